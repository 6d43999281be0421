#include "lampyris/bsdf/testing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <sstream>

#include "lampyris/core/rng.h"

namespace lampyris::testing {

namespace {
constexpr double kPi = std::numbers::pi;

// Series for P(a, x), valid for x < a + 1.
double gammaPSeries(double a, double x) {
  double term = 1 / a, sum = term;
  for (int n = 1; n < 10000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * 1e-15) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Continued fraction for Q(a, x) (modified Lentz), valid for x ≥ a + 1.
double gammaQContinuedFraction(double a, double x) {
  const double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1) < 1e-15) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

struct Grid {
  int nt, np;
  int cellOf(const Vec3d& w) const {
    const int i = std::clamp(int((1 - std::clamp(w.z, -1.0, 1.0)) / 2 * nt), 0, nt - 1);
    double phi = std::atan2(w.y, w.x);
    if (phi < 0) phi += 2 * kPi;
    const int j = std::clamp(int(phi / (2 * kPi) * np), 0, np - 1);
    return i * np + j;
  }
};

Vec3d direction(double z, double phi) {
  const double r = std::sqrt(std::max(0.0, 1 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// 3×3 Simpson rule on a rectangle, refined into quarters while the refinement changes the
// answer by more than 1e-7 (absolute, a fraction of the unit total) or 1e-5 relative, at most
// 6 times. The rule includes the corners, so a jump of a piecewise-constant pdf anywhere in a
// rectangle makes its nodes disagree and the rectangle is refined (Gauss nodes, all interior,
// can step over a thin sliver and stop); after 6 levels a jump is located within 1/192 of a
// cell, an error far below the counts' Poisson noise.
// Simpson's rule from the 3×3 node values v[a][b] (x index a, y index b).
double simpsonOf(const double v[3][3], double area) {
  static constexpr double kW[3] = {1.0 / 6, 4.0 / 6, 1.0 / 6};
  double sum = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) sum += kW[a] * kW[b] * v[a][b];
  return sum * area;
}

// Refines a rectangle whose 3×3 node values are known: the 5×5 grid of its four quarters
// needs 16 new evaluations.
template <typename F>
double integrateAdaptive(const F& f, double x0, double x1, double y0, double y1, const double v[3][3], int depth) {
  double g[5][5];
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b)
      g[a][b] = (a % 2 == 0 && b % 2 == 0) ? v[a / 2][b / 2] : f(x0 + (x1 - x0) * a / 4, y0 + (y1 - y0) * b / 4);
  const double area = (x1 - x0) * (y1 - y0) / 4;
  const double coarse = simpsonOf(v, 4 * area);
  double q[4], sub[4][3][3];
  for (int c = 0; c < 4; ++c) {
    const int ox = 2 * (c % 2), oy = 2 * (c / 2);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) sub[c][a][b] = g[ox + a][oy + b];
    q[c] = simpsonOf(sub[c], area);
  }
  const double fine = q[0] + q[1] + q[2] + q[3];
  if (depth >= 6 || std::abs(fine - coarse) <= std::max(1e-7, 1e-5 * std::abs(fine))) return fine;
  const double xm = 0.5 * (x0 + x1), ym = 0.5 * (y0 + y1);
  return integrateAdaptive(f, x0, xm, y0, ym, sub[0], depth + 1) + integrateAdaptive(f, xm, x1, y0, ym, sub[1], depth + 1) +
         integrateAdaptive(f, x0, xm, ym, y1, sub[2], depth + 1) + integrateAdaptive(f, xm, x1, ym, y1, sub[3], depth + 1);
}

template <typename F>
double integrateRectangle(const F& f, double x0, double x1, double y0, double y1) {
  double v[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) v[a][b] = f(x0 + (x1 - x0) * a / 2, y0 + (y1 - y0) * b / 2);
  return integrateAdaptive(f, x0, x1, y0, y1, v, 0);
}

bool relativelyEqual(double a, double b, double tol) {
  return std::abs(a - b) <= tol * std::max({std::abs(a), std::abs(b), 1e-300});
}
}  // namespace

Vec3d incidentDirection(double thetaDeg, bool back) {
  const double t = thetaDeg * kPi / 180;
  return {std::sin(t), 0, back ? -std::cos(t) : std::cos(t)};
}

double gammaQ(double a, double x) {
  if (x <= 0) return 1;
  return x < a + 1 ? 1 - gammaPSeries(a, x) : gammaQContinuedFraction(a, x);
}

double sidakThreshold(double alpha, int tests) { return 1 - std::pow(1 - alpha, 1.0 / tests); }

std::string ChiSquareResult::toString() const {
  std::ostringstream s;
  s << "chi2 " << statistic << " dof " << degreesOfFreedom << " p " << pValue << " pooled " << pooledCells
    << " integral(pdf) " << integratedPdf << " specular/failed " << specularOrFailed;
  if (!inconsistency.empty()) s << " INCONSISTENT: " << inconsistency;
  return s.str();
}

// How far below 1 the quadrature of a pdf with jumps (patch boundaries inside cells) can land.
constexpr double kQuadratureReach = 1e-3;

namespace {

// Expected fractions: ∫ pdf over each cell, adaptive Simpson in (θ, φ).
std::vector<double> expectedFractions(const Bsdf& bsdf, const Vec3d& wo, const ChiSquareOptions& o, const Grid& grid) {
  std::vector<double> expected(size_t(grid.nt * grid.np), 0.0);
  auto density = [&](double theta, double phi) {
    return bsdf.pdf(wo, direction(std::cos(theta), phi), o.nm, o.mode) * std::sin(theta);
  };
  for (int i = 0; i < grid.nt; ++i) {
    const double t0 = std::acos(std::clamp(1 - 2.0 * i / grid.nt, -1.0, 1.0));
    const double t1 = std::acos(std::clamp(1 - 2.0 * (i + 1) / grid.nt, -1.0, 1.0));
    for (int j = 0; j < grid.np; ++j) {
      const double p0 = 2 * kPi * j / grid.np, p1 = 2 * kPi * (j + 1) / grid.np;
      double sum = 0;
      const int s = o.subdivisions;
      for (int si = 0; si < s; ++si)
        for (int sj = 0; sj < s; ++sj)
          sum += integrateRectangle(density, t0 + (t1 - t0) * si / s, t0 + (t1 - t0) * (si + 1) / s,
                                   p0 + (p1 - p0) * sj / s, p0 + (p1 - p0) * (sj + 1) / s);
      expected[size_t(i * grid.np + j)] = sum;
    }
  }
  return expected;
}

}  // namespace

ChiSquareResult chiSquareSamplingTest(const Bsdf& bsdf, const Vec3d& wo, const ChiSquareOptions& o) {
  const Grid grid{o.thetaCells, o.phiCells};
  const int cells = grid.nt * grid.np;
  ChiSquareResult result;
  std::vector<double> expected = expectedFractions(bsdf, wo, o, grid);
  for (double e : expected) result.integratedPdf += e;

  // Observed counts; the last cell holds specular and failed samples.
  std::vector<double> observed(size_t(cells) + 1, 0.0);
  Rng rng(o.seed, 0, 0);
  for (int64_t k = 0; k < o.samples; ++k) {
    const double uLobe = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
    const auto s = bsdf.sample(wo, o.nm, uLobe, u1, u2, o.mode);
    if (!s || (s->flags & kSpecular)) {
      observed[size_t(cells)] += 1;
      continue;
    }
    observed[size_t(grid.cellOf(s->wi))] += 1;
    if (result.inconsistency.empty()) {
      const double p = bsdf.pdf(wo, s->wi, o.nm, o.mode);
      const double w = bsdf.eval(wo, s->wi, o.nm, o.mode) * absCosTheta(s->wi) / p;
      if (!relativelyEqual(p, s->pdf, 1e-6) || !relativelyEqual(w, s->weight, 1e-6) || !std::isfinite(s->weight))
        result.inconsistency = "wi " + s->wi.toString() + ": sample pdf " + std::to_string(s->pdf) + " vs pdf() " +
                               std::to_string(p) + ", weight " + std::to_string(s->weight) + " vs f|cos|/pdf " +
                               std::to_string(w);
    }
  }
  result.specularOrFailed = int64_t(observed[size_t(cells)]);
  const double n = double(o.samples);
  for (double& e : expected) e *= n;
  // The missing mass is a prediction of failed or specular samples only when it exceeds what
  // quadrature error makes of a discontinuous pdf (see testing.h).
  const bool missingMassIsReal = result.specularOrFailed > 0 || 1 - result.integratedPdf > kQuadratureReach;
  expected.push_back(missingMassIsReal ? std::max(0.0, n * (1 - result.integratedPdf)) : 0.0);

  // Pool low-expectation cells, then Pearson's statistic.
  double pooledObs = 0, pooledExp = 0, chi2 = 0;
  int used = 0;
  for (size_t c = 0; c < expected.size(); ++c) {
    if (expected[c] < 5) {
      pooledObs += observed[c];
      pooledExp += expected[c];
      ++result.pooledCells;
      continue;
    }
    chi2 += (observed[c] - expected[c]) * (observed[c] - expected[c]) / expected[c];
    ++used;
  }
  if (pooledExp > 0) {
    chi2 += (pooledObs - pooledExp) * (pooledObs - pooledExp) / pooledExp;
    ++used;
  } else if (pooledObs > 0) {
    chi2 = std::numeric_limits<double>::infinity();  // samples where the pdf says none can be
  }
  if (std::getenv("LAMPYRIS_CHI2_DEBUG"))
    for (size_t c = 0; c < expected.size(); ++c)
      if (expected[c] >= 5 && std::abs(observed[c] - expected[c]) > 4 * std::sqrt(expected[c]))
        std::fprintf(stderr, "cell %zu (row %zu col %zu): observed %g expected %g\n", c, c / size_t(grid.np), c % size_t(grid.np), observed[c], expected[c]);
  result.statistic = chi2;
  result.degreesOfFreedom = std::max(1, used - 1);
  result.pValue = std::isfinite(chi2) ? gammaQ(result.degreesOfFreedom / 2.0, chi2 / 2) : 0.0;
  return result;
}

std::string FurnaceResult::toString() const {
  return "albedo " + std::to_string(albedo) + " ± " + std::to_string(standardError);
}

FurnaceResult whiteFurnace(const Bsdf& bsdf, const Vec3d& wo, int64_t samples, uint64_t seed, double nm,
                           TransportMode mode) {
  Rng rng(seed, 1, 0);
  double sum = 0, sum2 = 0;
  for (int64_t k = 0; k < samples; ++k) {
    const double uLobe = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
    const auto s = bsdf.sample(wo, nm, uLobe, u1, u2, mode);
    const double w = s ? s->weight : 0.0;
    sum += w;
    sum2 += w * w;
  }
  const double n = double(samples), mean = sum / n;
  const double var = std::max(0.0, sum2 / n - mean * mean);
  return {mean, std::sqrt(var / n)};
}

double reciprocityError(const Bsdf& bsdf, int pairs, uint64_t seed, double nm) {
  Rng rng(seed, 2, 0);
  double worst = 0;
  for (int k = 0; k < pairs; ++k) {
    const Vec3d a = direction(rng.uniform(), 2 * kPi * rng.uniform());
    const Vec3d b = direction(rng.uniform(), 2 * kPi * rng.uniform());
    const double fab = bsdf.eval(a, b, nm, TransportMode::Radiance);
    const double fba = bsdf.eval(b, a, nm, TransportMode::Radiance);
    const double m = std::max(fab, fba);
    if (m > 0) worst = std::max(worst, std::abs(fab - fba) / m);
  }
  return worst;
}

std::string DeltaLobeResult::toString() const {
  std::ostringstream s;
  s << "reflected " << reflected << " transmitted " << transmitted << " failed " << failed << " p " << pValue;
  return s.str();
}

DeltaLobeResult deltaLobeTest(const Bsdf& bsdf, const Vec3d& wo, double expR, double expT, int64_t samples,
                              uint64_t seed, double nm) {
  Rng rng(seed, 3, 0);
  double counts[3] = {0, 0, 0};
  DeltaLobeResult r;
  for (int64_t k = 0; k < samples; ++k) {
    const double uLobe = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
    const auto s = bsdf.sample(wo, nm, uLobe, u1, u2, TransportMode::Importance);
    if (!s) { counts[2] += 1; continue; }
    if (s->flags & kReflection) { counts[0] += 1; r.reflectedDirection = s->wi; }
    else { counts[1] += 1; r.transmittedDirection = s->wi; }
  }
  const double n = double(samples);
  r.reflected = counts[0] / n;
  r.transmitted = counts[1] / n;
  r.failed = counts[2] / n;
  const double expected[3] = {expR * n, expT * n, std::max(0.0, 1 - expR - expT) * n};
  double chi2 = 0;
  int used = 0;
  for (int c = 0; c < 3; ++c) {
    if (expected[c] > 0) { chi2 += (counts[c] - expected[c]) * (counts[c] - expected[c]) / expected[c]; ++used; }
    else if (counts[c] > 0) chi2 = std::numeric_limits<double>::infinity();
  }
  r.pValue = std::isfinite(chi2) ? (used > 1 ? gammaQ((used - 1) / 2.0, chi2 / 2) : 1.0) : 0.0;
  return r;
}

}  // namespace lampyris::testing
