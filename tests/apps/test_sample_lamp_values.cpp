// The main job checked against values, not only "exit 0, pass": `lampyris evaluate` on the
// sample lamp's far field (tests/support/sample_lamp.h) gives the intensity at every UN R148
// test point and the colour of the stored long-run reference
// (tests/data/reference/rear-lamp.json; regenerate with tests/reference/make_rear_lamp_reference.sh)
// within noise. The test and the reference use different seeds (independent photons); each
// z = (test − reference)/√(σ_test² + σ_ref²), with σ from each run's own pass spread, must lie
// within the family-wise threshold (1e-3 over the points, their sum and the two chromaticity
// coordinates, t with the test's P − 1 dof: its noise dominates). The sum over the points
// (σ the root-sum-square: a photon lands in one bin only) catches a change of a few per cent
// that moves every point within its own noise. Physics within noise, never bit identity: the
// tracer's random sequences may change. Since that reference is written by the same `evaluate`,
// it is checked in turn against another method: orthographic images' Σ L·A at three test points.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "lampyris/core/statistics.h"
#include "lampyris/trace/images/image_render.h"
#include "sample_lamp.h"
#include "trace_harness.h"

namespace lampyris {
namespace {

constexpr long kPhotonsPerPass = 200000, kPasses = 30, kSeed = 7;  // 6e6 photons: about 13 s on 2 cores

TEST(SampleLampValues, TestPointsAndColourMatchTheLongRunReference) {
  const testing::LampValues ref = testing::readReference(testing::kSampleLampReference);
  ASSERT_NE(ref.seed, kSeed) << "the reference must use other photons than the test";
  const auto dir = testing::testDir("sample_lamp_values");
  const std::string scene =
      testing::writeText(dir / "lamp.yaml", testing::sampleLampFarFieldScene(kPhotonsPerPass, kPasses));
  const auto r = testing::runLampyris(
      "evaluate " + scene + " --seed " + std::to_string(kSeed) + " --out " + (dir / "out").string(), dir);
  ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 1) << r.err;  // the values are judged here, the verdict elsewhere
  const testing::LampValues got = testing::valuesOfRun(dir / "out");
  ASSERT_EQ(got.passes, kPasses);
  ASSERT_EQ(got.points.size(), ref.points.size());
  const double t = familyThreshold(double(ref.points.size() + 3), double(kPasses - 1));
  double sumGot = 0, sumRef = 0, varGot = 0, varRef = 0;
  for (size_t i = 0; i < ref.points.size(); ++i) {
    const testing::PointValue &a = got.points[i], &b = ref.points[i];
    ASSERT_EQ(a.name, b.name);
    ASSERT_EQ(a.hDeg, b.hDeg);
    ASSERT_EQ(a.vDeg, b.vDeg);
    const double sigma = std::hypot(a.relNoise * a.cd, b.relNoise * b.cd), z = (a.cd - b.cd) / sigma;
    EXPECT_LE(std::abs(z), t) << a.name << ": " << a.cd << " cd ± " << 100 * a.relNoise << " %, reference " << b.cd
                              << " cd ± " << 100 * b.relNoise << " % (z = " << z << ")";
    EXPECT_LT(b.relNoise, a.relNoise / 3) << a.name << ": the reference is too short to stand for the exact value";
    sumGot += a.cd;
    sumRef += b.cd;
    varGot += std::pow(a.relNoise * a.cd, 2);
    varRef += std::pow(b.relNoise * b.cd, 2);
  }
  const double zSum = (sumGot - sumRef) / std::sqrt(varGot + varRef);
  EXPECT_LE(std::abs(zSum), t) << "sum over the points " << sumGot << " cd ± " << std::sqrt(varGot) << ", reference "
                               << sumRef << " cd ± " << std::sqrt(varRef) << " (z = " << zSum << ")";
  const double sigma = std::hypot(got.colorSigma, ref.colorSigma);
  EXPECT_LE(std::abs(got.x - ref.x), t * sigma) << "x " << got.x << ", reference " << ref.x << ", sigma " << sigma;
  EXPECT_LE(std::abs(got.y - ref.y), t * sigma) << "y " << got.y << ", reference " << ref.y << ", sigma " << sigma;
  EXPECT_LT(ref.colorSigma, got.colorSigma / 3);
}

// One orthographic image of the lamp from (hDeg, vDeg): the bidirectional tracer's (the lamp
// shows diffuse housing and board), 1 mm pixels over 160 × 96 mm, exactly `passes` passes of two
// stratified camera samples a pixel (one a pixel over 8 passes left the comparison three times
// as noisy for about the same time: the die images' edges want stratified samples).
ImageResult lampImage(const testing::LoadedScene& s, double hDeg, double vDeg, long passes, uint64_t seed) {
  ImageDetector img;
  img.name = "view";
  img.view = {hDeg, vDeg};
  img.width = 160;
  img.height = 96;
  img.pixelMm = 1.0;
  ImageOptions o = imageOptionsFromScene(s.scene);
  o.method = ImageMethod::Auto;
  o.limits.minPasses = o.limits.maxPasses = passes;
  o.photonsPerPass = 100000;
  o.samplesPerPixel = 2;
  o.limits.targetNoise = 0;
  o.limits.maxSeconds = 1e9;
  o.seed = seed;
  auto r = renderImage(s.scene, *s.embree, img, &*s.scene.intensity, o);
  if (!r) {
    ADD_FAILURE() << r.error().toString();
    return {};
  }
  EXPECT_EQ(r->plan.method, ImageMethod::Bidirectional);
  EXPECT_EQ(r->passes, passes);
  // The lamp inside the image: the border's light under 1e-4 of the image's (the faintly lit
  // housing reaches it off axis), so what lies beyond is far below the comparison's noise.
  double border = 0, total = 0;
  for (int y = 0; y < r->height; ++y)
    for (int x = 0; x < r->width; ++x) {
      const double v = r->Y[size_t(y * r->width + x)];
      total += v;
      if (x == 0 || y == 0 || x == r->width - 1 || y == r->height - 1) border += v;
    }
  EXPECT_LE(border, 1e-4 * total) << "view " << hDeg << ", " << vDeg << ": the lamp is not inside the image";
  return std::move(*r);
}

// The reference's far field (forward photons binned into 1° bins) against a different method: the
// orthographic bidirectional image seen from a test point's direction, whose Σ L·A over the
// pixels is the intensity there (docs/scene-file.md, images). The bin is the mean over its
// solid angle, so the image side is too: 2 × 2 Gauss–Legendre views at ±0.5°/√3 about the bin's
// centre, weighted by cos V (vertical_polar), exact for an intensity cubic in H and in V over
// the bin. Each comparison within the joint noise: the views' σ from each one's 6 passes, their
// weighted sum's dof by Satterthwaite (at most 4 × 5), the reference's σ from its 150 passes
// (its dof taken as infinite); Student t, family-wise false alarm 1e-3 over the directions. On
// axis, right and up-left (both angles turned). About 50 s in Release on 1–2 threads: heavy.
TEST(SampleLampValues, ReferenceEqualsTheOrthographicImagesIntensity) {
  const testing::LampValues ref = testing::readReference(testing::kSampleLampReference);
  auto s = testing::loadInline(testing::testDir("sample_lamp_images"), testing::lampWithoutImage());
  ASSERT_TRUE(s.embree);
  const long passes = 6;
  const char* names[] = {"H-V", "H-5R", "10U-5L"};
  uint64_t seed = 40;
  for (const char* name : names) {
    const testing::PointValue* point = nullptr;
    for (const auto& p : ref.points)
      if (p.name == name) point = &p;
    ASSERT_NE(point, nullptr) << name;
    const double g = 0.5 / std::sqrt(3.0), deg = std::numbers::pi / 180;
    double sumW = 0, sumI = 0, sumVar = 0, sumVar2 = 0;
    for (const double dh : {-g, g})
      for (const double dv : {-g, g}) {
        const ImageResult r = lampImage(s, point->hDeg + dh, point->vDeg + dv, passes, seed++);
        const double w = std::cos((point->vDeg + dv) * deg), v = std::pow(w * r.intensity.sigma, 2);
        sumW += w;
        sumI += w * r.intensity.cd;
        sumVar += v;
        sumVar2 += v * v;
      }
    const double image = sumI / sumW, imageSigma = std::sqrt(sumVar) / sumW, refSigma = point->relNoise * point->cd;
    const double dof = sumVar * sumVar / (sumVar2 / double(passes - 1));  // Satterthwaite
    const double t = familyThreshold(double(std::size(names)), dof);
    const double z = (image - point->cd) / std::hypot(imageSigma, refSigma);
    std::printf("%s: image %.3f ± %.3f cd (%.0f dof), reference %.3f ± %.3f cd, z = %.2f (threshold %.2f)\n", name,
                image, imageSigma, dof, point->cd, refSigma, z, t);
    EXPECT_LE(std::abs(z), t) << name;
    EXPECT_LT(imageSigma, 0.02 * image) << name << ": too noisy to tell a few per cent";
  }
}

}  // namespace
}  // namespace lampyris
