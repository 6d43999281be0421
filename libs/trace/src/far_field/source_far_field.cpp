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

double SourceFarFieldAccumulator::noiseAtBrightest(const std::vector<SourceScale>& scales) const {
  return combined(scales).noiseAtBrightest();
}

std::vector<BinMean> SourceFarFieldAccumulator::meanAndError(const std::vector<SourceScale>& scales) const {
  const FarFieldAccumulator acc = combined(scales);
  std::vector<BinMean> out(binCount());
  const double n = double(std::max(1L, passes_));
  const FarFieldAccumulator::State st = acc.state();
  for (size_t b = 0; b < out.size(); ++b) out[b] = {st.sumY[b] / n, acc.standardError(b)};
  return out;
}

// The numbers in a fixed order: counts, then every sum of the members' declaration order.
std::vector<double> SourceFarFieldAccumulator::state() const {
  std::vector<double> v{double(sources_), double(binCount()), double(passes_),
                        double(photons_), double(batches_),   double(batchedPasses_)};
  for (const auto* table : {&sumX_, &sumY_, &sumZ_, &sumYY_, &totalProducts_, &sumQ_})
    for (const auto& row : *table) v.insert(v.end(), row.begin(), row.end());
  v.insert(v.end(), totalSum_.begin(), totalSum_.end());
  v.insert(v.end(), totalQ_.begin(), totalQ_.end());
  return v;
}

bool SourceFarFieldAccumulator::restore(const std::vector<double>& v) {
  if (v.size() != state().size() || v[0] != double(sources_) || v[1] != double(binCount())) return false;
  passes_ = long(v[2]);
  photons_ = long(v[3]);
  batches_ = long(v[4]);
  batchedPasses_ = long(v[5]);
  const double* at = v.data() + 6;
  for (auto* table : {&sumX_, &sumY_, &sumZ_, &sumYY_, &totalProducts_, &sumQ_})
    for (auto& row : *table) {
      std::copy(at, at + row.size(), row.begin());
      at += row.size();
    }
  std::copy(at, at + totalSum_.size(), totalSum_.begin());
  at += totalSum_.size();
  std::copy(at, at + totalQ_.size(), totalQ_.begin());
  return true;
}

SourceFarFieldEstimate::SourceFarFieldEstimate(const ForwardTracer& tracer, SourceFarFieldAccumulator& acc,
                                               uint64_t seed, long photonsPerPass)
    : tracer_(tracer), acc_(acc), seed_(seed), photonsPerPass_(photonsPerPass) {}

size_t sourceTallyFields(size_t sources, size_t bins) {
  return 3 * bins * sources + 2 + sources * (sources + 1) / 2 * bins + 9 * sources * sources;
}

void packSourceTallies(const ForwardPass& p, std::vector<double>& v) {
  auto append = [&](const std::vector<XYZ>& bins) {
    for (const XYZ& b : bins) v.insert(v.end(), {b.X, b.Y, b.Z});
  };
  if (p.sourceBinLumens.empty()) append(p.binLumens);  // one source: the total is its tally
  for (const auto& source : p.sourceBinLumens) append(source);
  v.insert(v.end(), {double(p.batches.photons), double(p.batches.batches)});
  if (p.sourceBinLumens.empty()) {  // one source: its pair is the total's
    v.insert(v.end(), p.batches.binSquares.begin(), p.batches.binSquares.end());
    for (const auto& row : p.batches.totalSquares) v.insert(v.end(), row.begin(), row.end());
    return;
  }
  for (const auto& q : p.sourcePairSquares) v.insert(v.end(), q.begin(), q.end());
  v.insert(v.end(), p.sourceTotalSquares.begin(), p.sourceTotalSquares.end());
}

const double* addSourceTallies(const double* v, SourceFarFieldAccumulator& acc) {
  const size_t bins = acc.binCount(), sources = acc.sources(), pairs = sources * (sources + 1) / 2;
  std::vector<std::vector<XYZ>> lumens(sources, std::vector<XYZ>(bins));
  for (size_t s = 0; s < sources; ++s)
    for (size_t b = 0; b < bins; ++b, v += 3) lumens[s][b] = XYZ{v[0], v[1], v[2]};
  SourceFarFieldAccumulator::Batches batches{long(v[0]), long(v[1]), {}, {}};
  v += 2;
  for (size_t k = 0; k < pairs; ++k, v += bins) batches.pairSquares.emplace_back(v, v + bins);
  batches.totalSquares.assign(v, v + 9 * sources * sources);
  acc.addPass(lumens, &batches);
  return v + 9 * sources * sources;
}

PassTally SourceFarFieldEstimate::trace(long pass) {
  const ForwardPass p = tracer_.tracePass(seed_, pass, photonsPerPass_);
  assert((p.sourceBinLumens.empty() ? 1 : p.sourceBinLumens.size()) == acc_.sources() &&
         "source far field: the tracer keeps no per-source tallies");
  PassTally t;
  t.photons = p.photons;
  t.values.reserve(sourceTallyFields(acc_.sources(), acc_.binCount()) + kEnergyFields);
  packSourceTallies(p, t.values);
  packEnergy(p.energy, t.values);
  return t;
}

void SourceFarFieldEstimate::add(const PassTally& pass) {
  assert(pass.values.size() == sourceTallyFields(acc_.sources(), acc_.binCount()) + kEnergyFields &&
         "source far field: a pass of another grid");
  energy_ += unpackEnergy(addSourceTallies(pass.values.data(), acc_));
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
