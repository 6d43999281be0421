// The tolerance draws (scene/tolerances.h) through the chi-square harness: flux bin tables with
// their shares, the normal flux, and chromaticity uniform over convex quadrilaterals. Seeds
// fixed; family-wise significance 1 %, Šidák-corrected over this file's tests.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lampyris/core/chi_square.h"
#include "lampyris/core/rng.h"
#include "lampyris/core/statistics.h"
#include "lampyris/scene/tolerances.h"

namespace lampyris {
namespace {

using testing::ChiSquareDraw;
using testing::ChiSquareOptions;
using testing::SamplerUnderTest;

constexpr int kTests = 4;
const double kThreshold = sidakThreshold(0.01, kTests);

// Is p inside the convex quadrilateral q (corners in order, either orientation)?
bool insideQuad(const ChromaticityTolerance::Quad& q, double x, double y) {
  int sign = 0;
  for (size_t i = 0; i < 4; ++i) {
    const auto &a = q[i], &b = q[(i + 1) % 4];
    const double c = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
    const int s = c > 0 ? 1 : c < 0 ? -1 : 0;
    if (s != 0 && sign != 0 && s != sign) return false;
    if (s != 0) sign = s;
  }
  return true;
}

SamplerUnderTest scalarSampler(const ScalarTolerance& t, double a, double b, std::function<double(double)> pdf) {
  return {t.toString(),
          testing::intervalDomain(a, b),
          [t, a, b](Rng& rng) -> std::optional<ChiSquareDraw> {
            const double u1 = rng.uniform(), u2 = rng.uniform();
            const double x = t.draw(u1, u2);
            if (x < a || x > b) return std::nullopt;
            return ChiSquareDraw{{x, 0, 0}};
          },
          [pdf](const Vec3d& p) { return pdf(p.x); },
          {}};
}

}  // namespace

// Three bins of unequal widths and shares with a gap between the second and the third.
TEST(ToleranceDraws, FluxBinsFollowTheirShares) {
  ScalarTolerance t;
  t.kind = ScalarTolerance::Kind::Bins;
  t.bins = {{5.0, 5.5, 0.2}, {5.5, 6.5, 0.5}, {7.0, 7.2, 0.3}};
  auto pdf = [&](double x) {
    for (const auto& b : t.bins)
      if (x >= b.lo && x < b.hi) return b.share / (b.hi - b.lo);
    return 0.0;
  };
  ChiSquareOptions o;
  o.cellsX = 47;  // cell edges off the bins' edges
  o.cellsY = 1;
  const auto r = testing::chiSquareTest(scalarSampler(t, 5.0, 7.2, pdf), o);
  EXPECT_TRUE(r.passes(kThreshold)) << r.toString();
  EXPECT_NEAR(r.integratedPdf, 1, 1e-3);
}

TEST(ToleranceDraws, NormalFluxIsGaussian) {
  ScalarTolerance t;
  t.kind = ScalarTolerance::Kind::Normal;
  t.mean = 6;
  t.sigma = 0.3;
  auto pdf = [&](double x) {
    const double z = (x - t.mean) / t.sigma;
    return std::exp(-0.5 * z * z) / (t.sigma * std::sqrt(2 * std::numbers::pi));
  };
  ChiSquareOptions o;
  o.cellsX = 40;
  o.cellsY = 1;
  const auto r = testing::chiSquareTest(scalarSampler(t, 6 - 5 * 0.3, 6 + 5 * 0.3, pdf), o);
  EXPECT_TRUE(r.passes(kThreshold)) << r.toString();
}

// A skewed convex quad (a colour bin) scaled into the unit square, and two bins with shares.
TEST(ToleranceDraws, ChromaticityIsUniformOverItsQuads) {
  const ChromaticityTolerance::Quad a{{{0.1, 0.2}, {0.6, 0.1}, {0.8, 0.7}, {0.2, 0.5}}};
  const ChromaticityTolerance::Quad b{{{0.55, 0.75}, {0.9, 0.8}, {0.85, 0.95}, {0.6, 0.9}}};
  for (const auto& bins :
       {std::vector<ChromaticityTolerance::Bin>{{a, 1}}, std::vector<ChromaticityTolerance::Bin>{{a, 0.7}, {b, 0.3}}}) {
    ChromaticityTolerance t;
    t.bins = bins;
    SamplerUnderTest s{"chromaticity quads",
                       testing::squareDomain(),
                       [t](Rng& rng) -> std::optional<ChiSquareDraw> {
                         const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
                         const auto xy = t.draw(u1, u2, u3);
                         return ChiSquareDraw{{xy[0], xy[1], 0}};
                       },
                       [t](const Vec3d& p) {
                         double d = 0;
                         for (const auto& bin : t.bins)
                           if (insideQuad(bin.quad, p.x, p.y)) d += bin.share / quadArea(bin.quad);
                         return d;
                       },
                       {}};
    ChiSquareOptions o;
    o.cellsX = o.cellsY = 20;
    const auto r = testing::chiSquareTest(s, o);
    EXPECT_TRUE(r.passes(kThreshold)) << bins.size() << " bins: " << r.toString();
    EXPECT_NEAR(r.integratedPdf, 1, 1e-3);
  }
}

}  // namespace lampyris
