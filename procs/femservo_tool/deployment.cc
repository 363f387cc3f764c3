#include "procs/femservo_tool/deployment.h"

#include <filesystem>
#include <set>

#include "procs/runtime/lcm_url.h"

namespace femservo::tool {

void ProcessSpec::Read(ConfigNode& n) {
  n.Require("name", &name);
  n.Require("binary", &binary);
  n.Get("config", &config);
  n.Get("host", &host);
  n.Get("args", &args);
  n.Get("start_timeout", &start_timeout);
  n.Get("restart", &restart);
}

void Deployment::Read(ConfigNode& n) {
  n.Require("name", &name);
  n.Get("lcm_url", &lcm_url);
  n.Get("key_file", &key_file);
  n.Get("unauthenticated", &unauthenticated);
  ConfigNode r = n.Child("restart");
  r.Get("max_restarts", &restart.max_restarts);
  r.Get("backoff_initial", &restart.backoff_initial);
  r.Get("backoff_max", &restart.backoff_max);
  for (ConfigNode& p : n.Children("processes")) {
    ProcessSpec spec;
    spec.Read(p);
    processes.push_back(spec);
  }
}

void Deployment::Validate() const {
  CheckConfig(!processes.empty(), "processes", "at least one process is needed");
  std::set<std::string> names;
  for (size_t i = 0; i < processes.size(); ++i) {
    const ProcessSpec& p = processes[i];
    const std::string key = "processes[" + std::to_string(i) + "]";
    CheckConfig(!p.name.empty(), key + ".name", "must not be empty");
    CheckConfig(names.insert(p.name).second, key + ".name", "'" + p.name + "' is used twice");
    CheckConfig(!p.binary.empty(), key + ".binary", "must not be empty");
    CheckConfig(!p.host.empty(), key + ".host", "must not be empty");
    CheckRange(key + ".start_timeout", p.start_timeout, 0.1, 600.0);
    std::error_code ec;  // the throwing exists() fails on a name too long, for one
    CheckConfig(p.config.empty() || std::filesystem::exists(p.config, ec), key + ".config",
                "file " + p.config + " does not exist");
  }
  CheckRange("restart.max_restarts", restart.max_restarts, 0, 1000);
  CheckRange("restart.backoff_initial", restart.backoff_initial, 0.0, 600.0);
  CheckRange("restart.backoff_max", restart.backoff_max, restart.backoff_initial, 3600.0);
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
    d.Read(root);
    root.CheckAllKeysRead();
    const std::filesystem::path dir = std::filesystem::absolute(path).parent_path();
    for (ProcessSpec& p : d.processes) {
      if (!p.config.empty() && std::filesystem::path(p.config).is_relative()) {
        p.config = (dir / p.config).lexically_normal().string();
      }
    }
    if (!d.key_file.empty() && std::filesystem::path(d.key_file).is_relative()) {
      d.key_file = (dir / d.key_file).lexically_normal().string();
    }
    d.Validate();
  } catch (const ConfigError& e) {
    throw e.InFile(path);
  }
  d.path = path;
  return d;
}

}  // namespace femservo::tool
