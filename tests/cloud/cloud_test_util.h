// Assertions shared by the cloud file format tests: bit-exact cloud
// comparison and "the error names this place and this problem".
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <string_view>

#include "engine/cloud/point_cloud.h"
#include "engine/common/expected.h"

namespace nadir::test_util {

// Floats compared by bit pattern: a round trip must not change a single bit.
inline ::testing::AssertionResult same_points(const PointCloud& a, const PointCloud& b) {
  if (a.points.size() != b.points.size())
    return ::testing::AssertionFailure()
           << "point count " << a.points.size() << " vs " << b.points.size();
  for (std::size_t k = 0; k < a.points.size(); ++k) {
    const CloudPoint &p = a.points[k], &q = b.points[k];
    const bool same = std::memcmp(&p.x_m, &q.x_m, 4) == 0 && std::memcmp(&p.y_m, &q.y_m, 4) == 0 &&
                      std::memcmp(&p.z_m, &q.z_m, 4) == 0 &&
                      std::memcmp(&p.disparity_px, &q.disparity_px, 4) == 0 && p.row == q.row &&
                      p.col == q.col && p.r == q.r && p.g == q.g && p.b == q.b;
    if (!same)
      return ::testing::AssertionFailure()
             << "point " << k << " differs: (" << p.x_m << ", " << p.y_m << ", " << p.z_m << ", d "
             << p.disparity_px << ", row " << p.row << ", col " << p.col << ") vs (" << q.x_m
             << ", " << q.y_m << ", " << q.z_m << ", d " << q.disparity_px << ", row " << q.row
             << ", col " << q.col << ")";
  }
  return ::testing::AssertionSuccess();
}

// The parse failed and its message contains every given fragment.
template <typename T>
::testing::AssertionResult fails_with(const Expected<T>& result,
                                      std::initializer_list<std::string_view> fragments) {
  if (result.ok()) return ::testing::AssertionFailure() << "parse succeeded";
  const std::string& message = result.error().message;
  for (std::string_view f : fragments)
    if (message.find(f) == std::string::npos)
      return ::testing::AssertionFailure() << "message \"" << message << "\" lacks \"" << f << "\"";
  return ::testing::AssertionSuccess() << message;
}

}  // namespace nadir::test_util
