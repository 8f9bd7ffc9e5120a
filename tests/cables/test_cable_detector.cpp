// Cable detector acceptance tests on synthetic nadir clouds (640x480, 20 %
// holes in blobs, 2 mm z noise): orientation sweep, crossings, no false
// cables, holes, invisible and ground-lying cables, conventions, timings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "engine/cables/cable_detector.h"
#include "tests/support/synthetic_cloud.h"

namespace nadir {
namespace {

using testing::SyntheticCable;
using testing::SyntheticScene;

constexpr double kDegToRad = std::numbers::pi / 180.0;

// A realistic capture: ~20 % holes in blobs and ~2 mm of depth noise.
SyntheticScene scene(double altitude_m, std::uint32_t seed) {
  SyntheticScene s;
  s.altitude_m = altitude_m;
  s.hole_fraction = 0.2;
  s.z_noise_m = 0.002;
  s.seed = seed;
  return s;
}

// A cable whose axis is z_from_camera_m from the camera over flat ground.
SyntheticCable cable_at(double orientation_deg, double altitude_m, double z_from_camera_m,
                        double x_m = 0, double y_m = 0) {
  SyntheticCable c;
  c.orientation_deg = orientation_deg;
  c.center_x_m = x_m;
  c.center_y_m = y_m;
  c.height_m = altitude_m - z_from_camera_m - 0.5 * c.diameter_m;
  return c;
}

double orientation_error_deg(double a, double b) {
  double d = std::fmod(std::abs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

std::string describe(const CableDetection& d) {
  std::string s = "edges=" + std::to_string(d.edge_pixels) +
                  " best=" + std::to_string(d.best_votes) +
                  " rejected=" + std::to_string(d.rejected_lines) + " cables:";
  for (const Cable& c : d.cables)
    s += " [" + std::to_string(c.orientation_deg) + " deg, " + std::to_string(c.votes) +
         " votes, " + (c.cls == CableClass::Primary ? "primary" : "secondary") + "]";
  return s;
}

// Index of the detected cable nearest in orientation, or -1 beyond tol_deg.
int find_cable(const CableDetection& d, double orientation_deg, double tol_deg = 3.0) {
  int best = -1;
  double best_err = tol_deg;
  for (int k = 0; k < int(d.cables.size()); ++k) {
    const double e =
        orientation_error_deg(d.cables[std::size_t(k)].orientation_deg, orientation_deg);
    if (e <= best_err) {
      best_err = e;
      best = k;
    }
  }
  return best;
}

// Requirement 1: every elevated cable >= 25 deg from the baseline, whatever
// its alignment to the thesis' 4 deg bins, in several positions.
TEST(CableDetector, OrientationSweepFindsEveryCable) {
  struct Placement {
    double altitude_m, z_m, x_m, y_m;
  };
  // Cables 0.55-0.75 m above the ground (the Sobel threshold needs > 0.5 m).
  const Placement places[] = {{1.5, 0.75, 0.0, 0.0},
                              {1.3, 0.72, 0.05, -0.03},
                              {1.5, 0.9, -0.08, 0.06},
                              {1.4, 0.8, 0.1, 0.08}};
  int runs = 0;
  for (int step = 0; 25 + 3 * step + 0.7 * (step % 3) <= 155; ++step) {
    {
      // Steps of 3 deg with 0, 0.7 or 1.4 deg added: every phase against the
      // thesis' 4 deg bins.
      const double orientation = 25 + 3 * step + 0.7 * (step % 3);
      const Placement& pl = places[std::size_t(step % 4)];
      SyntheticScene s = scene(pl.altitude_m, std::uint32_t(100 + step));
      s.cables.push_back(cable_at(orientation, pl.altitude_m, pl.z_m, pl.x_m, pl.y_m));
      const CableDetection d = detect_cables(testing::make_synthetic_cloud(s), CableParams{});
      ASSERT_EQ(d.cables.size(), 1u) << "orientation " << orientation << ": " << describe(d);
      EXPECT_EQ(d.cables[0].cls, CableClass::Primary);
      EXPECT_LE(orientation_error_deg(d.cables[0].orientation_deg, orientation), 3.0)
          << "orientation " << orientation << ": " << describe(d);
      EXPECT_GT(d.cables[0].votes, 2 * CableParams{}.min_votes) << describe(d);
      ++runs;
    }
  }
  EXPECT_EQ(runs, 44);
}

struct Crossing {
  double altitude_m;
  double o1, z1, o2, z2;
};

void expect_crossing_found(const Crossing& c, std::uint32_t seed, double x_m = 0, double y_m = 0) {
  SyntheticScene s = scene(c.altitude_m, seed);
  s.cables.push_back(cable_at(c.o1, c.altitude_m, c.z1, x_m, y_m));
  s.cables.push_back(cable_at(c.o2, c.altitude_m, c.z2, x_m, y_m));
  const CableDetection d = detect_cables(testing::make_synthetic_cloud(s), CableParams{});
  SCOPED_TRACE(std::to_string(c.o1) + "/" + std::to_string(c.o2) + " at (" + std::to_string(x_m) +
               ", " + std::to_string(y_m) + "): " + describe(d));
  ASSERT_EQ(d.cables.size(), 2u);
  const int a = find_cable(d, c.o1), b = find_cable(d, c.o2);
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  EXPECT_NE(a, b);
  EXPECT_EQ(d.cables[0].cls, CableClass::Primary);
  EXPECT_EQ(d.cables[1].cls, CableClass::Secondary);
}

// Requirement 2: both cables of a crossing, primary + secondary.
TEST(CableDetector, CrossingsGivePrimaryAndSecondary) {
  const Crossing cases[] = {{1.5, 45, 0.75, 135, 0.9},
                            {1.5, 90, 0.9, 40, 0.75},
                            {1.4, 60, 0.8, 120, 0.7},
                            {1.3, 30, 0.7, 100, 0.75}};
  std::uint32_t seed = 7;
  for (const Crossing& c : cases) {
    expect_crossing_found(c, seed++);
    expect_crossing_found(c, seed++, 0.06, -0.04);
  }
}

// The thesis' Table 3.2 crossings, cables 1.09 m and 0.74 m from the camera.
// Its threshold needs > 0.5 m between a cable and the ground for cables along
// a pixel axis, and the thesis found Cross_45_2's 86 deg cable at 1.09 m, so
// its ground was at least ~1.6 m from the camera: 1.7 m here.
TEST(CableDetector, ThesisTable32Crossings) {
  const Crossing cases[] = {{1.7, 179, 1.09, 50, 0.74},
                            {1.7, 86, 1.09, 46, 0.74},
                            {1.7, 45, 1.09, 136, 0.74},
                            {1.7, 180, 1.09, 85, 0.74}};
  std::uint32_t seed = 40;
  for (const Crossing& c : cases) expect_crossing_found(c, seed++);
}

// With the 179/180 deg cables invisible to stereo (as in the thesis' images),
// only the other cable is reported.
TEST(CableDetector, ThesisTable32WithBaselineCableUnmatched) {
  SyntheticScene s = scene(1.7, 50);
  s.cables.push_back(cable_at(180, 1.7, 1.09));
  s.cables.back().invisible = true;
  s.cables.push_back(cable_at(85, 1.7, 0.74));
  const CableDetection d = detect_cables(testing::make_synthetic_cloud(s), CableParams{});
  ASSERT_EQ(d.cables.size(), 1u) << describe(d);
  EXPECT_GE(find_cable(d, 85), 0) << describe(d);
}

// Requirement 3: nothing elevated, ~20 % holes in blobs: no cable.
TEST(CableDetector, NoCableOnFlatGroundWithHoles) {
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    SyntheticScene s = scene(1.1 + 0.1 * seed, seed);
    const CableDetection d = detect_cables(testing::make_synthetic_cloud(s), CableParams{});
    EXPECT_TRUE(d.cables.empty()) << "seed " << seed << ": " << describe(d);
    EXPECT_GT(d.hole_pixels, 0);
  }
}

TEST(CableDetector, NoCableOnTiltedGroundOrTrench) {
  SyntheticScene tilted = scene(1.5, 11);
  tilted.ground_height_m = testing::tilted_ground(20);
  CableDetection d = detect_cables(testing::make_synthetic_cloud(tilted), CableParams{});
  EXPECT_TRUE(d.cables.empty()) << describe(d);
  EXPECT_EQ(d.edge_pixels, 0) << "a smooth slope has no steps";

  SyntheticScene ditch = scene(1.5, 12);
  ditch.ground_height_m = testing::trench(-0.2, 0.1, 0.6);
  d = detect_cables(testing::make_synthetic_cloud(ditch), CableParams{});
  EXPECT_TRUE(d.cables.empty()) << describe(d);
}

// A platform edge is a straight drop-off: the thesis' method reports it as a
// cable; Nadir leaves drop-offs to the terrain graph and reports only thin
// raised ridges (two facing edges at most max_cable_width_m apart).
TEST(CableDetector, PlatformEdgeIsADropOffNotACable) {
  SyntheticScene s = scene(1.5, 13);
  s.ground_height_m = testing::platform(-0.25, -0.15, 0.2, 0.2, 0.7);
  const PointCloud cloud = testing::make_synthetic_cloud(s);
  const CableDetection d = detect_cables(cloud, CableParams{});
  EXPECT_TRUE(d.cables.empty()) << describe(d);
  EXPECT_GT(d.edge_pixels, 0) << "the 0.7 m step is an edge";
  EXPECT_GT(d.rejected_lines, 0) << describe(d);

  CableParams thesis;
  thesis.require_paired_edges = false;
  EXPECT_FALSE(detect_cables(cloud, thesis).cables.empty())
      << "the thesis' rule alone takes the platform edge for a cable";
}

// A cable on a platform is still a cable, and the platform edges do not set
// the vote scale it is compared with.
TEST(CableDetector, CableAbovePlatformIsFound) {
  SyntheticScene s = scene(1.8, 14);
  s.ground_height_m = testing::platform(-0.3, -0.3, 0.0, 0.3, 0.7);
  s.cables.push_back(cable_at(70, 1.8, 0.8, 0.2, 0.0));
  const CableDetection d = detect_cables(testing::make_synthetic_cloud(s), CableParams{});
  ASSERT_EQ(d.cables.size(), 1u) << describe(d);
  EXPECT_GE(find_cable(d, 70), 0) << describe(d);
}

// Requirement 5: a cable lying on the ground is no hazard to report.
TEST(CableDetector, GroundLyingCableIsNotReported) {
  for (double o : {30.0, 90.0, 135.0}) {
    SyntheticScene s = scene(1.3, std::uint32_t(20 + o));
    SyntheticCable c;
    c.orientation_deg = o;
    c.height_m = 0;
    s.cables.push_back(c);
    const CableDetection d = detect_cables(testing::make_synthetic_cloud(s), CableParams{});
    EXPECT_TRUE(d.cables.empty()) << o << ": " << describe(d);
  }
}

// Requirement 5: stereo could not match a cable along the baseline; its
// pixels are holes, and holes are no z evidence: nothing is reported (the
// mission rotates the UAV to see it).
TEST(CableDetector, UnmatchedBaselineCableIsNotReported) {
  for (double o : {0.0, 5.0, 176.0}) {
    SyntheticScene s = scene(1.5, std::uint32_t(30 + o));
    s.cables.push_back(cable_at(o, 1.5, 0.8));
    s.cables.back().invisible = true;
    const CableDetection d = detect_cables(testing::make_synthetic_cloud(s), CableParams{});
    EXPECT_TRUE(d.cables.empty()) << o << ": " << describe(d);
    EXPECT_EQ(d.edge_pixels, 0) << "hole borders must not be edges";
  }
}

// Requirement 4: holes never create edges. With a cable 0.75 m up the mean z
// is off the ground, so holes at the mean level (the thesis' code) or at
// z = 0.5 (its text) would both be steps; here every edge pixel of the cable
// lies on its borders.
TEST(CableDetector, HolesCreateNoEdges) {
  SyntheticScene s = scene(1.5, 60);
  s.hole_fraction = 0.3;
  s.ground_height_m = testing::tilted_ground(15);
  s.cables.push_back(cable_at(60, 1.5, 0.75));
  const PointCloud cloud = testing::make_synthetic_cloud(s);
  const CableDetection d = detect_cables(cloud, CableParams{});
  ASSERT_GE(find_cable(d, 60), 0) << describe(d);
  // Cable 0.016 m at 0.75 m: ~15 px wide, centred on the image centre.
  const double a = 60 * kDegToRad;
  int far = 0;
  const int total = int(d.cables[0].pixels.size());
  EXPECT_GT(total, 0);
  // The cable's pixels (both its edges) lie on its borders, and they are
  // (nearly) all the edge pixels of the cloud: no hole border is an edge.
  for (const PixelRC& px : d.cables[0].pixels) {
    const double dist = std::abs(-std::sin(a) * (px.col - 319.5) + std::cos(a) * (px.row - 239.5));
    if (dist > 12) ++far;
  }
  EXPECT_EQ(far, 0);
  // Occlusion-shaped holes are filled as ground (CableParams::
  // max_occlusion_fill_px): where a blob of holes cuts into the cable, the
  // cable's end at the blob is a real step and an edge, across the cable
  // rather than along it (measured: 14 % more edges than the cable's lines
  // hold). Without the cable the same holes give no edge at all.
  EXPECT_LE(d.edge_pixels, total + total / 5) << "edges off the cable: " << describe(d);
  s.cables.clear();
  EXPECT_EQ(detect_cables(testing::make_synthetic_cloud(s), CableParams{}).edge_pixels, 0);
}

// Requirement 6: conventions of orientation, theta and rho.
TEST(CableDetector, LineConventions) {
  struct Case {
    double orientation_deg, theta_deg, rho_px;
  };
  // Cables through the image centre (col 319.5, row 239.5).
  const Case cases[] = {{90, 0, 319.5},
                        {45, 315, (319.5 - 239.5) / std::sqrt(2.0)},
                        {135, 45, (319.5 + 239.5) / std::sqrt(2.0)},
                        {30, 120, -319.5 * 0.5 + 239.5 * std::sqrt(3.0) / 2}};
  for (const Case& c : cases) {
    SyntheticScene s = scene(1.5, 70);
    s.cables.push_back(cable_at(c.orientation_deg, 1.5, 0.8));
    const CableDetection d = detect_cables(testing::make_synthetic_cloud(s), CableParams{});
    ASSERT_EQ(d.cables.size(), 1u) << describe(d);
    const Cable& k = d.cables[0];
    EXPECT_NEAR(orientation_error_deg(k.orientation_deg, c.orientation_deg), 0, 1.0);
    EXPECT_GE(k.orientation_deg, 0);
    EXPECT_LT(k.orientation_deg, 180);
    EXPECT_GE(k.theta_deg, 0);
    EXPECT_LT(k.theta_deg, 360);
    EXPECT_GE(k.rho_px, 0);
    double dt = std::abs(k.theta_deg - c.theta_deg);
    dt = std::min(dt, 360 - dt);
    EXPECT_LT(dt, 1.0) << k.theta_deg;
    EXPECT_NEAR(k.rho_px, std::abs(c.rho_px), 3.0);
    for (const PixelRC& px : k.pixels) {
      EXPECT_LT(px.row, 480);
      EXPECT_LT(px.col, 640);
    }
  }
}

// The Sobel threshold of the thesis decides the sensitivity: 0.45 m between
// an axis-aligned cable and the ground gives 4 * 0.45 * 30 = 54 < 60.
TEST(CableDetector, SensitivityFollowsThesisThreshold) {
  SyntheticScene low = scene(1.5, 80);
  low.cables.push_back(cable_at(90, 1.5, 1.05));
  EXPECT_TRUE(detect_cables(testing::make_synthetic_cloud(low), CableParams{}).cables.empty());
  SyntheticScene high = scene(1.5, 80);
  high.cables.push_back(cable_at(90, 1.5, 0.95));
  EXPECT_EQ(detect_cables(testing::make_synthetic_cloud(high), CableParams{}).cables.size(), 1u);
}

// DESIGN.md's coarse-bin effect, and what the fine accumulator does to it.
TEST(CableDetector, FineAccumulatorEvensOutBinAlignment) {
  auto votes = [](double orientation, const CableParams& p) {
    SyntheticScene s = scene(1.5, 90);
    s.hole_fraction = 0;
    s.cables.push_back(cable_at(orientation, 1.5, 0.8));
    const CableDetection d = detect_cables(testing::make_synthetic_cloud(s), p);
    return d.cables.empty() ? 0.0 : double(d.cables[0].votes);
  };
  CableParams thesis;
  thesis.theta_subdivisions = 1;
  thesis.rho_subdivisions = 1;
  // Normal 44 deg lies on a thesis bin centre, 46 deg midway between two.
  const double coarse_ratio = votes(134, thesis) / std::max(1.0, votes(136, thesis));
  const double fine_ratio = votes(134, CableParams{}) / std::max(1.0, votes(136, CableParams{}));
  std::printf("aligned/misaligned votes: thesis bins %.2f, fine accumulator %.2f\n", coarse_ratio,
              fine_ratio);
  EXPECT_GT(coarse_ratio, 2.0);
  EXPECT_LT(std::abs(fine_ratio - 1.0), 0.25);
}

TEST(CableDetector, BadDataGivesNoCable) {
  EXPECT_TRUE(detect_cables(PointCloud{}, CableParams{}).cables.empty());

  SyntheticScene s = scene(1.5, 3);
  s.hole_fraction = 1.0;
  EXPECT_TRUE(detect_cables(testing::make_synthetic_cloud(s), CableParams{}).cables.empty());

  PointCloud odd;
  odd.width = 4;
  odd.height = 3;
  CloudPoint p;
  p.z_m = std::numeric_limits<float>::quiet_NaN();
  odd.points.push_back(p);
  p.z_m = -1;
  p.row = 2;
  odd.points.push_back(p);
  p.z_m = 1;
  p.row = 100;  // outside the image: ignored
  odd.points.push_back(p);
  EXPECT_TRUE(detect_cables(odd, CableParams{}).cables.empty());

  CableParams broken;
  broken.theta_bins = 0;
  EXPECT_TRUE(detect_cables(testing::make_synthetic_cloud(scene(1.5, 4)), broken).cables.empty());
}

// Timing is reported, not asserted (see the benchmarks).
TEST(CableDetector, ReportsTiming) {
  SyntheticScene s = scene(1.5, 5);
  s.cables.push_back(cable_at(62, 1.5, 0.75));
  s.cables.push_back(cable_at(131, 1.5, 0.9, 0.05, 0.02));
  const PointCloud cloud = testing::make_synthetic_cloud(s);
  CableParams thesis_bins;
  thesis_bins.theta_subdivisions = 1;
  thesis_bins.rho_subdivisions = 1;
  // Fastest of several runs: the machine is shared, the minimum is the
  // least disturbed measurement.
  auto fastest_ms = [&](const CableParams& p, CableDetection& d) {
    double best = 1e9;
    for (int k = 0; k < 15; ++k) {
      d = detect_cables(cloud, p);
      best = std::min(best, d.elapsed_ms);
    }
    return best;
  };
  CableDetection d, coarse;
  const double fine_ms = fastest_ms(CableParams{}, d);
  const double coarse_ms = fastest_ms(thesis_bins, coarse);
  std::printf(
      "detect_cables 640x480, two cables, %d edge pixels: %.2f ms (thesis bins %.2f ms, "
      "ratio %.2f)\n",
      d.edge_pixels, fine_ms, coarse_ms, fine_ms / coarse_ms);
  EXPECT_EQ(d.cables.size(), 2u) << describe(d);
}

}  // namespace
}  // namespace nadir
