#include "lampyris/trace/far_field/far_field_estimate.h"

#include <cassert>

#include "lampyris/trace/far_field/source_far_field.h"

namespace lampyris {

void packEnergy(const EnergyBalance& e, std::vector<double>& v) {
  v.insert(v.end(), {e.emitted, e.escaped, e.escapedInGrid, e.absorbed, e.bounceLimit, e.leaked, double(e.segments)});
}

EnergyBalance unpackEnergy(const double* v) {
  EnergyBalance e;
  e.emitted = v[0];
  e.escaped = v[1];
  e.escapedInGrid = v[2];
  e.absorbed = v[3];
  e.bounceLimit = v[4];
  e.leaked = v[5];
  e.segments = long(v[6]);
  return e;
}

void packBatches(const PassBatches& b, std::vector<double>& v) {
  v.insert(v.end(), {double(b.photons), double(b.batches)});
  for (const auto& row : b.totalSquares) v.insert(v.end(), row.begin(), row.end());
  v.insert(v.end(), b.binSquares.begin(), b.binSquares.end());
}

PassBatches unpackBatches(const double* v, size_t bins) {
  PassBatches b;
  b.photons = long(v[0]);
  b.batches = long(v[1]);
  for (size_t i = 0; i < 3; ++i)
    for (size_t j = 0; j < 3; ++j) b.totalSquares[i][j] = v[2 + 3 * i + j];
  b.binSquares.assign(v + 11, v + 11 + bins);
  return b;
}

FarFieldEstimate::FarFieldEstimate(const ForwardTracer& tracer, FarFieldAccumulator& acc, uint64_t seed,
                                   long photonsPerPass, EnergyBalance start)
    : tracer_(tracer), acc_(acc), seed_(seed), photonsPerPass_(photonsPerPass) {
  resume(start);
}

void FarFieldEstimate::resume(const EnergyBalance& start) {
  energy_ = start;
  photons_ = acc_.passes() * photonsPerPass_;
  noise_ = acc_.noiseAtBrightest();
}

PassTally FarFieldEstimate::trace(long pass) { return pack(tracer_.tracePass(seed_, pass, photonsPerPass_)); }

PassTally FarFieldEstimate::pack(const ForwardPass& p) {
  ownSegments_ += p.energy.segments;
  PassTally t;
  t.photons = p.photons;
  t.values.reserve(3 * p.binLumens.size() + kEnergyFields);
  for (const XYZ& b : p.binLumens) t.values.insert(t.values.end(), {b.X, b.Y, b.Z});
  packEnergy(p.energy, t.values);
  packBatches(p.batches, t.values);
  if (perSource_) packSourceTallies(p, t.values);
  if (tracer_.keepsPathClasses()) packPathTally(p.classes, t.values);
  return t;
}

void FarFieldEstimate::add(const PassTally& pass) {
  const size_t bins = acc_.binCount();
  assert(pass.values.size() >= 3 * bins + kEnergyFields + batchFields(bins) && "far field: a pass of another grid");
  std::vector<XYZ> lumens(bins);
  for (size_t i = 0; i < bins; ++i) lumens[i] = XYZ{pass.values[3 * i], pass.values[3 * i + 1], pass.values[3 * i + 2]};
  const PassBatches batches = unpackBatches(pass.values.data() + 3 * bins + kEnergyFields, bins);
  acc_.addPass(lumens, &batches);
  energy_ += unpackEnergy(pass.values.data() + 3 * bins);
  size_t at = 3 * bins + kEnergyFields + batchFields(bins);
  if (perSource_) at = size_t(addSourceTallies(pass.values.data() + at, *perSource_) - pass.values.data());
  if (tracer_.keepsPathClasses()) {
    PathTally tally;
    [[maybe_unused]] const bool read = readPathTally(pass.values, at, tally);
    assert(read && "far field: a pass without the path classes it should carry");
    paths_.addPass(tally);
  }
  photons_ += pass.photons;
  noise_ = acc_.noiseAtBrightest();
}

ProgressiveSummary runForwardProgressive(const ForwardTracer& tracer, FarFieldAccumulator& acc,
                                         const ProgressiveOptions& o) {
  FarFieldEstimate estimate(tracer, acc, o.seed, o.photonsPerPass);
  DriverOptions d;
  d.limits = o.limits;
  if (o.stopRule) d.stopRule = [&] { return o.stopRule(acc.result()); };
  const DriverSummary s = runProgressive(estimate, d);
  return {s.passes, s.photons, s.noise, s.seconds, s.reason, estimate.energy(), s.secondsToTarget};
}

}  // namespace lampyris
