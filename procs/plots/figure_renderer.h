#pragma once
/// @file
/// Draws a Figure (figure.h) onto a Canvas, and writes it as SVG and PNG.
///
/// In the SVG, each 2D panel is a `<g class="panel">` whose data-* attributes
/// give its axis ranges (x-min, x-max, y-min, y-max) and its plot box in
/// pixels (left, right, top, bottom), so a point of a `polyline
/// class="series"` maps back to data; each 3D panel is a `<g class="panel3d">`
/// with its cube (centre-x/y/z, half-side) and scale-px.

#include <string>

#include "procs/plots/canvas.h"
#include "procs/plots/figure.h"

namespace femservo::plots {

/// At most this many points of one series are drawn (every k-th beyond).
constexpr size_t kMaxDrawnPoints = 4000;

/// Draws `figure` on `canvas`, which is figure.width_px x figure.height_px.
void DrawFigure(const Figure& figure, Canvas* canvas);

/// Draws one 3D panel in the pixel box [top_left, bottom_right].
void DrawPanel3d(const Panel3d& panel, Point top_left, Point bottom_right, Canvas* canvas);

/// Writes `<path_stem>.svg` and `<path_stem>.png`; throws std::runtime_error
/// naming the file it cannot write.
void WriteFigure(const Figure& figure, const std::string& path_stem);

}  // namespace femservo::plots
