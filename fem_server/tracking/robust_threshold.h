#pragma once
/// @file
/// Outlier threshold of a set of correspondence distances.

#include <vector>

namespace femservo::fem {

/// The distance above which a correspondence is an outlier:
///   min(max_distance, median + max(min_margin, k * 1.4826 * MAD))
/// of `distances` (m), with MAD the median absolute deviation from the
/// median (1.4826 MAD estimates sigma for Gaussian data and ignores up to
/// half of the values being outliers, where mean + k sigma would be dragged
/// by them). Returns max_distance for an empty set.
///
/// `scratch` is overwritten (a copy of the distances, partially sorted); it
/// keeps its capacity so that calls per step do not allocate after the
/// first. The median of an even count is the upper middle value (one
/// nth_element, O(n)). Of more than 2,048 distances, 2,048 of them at
/// positions spread without a period (a golden-ratio sequence) give the
/// statistics.
double RobustThreshold(const std::vector<double>& distances, double k, double min_margin,
                       double max_distance, std::vector<double>* scratch);

}  // namespace femservo::fem
