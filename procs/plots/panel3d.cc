// DrawPanel3d (figure_renderer.h): trajectories in a cube with equal axes,
// its edges, the three axes' names and range, markers and a legend.
#include <cmath>
#include <cstdio>

#include "procs/plots/axis_ticks.h"
#include "procs/plots/equal_axes_view.h"
#include "procs/plots/figure_renderer.h"

namespace femservo::plots {
namespace {

const Rgb kBox{150, 150, 150};
const Rgb kText{40, 40, 40};
constexpr double kMinSide = 1e-6;  // data units: a trajectory that does not move still gets a cube

std::string Str(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

MarkerShape ShapeOf(MarkerRole role) {
  switch (role) {
    case MarkerRole::kStart: return MarkerShape::kCircle;
    case MarkerRole::kTarget: return MarkerShape::kCross;
    case MarkerRole::kEnd: return MarkerShape::kSquare;
  }
  return MarkerShape::kCircle;
}

Eigen::Vector3d Corner(const EqualAxesView& v, int i) {
  const Eigen::Vector3d u((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
  return v.centre() + v.half_side() * u;
}

Point Mid(Point a, Point b) { return {0.5 * (a.x + b.x), 0.5 * (a.y + b.y)}; }

/// The cube's 12 edges; along each data axis, the edge lowest on screen (or,
/// for an axis that runs up the screen, the leftmost) carries its name and range.
void DrawCube(const Panel3d& panel, const EqualAxesView& v, Canvas* c) {
  const Point centre = v.Project(v.centre());
  const double half = v.half_side();
  for (int axis = 0; axis < 3; ++axis) {
    const int bit = 1 << axis;
    int best = -1;
    double best_score = -1e300;
    for (int i = 0; i < 8; ++i) {
      if (i & bit) continue;
      const Point a = v.Project(Corner(v, i)), b = v.Project(Corner(v, i | bit));
      c->Polyline({a, b}, kBox, 1, "box", "");
      const bool vertical = std::abs(b.y - a.y) > std::abs(b.x - a.x);
      const Point m = Mid(a, b);
      const double score = vertical ? -m.x : m.y;
      if (score > best_score) best_score = score, best = i;
    }
    const Point a = v.Project(Corner(v, best)), b = v.Project(Corner(v, best | bit));
    const Point m = Mid(a, b);
    const double dx = m.x - centre.x, dy = m.y - centre.y, n = std::max(1e-9, std::hypot(dx, dy));
    const Point label{m.x + 34 * dx / n, m.y + 34 * dy / n + 4};
    c->Text(label, panel.axis_labels[static_cast<size_t>(axis)], 12, Anchor::kMiddle, kText);
    // The range at the edge's ends, moved a little along the edge so that two
    // axes' labels at a shared corner do not overlap.
    const double lo = v.centre()(axis) - half, hi = v.centre()(axis) + half;
    const Point at_lo{a.x + 0.12 * (m.x - a.x) + 14 * dx / n, a.y + 0.12 * (m.y - a.y) + 14 * dy / n + 4};
    const Point at_hi{b.x + 0.12 * (m.x - b.x) + 14 * dx / n, b.y + 0.12 * (m.y - b.y) + 14 * dy / n + 4};
    c->Text(at_lo, FormatTick(lo, half / 100), 10, Anchor::kMiddle, kText);
    c->Text(at_hi, FormatTick(hi, half / 100), 10, Anchor::kMiddle, kText);
  }
}

void DrawLegend(const Panel3d& panel, Point at, Canvas* c) {
  double y = at.y;
  for (const Line3d& l : panel.lines) {
    c->Polyline({{at.x, y - 4}, {at.x + 22, y - 4}}, l.colour, 2.5, "legend", "");
    c->Text({at.x + 28, y}, l.label, 12, Anchor::kStart, kText);
    y += 18;
  }
  for (MarkerRole role : {MarkerRole::kStart, MarkerRole::kTarget, MarkerRole::kEnd}) {
    y += 2;
    // A legend marker has role "legend-<role>", so a count of data-role="start" stays the data's.
    c->Marker({at.x + 11, y - 4}, ShapeOf(role), kText, 9, std::string("legend-") + RoleName(role), "");
    c->Text({at.x + 28, y}, RoleName(role), 12, Anchor::kStart, kText);
    y += 18;
  }
}

}  // namespace

void DrawPanel3d(const Panel3d& panel, Point tl, Point br, Canvas* c) {
  std::vector<Eigen::Vector3d> all;
  for (const Line3d& l : panel.lines) all.insert(all.end(), l.points.begin(), l.points.end());
  for (const Marker3d& m : panel.markers) all.push_back(m.p);
  const EqualAxesView v(all, panel.R_display_data, panel.azimuth_deg, panel.elevation_deg, {tl.x + 50, tl.y + 40},
                        {br.x - 50, br.y - 40}, kMinSide);
  c->BeginGroup("panel3d", {{"title", panel.title},
                            {"centre-x", Str(v.centre().x())},
                            {"centre-y", Str(v.centre().y())},
                            {"centre-z", Str(v.centre().z())},
                            {"half-side", Str(v.half_side())},
                            {"scale-px", Str(v.scale_px())}});
  c->Text({tl.x, tl.y + 4}, panel.title, 13, Anchor::kStart, {0, 0, 0});
  DrawCube(panel, v, c);
  for (const Line3d& l : panel.lines) {
    const size_t n = l.points.size();
    const size_t stride = n > kMaxDrawnPoints ? (n + kMaxDrawnPoints - 1) / kMaxDrawnPoints : 1;
    std::vector<Point> run;
    for (size_t i = 0; i < n; i += stride) {
      if (l.points[i].allFinite()) run.push_back(v.Project(l.points[i]));
    }
    c->Polyline(run, l.colour, 2, "series", l.label);
  }
  for (const Marker3d& m : panel.markers) {
    if (m.p.allFinite()) c->Marker(v.Project(m.p), ShapeOf(m.role), m.colour, 11, RoleName(m.role), m.label);
  }
  DrawLegend(panel, {br.x + 34, tl.y + 30}, c);
  c->EndGroup();
}

}  // namespace femservo::plots
