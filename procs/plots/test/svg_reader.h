#pragma once
/// @file
/// Test support: reads back what SvgCanvas wrote (one element per line) —
/// the panels' groups with their data-* attributes, their data polylines and
/// markers — and fits the affine map of a 3D panel's projection.

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "procs/plots/canvas.h"

namespace femservo::plots::testing {

struct SvgPolyline {
  std::string cls;
  std::string label;
  std::vector<Point> points;
};

struct SvgMarker {
  std::string role;
  std::string label;
  Point centre;
};

struct SvgGroup {
  std::string cls;
  std::map<std::string, std::string> data;  ///< data-* attributes without "data-"
  std::vector<SvgPolyline> polylines;
  std::vector<SvgMarker> markers;
  double Number(const std::string& key) const;  ///< throws if missing
  /// The polylines of class "series" with `label`, in order.
  std::vector<const SvgPolyline*> Series(const std::string& label) const;
};

/// Every top-level group of the document.
std::vector<SvgGroup> ReadSvgGroups(const std::string& svg);
/// The file's text (empty if it cannot be read).
std::string ReadFile(const std::string& path);

/// Least-squares pixel = M p + b over pairs (p_data[i], px[i]).
struct AffineFit {
  Eigen::Matrix<double, 2, 3> M;
  Eigen::Vector2d b;
  double max_residual_px = 0.0;
};
AffineFit FitAffine(const std::vector<Eigen::Vector3d>& p_data, const std::vector<Point>& px);

}  // namespace femservo::plots::testing
