#pragma once
/// @file
/// A Canvas that rasterises with OpenCV (antialiased lines, Hershey text)
/// and writes PNG. OpenCV is already a dependency of the perception core;
/// no plotting library or external program is needed.

#include <memory>
#include <string>

#include "procs/plots/canvas.h"

namespace femservo::plots {

class PngCanvas final : public Canvas {
 public:
  PngCanvas(int width_px, int height_px);
  ~PngCanvas() override;
  void BeginGroup(const std::string&, const Attributes&) override {}
  void EndGroup() override {}
  void Polyline(const std::vector<Point>& points, Rgb colour, double width_px, const std::string& cls,
                const std::string& label) override;
  void Rect(Point top_left, Point bottom_right, Rgb stroke, double width_px) override;
  void Marker(Point p, MarkerShape shape, Rgb colour, double size_px, const std::string& role,
              const std::string& label) override;
  void Text(Point p, const std::string& text, double size_px, Anchor anchor, Rgb colour, bool vertical) override;
  /// Writes the image; throws std::runtime_error naming `path` when it cannot.
  void Write(const std::string& path) const;

 private:
  struct Image;
  std::unique_ptr<Image> image_;
};

}  // namespace femservo::plots
