#pragma once
/// @file
/// The whole simulated femservo system split over two "machines" — two
/// network namespaces of a NamespaceLan — as deploy/sim-two-hosts.yaml names
/// them: fem_server on "fem-host"; robot_bridge, controller and the
/// simulated sources (sim_world, camera_capture, segmenter, marker_tracker)
/// on "robot-host"; LCM with ttl=1 and a command key file. Each host runs
/// `femservo launch <deployment> --host NAME` in its namespace.
///
/// With `Options::relays`, fem-host's processes are instead started one by
/// one behind two femservo_relays at its edge (one per direction), which drop
/// and delay every message crossing it: fem_server then talks on a URL local
/// to fem-host.
///
/// The test observes from inside the namespaces: on robot-host, what the
/// bridge side sees (ROBOT_STATE checked against the bridge's limits,
/// CONTROL_STATUS, DEFORMATION_MODEL as it arrives, HEARTBEAT); on fem-host,
/// the ROBOT_STATE and OBJECT_CLOUD that reach fem_server. Times are this
/// host's monotonic clock (s) at receipt. Everything started is stopped, and
/// the namespaces removed, by the destructor, also when a test fails.

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "femservo/control_status_t.hpp"
#include "femservo/deformation_model_t.hpp"
#include "femservo/heartbeat_t.hpp"
#include "femservo/robot_state_t.hpp"
#include "tests/harness/limit_watch.h"
#include "tests/harness/netns.h"
#include "tests/harness/process_harness.h"

namespace femservo::testing {

class TwoHostSystem {
 public:
  static constexpr const char* kFemHost = "fem-host";
  static constexpr const char* kRobotHost = "robot-host";

  struct Options {
    bool relays = false;            ///< fem-host behind two femservo_relays
    double drop_probability = 0.0;  ///< per message, each direction (relays only)
    double delay = 0.0;             ///< s, added each direction (relays only)
    /// s, GRIPPER_CMD deadline at the bridge (robot_bridge.yaml
    /// commands.timeout) and the controller's command validity; <= 0 keeps
    /// the shipped values (0.05, 0.1).
    double command_timeout = 0.0;
  };

  /// One ROBOT_STATE, reduced: the largest |dq| and |dq_cmd| over the joints.
  struct Motion {
    double t;
    double dq_max, dq_cmd_max;
    int8_t mode;
  };
  struct Status {
    double t;
    control_status_t msg;  ///< without its error vector
  };
  struct Arrival {
    double t;
    int64_t seq;
    int8_t status;  ///< DEFORMATION_MODEL status (0 for other channels)
  };

  /// Builds the LAN, the key, the deployment; starts both hosts. Throws on a
  /// setup failure (with the command's output).
  explicit TwoHostSystem(const Options& options);
  ~TwoHostSystem();
  TwoHostSystem(const TwoHostSystem&) = delete;
  TwoHostSystem& operator=(const TwoHostSystem&) = delete;

  /// Waits up to `timeout` s until robot-host sees the bridge armed, a
  /// tracked DEFORMATION_MODEL and CONTROL_STATUS. "" when ready, else what
  /// was missing.
  std::string WaitReady(double timeout);

  /// `femservo task --relative` from robot-host: feature `feature` moved by
  /// `offset_C` (m, in C) from where it is measured now. Returns the task id.
  /// Throws when the tool fails.
  int64_t SendRelativeTask(int feature, double dx, double dy, double dz);

  /// Polls until `pred` holds for a CONTROL_STATUS of `task_id` received
  /// after `since`; the first such status, or nullopt after `timeout` s.
  /// (A stream that stalls past the bridge's 50 ms command timeout on this
  /// 2-core host is a hold, not a fault: holds() counts them.)
  std::optional<Status> WaitStatus(int64_t task_id, double since, double timeout,
                                   bool (*pred)(const control_status_t&));
  /// The first DEFORMATION_MODEL received on robot-host after `since` with
  /// `status`, waiting up to `timeout` s.
  std::optional<Arrival> WaitModel(double since, int8_t status, double timeout);
  /// Polls until the robot, seen on robot-host, has been at rest (every
  /// |dq| and |dq_cmd| below `eps` rad/s) for `hold` s, from a time >= since.
  /// The first time of that rest, or nullopt after `timeout` s.
  std::optional<double> WaitRest(double since, double eps, double hold, double timeout);
  /// Polls until a ROBOT_STATE after `since` shows |dq_cmd| above `eps`.
  std::optional<double> WaitMotion(double since, double eps, double timeout);
  /// For failure messages: how task `task_id` went since `since` — the
  /// reasons given and how often, the state, and the feature error (last,
  /// smallest) over the last 5 s.
  std::string TaskHistory(int64_t task_id, double since);
  /// Why the robot is held at rest now, as robot-host sees it: "bridge:
  /// <ROBOT_STATE fault>" or "controller: <CONTROL_STATUS reason>"; "" when
  /// neither gives one.
  std::string StopReason();
  /// Polls until the last ROBOT_STATE shows the robot running with |dq_cmd|
  /// above `eps`.
  bool WaitMovingNow(double eps, double timeout);
  /// The largest |dq_cmd| of the last ROBOT_STATE received before `t` (0: none).
  double SpeedBefore(double t);

  /// Latest HEARTBEAT of each process seen on robot-host (and the first pid).
  struct Liveness {
    heartbeat_t last;
    int32_t first_pid = 0;
    double t = -1.0;
  };
  std::map<std::string, Liveness> heartbeats();
  /// "" when every process of the deployment sent a HEARTBEAT within
  /// `max_age` s under the pid it started with; otherwise who did not.
  std::string CheckAlive(double max_age);

  /// Messages of `channel` (ROBOT_STATE, OBJECT_CLOUD seen on fem-host;
  /// DEFORMATION_MODEL, CONTROL_STATUS seen on robot-host) received in
  /// [from, to], and how many of the publisher's seq in that span never came.
  struct Count {
    int64_t received = 0;
    int64_t lost = 0;
  };
  Count Arrivals(const std::string& channel, double from, double to);

  /// Command-timeout holds of the bridge so far (ROBOT_STATE command_holds).
  int64_t holds();

  NamespaceLan& lan() { return *lan_; }
  LimitWatch& limits() { return *limits_; }
  const std::string& url() const { return url_; }
  /// The robot_bridge.yaml the bridge runs with.
  const std::string& bridge_config() const { return bridge_config_; }
  /// For failure messages: what robot-host saw last (CONTROL_STATUS,
  /// DEFORMATION_MODEL, ROBOT_STATE, each process's HEARTBEAT), then the
  /// end of what the launchers and processes printed.
  std::string Outputs();

 private:
  void ObserveRobotHost();
  void ObserveFemHost(const std::string& url);
  std::string WriteDeployment(const Options& options);
  std::string ConfigCopy(const std::string& name, const std::string& from, const std::string& to);
  void StartFemHostBehindRelays(const Options& options);

  std::string root_;
  std::string url_;
  TempDir dir_;
  std::string key_file_;
  std::string bridge_config_;
  std::unique_ptr<NamespaceLan> lan_;  // destroyed last: kills what is left inside
  std::unique_ptr<LimitWatch> limits_;
  std::vector<std::string> names_;     // every process of the deployment
  std::vector<std::pair<std::string, std::unique_ptr<TestProcess>>> processes_;
  std::mutex mutex_;
  std::vector<Motion> motion_;
  std::vector<Status> statuses_;
  std::map<std::string, std::vector<Arrival>> arrivals_;
  std::map<std::string, Liveness> heartbeats_;
  std::vector<std::string> mode_changes_;  // the bridge's, as seen: time, mode, fault
  std::string last_fault_;                 // of the last ROBOT_STATE
  int64_t holds_ = 0;
  std::unique_ptr<TestNode> robot_node_, fem_node_;  // stopped before the state above dies
};

}  // namespace femservo::testing
