#pragma once
/// @file
/// Axis ranges with round ticks (1, 2, 5 times a power of ten).

#include <string>
#include <vector>

namespace femservo::plots {

struct AxisTicks {
  double lo = 0.0;  ///< the axis range, widened to whole steps
  double hi = 1.0;
  double step = 0.1;
  std::vector<double> values;  ///< lo, lo + step, ..., hi
};

/// Ticks covering [lo, hi] with about `count` steps; a degenerate or
/// non-finite range is widened (an empty one becomes [0, 1]).
AxisTicks NiceTicks(double lo, double hi, int count = 6);

/// `v` with as many decimals as `step` needs ("0.005", "12", "-3.5").
std::string FormatTick(double v, double step);

/// The finite minimum and maximum of `values` (both NaN if none is finite).
std::pair<double, double> FiniteRange(const std::vector<double>& values);

}  // namespace femservo::plots
