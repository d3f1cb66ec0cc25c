// Small statistics over samples that several modules report.
#pragma once

#include <algorithm>
#include <vector>

namespace gcasp {

// The middle of the values in sorted order (the upper of the two middle
// ones for an even count); 0 for no values.
inline double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<long>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace gcasp
