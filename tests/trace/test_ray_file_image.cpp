// A real LED ray file (OSRAM LERTDUW S2WP, IES TM-25, 10⁵ rays) behind a Lambertian diffuser:
// the camera pass lights the diffuser from the ray file's own emission model (light.h) and the
// far field traces the rays themselves; the orthographic image's Σ L·A must equal the far-field
// intensity in its direction (two independent routes: docs/architecture.md, "The
// bidirectional image in short"), |z| ≤ 4 on their combined noise. The diffuser (f = τ/π)
// makes I ∝ cos θ, so the far-field bin's average over its solid angle is corrected to its
// centre exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "image_harness.h"

namespace lampyris {

namespace {
constexpr double kPi = std::numbers::pi;

// Mean of cos θ (θ from the axis) over a vertical_polar bin, relative to cos θ at its centre.
double binAverageOverCentre(double h0, double v0, double step) {
  double sum = 0, weight = 0;
  const int n = 64;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double h = (h0 + ((a + 0.5) / n - 0.5) * step) * kPi / 180,
                   v = (v0 + ((b + 0.5) / n - 0.5) * step) * kPi / 180;
      sum += std::cos(v) * std::cos(v) * std::cos(h);  // cos θ = cos V cos H, dΩ ∝ cos V
      weight += std::cos(v);
    }
  return sum / weight / (std::cos(v0 * kPi / 180) * std::cos(h0 * kPi / 180));
}
}  // namespace

TEST(RayFileImage, ImageOfADiffuserLitByARayFileEqualsTheFarField) {
  const std::string file =
      std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/rayfiles/rayfile_LERTDUW_S2WP_green_100k_20161013_IES_TM25.TM25RAY";
  const auto dir = testing::testDir("ray-file-image");
  const auto s = testing::loadInline(
      dir,
      "version: 1\n"
      "geometry:\n"
      "  - shape: {type: rectangle, center: [0, 0, 6], normal: [0, 0, 1], up: [0, 1, 0], size: [60, 60]}\n"
      "    material: diffuser\n"
      "materials:\n  diffuser: {type: lambert, reflectance: 0.3, transmittance: 0.6}\n"
      "sources:\n  - {name: osram, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], distribution: {rayfile: " +
          file +
          "}}\n"
          "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], right: [1, 0, 0], h_deg: [-45, 45, 10], v_deg: "
          "[-45, 45, 10]}\n");
  ASSERT_TRUE(s.embree);
  FarFieldAccumulator acc(*s.scene.intensity);
  ForwardTracer tracer(s.scene, *s.embree, acc);
  ProgressiveOptions fo;
  fo.photonsPerPass = 200000;
  fo.limits.minPasses = fo.limits.maxPasses = 16;
  fo.limits.targetNoise = 1e-9;
  fo.limits.maxSeconds = 1e9;
  fo.seed = 3;
  runForwardProgressive(tracer, acc, fo);
  const IntensityGrid grid = acc.result();
  for (const HV near : {HV{0, 0}, HV{20, 10}}) {
    const int ih = grid.h.binOf(near.hDeg), iv = grid.v.binOf(near.vDeg);
    const HV view{grid.h.at(ih), grid.v.at(iv)};  // the bin's centre
    ImageDetector img;
    img.name = "diffuser";
    img.view = view;
    img.center = Vec3d{0, 0, 6};
    img.width = img.height = 72;
    img.pixelMm = 1.0;
    const ImageResult r = testing::render(s, img, testing::fixedPasses(ImageMethod::Auto, 8, 0, 2, 7));
    EXPECT_EQ(r.plan.method, ImageMethod::BackwardOnly) << "the diffuser is lit only directly";
    const double forward = grid.intensity(ih, iv) / binAverageOverCentre(grid.h.at(ih), grid.v.at(iv), grid.h.step);
    const double forwardSigma = grid.relNoise[grid.index(ih, iv)] * forward;
    const double z = (r.intensity.cd - forward) / std::hypot(r.intensity.sigma, forwardSigma);
    std::printf("H %.0f V %.0f: image %.4g ± %.2g cd, far field %.4g ± %.2g cd, z = %.2f\n", view.hDeg, view.vDeg,
                r.intensity.cd, r.intensity.sigma, forward, forwardSigma, z);
    EXPECT_LE(std::abs(z), 4.0);
    EXPECT_LT(forwardSigma, 0.02 * forward) << "the comparison must be sharp enough to mean something";
  }
}

}  // namespace lampyris
