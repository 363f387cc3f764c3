#include "procs/closed_loop_sim/closed_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <optional>
#include <random>
#include <string_view>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "controller/servo_controller.h"
#include "femservo/deformation_model_t.hpp"
#include "femservo/feature_points_t.hpp"
#include "femservo/gripper_cmd_t.hpp"
#include "perception/apriltag_tracker.h"
#include "perception/color_segmenter.h"
#include "perception/sim_camera.h"
#include "procs/camera_capture/camera_capture_config.h"
#include "procs/closed_loop_sim/convergence_metrics.h"
#include "procs/closed_loop_sim/periodic_schedule.h"
#include "procs/closed_loop_sim/trace_csv.h"
#include "procs/controller/controller_config.h"
#include "procs/fem_server/cloud_motion.h"
#include "procs/fem_server/tracked_model.h"
#include "procs/marker_tracker/marker_tracker_config.h"
#include "procs/robot_bridge/bridge_process_config.h"
#include "procs/segmenter/segmenter_config.h"
#include "procs/sim_world/sim_object.h"
#include "procs/translators/controller_translators.h"
#include "procs/translators/feature_translator.h"
#include "procs/translators/fem_server_translators.h"
#include "robot_bridge/bridge_core.h"
#include "robot_bridge/sim_backend.h"

namespace femservo {
namespace {

constexpr double kTick = 1e-3;                       // s, the bridge's period
constexpr int64_t kEpochUtime = 1'800'000'000'000'000;  // us: simulated wall clock at t = 0
constexpr int64_t kSession = 1;

int64_t Utime(double t) { return kEpochUtime + static_cast<int64_t>(std::llround(t * 1e6)); }

/// Perception output waiting for its latency.
struct Delivery {
  double available = 0;
  CloudSample cloud;
  feature_points_t features;
};

}  // namespace

struct ClosedLoop::Parts {
  BridgeProcessConfig bridge_config;
  ControllerConfig controller_config;
  SimWorldConfig world_config;
  FemServerConfig model_config;
  SegmenterConfig segmenter_config;
  MarkerTrackerConfig tracker_config;
  CameraCaptureConfig camera_config;

  std::unique_ptr<bridge::BridgeCore> bridge;
  std::unique_ptr<bridge::SimPanda> panda;
  std::unique_ptr<SimObject> world;
  std::unique_ptr<TrackedModel> model;
  std::unique_ptr<control::ServoController> servo;
  std::unique_ptr<perception::SimCamera> camera;
  std::unique_ptr<perception::ColorSegmenter> segmenter;
  std::unique_ptr<perception::AprilTagTracker> tracker;
};

std::string SimSummary::Line() const {
  std::string s = scenario + " (" + law + "): ";
  char buf[160];
  if (converged) {
    std::snprintf(buf, sizeof(buf), "converged in %.2f s (within the band after %.2f s)", time_to_converge,
                  time_to_band);
  } else {
    std::snprintf(buf, sizeof(buf), "NOT converged%s%s", stop_reason.empty() ? "" : ": ", stop_reason.c_str());
  }
  s += buf;
  for (size_t i = 0; i < feature_ids.size(); ++i) {
    std::snprintf(buf, sizeof(buf), "; feature %d final error %.2f mm (true %.2f mm)", feature_ids[i],
                  1e3 * final_error[i], 1e3 * final_true_error[i]);
    s += buf;
  }
  std::snprintf(buf, sizeof(buf), "; overshoot %.2f mm; %.1f s simulated in %.1f s (%.1fx real time)%s",
                1e3 * max_overshoot, sim_time, wall_time, wall_time > 0 ? sim_time / wall_time : 0.0,
                left_workspace ? "; LEFT THE WORKSPACE" : "");
  return s + buf;
}

ClosedLoop::ClosedLoop(const Scenario& scenario) : scenario_(scenario), parts_(std::make_unique<Parts>()) {
  Parts& p = *parts_;
  p.bridge_config = LoadConfig<BridgeProcessConfig>(scenario.Resolve(scenario.bridge));
  p.controller_config = LoadConfig<ControllerConfig>(scenario.Resolve(scenario.controller));
  if (!scenario.law.empty()) p.controller_config.law = scenario.law;
  // The workspace is the bridge's: one declaration for both.
  p.controller_config.workspace.min = p.bridge_config.core.workspace.min;
  p.controller_config.workspace.max = p.bridge_config.core.workspace.max;
  p.world_config = LoadConfig<SimWorldConfig>(scenario.Resolve(scenario.world));
  p.model_config = LoadConfig<FemServerConfig>(scenario.Resolve(scenario.model));
  p.segmenter_config = LoadConfig<SegmenterConfig>(scenario.Resolve(scenario.segmenter));
  p.tracker_config = LoadConfig<MarkerTrackerConfig>(scenario.Resolve(scenario.marker_tracker));
  p.world_config.object.fixed = scenario.fixed;
  p.model_config.object.fixed = scenario.fixed;
  if (scenario.world_young_modulus > 0) p.world_config.object.params.young_modulus = scenario.world_young_modulus;
  if (scenario.model_young_modulus > 0) p.model_config.object.params.young_modulus = scenario.model_young_modulus;
  p.camera_config.sim.camera.seed = static_cast<uint32_t>(scenario.seed);
  p.bridge = std::make_unique<bridge::BridgeCore>(p.bridge_config.core);
  p.panda = std::make_unique<bridge::SimPanda>(p.bridge_config.sim);
  p.world = std::make_unique<SimObject>(p.world_config);
  p.model = std::make_unique<TrackedModel>(p.model_config);
  p.servo = std::make_unique<control::ServoController>(p.controller_config.ToServoParams());
  p.camera = std::make_unique<perception::SimCamera>(p.camera_config.sim.camera);
  p.segmenter = std::make_unique<perception::ColorSegmenter>(p.segmenter_config.options);
  p.tracker = std::make_unique<perception::AprilTagTracker>(p.tracker_config.options);
}

ClosedLoop::~ClosedLoop() = default;

// One run's state: the messages between the stages and their counters. Each
// stage is one method, run when its schedule is due.
struct ClosedLoop::RunState {
  RunState(const Scenario& sc, Parts& p)
      : sc(sc),
        p(p),
        F(static_cast<int>(sc.feature_ids.size())),
        rng(static_cast<uint32_t>(sc.seed)),
        noise(0.0, sc.feature_noise > 0 ? sc.feature_noise : 1.0),
        X_CB(p.bridge_config.core.X_BC.inverse()),
        metrics(F, sc.tolerance) {}

  // The bridge: commands that have arrived, its tick, the robot.
  void TickBridge(double t, bool heartbeat) {
    while (!commands.empty() && commands.front().first <= t) {
      p.bridge->OnCommand(commands.front().second, t, Utime(t));
      commands.pop_front();
    }
    if (heartbeat) p.bridge->OnControllerHeartbeat(t);
    out = &p.bridge->Tick(t, p.panda->state());
    p.panda->Step(kTick, out->dq_cmd);
    poses.Add(Utime(t), out->X_CG);
    const bridge::WorkspaceBox& box = p.bridge_config.core.workspace;
    metrics.GripperAt(out->X_BG.translation(), box.min, box.max);
  }

  // The true object, pushed while the scenario says so.
  void StepWorld(double t) {
    const double push_end = sc.push.at + sc.push.duration;
    if (sc.push.enabled() && t >= sc.push.at && t < push_end) {
      const Eigen::Vector3d centre = p.world->data().x.col(p.world->object().feature_nodes.front());
      p.world->Push(centre, sc.push.force_B, sc.push.radius);
    } else if (sc.push.enabled() && t >= push_end) {
      p.world->ClearPush();
    }
    p.world->Step(out->X_BG);
    truth = &p.world->Truth(X_CB);
  }

  // The camera: render, segment, features; delivered after the latency.
  void Capture(double t, const std::string& frame_dir, int frame_every) {
    const perception::RgbdImage image = p.camera->Render(*truth, frame_seq, Utime(t));
    if (frame_every > 0 && frame_seq % frame_every == 0) {
      cv::Mat bgr;
      cv::cvtColor(image.color, bgr, cv::COLOR_RGB2BGR);
      cv::imwrite(frame_dir + "/frame_" + std::to_string(frame_seq) + ".png", bgr);
    }
    Delivery d;
    d.available = t + sc.latency;
    const perception::SegmentedCloud seg = p.segmenter->Segment(image);
    d.cloud.p_CY.resize(3, static_cast<Eigen::Index>(seg.points_C.size()));
    for (size_t i = 0; i < seg.points_C.size(); ++i) d.cloud.p_CY.col(static_cast<Eigen::Index>(i)) = seg.points_C[i];
    d.cloud.seq = frame_seq;
    d.cloud.utime = Utime(t);
    std::vector<perception::MarkerMeasurement> found;
    if (sc.features_from == "markers") {
      found = p.tracker->Track(image);
    } else {
      for (const perception::MarkerTruth& marker : truth->markers) {
        perception::MarkerMeasurement f;
        f.id = marker.id;
        for (int a = 0; a < 3; ++a) f.p_C(a) = marker.p_CM(a) + (sc.feature_noise > 0 ? noise(rng) : 0.0);
        f.valid = true;
        found.push_back(f);
      }
    }
    if (sc.dropout.Covers(t)) {
      for (perception::MarkerMeasurement& f : found) {
        if (std::find(sc.feature_ids.begin(), sc.feature_ids.end(), f.id) != sc.feature_ids.end()) f.valid = false;
      }
    }
    d.features = FeaturesToMessage(found, image, frame_seq);
    pending.push_back(std::move(d));
    ++frame_seq;
  }

  // Perception output whose latency has passed reaches fem_server and the controller.
  void Deliver(double t) {
    while (!pending.empty() && pending.front().available <= t) {
      Delivery& d = pending.front();
      if (d.cloud.p_CY.cols() > 0) {
        cloud = std::move(d.cloud);
        cloud.received = t;
        have_cloud = true;
      }
      FeatureMeasurementFromMessage(d.features, t, &features);
      pending.pop_front();
    }
  }

  // The model (fem_server's core).
  void StepModel(double t, int k, bool log_events) {
    RobotSample robot;
    robot.X_CG = out->X_CG;
    robot.X_BG = out->X_BG;
    robot.V_G_C = out->V_G_C;
    robot.seq = k;
    robot.utime = Utime(t);
    robot.received = t;
    if (have_cloud) MoveCloudWithGripper(cloud, poses, out->X_CG, &cloud_moved);
    const auto t0 = std::chrono::steady_clock::now();
    const StepReport& report = p.model->Step(t, robot, have_cloud ? &cloud_moved : nullptr);
    const double step_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!report.event.empty() && log_events)
      std::fprintf(stderr, "  t = %5.2f s  model: %s\n", t, report.event.c_str());
    if (p.model->phase() != ModelPhase::kWaitingForRobot) {
      DeformationModelToMessage(*p.model, report, robot, step_time, &model_msg);
      model_msg.header.utime = Utime(t + report.state_lead);
      model_msg.header.seq = ++model_seq;
      ModelSnapshotFromMessage(model_msg, t, &snapshot);
    }
  }

  // The task, once the features are measured: the scenario's offsets from where they are.
  void StartTask(double t) {
    task_started = true;
    task_start = t;
    metrics.TaskStarted(t);
    control::TaskSpec spec;
    spec.feature_ids = sc.feature_ids;
    spec.tolerance = sc.tolerance;
    spec.hold = sc.hold;
    Eigen::VectorXd x0(3 * F);
    for (int i = 0; i < F; ++i) {
      const auto it = std::find(features.ids.begin(), features.ids.end(), sc.feature_ids[static_cast<size_t>(i)]);
      const size_t j = static_cast<size_t>(it - features.ids.begin());
      x0.segment<3>(3 * i) = it == features.ids.end()
                                 ? Eigen::Vector3d::Zero()
                                 : Eigen::Vector3d(features.p_C.segment<3>(3 * static_cast<Eigen::Index>(j)));
    }
    for (const Eigen::VectorXd& o : sc.offsets) spec.targets.push_back(x0 + o);
    p.servo->StartTask(spec, features, snapshot, t);
    if (!p.servo->task().active()) metrics.Refused(p.servo->task().reason());
  }

  // The controller: its cycle, the command to the bridge 1 ms later.
  const control::ServoCommand& Control(double t) {
    if (!task_started && t >= sc.start_after && features.received >= 0 &&
        (snapshot.valid || t >= sc.start_after + sc.start_wait)) {
      StartTask(t);
    }
    control::RobotPose robot;
    robot.received = t;
    robot.p_BG = out->X_BG.translation();
    robot.R_BC = out->X_BG.linear() * out->X_CG.linear().transpose();
    p.servo->ObserveRobot(robot);
    const control::ServoCommand& cmd = p.servo->Cycle(t, t - last_control, features, snapshot);
    last_control = t;
    bridge::GripperCommand g;
    g.utime = Utime(t);
    g.seq = cmd_seq++;
    g.source_seq = features.seq;
    g.source_utime = features.utime;
    g.session = kSession;
    g.twist_frame = gripper_cmd_t::FRAME_C;
    g.V_G = cmd.V_G_C;
    g.stop = !cmd.motion;
    g.timeout = p.controller_config.command_timeout;
    commands.emplace_back(t + kTick, g);
    return cmd;
  }

  // The task's figures after a control cycle; the trace row, if the task has
  // targets (the worst measured error in *worst).
  std::optional<TraceRow> Measure(double t, const control::ServoCommand& cmd, double* worst) {
    if (!task_started) return std::nullopt;
    const control::TaskSequencer& task = p.servo->task();
    metrics.TaskState(t, task.state() == control::TaskState::kDone, task.state() == control::TaskState::kStopped,
                      task.reason());
    if (task.spec().targets.empty()) return std::nullopt;
    TraceRow row;
    row.features = ErrorsAgainstTarget(sc.feature_ids, task.target(), features, truth);
    const bool last_step = task.step() + 1 == static_cast<int>(task.spec().targets.size());
    *worst = metrics.Errors(t, last_step, row.features);
    row.t = t;
    row.task_state = static_cast<int>(task.state());
    row.model_status = static_cast<int>(model_msg.status);
    row.tracking_residual = model_msg.tracking_residual;
    row.V_G_C = cmd.V_G_C;
    row.p_BG = out->X_BG.translation();
    row.target_C = task.target();
    return row;
  }

  const Scenario& sc;
  Parts& p;
  const int F;
  std::mt19937 rng;
  std::normal_distribution<double> noise;
  const Eigen::Isometry3d X_CB;
  ConvergenceMetrics metrics;
  const bridge::BridgeOutput* out = nullptr;  // the bridge's newest tick
  PoseHistory poses;
  std::deque<Delivery> pending;
  std::deque<std::pair<double, bridge::GripperCommand>> commands;
  control::FeatureMeasurement features;
  control::ModelSnapshot snapshot;
  CloudSample cloud, cloud_moved;
  bool have_cloud = false;
  deformation_model_t model_msg{};
  const perception::SceneTruth* truth = nullptr;  // the world's, valid until its next step
  int64_t frame_seq = 0, model_seq = 0, cmd_seq = 0;
  double last_control = 0;
  bool task_started = false;
  double task_start = 0, first_held = -1, ended = -1;
  int stops = 0;
  std::string last_reason;
};

SimSummary ClosedLoop::Run(std::ostream* csv, const std::function<void(double, double)>& progress) {
  Parts& p = *parts_;
  const auto wall0 = std::chrono::steady_clock::now();
  p.bridge->Start(0.0, p.panda->state());
  p.bridge->Arm(kSession, 0.0);
  RunState run(scenario_, p);
  PeriodicSchedule heartbeat(0.2, 0.0, 0.0), physics(p.world_config.physics_step), camera(1.0 / p.camera_config.rate),
      model(p.model->h()), control(1.0 / p.controller_config.rate), report(1.0, 1.0, 0.0);
  std::optional<TraceCsv> trace;
  if (csv) trace.emplace(*csv, scenario_.feature_ids);

  const int ticks = static_cast<int>(std::ceil(scenario_.duration / kTick));
  for (int k = 0; k <= ticks; ++k) {
    const double t = k * kTick;
    run.TickBridge(t, heartbeat.Due(t));
    if (physics.Due(t)) run.StepWorld(t);
    if (run.truth != nullptr && camera.Due(t)) run.Capture(t, frame_dir_, frame_every_);
    run.Deliver(t);
    if (model.Due(t)) run.StepModel(t, k, log_events_);
    if (!control.Due(t)) continue;
    const control::ServoCommand& cmd = run.Control(t);
    if (log_events_ && run.task_started) {
      // The controller's notes, as its log has them (a changed figure is not news).
      const std::string_view reason(cmd.reason);
      const std::string_view note = reason.substr(0, reason.find_first_of("(0123456789"));
      if (run.last_reason != note) {
        run.last_reason = note;
        std::fprintf(stderr, "  t = %5.2f s  controller: %s\n", t, cmd.reason[0] ? cmd.reason : "moving");
      }
    }
    if (run.task_started) {
      const control::TaskSequencer& task = p.servo->task();
      const double since = t - run.task_start;
      if (task.active() && !cmd.motion) ++run.stops;
      if (run.first_held < 0 && std::strstr(cmd.reason, "held at the workspace") != nullptr) run.first_held = since;
      if (run.ended < 0 && task.failure() != control::TaskFailure::kNone) run.ended = since;
    }
    double worst = 0;
    const std::optional<TraceRow> row = run.Measure(t, cmd, &worst);
    if (!row) continue;
    if (trace) trace->Write(*row);
    if (progress && report.Due(t)) progress(t, worst);
  }
  SimSummary summary;
  summary.scenario = scenario_.name;
  summary.law = p.controller_config.law;
  summary.feature_ids = scenario_.feature_ids;
  run.metrics.Fill(&summary);
  summary.failure = p.servo->task().failure();
  summary.stops = run.stops;
  summary.first_held = run.first_held;
  summary.ended = run.ended;
  if (!summary.converged && summary.stop_reason.empty() && run.task_started) {
    summary.stop_reason = "still running when the run ended";
  }
  summary.sim_time = scenario_.duration;
  summary.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return summary;
}

}  // namespace femservo
