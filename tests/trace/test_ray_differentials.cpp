// Integration radii that follow the pixel through a curved mirror (ray differentials). An
// orthographic camera looks straight down the axis of a paraboloid mirror of focal length f
// (vertex at the origin); every ray at radius ρ from the axis meets it at z = ρ²/4f and leaves
// through the focus, so a diffuser disk facing down at height h < f is met at radius
// ρ' = ρ·(f − h)/(f − ρ²/4f). A pixel's square of side w there becomes, on the diffuser, a patch
// of area w²·(ρ'/ρ)·dρ'/dρ (tangential and radial magnification), and its integration radius
// must be that patch's disc: R = w·√((ρ'/ρ)·(dρ'/dρ)/π), about half the path-length one here.
// Where the camera sees the diffuser's top directly, R = w/√π as without differentials.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "image_harness.h"
#include "lampyris/core/sobol.h"
#include "lampyris/trace/path/camera_pass.h"
#include "lampyris/trace/path/spectral_nodes.h"

namespace lampyris {

namespace {

constexpr double kFocal = 20, kHeight = 10, kDiffuserRadius = 6, kPixelMm = 0.5;

std::string cupScene() {
  return R"(version: 1
geometry:
  - {name: cup, shape: {type: paraboloid, vertex: [0, 0, 0], axis: [0, 0, 1], focal_mm: 20, aperture_radius: 14}, material: chrome}
  - {name: diffuser, shape: {type: disk, center: [0, 0, 10], normal: [0, 0, -1], radius: 6}, material: white}
materials:
  white: {type: lambert, reflectance: 0.5}
  chrome: {type: mirror, reflectance: 0.9}
sources:
  - {name: led, position: [0, 0, 5], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [0, 0], flux_lm: 100,
     distribution: lambertian, spectrum: {peak_nm: 555, fwhm_nm: 20}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-10, 10, 1], v_deg: [-10, 10, 1]}
  images:
    - {name: top, view: {h_deg: 0, v_deg: 0}, center: [0, 0, 0], pixels: [64, 64], pixel_mm: 0.5}
)";
}

// The ray radius ρ at the mirror whose reflection meets the diffuser at ρ' (the positive root of
// (ρ'/4f)ρ² + (f − h)ρ − ρ'f = 0).
double mirrorRadius(double rhoOnDiffuser) {
  const double a = rhoOnDiffuser / (4 * kFocal), b = kFocal - kHeight, c = -rhoOnDiffuser * kFocal;
  return (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
}

double analyticRadius(double rhoOnDiffuser) {
  const double rho = mirrorRadius(rhoOnDiffuser), zp = rho * rho / (4 * kFocal);
  const double tangential = (kFocal - kHeight) / (kFocal - zp);
  const double radial = (kFocal - kHeight) * (kFocal + zp) / ((kFocal - zp) * (kFocal - zp));
  return kPixelMm * std::sqrt(tangential * radial / std::numbers::pi);
}

}  // namespace

TEST(RayDifferentials, RadiusThroughAParaboloidMirrorIsTheMagnifiedFootprint) {
  auto s = testing::loadInline(testing::testDir("ray_differentials_cup"), cupScene());
  ASSERT_TRUE(s.embree);
  auto camera = ImageCamera::make(s.scene, s.scene.images[0], &*s.scene.intensity);
  ASSERT_TRUE(camera);
  const LightSampler lights(s.scene);
  const SpectralNodes nodes(s.scene);
  CameraSettings cs;
  const CameraTracer tracer(s.scene, *s.embree, *camera, nodes, lights, cs);
  // Pixels along the row through the axis: |x| < 6 mm sees the top, 6 < |x| < 11 the underside.
  std::vector<VisibilityPoint> points;
  const int row = camera->height() / 2;
  for (int x = 0; x < camera->width(); ++x)
    for (int k = 0; k < 4; ++k) {
      Rng rng(7, 1, uint64_t(x * 4 + k));
      PathSampler sampler(uint32_t(k), mixBits(7, uint64_t(x)), rng);
      XYZ primary;
      tracer.tracePath(uint32_t(row * camera->width() + x), 1.0, sampler, points, primary);
    }
  int under = 0, top = 0;
  double worst = 0;
  for (const VisibilityPoint& vp : points) {
    if (std::abs(vp.p.z - kHeight) > 1e-3) continue;
    const double rhoOnDiffuser = std::hypot(vp.p.x, vp.p.y);
    if (vp.frame().z.z > 0) {  // seen from above: the footprint of the pixel itself
      ++top;
      EXPECT_NEAR(vp.radius, kPixelMm / std::sqrt(std::numbers::pi), 1e-5);
      continue;
    }
    if (rhoOnDiffuser < 3) continue;  // rays near the diffuser's rim on the way down, none here
    ++under;
    const double expected = analyticRadius(rhoOnDiffuser);
    worst = std::max(worst, std::abs(double(vp.radius) / expected - 1));
    EXPECT_NEAR(double(vp.radius) / expected, 1.0, 0.02) << "at ρ' = " << rhoOnDiffuser << " mm";
    // Well below the path-length radius (w/√(π cos θ)): the differentials did change it.
    const double cosSeen = std::abs(vp.wo.unpack().z);
    EXPECT_LT(vp.radius, 0.75 * kPixelMm / std::sqrt(std::numbers::pi * cosSeen));
  }
  std::printf("%d points seen through the cup (largest deviation %.3f %%), %d seen directly\n", under, 100 * worst,
              top);
  EXPECT_GT(under, 20);
  EXPECT_GT(top, 20);
}

// The image's blur bound (run.json's integration_radius.points_mean_mm, points_p95_mm): over the
// visibility points of its passes. Here every point is either seen directly (R = w/√π) or
// through the cup (smaller, ~0.55 of it), so the mean lies between and the 95th percentile is
// the direct one's (to the tally's 1 % bins).
TEST(RayDifferentials, ImageReportsTheRadiiAtItsVisibilityPoints) {
  auto s = testing::loadInline(testing::testDir("ray_differentials_report"), cupScene());
  ASSERT_TRUE(s.embree);
  const auto r = testing::render(s, s.scene.images[0], testing::fixedPasses(ImageMethod::Bidirectional, 2, 20000, 2));
  const double direct = kPixelMm / std::sqrt(std::numbers::pi);
  std::printf("radius at the points: mean %.4f mm, 95th percentile %.4f mm (direct view %.4f mm)\n",
              r.pointRadiusMeanMm, r.pointRadiusP95Mm, direct);
  EXPECT_GT(r.pointRadiusMeanMm, 0.5 * direct);
  EXPECT_LT(r.pointRadiusMeanMm, 0.95 * direct);
  EXPECT_NEAR(r.pointRadiusP95Mm, direct, 0.011 * direct);
}

}  // namespace lampyris
