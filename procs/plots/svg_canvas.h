#pragma once
/// @file
/// A Canvas that writes SVG 1.1 text. Data polylines carry class="series"
/// and data-label, markers class="marker" and data-role, and groups their
/// data-* attributes, so a test (or a user) can read the plotted values back.

#include <sstream>
#include <string>

#include "procs/plots/canvas.h"

namespace femservo::plots {

class SvgCanvas final : public Canvas {
 public:
  SvgCanvas(int width_px, int height_px, const std::string& title);
  void BeginGroup(const std::string& cls, const Attributes& attributes) override;
  void EndGroup() override;
  void Polyline(const std::vector<Point>& points, Rgb colour, double width_px, const std::string& cls,
                const std::string& label) override;
  void Rect(Point top_left, Point bottom_right, Rgb stroke, double width_px) override;
  void Marker(Point p, MarkerShape shape, Rgb colour, double size_px, const std::string& role,
              const std::string& label) override;
  void Text(Point p, const std::string& text, double size_px, Anchor anchor, Rgb colour, bool vertical) override;
  /// The document so far, closed.
  std::string str() const;

 private:
  std::ostringstream out_;
};

/// `s` with &, <, >, " escaped for XML text and attributes.
std::string XmlEscape(const std::string& s);

}  // namespace femservo::plots
