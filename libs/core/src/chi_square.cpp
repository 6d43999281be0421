#include "lampyris/core/chi_square.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "lampyris/core/statistics.h"

namespace lampyris::testing {

namespace {
constexpr double kPi = std::numbers::pi;
// How far below 1 the quadrature of a pdf with jumps (cell boundaries inside cells) can land.
constexpr double kQuadratureReach = 1e-3;

// Simpson's rule from the 3×3 node values v[a][b] (x index a, y index b).
double simpsonOf(const double v[3][3], double area) {
  static constexpr double kW[3] = {1.0 / 6, 4.0 / 6, 1.0 / 6};
  double sum = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) sum += kW[a] * kW[b] * v[a][b];
  return sum * area;
}

// Refines a rectangle whose 3×3 node values are known (chi_square.h): the 5×5 grid of its four
// quarters needs 16 new evaluations.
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
  return integrateAdaptive(f, x0, xm, y0, ym, sub[0], depth + 1) +
         integrateAdaptive(f, xm, x1, y0, ym, sub[1], depth + 1) +
         integrateAdaptive(f, x0, xm, ym, y1, sub[2], depth + 1) +
         integrateAdaptive(f, xm, x1, ym, y1, sub[3], depth + 1);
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

struct Cells {
  const ChiSquareDomain& d;
  int nx, ny;
  // Parameters of the cell grid's line i (x) or j (y).
  [[nodiscard]] double x(int i) const { return d.parametersOfCell({double(i) / nx, 0}).x; }
  [[nodiscard]] double y(int j) const { return d.parametersOfCell({0, double(j) / ny}).y; }
  [[nodiscard]] int indexOf(const Vec3d& point) const {
    const Vec2d s = d.cellOf(point);
    const int i = std::clamp(int(s.x * nx), 0, nx - 1), j = std::clamp(int(s.y * ny), 0, ny - 1);
    return j * nx + i;
  }
  [[nodiscard]] std::string describe(int c) const {
    char buf[160];
    std::snprintf(buf, sizeof buf, "cell (%d, %d) = parameters [%.4g, %.4g] x [%.4g, %.4g]", c % nx, c / nx, x(c % nx),
                  x(c % nx + 1), y(c / nx), y(c / nx + 1));
    return buf;
  }
};

std::string disagreement(const SamplerUnderTest& s, const ChiSquareDraw& d) {
  const double p = s.pdf(d.point);
  char buf[200];
  if (d.pdf != kNotReported && !relativelyEqual(d.pdf, p, 1e-6)) {
    std::snprintf(buf, sizeof buf, "at %s: the draw's pdf %.9g, pdf() %.9g", d.point.toString().c_str(), d.pdf, p);
    return buf;
  }
  if (d.weight != kNotReported && s.expectedWeight) {
    const double w = s.expectedWeight(d.point);
    if (!std::isfinite(d.weight) || !relativelyEqual(d.weight, w, 1e-6)) {
      std::snprintf(buf, sizeof buf, "at %s: the draw's weight %.9g, expected %.9g", d.point.toString().c_str(),
                    d.weight, w);
      return buf;
    }
  }
  return "";
}

// Pearson's statistic with low-expectation cells pooled; fills the result's statistic fields.
void pearson(const std::vector<double>& observed, const std::vector<double>& expected, const Cells& cells,
             double minExpected, ChiSquareResult& r) {
  double pooledObs = 0, pooledExp = 0, chi2 = 0, worst = -1;
  int used = 0;
  for (size_t c = 0; c < expected.size(); ++c) {
    if (expected[c] < minExpected) {
      pooledObs += observed[c];
      pooledExp += expected[c];
      ++r.pooledCells;
      continue;
    }
    const double z = (observed[c] - expected[c]) / std::sqrt(expected[c]);
    chi2 += z * z;
    ++used;
    if (std::abs(z) > worst) {
      worst = std::abs(z);
      char buf[120];
      std::snprintf(buf, sizeof buf, ": observed %.0f, expected %.1f (%+.1f sigma)", observed[c], expected[c], z);
      r.worstCell = (c + 1 == expected.size() ? std::string("the outside cell") : cells.describe(int(c))) + buf;
    }
  }
  if (pooledExp > 0) {
    chi2 += (pooledObs - pooledExp) * (pooledObs - pooledExp) / pooledExp;
    ++used;
  } else if (pooledObs > 0) {
    chi2 = std::numeric_limits<double>::infinity();  // draws where the pdf says none can be
    r.worstCell = std::to_string(int64_t(pooledObs)) + " draws in cells of zero density";
  }
  r.statistic = chi2;
  r.degreesOfFreedom = std::max(1, used - 1);
  r.pValue = std::isfinite(chi2) ? chiSquareTail(chi2, r.degreesOfFreedom) : 0.0;
}

}  // namespace

ChiSquareDomain sphereDomain() {
  ChiSquareDomain d;
  d.name = "sphere";
  d.parametersOfCell = [](const Vec2d& s) {
    return Vec2d{2 * kPi * s.x, std::acos(std::clamp(1 - 2 * s.y, -1.0, 1.0))};
  };
  d.cellOf = [](const Vec3d& w) {
    double phi = std::atan2(w.y, w.x);
    if (phi < 0) phi += 2 * kPi;
    return Vec2d{phi / (2 * kPi), (1 - std::clamp(w.z, -1.0, 1.0)) / 2};
  };
  d.toPoint = [](const Vec2d& p) {
    return Vec3d{std::sin(p.y) * std::cos(p.x), std::sin(p.y) * std::sin(p.x), std::cos(p.y)};
  };
  d.jacobian = [](const Vec2d& p) { return std::sin(p.y); };
  return d;
}

ChiSquareDomain squareDomain() {
  ChiSquareDomain d;
  d.name = "unit square";
  d.parametersOfCell = [](const Vec2d& s) { return s; };
  d.cellOf = [](const Vec3d& q) { return Vec2d{q.x, q.y}; };
  d.toPoint = [](const Vec2d& p) { return Vec3d{p.x, p.y, 0}; };
  d.jacobian = [](const Vec2d&) { return 1.0; };
  return d;
}

ChiSquareDomain intervalDomain(double a, double b) {
  ChiSquareDomain d;
  d.name = "interval";
  d.parametersOfCell = [a, b](const Vec2d& s) { return Vec2d{a + (b - a) * s.x, s.y}; };
  d.cellOf = [a, b](const Vec3d& q) { return Vec2d{(q.x - a) / (b - a), 0.5}; };
  d.toPoint = [](const Vec2d& p) { return Vec3d{p.x, 0, 0}; };
  d.jacobian = [](const Vec2d&) { return 1.0; };
  return d;
}

std::string ChiSquareResult::toString() const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "chi2 %.6g, dof %d, p %.3g, pooled %d, integral(pdf) %.6f, outside %lld", statistic,
                degreesOfFreedom, pValue, pooledCells, integratedPdf, static_cast<long long>(outside));
  std::string s = buf;
  if (!worstCell.empty()) s += "; worst " + worstCell;
  if (!inconsistency.empty()) s += "; INCONSISTENT " + inconsistency;
  return s;
}

std::vector<double> cellIntegrals(const ChiSquareDomain& domain, const std::function<double(const Vec3d&)>& f,
                                  const ChiSquareOptions& o) {
  const Cells cells{domain, o.cellsX, o.cellsY};
  auto integrand = [&](double x, double y) {
    const Vec2d p{x, y};
    return f(domain.toPoint(p)) * domain.jacobian(p);
  };
  std::vector<double> out(size_t(cells.nx) * size_t(cells.ny), 0.0);
  const int k = o.subdivisions;
  for (int j = 0; j < cells.ny; ++j)
    for (int i = 0; i < cells.nx; ++i) {
      double sum = 0;
      const double x0 = cells.x(i), x1 = cells.x(i + 1), y0 = cells.y(j), y1 = cells.y(j + 1);
      for (int a = 0; a < k; ++a)  // split evenly in parameters
        for (int b = 0; b < k; ++b)
          sum += integrateRectangle(integrand, x0 + (x1 - x0) * a / k, x0 + (x1 - x0) * (a + 1) / k,
                                    y0 + (y1 - y0) * b / k, y0 + (y1 - y0) * (b + 1) / k);
      out[size_t(j) * size_t(cells.nx) + size_t(i)] = sum;
    }
  return out;
}

ChiSquareResult chiSquareTest(const SamplerUnderTest& s, const ChiSquareOptions& o) {
  const Cells cells{s.domain, o.cellsX, o.cellsY};
  ChiSquareResult result;
  std::vector<double> expected = cellIntegrals(s.domain, s.pdf, o);
  for (double e : expected) result.integratedPdf += e;

  std::vector<double> observed(expected.size() + 1, 0.0);  // the last cell: draws outside the density
  Rng rng(o.seed, 0, 0);
  for (int64_t k = 0; k < o.samples; ++k) {
    const auto d = s.sample(rng);
    if (!d) {
      observed.back() += 1;
      continue;
    }
    observed[size_t(cells.indexOf(d->point))] += 1;
    if (result.inconsistency.empty()) result.inconsistency = disagreement(s, *d);
  }
  result.outside = int64_t(observed.back());
  const double n = double(o.samples);
  for (double& e : expected) e *= n;
  const bool missingMassIsReal = result.outside > 0 || 1 - result.integratedPdf > kQuadratureReach;
  expected.push_back(missingMassIsReal ? std::max(0.0, n * (1 - result.integratedPdf)) : 0.0);
  pearson(observed, expected, cells, o.minExpected, result);
  return result;
}

}  // namespace lampyris::testing
