#include "procs/femservo_tool/deployment.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "controller/workspace_guard.h"
#include "procs/runtime/lcm_url.h"
#include "robot_bridge/twist_limits.h"

namespace femservo::tool {

std::string Deployment::FirstRepeatedName() const {
  std::set<std::string> names;
  for (const ProcessSpec& p : processes) {
    if (!names.insert(p.name).second) return p.name;
  }
  return "";
}

void Deployment::CheckConsistent() const {
  for (size_t i = 0; i < processes.size(); ++i) {
    const ProcessSpec& p = processes[i];
    const std::string key = "processes[" + std::to_string(i) + "]";
    std::error_code ec;  // the throwing exists() fails on a name too long, for one
    CheckConfig(p.config.empty() || std::filesystem::is_regular_file(p.config, ec), key + ".config",
                "file " + p.config + " does not exist (or is not a regular file)");
  }
  const std::string ttl = UrlOption(lcm_url, "ttl");
  const bool multi_host = Hosts().size() > 1;
  CheckConfig(!multi_host || (ttl != "" && ttl != "0"), "lcm_url",
              "processes on several hosts need ttl >= 1 (ttl=0 keeps traffic on one host)");
  // Unauthenticated only where nothing can reach it from another machine.
  CheckConfig(!unauthenticated || !multi_host, "unauthenticated",
              "a deployment across hosts must authenticate its commands: remove unauthenticated and name a key_file");
  CheckConfig(!unauthenticated || ttl == "0", "unauthenticated",
              "needs an LCM URL with ttl=0 (this one, " + lcm_url + ", reaches other machines)");
  CheckConfig(!unauthenticated || key_file.empty(), "unauthenticated", "true with a key_file: choose one");
  CheckConfig(!multi_host || !key_file.empty(), "key_file",
              "a deployment across hosts must name the command key file, the same on every host (femservo keygen)");
  CheckCamera();
  CheckWorkspace();
}

void Deployment::CheckWorkspace() const {
  const auto find = [&](const char* kind) -> const ProcessSpec* {
    const auto it =
        std::find_if(processes.begin(), processes.end(), [&](const ProcessSpec& p) { return IsKind(p, kind); });
    return it == processes.end() ? nullptr : &*it;
  };
  const ProcessSpec* bridge = find("robot_bridge");
  const ProcessSpec* controller = find("controller");
  if (bridge == nullptr || controller == nullptr) return;
  // Each process's box as it reads it: its config's workspace, else its default.
  const auto box = [](const ProcessSpec& p, const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
    std::vector<double> lo(min.data(), min.data() + 3), hi(max.data(), max.data() + 3);
    if (!p.config.empty()) {
      ConfigNode w = ConfigNode::LoadFile(p.config).Child("workspace");
      w.Get("min", &lo);
      w.Get("max", &hi);
    }
    lo.insert(lo.end(), hi.begin(), hi.end());
    return lo;
  };
  const bridge::WorkspaceBox bridge_default;
  const control::WorkspaceLimits controller_default;
  const std::vector<double> b = box(*bridge, bridge_default.min, bridge_default.max);
  const std::vector<double> c = box(*controller, controller_default.min, controller_default.max);
  if (b == c) return;
  const auto text = [](const std::vector<double>& v) {
    std::ostringstream s;
    s << "{min: [";
    for (size_t i = 0; i < v.size(); ++i) s << (i == 3 ? "], max: [" : i > 0 ? ", " : "") << v[i];
    s << "]}";
    return s.str();
  };
  throw ConfigError(
      "processes", controller->name + "'s workspace " + text(c) + " is not " + bridge->name + "'s " + text(b) +
                       ": give " +
                       (controller->config.empty() ? std::string("the controller a config with") : controller->config) +
                       " the bridge's workspace (the controller keeps the gripper inside it)");
}

void Deployment::CheckCamera() const {
  const auto camera_it = std::find_if(processes.begin(), processes.end(),
                                      [](const ProcessSpec& p) { return IsKind(p, "camera_capture"); });
  const ProcessSpec* camera = camera_it == processes.end() ? nullptr : &*camera_it;
  const std::string image_url = image_lcm_url.empty() ? ImageLcmUrl(lcm_url) : image_lcm_url;
  const std::string image_ttl = UrlOption(image_url, "ttl");
  for (size_t i = 0; camera != nullptr && i < processes.size(); ++i) {
    const ProcessSpec& p = processes[i];
    const bool reads_images = IsKind(p, "segmenter") || IsKind(p, "marker_tracker");
    if (!reads_images || p.host == camera->host || (image_ttl != "" && image_ttl != "0")) continue;
    throw ConfigError("image_lcm_url", p.name + " (host " + p.host + ") reads CAMERA_RGBD from " + camera->name +
                                           " (host " + camera->host + "), but images stay on the camera's host (" +
                                           image_url + "): run " + p.name + " on " + camera->host +
                                           ", or set image_lcm_url with ttl=1 (~39 MB/s of raw frames on the lab "
                                           "network)");
  }
  const bool has_world =
      std::any_of(processes.begin(), processes.end(), [](const ProcessSpec& p) { return IsKind(p, "sim_world"); });
  for (size_t i = 0; i < processes.size(); ++i) {
    const ProcessSpec& p = processes[i];
    if (!IsKind(p, "camera_capture") || has_world || ConfiguredBackend(p) != "sim") continue;
    throw ConfigError("processes[" + std::to_string(i) + "]",
                      p.name + " has the simulated camera (backend sim" +
                          (p.config.empty() ? ", the default: no config" : " in " + p.config) +
                          "), which renders what sim_world publishes, and this deployment has no sim_world: give "
                          "it a config with backend: realsense (or files), or add femservo_sim_world");
  }
}

bool IsKind(const ProcessSpec& p, const std::string& kind) {
  const std::string base = std::filesystem::path(p.binary).filename().string();
  return base == "femservo_" + kind;
}

std::string ConfiguredBackend(const ProcessSpec& p) {
  std::string backend = "sim";
  if (p.config.empty()) return backend;
  ConfigNode n = ConfigNode::LoadFile(p.config);
  n.Get("backend", &backend);
  return backend;
}

std::vector<const ProcessSpec*> Deployment::ForHost(const std::string& host) const {
  std::vector<const ProcessSpec*> out;
  for (const ProcessSpec& p : processes) {
    if (host.empty() || p.host == host) out.push_back(&p);
  }
  return out;
}

std::vector<std::string> Deployment::Hosts() const {
  std::vector<std::string> hosts;
  for (const ProcessSpec& p : processes) {
    bool known = false;
    for (const std::string& h : hosts) known = known || h == p.host;
    if (!known) hosts.push_back(p.host);
  }
  return hosts;
}

Deployment LoadDeployment(const std::string& path) {
  Deployment d;
  try {
    ConfigNode root = ConfigNode::LoadFile(path);
    ReadConfig(root, &d);
    const std::filesystem::path dir = std::filesystem::absolute(path).parent_path();
    for (ProcessSpec& p : d.processes) {
      if (!p.config.empty() && std::filesystem::path(p.config).is_relative()) {
        p.config = (dir / p.config).lexically_normal().string();
      }
    }
    if (!d.key_file.empty() && std::filesystem::path(d.key_file).is_relative()) {
      d.key_file = (dir / d.key_file).lexically_normal().string();
    }
    d.CheckConsistent();
  } catch (const ConfigError& e) {
    throw e.InFile(path);
  }
  d.path = path;
  return d;
}

}  // namespace femservo::tool
