#pragma once
/// @file
/// What a figure shows, independent of how it is drawn: 2D panels of lines
/// against a common x (time), or one 3D panel of trajectories with markers.
/// figure_renderer.h draws a Figure onto a Canvas (SVG or PNG), so both files
/// of one figure show the same thing.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace femservo::plots {

struct Rgb {
  uint8_t r = 0;
  uint8_t g = 0;
  uint8_t b = 0;
};

/// A line of y against x (same length); a NaN y breaks the line.
struct Series2d {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  Rgb colour;
  double width_px = 1.5;
};

/// One axes box of 2D lines.
struct Panel2d {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<Series2d> series;
};

/// What a 3D marker marks (its shape follows from it).
enum class MarkerRole { kStart, kTarget, kEnd };

/// The name of a role as written in the SVG (`data-role`): start, target, end.
const char* RoleName(MarkerRole role);

struct Marker3d {
  MarkerRole role = MarkerRole::kStart;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< in the panel's data units
  Rgb colour;
  std::string label;  ///< e.g. "feature 1"
};

/// A 3D polyline; NaN points are skipped.
struct Line3d {
  std::string label;
  std::vector<Eigen::Vector3d> points;
  Rgb colour;
};

/// A 3D panel drawn with equal axes (one scale for x, y and z: a cube of the
/// largest data range) in an orthographic view.
struct Panel3d {
  std::string title;
  std::array<std::string, 3> axis_labels{"x", "y", "z"};
  std::vector<Line3d> lines;
  std::vector<Marker3d> markers;
  /// Display axes from data axes (a rotation): the view turns display z up.
  Eigen::Matrix3d R_display_data = Eigen::Matrix3d::Identity();
  double azimuth_deg = -55.0;   ///< about display z
  double elevation_deg = 20.0;  ///< above the display x-y plane
};

/// A figure: 2D panels stacked top to bottom, or one 3D panel.
struct Figure {
  std::string title;
  int width_px = 1000;
  int height_px = 600;
  std::vector<Panel2d> panels;
  std::optional<Panel3d> panel_3d;
};

/// A distinct colour for series `i` (a fixed cycle, the same in SVG and PNG).
Rgb PaletteColour(int i);

}  // namespace femservo::plots
