// The image's photons per pass, balanced against its camera samples from the pilot
// (photon_balance.h): the choice is the least time to a noise target (against a brute-force
// minimum of the cost model), the pilot's two halves of photons measure the photons' share of
// the noise (against the change of the measured noise with the photons per pass), the choice
// follows that share (a diffuser lit only through a mirror, and the same with a direct LED), and
// the image stays unbiased (the analytic luminance; the image at photons_per_pass).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "image_harness.h"
#include "lampyris/core/statistics.h"
#include "lampyris/trace/images/photon_balance.h"
#include "mirror_lit_diffuser.h"

namespace lampyris {

namespace {

using Lit = analytic::MirrorLitDiffuser;

constexpr int kPixels = 16;
constexpr double kPixelMm = 0.5, kCentre = 3;

// The analytic luminance of pixel (px, py) of sceneWithDirectLed(0)'s image, cd/m².
double exactLuminance(int px, int py) {
  const double x0 = kCentre - kPixels * kPixelMm / 2 + px * kPixelMm,
               y1 = kCentre + kPixels * kPixelMm / 2 - py * kPixelMm;
  return Lit::pixelLuminance(x0, y1 - kPixelMm, kPixelMm);
}
// Its brightest pixel's, about (the inner edge of the lit ring).
const double kBrightest = Lit::luminance(Lit::kMirrorHalf, Lit::kMirrorHalf);

// Pixel (px, py) lies a pixel or more inside the lit ring: the integration spheres (a pixel's
// footprint) blur its edges, and nothing else.
bool awayFromEdges(int px, int py) {
  const double x0 = kCentre - kPixels * kPixelMm / 2 + (px - 1) * kPixelMm, x1 = x0 + 3 * kPixelMm;
  const double y1 = kCentre + kPixels * kPixelMm / 2 - (py - 1) * kPixelMm, y0 = y1 - 3 * kPixelMm;
  const double outer = Lit::kEdge, inner = Lit::kMirrorHalf;
  const bool withinOuter = std::max({std::abs(x0), std::abs(x1), std::abs(y0), std::abs(y1)}) < outer;
  const bool meetsInner = x0 < inner && x1 > -inner && y0 < inner && y1 > -inner;
  return withinOuter && !meetsInner;
}

// Time to a noise target in the model, up to a constant: Q(N)·cost(N).
double modelTime(const PhotonBalanceInput& in, double n) {
  const double q = in.shares.camera + in.shares.photons * double(in.pilotPhotons) / n;
  return q * (in.cameraRaysPerPass + in.pilotPhotonRays / double(in.pilotPhotons) * n);
}

// The mirror-lit diffuser, with `directLm` more lumens from an LED 20 mm above it facing down
// (none when 0): light the camera's shadow rays find, beside the photons' light from the mirror.
std::string sceneWithDirectLed(double directLm) {
  std::string yaml = Lit::scene("top", kCentre, kCentre, kPixels, kPixels, kPixelMm);
  if (directLm <= 0) return yaml;
  const std::string led =
      "  - {name: down, position: [8, 8, 20], axis: [0, 0, -1], up: [0, 1, 0], emitter_mm: [0, 0], "
      "flux_lm: " +
      std::to_string(directLm) + ", distribution: lambertian, spectrum: {peak_nm: 555, fwhm_nm: 20}}\n";
  const size_t at = yaml.find("detectors:");
  return yaml.insert(at, led);
}

// Unguided photons: the pilot's and the passes' are then the same estimator.
ImageOptions balancedPasses(long passes, long photons, uint64_t seed, bool guided = false) {
  ImageOptions o = testing::fixedPasses(ImageMethod::Bidirectional, passes, photons, 4, seed);
  o.guidePhotons = guided;
  return o;
}

}  // namespace

TEST(PhotonBalance, ChoosesTheLeastTimeOfTheCostModel) {
  struct Case {
    double camera, photons, cameraRays, photonRays;
  };
  const long n0 = 1'000'000;
  for (const Case& c :
       {Case{1, 1e-3, 4e6, 5e6}, Case{1, 1, 4e6, 5e6}, Case{1, 0.05, 1e6, 8e6}, Case{3, 0.2, 2e7, 3e6}}) {
    PhotonBalanceInput in;
    in.shares = {c.camera, c.photons, 100};
    in.pilotPhotons = n0;
    in.cameraRaysPerPass = c.cameraRays;
    in.pilotPhotonRays = c.photonRays;
    const PhotonBalance b = balancePhotons(in, 1, 1L << 40);
    double best = INFINITY, argBest = 0;  // brute force over 1 … 10⁹ photons, 0.1 % steps
    for (double n = 1; n < 1e9; n *= 1.001)
      if (const double t = modelTime(in, n); t < best) {
        best = t;
        argBest = n;
      }
    std::printf("shares %g / %g, rays %g / %g: %ld photons (brute force %.0f), time %.5f of the least\n", c.camera,
                c.photons, c.cameraRays, c.photonRays, b.photonsPerPass, argBest,
                modelTime(in, double(b.photonsPerPass)) / best);
    EXPECT_NEAR(double(b.photonsPerPass), argBest, 0.05 * argBest) << "two significant digits";
    EXPECT_LE(modelTime(in, double(b.photonsPerPass)), best * (1 + 1e-3));
    // At the optimum the photons' share of the rays equals their share of the noise.
    EXPECT_NEAR(b.photonShareOfNoise, b.photonShareOfRays, 0.05);
  }
}

TEST(PhotonBalance, KeepsWithinItsBoundsAndTakesTheCapWithoutAMeasure) {
  PhotonBalanceInput in;
  in.shares = {1, 1e-9, 50};
  in.pilotPhotons = 500000;
  in.cameraRaysPerPass = 1e6;
  in.pilotPhotonRays = 2.5e6;
  EXPECT_EQ(balancePhotons(in, photonFloor(500000), 500000).photonsPerPass, 5000) << "a hundredth at least";
  in.shares = {1e-9, 1, 50};
  EXPECT_EQ(balancePhotons(in, photonFloor(500000), 500000).photonsPerPass, 500000) << "photons_per_pass at most";
  in.shares = {};  // no lit pixel
  EXPECT_EQ(balancePhotons(in, photonFloor(500000), 500000).photonsPerPass, 500000);
  EXPECT_EQ(photonFloor(20000), 1000);
  EXPECT_EQ(photonFloor(300), 300);
}

// The two halves' variance estimate against the change of the measured noise: the per-pass
// variance at N photons is V_cam + V_ph·N₀/N per pixel, so between N₁ and N₂ its mean relative
// value over lit pixels changes by Q_ph·N₀·(1/N₁ − 1/N₂)/lit, whatever the camera's share. Both
// images share their seed (the same camera samples); their variances are taken relative to the
// analytic luminance. The pilot's photons are many (its pixel means, which its relative
// variances divide by, within ~3 %). With uniform samples the passes' photon noise is the
// pilot's; with adaptive ones a pixel given fewer samples averages its photons over fewer
// spheres (here 1.37 times the variance), which the pilot's slot-by-slot halves predict. The
// measured change has the spread of 8 passes over ~200 pixels (~5 %), the pilot's estimate from
// one pass of halves about 10 %: within 30 %.
TEST(PhotonBalance, PilotHalvesMeasureThePhotonsShareOfTheNoise) {
  auto s = testing::loadInline(testing::testDir("photon_balance_halves"), sceneWithDirectLed(0));
  ASSERT_TRUE(s.embree);
  const long passes = 8, n0 = 2'000'000, n1 = 100'000, n2 = 1'000'000;
  for (const bool adaptive : {false, true}) {
    ImageOptions few = balancedPasses(passes, n0, 3), many = few;
    few.adaptiveSampling = many.adaptiveSampling = adaptive;
    few.imagePhotonsPerPass = n1;
    many.imagePhotonsPerPass = n2;
    const auto a = testing::render(s, s.scene.images[0], few);
    const auto b = testing::render(s, s.scene.images[0], many);
    ASSERT_TRUE(a.photonBalance.has_value());
    EXPECT_EQ(a.photonsPerPass, n1);
    EXPECT_EQ(b.photonsPerPass, n2);
    const PhotonNoiseShares& q = a.photonBalance->shares;
    ASSERT_GT(q.litPixels, 100);
    double change = 0;
    long lit = 0;
    for (int py = 0; py < kPixels; ++py)
      for (int px = 0; px < kPixels; ++px) {
        const double exact = exactLuminance(px, py);
        if (!(exact > 0.05 * kBrightest)) continue;
        const size_t i = size_t(py * kPixels + px);
        const auto perPass = [&](const ImageResult& r) { return std::pow(r.relNoise[i] * r.Y[i] / exact, 2) * passes; };
        change += perPass(a) - perPass(b);
        ++lit;
      }
    const double measured = change / double(lit);
    const double predicted = q.photons / double(q.litPixels) * double(n0) * (1.0 / n1 - 1.0 / n2);
    std::printf(
        "%s samples, per-pass relative variance over %ld lit pixels: change from %ld to %ld photons %.4g, "
        "predicted by the pilot's halves %.4g (ratio %.3f)\n",
        adaptive ? "adaptive" : "uniform", lit, n1, n2, measured, predicted, measured / predicted);
    EXPECT_NEAR(measured / predicted, 1, 0.3) << (adaptive ? "adaptive" : "uniform");
  }
}

// Photons alone light the diffuser: they carry most of the noise and the plan keeps many (guided
// photons, so that the pixels' own noise estimates hold: unguided, 1 % reach the mirror). A
// direct LED beside (its light found by the camera's shadow rays) takes most of the lit pixels'
// noise from the photons' side: the plan takes fewer. Both images agree with an independent
// answer: the first with the analytic luminance, the second with the same image at
// photons_per_pass (image_photons_per_pass fixed), pixel by pixel within their joint noise
// (family-wise false alarm 1e-3); the first a pixel or more inside its edges (the spheres blur them).
TEST(PhotonBalance, FollowsThePhotonsShareAndKeepsTheImageUnbiased) {
  const long passes = 12, n0 = 200000;
  auto lit = testing::loadInline(testing::testDir("photon_balance_mirror"), sceneWithDirectLed(0));
  auto both = testing::loadInline(testing::testDir("photon_balance_direct"), sceneWithDirectLed(20000));
  ASSERT_TRUE(lit.embree && both.embree);
  const auto onlyPhotons = testing::render(lit, lit.scene.images[0], balancedPasses(passes, n0, 5, true));
  const auto withDirect = testing::render(both, both.scene.images[0], balancedPasses(passes, n0, 6, true));
  ImageOptions fixed = balancedPasses(passes, n0, 7, true);
  fixed.imagePhotonsPerPass = n0;
  const auto atCap = testing::render(both, both.scene.images[0], fixed);
  ASSERT_TRUE(onlyPhotons.photonBalance && withDirect.photonBalance);
  std::printf("mirror only: %ld photons per pass (photons %.0f %% of the noise); with a direct LED: %ld (%.0f %%)\n",
              onlyPhotons.photonsPerPass, 100 * onlyPhotons.photonBalance->photonShareOfNoise,
              withDirect.photonsPerPass, 100 * withDirect.photonBalance->photonShareOfNoise);
  EXPECT_GT(onlyPhotons.photonBalance->photonShareOfNoise, 0.3);
  EXPECT_LT(withDirect.photonsPerPass, onlyPhotons.photonsPerPass / 2);
  // The camera's share: the pilot's prediction of the whole noise at photons_per_pass, where the
  // photons' share is small (guided or not), against that image's own noise measure (the spread
  // of its 12 passes over ~200 pixels: a few per cent).
  const PhotonNoiseShares& q = withDirect.photonBalance->shares;
  const double predicted = (q.camera + q.photons) / double(q.litPixels);
  const double measured = atCap.noise * atCap.noise * double(passes);
  std::printf(
      "with a direct LED at %ld photons, per-pass relative variance over lit pixels: %.4g measured, %.4g "
      "predicted (the photons' share %.4g)\n",
      n0, measured, predicted, q.photons / double(q.litPixels));
  EXPECT_NEAR(measured / predicted, 1, 0.3);
  bool noted = false;
  for (const auto& n : withDirect.plan.notes)
    noted = noted || n.find("photons per pass (the plan's choice") != std::string::npos;
  EXPECT_TRUE(noted) << "the plan says how many photons a pass takes";

  const int pixels = kPixels;
  const double t = familyThreshold(2.0 * pixels * pixels, passes - 1);
  double worst = 0;
  for (int py = 0; py < pixels; ++py)
    for (int px = 0; px < pixels; ++px) {
      const size_t i = size_t(py * pixels + px);
      const double exact = exactLuminance(px, py);
      const double sigma = onlyPhotons.relNoise[i] * onlyPhotons.Y[i];
      if (awayFromEdges(px, py) && sigma > 0) {
        worst = std::max(worst, std::abs(onlyPhotons.Y[i] - exact) / sigma);
        EXPECT_LE(std::abs(onlyPhotons.Y[i] - exact), t * sigma) << "pixel " << px << "," << py;
      }
      const double joint = std::hypot(withDirect.relNoise[i] * withDirect.Y[i], atCap.relNoise[i] * atCap.Y[i]);
      if (joint > 0) {
        worst = std::max(worst, std::abs(withDirect.Y[i] - atCap.Y[i]) / joint);
        EXPECT_LE(std::abs(withDirect.Y[i] - atCap.Y[i]), t * joint) << "pixel " << px << "," << py;
      }
    }
  std::printf("worst |z| = %.2f (threshold %.2f)\n", worst, t);
}

}  // namespace lampyris
