// Order statistics shared by the stages' diagnostics and the benchmark tools.
// ROS-free and header-only.
#pragma once

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace kitchen_diagnostics
{
/// The `fraction` quantile (0..1) of `values`, interpolated linearly between the two
/// nearest order statistics (numpy's default), so 0.5 of {1, 2} is 1.5. Takes the
/// values by copy because it partially sorts them.
/// @throws std::invalid_argument for no values or a fraction outside [0, 1].
template <class T>
double percentile(std::vector<T> values, double fraction)
{
  if (values.empty())
    throw std::invalid_argument("percentile of no values");
  if (!(fraction >= 0.0 && fraction <= 1.0))
    throw std::invalid_argument("percentile fraction outside [0, 1]");
  const double position = fraction * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const auto lower = values.begin() + static_cast<std::ptrdiff_t>(below);
  std::nth_element(values.begin(), lower, values.end());
  const double low = static_cast<double>(*lower);
  if (below + 1 >= values.size())
    return low;
  // After nth_element everything past `lower` is >= it: the next order statistic is their minimum.
  const double high = static_cast<double>(*std::min_element(std::next(lower), values.end()));
  return low + (position - static_cast<double>(below)) * (high - low);
}

/// Mean of `values`; 0 for none.
template <class T>
double mean(const std::vector<T>& values)
{
  if (values.empty())
    return 0.0;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

}  // namespace kitchen_diagnostics
