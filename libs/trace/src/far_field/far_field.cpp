#include "lampyris/trace/far_field/far_field.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "lampyris/trace/path/batch_moments.h"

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
  sumY_ = sumZ_ = sumYY_ = sumQ_ = sumX_;
}

int FarFieldAccumulator::binOf(const Vec3d& dir) const {
  const HV hv = detector_.frame.toHV(dir);
  const auto& g = detector_.grid;
  const int ih = g.h.binOf(hv.hDeg), iv = g.v.binOf(hv.vDeg);
  if (ih < 0 || iv < 0) return -1;
  return int(g.index(ih, iv));
}

void FarFieldAccumulator::addPass(const std::vector<XYZ>& lm, const PassBatches* batches) {
  if (batches && batches->batches > 0) {
    assert(batches->binSquares.size() == lm.size() && "far field: batches of another grid");
    for (size_t i = 0; i < lm.size(); ++i) sumQ_[i] += batches->binSquares[i] / (solidAngle_[i] * solidAngle_[i]);
    for (size_t a = 0; a < 3; ++a)
      for (size_t b = 0; b < 3; ++b) totalsQ_[a][b] += batches->totalSquares[a][b];
    photons_ += batches->photons;
    batches_ += batches->batches;
    ++batchedPasses_;
  }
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
  g.chromaticitySigma = chromaticityNoise().worst;  // infinite while not known
  g.noiseDof = noiseDof();
  g.noiseMethod = batched() ? NoiseMethod::Batches : NoiseMethod::PassSpread;
  for (size_t i = 0; i < g.Y.size(); ++i) {
    g.X[i] = sumX_[i] / n;
    g.Y[i] = sumY_[i] / n;
    g.Z[i] = sumZ_[i] / n;
    if (noiseDof() > 0 && g.Y[i] > 0) {
      g.relNoise[i] = std::sqrt(varianceOfMean(i, g.Y[i])) / g.Y[i];
    } else {
      // No photon yet (or one pass): the value is unknown, not certainly zero.
      g.relNoise[i] = std::numeric_limits<double>::infinity();
    }
  }
  return g;
}

double FarFieldAccumulator::noiseDof() const {
  return batched() ? double(batches_ - 1) : double(std::max(0L, passes_ - 1));
}

double FarFieldAccumulator::varianceOfMean(size_t i, double mean) const {
  const double n = double(passes_);
  if (batched()) return batchVarianceOfMean(sumY_[i], sumQ_[i], double(photons_), double(batches_), n);
  return std::max(0.0, (sumYY_[i] - n * mean * mean) / (n - 1)) / n;
}

double FarFieldAccumulator::standardError(size_t bin) const {
  if (!(noiseDof() > 0)) return INFINITY;
  return std::sqrt(varianceOfMean(bin, sumY_[bin] / double(passes_)));
}

FarFieldAccumulator::State FarFieldAccumulator::state() const {
  State s{passes_, sumX_, sumY_, sumZ_, sumYY_, totals_};
  s.sumQ = sumQ_;
  s.totalsQ = totalsQ_;
  s.photons = photons_;
  s.batches = batches_;
  s.batchedPasses = batchedPasses_;
  return s;
}

double FarFieldAccumulator::noiseAtBrightest() const {
  if (!(noiseDof() > 0)) return INFINITY;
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
  sumQ_ = s.sumQ.size() == sumY_.size() ? s.sumQ : std::vector<double>(sumY_.size(), 0.0);
  totalsQ_ = s.totalsQ;
  photons_ = s.photons;
  batches_ = s.batches;
  batchedPasses_ = s.batchedPasses;
}

// x = X/S, y = Y/S with S = X + Y + Z, of the mean totals; their covariance is J C Jᵀ with C
// the covariance of the mean totals (from the batches, or from the passes' spread) and J the
// Jacobian of (x, y) in (X, Y, Z).
FarFieldAccumulator::ChromaticityNoise FarFieldAccumulator::chromaticityNoise() const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double n = double(passes_);
  std::array<double, 3> m{};  // mean totals X, Y, Z
  for (size_t a = 0; a < 3; ++a) m[a] = totals_.sum[a] / std::max(1.0, n);
  const double X = m[0], Y = m[1], Z = m[2], S = X + Y + Z;
  if (!(noiseDof() > 0) || !(S > 0) || !(Y > 0)) return {inf, inf, 0, inf};
  double C[3][3];  // covariance of the mean totals
  for (size_t a = 0; a < 3; ++a)
    for (size_t b = 0; b < 3; ++b) {
      if (batched()) {
        const double q = totalsQ_[a][b] - totals_.sum[a] * totals_.sum[b] / double(photons_);
        C[a][b] = double(photons_) * q / (double(batches_ - 1) * n * n);
      } else {
        C[a][b] = (totals_.products[a][b] - n * m[a] * m[b]) / ((n - 1) * n);
      }
    }
  const double s2 = S * S;
  const double jx[3] = {(Y + Z) / s2, -X / s2, -X / s2}, jy[3] = {-Y / s2, (X + Z) / s2, -Y / s2};
  auto quad = [&](const double* a, const double* b) {
    double q = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) q += a[i] * C[i][j] * b[j];
    return q;
  };
  const double vx = std::max(0.0, quad(jx, jx)), vy = std::max(0.0, quad(jy, jy)), cxy = quad(jx, jy);
  const double half = 0.5 * (vx + vy), spread = std::sqrt(0.25 * (vx - vy) * (vx - vy) + cxy * cxy);
  return {std::sqrt(vx), std::sqrt(vy), cxy, std::sqrt(half + spread)};
}

}  // namespace lampyris
