// What the loader builds from sources and the far-field detector, checked on the Scene against
// hand-worked values: positions in mm whatever the file's units, the source frame (z the
// normalised axis, y the die's up made orthogonal to it, x = y × z), the die, the flux, the
// profile, and the detector's frame and grid.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_files.h"

namespace lampyris {
namespace {

void expectNear(const Vec3d& got, const Vec3d& expected, const std::string& what) {
  EXPECT_NEAR(length(got - expected), 0, 1e-12)
      << what << ": got " << got.toString() << ", expected " << expected.toString();
}

TEST(LoaderSources, FrameDieFluxAndProfile) {
  const auto scene =
      testing::loadInlineScene(testing::testDir("loader_sources"),
                               "version: 1\nunits: m\n"
                               "sources:\n  - {name: led, position: [0.001, 0.002, -0.003], axis: [0, -2, 0], up: [0, "
                               "0.5, 3], emitter_mm: [1, 0.5],\n"
                               "     flux_lm: 6, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}\n"
                               "detectors:\n  intensity: {axis: [0, -1, 0], up: [0, 0, 1], right: [1, 0, 0], h_deg: "
                               "[-30, 30, 0.5], v_deg: [-15, 10, 5],\n"
                               "              convention: horizontal_polar}\n");
  ASSERT_TRUE(scene);
  ASSERT_EQ(scene->sources.size(), 1u);
  const Source& s = scene->sources[0];
  expectNear(s.position, {1, 2, -3}, "position in mm");
  expectNear(s.frame.z, {0, -1, 0}, "axis");
  expectNear(s.frame.y, {0, 0, 1}, "up without its part along the axis");
  expectNear(s.frame.x, {1, 0, 0}, "x = y × z");
  EXPECT_EQ(s.emitterWidthMm, 1);  // emitter_mm is in mm in any units
  EXPECT_EQ(s.emitterHeightMm, 0.5);
  EXPECT_EQ(s.fluxLm, 6);
  ASSERT_NE(s.profile, nullptr);
  EXPECT_EQ(s.profile->toString(), "lambertian");
  EXPECT_NEAR(s.profile->density({0, 0, 1}), 1 / 3.14159265358979323846, 1e-12);  // cos θ / π on the axis
  EXPECT_NEAR(scene->totalFluxLm(), 6, 1e-12);

  ASSERT_TRUE(scene->intensity.has_value());
  const IntensityDetector& d = *scene->intensity;
  expectNear(d.frame.axis(), {0, -1, 0}, "detector axis");
  expectNear(d.frame.up(), {0, 0, 1}, "detector up");
  expectNear(d.frame.right(), {1, 0, 0}, "detector right");
  EXPECT_EQ(d.frame.convention(), AngleConvention::HorizontalPolar);
  EXPECT_EQ(d.grid.h.count(), 121);  // −30 … 30 every 0.5
  EXPECT_EQ(d.grid.v.count(), 6);    // −15 … 10 every 5
  // H = 10°, V = 0 in horizontal_polar: H = asin(r), so the direction is (sin 10°, −cos 10°, 0).
  const double h = 10 * 3.14159265358979323846 / 180;
  expectNear(d.frame.toDirection({10, 0}), {std::sin(h), -std::cos(h), 0}, "direction of H 10, V 0");
}

}  // namespace
}  // namespace lampyris
