#include "procs/plots/figure_renderer.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "procs/plots/axis_ticks.h"
#include "procs/plots/png_canvas.h"
#include "procs/plots/svg_canvas.h"

namespace femservo::plots {
namespace {

const Rgb kBlack{0, 0, 0};
const Rgb kGrid{225, 225, 225};
const Rgb kText{40, 40, 40};
constexpr double kLeft = 80, kLegend = 170, kTitle = 40;

std::string Str(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

/// One series as polylines through its finite points (every k-th of a long one).
void DrawSeries(const Series2d& s, const AxisTicks& x, const AxisTicks& y, Point tl, Point br, Canvas* c) {
  const size_t n = std::min(s.x.size(), s.y.size());
  const size_t stride = n > kMaxDrawnPoints ? (n + kMaxDrawnPoints - 1) / kMaxDrawnPoints : 1;
  std::vector<Point> run;
  auto flush = [&] {
    c->Polyline(run, s.colour, s.width_px, "series", s.label);
    run.clear();
  };
  for (size_t i = 0; i < n; i += stride) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      flush();
      continue;
    }
    run.push_back({tl.x + (s.x[i] - x.lo) / (x.hi - x.lo) * (br.x - tl.x),
                   br.y - (s.y[i] - y.lo) / (y.hi - y.lo) * (br.y - tl.y)});
  }
  flush();
}

void DrawLegend(const std::vector<std::pair<std::string, Rgb>>& entries, Point at, Canvas* c) {
  for (size_t i = 0; i < entries.size(); ++i) {
    const double y = at.y + 18.0 * static_cast<double>(i);
    c->Polyline({{at.x, y - 4}, {at.x + 22, y - 4}}, entries[i].second, 2.5, "legend", "");
    c->Text({at.x + 28, y}, entries[i].first, 12, Anchor::kStart, kText);
  }
}

void DrawPanel2d(const Panel2d& p, const AxisTicks& x, Point area_tl, Point area_br, Canvas* c) {
  const Point tl{area_tl.x + kLeft, area_tl.y + 24};
  const Point br{area_br.x - kLegend, area_br.y - 40};
  std::vector<double> ys;
  for (const Series2d& s : p.series) ys.insert(ys.end(), s.y.begin(), s.y.end());
  const auto [ylo, yhi] = FiniteRange(ys);
  const AxisTicks y = NiceTicks(ylo, yhi, 5);
  c->BeginGroup("panel", {{"title", p.title},
                          {"x-min", Str(x.lo)},
                          {"x-max", Str(x.hi)},
                          {"y-min", Str(y.lo)},
                          {"y-max", Str(y.hi)},
                          {"left", Str(tl.x)},
                          {"right", Str(br.x)},
                          {"top", Str(tl.y)},
                          {"bottom", Str(br.y)}});
  for (double v : y.values) {
    const double py = br.y - (v - y.lo) / (y.hi - y.lo) * (br.y - tl.y);
    c->Polyline({{tl.x, py}, {br.x, py}}, kGrid, 1, "grid", "");
    c->Text({tl.x - 6, py + 4}, FormatTick(v, y.step), 11, Anchor::kEnd, kText);
  }
  for (double v : x.values) {
    const double px = tl.x + (v - x.lo) / (x.hi - x.lo) * (br.x - tl.x);
    c->Polyline({{px, tl.y}, {px, br.y}}, kGrid, 1, "grid", "");
    c->Text({px, br.y + 16}, FormatTick(v, x.step), 11, Anchor::kMiddle, kText);
  }
  for (const Series2d& s : p.series) DrawSeries(s, x, y, tl, br, c);
  c->Rect(tl, br, kBlack, 1);
  c->Text({tl.x, tl.y - 7}, p.title, 13, Anchor::kStart, kBlack);
  c->Text({0.5 * (tl.x + br.x), br.y + 33}, p.x_label, 12, Anchor::kMiddle, kText);
  c->Text({area_tl.x + 18, 0.5 * (tl.y + br.y)}, p.y_label, 12, Anchor::kMiddle, kText, true);
  std::vector<std::pair<std::string, Rgb>> legend;
  for (const Series2d& s : p.series) legend.emplace_back(s.label, s.colour);
  DrawLegend(legend, {br.x + 14, tl.y + 10}, c);
  c->EndGroup();
}

}  // namespace

void DrawFigure(const Figure& f, Canvas* c) {
  c->Text({f.width_px / 2.0, 24}, f.title, 16, Anchor::kMiddle, kBlack);
  const Point tl{0, kTitle};
  const Point br{static_cast<double>(f.width_px), static_cast<double>(f.height_px)};
  if (f.panel_3d) {
    DrawPanel3d(*f.panel_3d, {tl.x + 20, tl.y + 10}, {br.x - kLegend - 20, br.y - 20}, c);
    return;
  }
  // One time axis for every panel, so they line up.
  std::vector<double> xs;
  for (const Panel2d& p : f.panels)
    for (const Series2d& s : p.series) xs.insert(xs.end(), s.x.begin(), s.x.end());
  const auto [xlo, xhi] = FiniteRange(xs);
  const AxisTicks x = NiceTicks(xlo, xhi, 8);
  const double h = (br.y - tl.y) / std::max<size_t>(1, f.panels.size());
  for (size_t i = 0; i < f.panels.size(); ++i) {
    const double top = tl.y + h * static_cast<double>(i);
    DrawPanel2d(f.panels[i], x, {tl.x, top}, {br.x, top + h}, c);
  }
}

void WriteFigure(const Figure& figure, const std::string& path_stem) {
  SvgCanvas svg(figure.width_px, figure.height_px, figure.title);
  DrawFigure(figure, &svg);
  const std::string svg_path = path_stem + ".svg";
  std::ofstream out(svg_path);
  out << svg.str();
  out.close();
  if (!out) throw std::runtime_error("cannot write " + svg_path);
  PngCanvas png(figure.width_px, figure.height_px);
  DrawFigure(figure, &png);
  png.Write(path_stem + ".png");
}

}  // namespace femservo::plots
