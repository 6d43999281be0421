#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "lampyris/core/chi_square.h"
#include "lampyris/core/frame.h"
#include "lampyris/core/rng.h"
#include "lampyris/core/sampling.h"
#include "lampyris/core/statistics.h"

namespace lampyris {
namespace {

using testing::ChiSquareDraw;
using testing::ChiSquareOptions;
using testing::SamplerUnderTest;

// Family-wise significance of this file's chi-square tests: 1 %, Šidák-corrected over them.
constexpr int kChiSquareTests = 5;
const double kThreshold = sidakThreshold(0.01, kChiSquareTests);

SamplerUnderTest cosineHemisphere() {
  return {"cosine hemisphere",
          testing::sphereDomain(),
          [](Rng& rng) -> std::optional<ChiSquareDraw> {
            const Vec3d w = sampleCosineHemisphere(rng.uniform(), rng.uniform());
            return ChiSquareDraw{w, cosineHemispherePdf(w.z)};
          },
          [](const Vec3d& w) { return cosineHemispherePdf(w.z); },
          {}};
}

SamplerUnderTest uniformSphere() {
  return {"uniform sphere",
          testing::sphereDomain(),
          [](Rng& rng) -> std::optional<ChiSquareDraw> {
            return ChiSquareDraw{sampleUniformSphere(rng.uniform(), rng.uniform()), uniformSpherePdf()};
          },
          [](const Vec3d&) { return uniformSpherePdf(); },
          {}};
}

// A wide cone (θmax ≈ 72.5°), so that the sphere's cells resolve its edge.
constexpr double kConeCosMax = 0.3;
SamplerUnderTest uniformCone() {
  return {"uniform cone",
          testing::sphereDomain(),
          [](Rng& rng) -> std::optional<ChiSquareDraw> {
            const Vec3d w = sampleUniformCone(kConeCosMax, rng.uniform(), rng.uniform());
            return ChiSquareDraw{w, uniformConePdf(kConeCosMax, w.z)};
          },
          [](const Vec3d& w) { return uniformConePdf(kConeCosMax, w.z); },
          {}};
}

// Weights with empty cells, a dominant one and small ones: every branch of the CDF search.
const std::vector<double> kWeights1D{0, 1, 3, 0.5, 0, 2, 0.01, 7};

SamplerUnderTest distribution1D(const Distribution1D& d) {
  return {"Distribution1D",
          testing::intervalDomain(0, 1),
          [&d](Rng& rng) -> std::optional<ChiSquareDraw> {
            double pdf = 0;
            const double x = d.sample(rng.uniform(), &pdf);
            return ChiSquareDraw{{x, 0, 0}, pdf};
          },
          [&d](const Vec3d& p) { return d.pdf(p.x); },
          {}};
}

// Rows of different totals, an empty row and empty cells.
std::vector<double> weights2D(int nx, int ny) {
  std::vector<double> w(size_t(nx * ny));
  for (int i = 0; i < nx * ny; ++i) w[size_t(i)] = (i * 7) % 5 + 0.1 * (i % 3);
  for (int x = 0; x < nx; ++x) w[size_t(2 * nx + x)] = 0;  // row 2 empty
  return w;
}

SamplerUnderTest distribution2D(const Distribution2D& d) {
  return {"Distribution2D",
          testing::squareDomain(),
          [&d](Rng& rng) -> std::optional<ChiSquareDraw> {
            double pdf = 0;
            const Vec2d p = d.sample(rng.uniform(), rng.uniform(), &pdf);
            return ChiSquareDraw{{p.x, p.y, 0}, pdf};
          },
          [&d](const Vec3d& p) {
            return d.pdf({p.x, p.y});
          },
          {}};
}

TEST(Warps, CosineHemisphereAndUniformSphereMatchTheirPdfs) {
  for (const SamplerUnderTest& s : {cosineHemisphere(), uniformSphere()}) {
    const auto r = testing::chiSquareTest(s);
    EXPECT_TRUE(r.passes(kThreshold)) << s.name << ": " << r.toString();
    EXPECT_NEAR(r.integratedPdf, 1, 1e-6) << s.name;
  }
}

TEST(Warps, UniformConeMatchesItsPdf) {
  const auto r = testing::chiSquareTest(uniformCone());
  EXPECT_TRUE(r.passes(kThreshold)) << r.toString();
  EXPECT_NEAR(r.integratedPdf, 1, 1e-3);  // the cone's edge cuts cells: their pdf is integrated numerically
}

TEST(Distribution1D, SamplesMatchItsPdf) {
  const Distribution1D d(kWeights1D);
  ChiSquareOptions o;
  o.cellsX = 3 * int(kWeights1D.size()) + 1;  // cell edges off the distribution's: jumps inside cells
  o.cellsY = 1;
  const auto r = testing::chiSquareTest(distribution1D(d), o);
  EXPECT_TRUE(r.passes(kThreshold)) << r.toString();
  EXPECT_NEAR(r.integratedPdf, 1, 1e-3);  // the quadrature's reach across jumps (chi_square.h)
}

TEST(Distribution2D, SamplesMatchItsPdf) {
  const int nx = 6, ny = 5;
  const auto w = weights2D(nx, ny);
  const Distribution2D d(w, nx, ny);
  ChiSquareOptions o;
  o.cellsX = 2 * nx + 1;
  o.cellsY = 2 * ny + 1;
  const auto r = testing::chiSquareTest(distribution2D(d), o);
  EXPECT_TRUE(r.passes(kThreshold)) << r.toString();
  EXPECT_NEAR(r.integratedPdf, 1, 1e-3);  // the quadrature's reach across jumps (chi_square.h)
}

// The sampler with its draws' own pdfs hidden, so that only their distribution can give it away.
SamplerUnderTest withoutReportedPdf(SamplerUnderTest s) {
  s.sample = [inner = s.sample](Rng& rng) -> std::optional<ChiSquareDraw> {
    auto d = inner(rng);
    if (d) d->pdf = testing::kNotReported;
    return d;
  };
  return s;
}

// The harness's power: each sampler tested against a density slightly different from its own
// fails (p below 1e-6), so a wrong sampler cannot pass by a weak test.
TEST(ChiSquareHarness, RejectsSamplersAgainstANearbyDensity) {
  constexpr double kPi = std::numbers::pi;
  SamplerUnderTest cosine = withoutReportedPdf(cosineHemisphere());
  cosine.pdf = [](const Vec3d& w) { return w.z > 0 ? 2.2 * std::pow(w.z, 1.2) / (2 * kPi) : 0; };  // cos^1.2
  SamplerUnderTest sphere = withoutReportedPdf(uniformSphere());
  sphere.pdf = [](const Vec3d& w) { return (1 + 0.05 * w.z) / (4 * kPi); };  // 5 % tilt
  const Distribution1D d1(kWeights1D);
  std::vector<double> heavier = kWeights1D;
  heavier[2] *= 1.1;  // one cell 10 % heavier
  const Distribution1D wrong1(heavier);
  SamplerUnderTest s1 = withoutReportedPdf(distribution1D(d1));
  s1.pdf = [&wrong1](const Vec3d& p) { return wrong1.pdf(p.x); };
  ChiSquareOptions o1;
  o1.cellsX = 25;
  o1.cellsY = 1;
  for (const auto& [s, o] :
       {std::pair{cosine, ChiSquareOptions{}}, std::pair{sphere, ChiSquareOptions{}}, std::pair{s1, o1}}) {
    const auto r = testing::chiSquareTest(s, o);
    EXPECT_LT(r.pValue, 1e-6) << s.name << ": " << r.toString();
  }
}

// The draw's own pdf is checked against pdf(): a sampler reporting a density 1 % off is caught
// on its first draw.
TEST(ChiSquareHarness, ReportsADrawWhosePdfDisagrees) {
  SamplerUnderTest s = uniformSphere();
  const auto inner = s.sample;
  s.sample = [inner](Rng& rng) -> std::optional<ChiSquareDraw> {
    auto d = inner(rng);
    d->pdf *= 1.01;
    return d;
  };
  const auto r = testing::chiSquareTest(s);
  EXPECT_FALSE(r.inconsistency.empty());
  EXPECT_FALSE(r.passes(kThreshold));
}

// Every warp with an inverse: sample then invert gives back the random numbers.
TEST(Warps, RoundTrip) {
  Rng rng(3, 0, 0);
  const Distribution1D d1(kWeights1D);
  const int nx = 6, ny = 5;
  const auto w = weights2D(nx, ny);
  const Distribution2D d2(w, nx, ny);
  for (int i = 0; i < 10000; ++i) {
    const double u1 = rng.uniform(), u2 = rng.uniform();
    const Vec2d c = invertCosineHemisphere(sampleCosineHemisphere(u1, u2));
    EXPECT_NEAR(c.x, u1, 1e-9);
    EXPECT_NEAR(c.y, u2, 1e-9);
    const Vec2d s = invertUniformSphere(sampleUniformSphere(u1, u2));
    EXPECT_NEAR(s.x, u1, 1e-9);
    EXPECT_NEAR(s.y, u2, 1e-9);
    const Vec2d k = invertUniformCone(kConeCosMax, sampleUniformCone(kConeCosMax, u1, u2));
    EXPECT_NEAR(k.x, u1, 1e-9);
    EXPECT_NEAR(k.y, u2, 1e-9);
    const Vec2d q = invertUniformDisk(sampleUniformDisk(u1, u2));
    EXPECT_NEAR(q.x, u1, 1e-9);
    EXPECT_NEAR(q.y, u2, 1e-9);
    EXPECT_NEAR(d1.invert(d1.sample(u1)), u1, 1e-9);
    const Vec2d p = d2.invert(d2.sample(u1, u2));
    EXPECT_NEAR(p.x, u1, 1e-9);
    EXPECT_NEAR(p.y, u2, 1e-9);
  }
}

TEST(Frame, IsOrthonormalForAnyNormal) {
  for (const Vec3d n : {Vec3d{0, 0, 1}, Vec3d{0, 0, -1}, normalize(Vec3d{1, 2, 3}), normalize(Vec3d{-1e-9, 0, -1})}) {
    const Frame f = Frame::fromZ(n);
    EXPECT_NEAR(dot(f.x, f.y), 0, 1e-12);
    EXPECT_NEAR(dot(f.x, f.z), 0, 1e-12);
    EXPECT_NEAR(length(f.x), 1, 1e-12);
    EXPECT_NEAR(length(f.y), 1, 1e-12);
    EXPECT_NEAR(dot(cross(f.x, f.y), f.z), 1, 1e-12);  // right-handed
    const Vec3d v{0.3, -0.4, 0.5};
    const Vec3d back = f.fromLocal(f.toLocal(v));
    EXPECT_NEAR(length(back - v), 0, 1e-12);
  }
}

}  // namespace
}  // namespace lampyris
