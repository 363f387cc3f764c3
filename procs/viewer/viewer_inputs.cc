#include "procs/viewer/viewer_inputs.h"

#include "procs/runtime/channels.h"
#include "procs/runtime/wire_schema.h"
#include "procs/translators/message_checks.h"
#include "procs/viewer/scene_geometry.h"

namespace femservo::viewer {
namespace {

std::string Str(int64_t v) { return std::to_string(v); }

ValidationResult Frame(const std::string& frame, const char* expected) {
  if (frame != expected) return "frame '" + frame.substr(0, 20) + "', expected " + expected;
  return std::nullopt;
}

ValidationResult Indices(const std::vector<int32_t>& idx, int64_t n, const char* what) {
  for (int32_t i : idx) {
    if (i < 0 || i >= n) return std::string(what) + " index " + Str(i) + " outside [0, " + Str(n) + ")";
  }
  return std::nullopt;
}

/// Wire check, decode, semantic check.
template <class Msg>
std::string Decode(const void* data, size_t size, ValidationResult (*check)(const Msg&),
                   std::shared_ptr<const Msg>* out) {
  const wire::TypeSchema* schema = wire::FindTypeByFingerprint(static_cast<uint64_t>(Msg::getHash()));
  if (schema == nullptr) return "no wire schema for this type";
  if (std::optional<std::string> err = wire::CheckEncoded(*schema, data, size)) return *err;
  auto msg = std::make_shared<Msg>();
  if (msg->decode(data, 0, static_cast<int>(size)) != static_cast<int>(size)) return "decode failed";
  if (ValidationResult err = check(*msg)) return *err;
  *out = std::move(msg);
  return "";
}

}  // namespace

const std::vector<std::string>& ViewedChannels() {
  static const std::vector<std::string> kChannels = {
      channels::kFemState,         channels::kObjectCloud,   channels::kFeaturePoints, channels::kTask,
      channels::kDeformationModel, channels::kControlStatus, channels::kRobotState,    channels::kSimObjectTruth};
  return kChannels;
}

ValidationResult CheckFemState(const fem_state_t& m) {
  if (ValidationResult e = Frame(m.header.frame, "C")) return e;
  if (m.n_nodes < 1 || m.n_nodes > 1000000) return "n_nodes = " + Str(m.n_nodes) + " outside [1, 1e6]";
  if (m.n3 != 3 * m.n_nodes) return "n3 = " + Str(m.n3) + " but n_nodes = " + Str(m.n_nodes);
  if (m.n_tets < 0 || m.n4 != 4 * m.n_tets) return "n4 = " + Str(m.n4) + " but n_tets = " + Str(m.n_tets);
  return Indices(m.tets, m.n_nodes, "tets");
}

ValidationResult CheckCloud(const point_cloud_t& m) {
  if (ValidationResult e = Frame(m.header.frame, "C")) return e;
  if (m.n < 0 || m.n > 10000000) return "n = " + Str(m.n) + " outside [0, 1e7]";
  if (m.n3 != 3 * m.n) return "n3 = " + Str(m.n3) + " but n = " + Str(m.n);
  return std::nullopt;
}

ValidationResult CheckTask(const task_t& m) {
  if (m.action < task_t::ACTION_START || m.action > task_t::ACTION_RESUME)
    return "action " + Str(m.action) + " unknown";
  if (m.action != task_t::ACTION_START) return std::nullopt;
  if (ValidationResult e = Frame(m.header.frame, "C")) return e;
  if (m.n_features < 1 || m.n_features > 1000) return "n_features = " + Str(m.n_features) + " outside [1, 1000]";
  if (m.n_steps < 1 || m.n_targets != 3 * m.n_features * m.n_steps)
    return std::string("n_targets must be 3 n_features n_steps");
  return std::nullopt;
}

ValidationResult CheckStatus(const control_status_t& m) {
  if (m.n3 < 0 || m.n3 % 3 != 0 || m.n3 > 3000) return "n3 = " + Str(m.n3) + " not 3 F with F in [0, 1000]";
  return std::nullopt;
}

ValidationResult CheckTruth(const sim_object_truth_t& m) {
  if (ValidationResult e = Frame(m.header.frame, "C")) return e;
  return CheckSimObjectTruth(m);
}

std::string ViewerInputs::Ingest(const std::string& channel, const void* data, size_t size) {
  std::string err;
  auto keep = [&](auto& slot, auto decoded) {
    if (!err.empty()) return;
    std::lock_guard<std::mutex> lock(mutex_);
    slot.msg = std::move(decoded);
    slot.changed = true;
  };
  if (channel == channels::kFemState) {
    std::shared_ptr<const fem_state_t> m;
    err = Decode(data, size, &CheckFemState, &m);
    std::shared_ptr<const std::vector<int32_t>> surface;
    if (err.empty() && m->n_tets > 0)
      surface = std::make_shared<const std::vector<int32_t>>(SurfaceTriangles(m->tets, m->x));
    if (err.empty()) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (surface) {
        latest_.surface = surface;
        latest_.surface_nodes = m->n_nodes;
        latest_.surface_changed = true;
      }
    }
    keep(latest_.fem, m);
  } else if (channel == channels::kObjectCloud) {
    std::shared_ptr<const point_cloud_t> m;
    err = Decode(data, size, &CheckCloud, &m);
    keep(latest_.cloud, m);
  } else if (channel == channels::kFeaturePoints) {
    std::shared_ptr<const feature_points_t> m;
    err = Decode(data, size, &CheckFeaturePoints, &m);
    keep(latest_.features, m);
  } else if (channel == channels::kTask) {
    std::shared_ptr<const task_t> m;
    err = Decode(data, size, &CheckTask, &m);
    if (err.empty() && m->action != task_t::ACTION_START) return "";  // only a START has targets
    keep(latest_.task, m);
  } else if (channel == channels::kDeformationModel) {
    std::shared_ptr<const deformation_model_t> m;
    err = Decode(data, size, &CheckDeformationModel, &m);
    keep(latest_.model, m);
  } else if (channel == channels::kControlStatus) {
    std::shared_ptr<const control_status_t> m;
    err = Decode(data, size, &CheckStatus, &m);
    keep(latest_.status, m);
  } else if (channel == channels::kRobotState) {
    std::shared_ptr<const robot_state_t> m;
    err = Decode(data, size, &CheckRobotState, &m);
    keep(latest_.robot, m);
  } else if (channel == channels::kSimObjectTruth) {
    std::shared_ptr<const sim_object_truth_t> m;
    err = Decode(data, size, &CheckTruth, &m);
    keep(latest_.truth, m);
  } else {
    return "";  // not a channel the viewer shows
  }
  return err;
}

InputSnapshot ViewerInputs::Take() {
  std::lock_guard<std::mutex> lock(mutex_);
  InputSnapshot s = latest_;
  latest_.fem.changed = latest_.cloud.changed = latest_.features.changed = latest_.task.changed = false;
  latest_.model.changed = latest_.status.changed = latest_.robot.changed = latest_.truth.changed = false;
  latest_.surface_changed = false;
  return s;
}

void ViewerInputs::Clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  latest_ = InputSnapshot{};
}

}  // namespace femservo::viewer
