#include "lampyris/trace/far_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lampyris {

EnergyBalance& EnergyBalance::operator+=(const EnergyBalance& o) {
  emitted += o.emitted;
  escaped += o.escaped;
  escapedInGrid += o.escapedInGrid;
  absorbed += o.absorbed;
  bounceLimit += o.bounceLimit;
  leaked += o.leaked;
  segments += o.segments;
  return *this;
}

FarFieldAccumulator::FarFieldAccumulator(const IntensityDetector& d) : detector_(d) {
  detector_.grid.resize();
  const auto& g = detector_.grid;
  solidAngle_.resize(g.Y.size());
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) solidAngle_[g.index(ih, iv)] = g.binSolidAngle(ih, iv);
  sumX_.assign(solidAngle_.size(), 0);
  sumY_ = sumZ_ = sumYY_ = sumX_;
}

int FarFieldAccumulator::binOf(const Vec3d& dir) const {
  const HV hv = detector_.frame.toHV(dir);
  const auto& g = detector_.grid;
  const int ih = g.h.binOf(hv.hDeg), iv = g.v.binOf(hv.vDeg);
  if (ih < 0 || iv < 0) return -1;
  return int(g.index(ih, iv));
}

void FarFieldAccumulator::addPass(const std::vector<XYZ>& lm) {
  XYZ total;
  for (const XYZ& c : lm) total += c;
  const std::array<double, 3> t{total.X, total.Y, total.Z};
  for (size_t a = 0; a < 3; ++a) {
    totals_.sum[a] += t[a];
    for (size_t b = 0; b < 3; ++b) totals_.products[a][b] += t[a] * t[b];
  }
  for (size_t i = 0; i < lm.size(); ++i) {
    const double k = 1.0 / solidAngle_[i];
    const double y = lm[i].Y * k;
    sumX_[i] += lm[i].X * k;
    sumY_[i] += y;
    sumZ_[i] += lm[i].Z * k;
    sumYY_[i] += y * y;
  }
  ++passes_;
}

IntensityGrid FarFieldAccumulator::result() const {
  IntensityGrid g = detector_.grid;
  const double n = double(std::max(1L, passes_));
  g.chromaticitySigma = chromaticityNoise().worst;  // infinite before two passes: not yet known
  for (size_t i = 0; i < g.Y.size(); ++i) {
    g.X[i] = sumX_[i] / n;
    g.Y[i] = sumY_[i] / n;
    g.Z[i] = sumZ_[i] / n;
    if (passes_ > 1 && g.Y[i] > 0) {
      const double var = std::max(0.0, (sumYY_[i] - n * g.Y[i] * g.Y[i]) / (n - 1));
      g.relNoise[i] = std::sqrt(var / n) / g.Y[i];
    } else {
      // No photon yet (or one pass): the value is unknown, not certainly zero.
      g.relNoise[i] = std::numeric_limits<double>::infinity();
    }
  }
  return g;
}

double FarFieldAccumulator::noiseAtBrightest() const {
  if (passes_ < 2) return INFINITY;
  const IntensityGrid g = result();
  std::vector<size_t> lit;
  for (size_t i = 0; i < g.Y.size(); ++i)
    if (g.Y[i] > 0) lit.push_back(i);
  if (lit.empty()) return INFINITY;
  std::sort(lit.begin(), lit.end(), [&](size_t a, size_t b) { return g.Y[a] > g.Y[b]; });
  const size_t n = std::max<size_t>(1, lit.size() / 10);
  double sum2 = 0;
  for (size_t k = 0; k < n; ++k) sum2 += g.relNoise[lit[k]] * g.relNoise[lit[k]];
  return std::sqrt(sum2 / double(n));
}

void FarFieldAccumulator::restore(const State& s) {
  passes_ = s.passes;
  sumX_ = s.sumX;
  sumY_ = s.sumY;
  sumZ_ = s.sumZ;
  sumYY_ = s.sumYY;
  totals_ = s.totals;
}

// x = X/S, y = Y/S with S = X + Y + Z, of the mean totals; their covariance is J C Jᵀ / n with C
// the covariance of one pass's totals and J the Jacobian of (x, y) in (X, Y, Z).
FarFieldAccumulator::ChromaticityNoise FarFieldAccumulator::chromaticityNoise() const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double n = double(passes_);
  std::array<double, 3> m{};  // mean totals X, Y, Z
  for (size_t a = 0; a < 3; ++a) m[a] = totals_.sum[a] / std::max(1.0, n);
  const double X = m[0], Y = m[1], Z = m[2], S = X + Y + Z;
  if (passes_ < 2 || !(S > 0) || !(Y > 0)) return {inf, inf, 0, inf};
  double C[3][3];  // covariance of one pass's totals
  for (size_t a = 0; a < 3; ++a)
    for (size_t b = 0; b < 3; ++b) C[a][b] = (totals_.products[a][b] - n * m[a] * m[b]) / (n - 1);
  const double s2 = S * S;
  const double jx[3] = {(Y + Z) / s2, -X / s2, -X / s2}, jy[3] = {-Y / s2, (X + Z) / s2, -Y / s2};
  auto quad = [&](const double* a, const double* b) {
    double q = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) q += a[i] * C[i][j] * b[j];
    return q / n;
  };
  const double vx = std::max(0.0, quad(jx, jx)), vy = std::max(0.0, quad(jy, jy)), cxy = quad(jx, jy);
  const double half = 0.5 * (vx + vy), spread = std::sqrt(0.25 * (vx - vy) * (vx - vy) + cxy * cxy);
  return {std::sqrt(vx), std::sqrt(vy), cxy, std::sqrt(half + spread)};
}

}  // namespace lampyris
