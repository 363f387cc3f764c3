#include "procs/plots/session_figures.h"

#include <cmath>
#include <limits>

namespace femservo::plots {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Title(const std::string& what, const Session& s) { return what + " (" + s.title + ")"; }

/// The first (or, with `last`, the final) known position; NaN if none is.
Eigen::Vector3d FirstFinite(const std::vector<Eigen::Vector3d>& p, bool last) {
  for (size_t k = 0; k < p.size(); ++k) {
    const Eigen::Vector3d& q = p[last ? p.size() - 1 - k : k];
    if (q.allFinite()) return q;
  }
  return Eigen::Vector3d::Constant(kNaN);
}

}  // namespace

Eigen::Matrix3d CameraFrameView() {
  Eigen::Matrix3d R;
  R << 1, 0, 0,  //
      0, 0, 1,   //
      0, -1, 0;
  return R;
}

Figure ErrorFigure(const Session& s) {
  Figure f;
  f.title = Title("feature error x_f - x_f* in C vs time", s);
  const int n = static_cast<int>(s.feature_ids.size());
  f.height_px = 60 + 230 * std::max(1, n);
  for (int id : s.feature_ids) {
    Panel2d p;
    p.title = "feature " + std::to_string(id);
    p.x_label = "t (s)";
    p.y_label = "error (mm)";
    const char* names[4] = {"x", "y", "z", "norm"};
    for (int k = 0; k < 4; ++k) {
      Series2d line;
      line.label = k < 3 ? std::string("e_") + names[k] : "|e|";
      line.colour = k < 3 ? PaletteColour(k) : Rgb{0, 0, 0};
      line.width_px = k < 3 ? 1.5 : 2.5;
      p.series.push_back(line);
    }
    int64_t task = 0;
    bool first = true;
    for (const ErrorSample& e : s.errors) {
      if (e.feature_id != id) continue;
      const bool task_changed = !first && e.task_id != task;
      first = false;
      task = e.task_id;
      for (int k = 0; k < 4; ++k) {
        Series2d& line = p.series[static_cast<size_t>(k)];
        if (task_changed) line.x.push_back(e.t), line.y.push_back(kNaN);  // no line across tasks
        line.x.push_back(e.t);
        line.y.push_back(1e3 * (k < 3 ? e.e_C(k) : e.e_C.norm()));
      }
    }
    f.panels.push_back(p);
  }
  return f;
}

Figure TwistFigure(const Session& s) {
  Figure f;
  f.title = Title("commanded gripper twist V_G in C vs time", s);
  f.height_px = 520;
  const char* names[6] = {"v_x", "v_y", "v_z", "w_x", "w_y", "w_z"};
  for (int half = 0; half < 2; ++half) {
    Panel2d p;
    p.title = half == 0 ? "linear velocity" : "angular velocity";
    p.x_label = "t (s)";
    p.y_label = half == 0 ? "v (m/s)" : "w (rad/s)";
    for (int k = 0; k < 3; ++k) {
      Series2d line;
      line.label = names[3 * half + k];
      line.colour = PaletteColour(k);
      for (const TwistSample& tw : s.twists) {
        line.x.push_back(tw.t);
        line.y.push_back(tw.V_G_C(3 * half + k));
      }
      p.series.push_back(line);
    }
    f.panels.push_back(p);
  }
  return f;
}

Figure TrajectoryFigure(const Session& s) {
  Figure f;
  f.title = Title("feature trajectories in C, " + s.positions_from, s);
  f.width_px = 900;
  f.height_px = 760;
  Panel3d p;
  p.title = "equal axes, mm";
  p.axis_labels = {"x_C (mm)", "y_C (mm)", "z_C (mm)"};
  p.R_display_data = CameraFrameView();
  for (size_t i = 0; i < s.trajectories.size(); ++i) {
    const Trajectory& tr = s.trajectories[i];
    const Rgb colour = PaletteColour(static_cast<int>(i));
    const std::string name = "feature " + std::to_string(tr.feature_id);
    Line3d line{name, {}, colour};
    for (const Eigen::Vector3d& p_C : tr.p_C) line.points.push_back(1e3 * p_C);
    p.lines.push_back(line);
    for (const Eigen::Vector3d& t_C : tr.targets_C) p.markers.push_back({MarkerRole::kTarget, 1e3 * t_C, colour, name});
    const Eigen::Vector3d start = FirstFinite(tr.p_C, false);
    if (start.allFinite()) {
      p.markers.push_back({MarkerRole::kStart, 1e3 * start, colour, name});
      p.markers.push_back({MarkerRole::kEnd, 1e3 * FirstFinite(tr.p_C, true), colour, name});
    }
  }
  f.panel_3d = p;
  return f;
}

}  // namespace femservo::plots
