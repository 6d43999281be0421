// Volume scattering against the analytic single-scattering solution. A pencil beam crosses a
// slab (index 1, so its faces do nothing; thickness d, scattering σs, absorption σa, HG g);
// photons are walked by the tracer's own walk (walkPhoton, photon_walk.h) and sorted by how
// often they scattered, so the once-scattered light is compared with the first-order formula
// exactly, with no multiple-scattering bias to tolerate. Per unit incident flux, with σt = σs + σa
// and μ the cosine from the beam (the slab normal):
//   unscattered:          e^{−σt d}
//   once, into dμ:        2π p(μ) dμ ∫₀ᵈ σs e^{−σt x} e^{−σt ℓ(x, μ)} dx,
//                         ℓ = (d − x)/μ leaving through the far face (μ > 0), x/|μ| back (μ < 0).
// The inner integral is closed-form (forward, with y = d − x, e^{−σt d} ∫₀ᵈ e^{−σt (1/μ − 1) y} dy);
// each μ bin is integrated by a 400-point midpoint rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "lampyris/core/statistics.h"
#include "walk_harness.h"

namespace lampyris {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kD = 1.0, kSigmaS = 0.3, kSigmaA = 0.1, kG = 0.6;  // τs = 0.3: thin, many photons scatter
constexpr int kBins = 40;                                           // in μ over [−1, 1]

// ∫₀ᵈ e^{−a x} dx, stable for a → 0.
double expIntegral(double a, double d) { return std::abs(a * d) < 1e-12 ? d : -std::expm1(-a * d) / a; }

// First-order flux per unit μ leaving in direction μ, per unit incident flux.
double onceScattered(double mu) {
  const double t = kSigmaS + kSigmaA;
  // Forward, with y = d − x: e^{−σt x − σt y/μ} = e^{−σt d} e^{−σt (1/μ − 1) y}.
  const double inner = mu > 0 ? kSigmaS * std::exp(-t * kD) * expIntegral(t * (1 / mu - 1), kD)
                              : kSigmaS * expIntegral(t * (1 + 1 / -mu), kD);
  return 2 * kPi * henyeyGreensteinPdf(mu, kG) * inner;
}

int binOf(double mu) { return std::clamp(int((mu + 1) / 2 * kBins), 0, kBins - 1); }

std::vector<double> expectedPerBin() {
  std::vector<double> e(kBins, 0.0);
  const int sub = 400;
  for (int k = 0; k < kBins; ++k)
    for (int i = 0; i < sub; ++i) {
      const double width = 2.0 / kBins / sub, mu = -1 + k * 2.0 / kBins + (i + 0.5) * width;
      e[size_t(k)] += onceScattered(mu) * width;
    }
  return e;
}

// Per photon: the weight that left unscattered, and that which left after exactly one scatter,
// by μ bin.
struct ScatterCounter {
  int scatters = 0;
  double unscattered = 0, once = 0;
  int onceBin = -1;
  void onEscape(const Vec3d& dir, double w) {
    if (scatters == 0) unscattered = w;
    if (scatters == 1) {
      once = w;
      onceBin = binOf(dir.z);
    }
  }
  void onSurface(const SurfaceHit&, const Vec3d&, double, int) {}
  void onMediumScatter(const Vec3d&, const Vec3d&, double, uint32_t) { ++scatters; }
  void onEnd(PhotonEnd, double) {}
};

struct Tally {
  double sum = 0, sum2 = 0;
  void add(double w) {
    sum += w;
    sum2 += w * w;
  }
  [[nodiscard]] double z(double expected, double n) const {
    const double mean = sum / n, var = std::max(0.0, sum2 / n - mean * mean);
    return (mean - expected) / std::sqrt(var / n);
  }
};

std::string slabScene() {
  char buf[600];
  std::snprintf(
      buf, sizeof buf,
      "version: 1\n"
      "geometry:\n  - {name: slab, shape: {type: box, min: [-500, -500, 0], max: [500, 500, %g]}, material: milky}\n"
      "materials:\n  milky: {type: dielectric, ior: 1, medium: {scattering_per_mm: %g, absorption_per_mm: %g, g: %g}}\n"
      "sources:\n  - {name: unused, position: [0, 0, -10], axis: [0, 0, 1], flux_lm: 1, distribution: lambertian,\n"
      "     spectrum: {peak_nm: 550, fwhm_nm: 20}}\n",
      kD, kSigmaS, kSigmaA, kG);
  return buf;
}

// 400 000 photons; both totals' z and that of every bin expecting at least 50 once-scattered
// photons (weights are ≤ 1, so n·E ≥ 50 does; the normal approximation holds: all 40 bins here)
// within the Bonferroni threshold of their count at family-wise 1e-3 (4.23).
TEST(SlabSingleScattering, OnceScatteredLightFollowsTheFirstOrderFormula) {
  const auto s = testing::loadInline(testing::testDir("slab_single_scattering"), slabScene());
  ASSERT_TRUE(s.embree);
  const long n = 400000;
  Tally unscattered, once;
  std::vector<Tally> bins(kBins);
  WalkSettings ws;
  ws.rouletteAfter = 1000;  // no Russian roulette: weights stay the analytic ones
  for (long i = 0; i < n; ++i) {
    Rng rng(31, 0, uint64_t(i));
    ScatterCounter c;
    walkPhoton(s.scene, *s.embree, rng, Vec3d{0, 0, -10}, Vec3d{0, 0, 1}, 550, ws, c);
    unscattered.add(c.unscattered);
    once.add(c.once);
    for (int k = 0; k < kBins; ++k) bins[size_t(k)].add(k == c.onceBin ? c.once : 0.0);
  }
  const std::vector<double> expected = expectedPerBin();
  double expectedOnce = 0;
  for (double e : expected) expectedOnce += e;
  int compared = 2;
  for (double e : expected) compared += e * double(n) >= 50;
  EXPECT_GE(compared, kBins);
  const double t = familyThreshold(compared, std::numeric_limits<double>::infinity());
  const double zUnscattered = unscattered.z(std::exp(-(kSigmaS + kSigmaA) * kD), double(n));
  EXPECT_LE(std::abs(zUnscattered), t) << "unscattered " << unscattered.sum / double(n) << ", expected "
                                       << std::exp(-(kSigmaS + kSigmaA) * kD);
  EXPECT_LE(std::abs(once.z(expectedOnce, double(n))), t)
      << "once scattered " << once.sum / double(n) << ", expected " << expectedOnce;
  for (int k = 0; k < kBins; ++k) {
    if (expected[size_t(k)] * double(n) < 50) continue;
    const double mu = -1 + (k + 0.5) * 2.0 / kBins;
    EXPECT_LE(std::abs(bins[size_t(k)].z(expected[size_t(k)], double(n))), t)
        << "mu " << mu << ": " << bins[size_t(k)].sum / double(n) << ", first order " << expected[size_t(k)];
  }
}

}  // namespace
}  // namespace lampyris
