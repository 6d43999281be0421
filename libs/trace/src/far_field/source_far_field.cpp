#include "lampyris/trace/far_field/source_far_field.h"

#include <cassert>

namespace lampyris {

SourceScale chromaticityScale(double x, double y, double xNew, double yNew) {
  const double z = 1 - x - y, zNew = 1 - xNew - yNew;
  return {(xNew / yNew) / (x / y), 1, (zNew / yNew) / (z / y)};
}

SourceFarFieldAccumulator::SourceFarFieldAccumulator(const IntensityDetector& detector, size_t sources)
    : shape_(detector), sources_(sources) {
  const std::vector<double> zeros(shape_.binCount(), 0.0);
  sumX_.assign(sources, zeros);
  sumY_ = sumZ_ = sumX_;
  sumYY_.assign(sources * (sources + 1) / 2, zeros);
  totalSum_.assign(3 * sources, 0);
  totalProducts_.assign(3 * sources, std::vector<double>(3 * sources, 0));
  sumQ_ = sumYY_;
  totalQ_.assign(9 * sources * sources, 0);
}

void SourceFarFieldAccumulator::addPass(const std::vector<std::vector<XYZ>>& lm, const Batches* batches) {
  assert(lm.size() == sources_ && "source far field: a pass with another number of sources");
  if (batches && batches->batches > 0) {
    assert(batches->pairSquares.size() == sumQ_.size() && batches->totalSquares.size() == totalQ_.size() &&
           "source far field: batches of other sources");
    for (size_t k = 0; k < sumQ_.size(); ++k)
      for (size_t b = 0; b < shape_.binCount(); ++b)
        sumQ_[k][b] += batches->pairSquares[k][b] / (shape_.solidAngle(b) * shape_.solidAngle(b));
    for (size_t i = 0; i < totalQ_.size(); ++i) totalQ_[i] += batches->totalSquares[i];
    photons_ += batches->photons;
    batches_ += batches->batches;
    ++batchedPasses_;
  }
  std::vector<double> total(3 * sources_, 0);
  std::vector<double> y(sources_);
  for (size_t b = 0; b < shape_.binCount(); ++b) {
    const double k = 1.0 / shape_.solidAngle(b);
    for (size_t s = 0; s < sources_; ++s) {
      const XYZ& c = lm[s][b];
      total[3 * s] += c.X;
      total[3 * s + 1] += c.Y;
      total[3 * s + 2] += c.Z;
      y[s] = c.Y * k;
      sumX_[s][b] += c.X * k;
      sumY_[s][b] += y[s];
      sumZ_[s][b] += c.Z * k;
    }
    for (size_t s = 0; s < sources_; ++s)
      for (size_t t = s; t < sources_; ++t) sumYY_[pair(s, t)][b] += y[s] * y[t];
  }
  for (size_t i = 0; i < total.size(); ++i) {
    totalSum_[i] += total[i];
    for (size_t j = 0; j < total.size(); ++j) totalProducts_[i][j] += total[i] * total[j];
  }
  ++passes_;
}

// The batches' sums a single-tally run with these scales would hold (products of the scales).
void SourceFarFieldAccumulator::addBatchesTo(FarFieldAccumulator::State& st, const std::vector<SourceScale>& a) const {
  const size_t bins = shape_.binCount(), m = 3 * sources_;
  st.sumQ.assign(bins, 0.0);
  for (size_t s = 0; s < sources_; ++s)
    for (size_t t = s; t < sources_; ++t) {
      const double k = a[s].y * a[t].y * (s == t ? 1.0 : 2.0);
      const std::vector<double>& q = sumQ_[pair(s, t)];
      for (size_t b = 0; b < bins; ++b) st.sumQ[b] += k * q[b];
    }
  auto factor = [&](size_t s, size_t c) { return c == 0 ? a[s].x : c == 1 ? a[s].y : a[s].z; };
  for (size_t c = 0; c < 3; ++c)
    for (size_t d = 0; d < 3; ++d)
      for (size_t s = 0; s < sources_; ++s)
        for (size_t t = 0; t < sources_; ++t)
          st.totalsQ[c][d] += factor(s, c) * factor(t, d) * totalQ_[(3 * s + c) * m + 3 * t + d];
  st.photons = photons_;
  st.batches = batches_;
  st.batchedPasses = batchedPasses_;
}

// The sums a single-tally run with these scales would hold: linear sums scale linearly, the
// products by the products of the scales.
FarFieldAccumulator SourceFarFieldAccumulator::combined(const std::vector<SourceScale>& a) const {
  assert(a.size() == sources_ && "source far field: one scale per source");
  const size_t bins = shape_.binCount();
  FarFieldAccumulator::State st{passes_, std::vector<double>(bins, 0), {}, {}, {}, {}};
  st.sumY = st.sumZ = st.sumYY = st.sumX;
  for (size_t s = 0; s < sources_; ++s)
    for (size_t b = 0; b < bins; ++b) {
      st.sumX[b] += a[s].x * sumX_[s][b];
      st.sumY[b] += a[s].y * sumY_[s][b];
      st.sumZ[b] += a[s].z * sumZ_[s][b];
    }
  for (size_t s = 0; s < sources_; ++s)
    for (size_t t = s; t < sources_; ++t) {
      const double k = a[s].y * a[t].y * (s == t ? 1.0 : 2.0);
      const std::vector<double>& p = sumYY_[pair(s, t)];
      for (size_t b = 0; b < bins; ++b) st.sumYY[b] += k * p[b];
    }
  auto factor = [&](size_t s, size_t c) { return c == 0 ? a[s].x : c == 1 ? a[s].y : a[s].z; };
  for (size_t c = 0; c < 3; ++c)
    for (size_t s = 0; s < sources_; ++s) {
      st.totals.sum[c] += factor(s, c) * totalSum_[3 * s + c];
      for (size_t d = 0; d < 3; ++d)
        for (size_t t = 0; t < sources_; ++t)
          st.totals.products[c][d] += factor(s, c) * factor(t, d) * totalProducts_[3 * s + c][3 * t + d];
    }
  addBatchesTo(st, a);
  FarFieldAccumulator acc = shape_;
  acc.restore(st);
  return acc;
}

IntensityGrid SourceFarFieldAccumulator::combine(const std::vector<SourceScale>& scales) const {
  return combined(scales).result();
}

double SourceFarFieldAccumulator::noiseAtBrightest() const {
  return combined(std::vector<SourceScale>(sources_)).noiseAtBrightest();
}

SourceFarFieldEstimate::SourceFarFieldEstimate(const ForwardTracer& tracer, SourceFarFieldAccumulator& acc,
                                               uint64_t seed, long photonsPerPass)
    : tracer_(tracer), acc_(acc), seed_(seed), photonsPerPass_(photonsPerPass) {}

PassTally SourceFarFieldEstimate::trace(long pass) {
  const ForwardPass p = tracer_.tracePass(seed_, pass, photonsPerPass_);
  assert((p.sourceBinLumens.empty() ? 1 : p.sourceBinLumens.size()) == acc_.sources() &&
         "source far field: the tracer keeps no per-source tallies");
  PassTally t;
  t.photons = p.photons;
  t.values.reserve(3 * acc_.sources() * acc_.binCount() + kEnergyFields);
  auto append = [&](const std::vector<XYZ>& bins) {
    for (const XYZ& b : bins) t.values.insert(t.values.end(), {b.X, b.Y, b.Z});
  };
  if (p.sourceBinLumens.empty()) append(p.binLumens);  // one source: the total is its tally
  for (const auto& source : p.sourceBinLumens) append(source);
  packEnergy(p.energy, t.values);
  t.values.insert(t.values.end(), {double(p.batches.photons), double(p.batches.batches)});
  if (p.sourceBinLumens.empty()) {  // one source: its pair is the total's
    t.values.insert(t.values.end(), p.batches.binSquares.begin(), p.batches.binSquares.end());
    for (const auto& row : p.batches.totalSquares) t.values.insert(t.values.end(), row.begin(), row.end());
    return t;
  }
  for (const auto& q : p.sourcePairSquares) t.values.insert(t.values.end(), q.begin(), q.end());
  t.values.insert(t.values.end(), p.sourceTotalSquares.begin(), p.sourceTotalSquares.end());
  return t;
}

void SourceFarFieldEstimate::add(const PassTally& pass) {
  const size_t bins = acc_.binCount(), sources = acc_.sources(), pairs = sources * (sources + 1) / 2;
  assert(pass.values.size() == 3 * bins * sources + kEnergyFields + 2 + pairs * bins + 9 * sources * sources &&
         "source far field: a pass of another grid");
  std::vector<std::vector<XYZ>> lumens(sources, std::vector<XYZ>(bins));
  const double* v = pass.values.data();
  for (size_t s = 0; s < sources; ++s)
    for (size_t b = 0; b < bins; ++b, v += 3) lumens[s][b] = XYZ{v[0], v[1], v[2]};
  energy_ += unpackEnergy(v);
  v += kEnergyFields;
  SourceFarFieldAccumulator::Batches batches{long(v[0]), long(v[1]), {}, {}};
  v += 2;
  for (size_t k = 0; k < pairs; ++k, v += bins) batches.pairSquares.emplace_back(v, v + bins);
  batches.totalSquares.assign(v, v + 9 * sources * sources);
  acc_.addPass(lumens, &batches);
  photons_ += pass.photons;
  noise_ = acc_.noiseAtBrightest();
}

ProgressiveSummary runSourceFarField(ForwardTracer& tracer, SourceFarFieldAccumulator& acc, uint64_t seed,
                                     long photonsPerPass, const DriverOptions& driver) {
  tracer.keepPerSource(true);
  SourceFarFieldEstimate estimate(tracer, acc, seed, photonsPerPass);
  const DriverSummary s = runProgressive(estimate, driver);
  return {s.passes, s.photons, s.noise, s.seconds, s.reason, estimate.energy(), s.secondsToTarget};
}

}  // namespace lampyris
