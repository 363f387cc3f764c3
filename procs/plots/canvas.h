#pragma once
/// @file
/// The drawing primitives a Figure is drawn with, in pixels (x right, y down
/// from the top-left corner). SvgCanvas and PngCanvas implement them, so the
/// layout code (figure_renderer.cc) exists once.

#include <map>
#include <string>
#include <vector>

#include "procs/plots/figure.h"

namespace femservo::plots {

struct Point {
  double x = 0.0;
  double y = 0.0;
};

enum class Anchor { kStart, kMiddle, kEnd };
enum class MarkerShape { kCircle, kCross, kSquare };

/// Attributes of a group (SVG `<g data-...>`); raster canvases ignore them.
using Attributes = std::map<std::string, std::string>;

class Canvas {
 public:
  virtual ~Canvas() = default;
  /// Opens a group; `cls` is its class, `attributes` its data-* attributes.
  virtual void BeginGroup(const std::string& cls, const Attributes& attributes) = 0;
  virtual void EndGroup() = 0;
  /// An open polyline. `cls` tells data ("series") from decoration ("grid",
  /// "axis"); `label` names the series.
  virtual void Polyline(const std::vector<Point>& points, Rgb colour, double width_px, const std::string& cls,
                        const std::string& label) = 0;
  virtual void Rect(Point top_left, Point bottom_right, Rgb stroke, double width_px) = 0;
  /// A marker centred at p; `role` is written as data-role.
  virtual void Marker(Point p, MarkerShape shape, Rgb colour, double size_px, const std::string& role,
                      const std::string& label) = 0;
  /// Text with its baseline at p.y; `vertical`: rotated 90 degrees counter-clockwise.
  virtual void Text(Point p, const std::string& text, double size_px, Anchor anchor, Rgb colour,
                    bool vertical = false) = 0;
};

}  // namespace femservo::plots
