#pragma once
// Per-source far-field tallies. The far field is linear in each source's emission, so one run
// that keeps each source's XYZ per bin apart gives the far field of any set of source fluxes
// and colours as a weighted sum, without re-tracing (LED flux and colour bins, tolerancing).
//
// A source's change is a SourceScale, factors on its X, Y and Z tallies:
//  - flux f times the nominal: {f, f, f}, exact;
//  - chromaticity moved from the nominal (x, y) to (x', y') at the same flux:
//    {(x'/y') / (x/y), 1, (z'/y') / (z/y)} with z = 1 − x − y (chromaticityScale). Exact when
//    the optics is spectrally neutral over the source's spectrum; otherwise the first-order
//    answer (each bin's X and Z of that source scaled as its emission's are).
//
// Noise: a combination's rel_noise and chromaticity sigma come from the passes' batches
// combined (batch_moments.h), or from the spread of the passes when a pass came without them.
// The photons of a batch pick their source at random, so the per-source tallies are
// correlated: per bin the products of every pair of sources' Y are kept (batch by batch, and
// pass by pass), and the products of every pair of sources' grid totals (X, Y, Z), so that every
// combination's noise is the one a run with those fluxes and the same photons would report.
//
// "Source" here is a tally: a scene source, or a group of them that every combination scales
// alike (ForwardTracer::keepPerGroup; a lamp's functions).
#include <vector>

#include "lampyris/trace/far_field/far_field.h"
#include "lampyris/trace/far_field/far_field_estimate.h"

namespace lampyris {

struct SourceScale {
  double x = 1, y = 1, z = 1;  // factors on the source's X, Y, Z
};

// The scale that moves a source of nominal chromaticity (x, y) to (xNew, yNew), same flux.
SourceScale chromaticityScale(double x, double y, double xNew, double yNew);

class SourceFarFieldAccumulator final {
 public:
  SourceFarFieldAccumulator(const IntensityDetector& detector, size_t sources);
  // One pass's batches: per pair of sources (ForwardPass::sourcePairSquares' order) and bin,
  // and the grid totals' (3S × 3S), lm².
  struct Batches {
    long photons = 0, batches = 0;
    std::vector<std::vector<double>> pairSquares;
    std::vector<double> totalSquares;
  };
  // One pass: per source, per bin lumens (X, Y, Z), in bin order, with its batches if any.
  void addPass(const std::vector<std::vector<XYZ>>& sourceLumens, const Batches* batches = nullptr);
  [[nodiscard]] long passes() const { return passes_; }
  [[nodiscard]] size_t sources() const { return sources_; }
  [[nodiscard]] size_t binCount() const { return shape_.binCount(); }
  [[nodiscard]] const IntensityDetector& detector() const { return shape_.detector(); }
  // The far field with source s scaled by scales[s] (one per source), its rel_noise and
  // chromaticity sigma from the spread between passes.
  [[nodiscard]] IntensityGrid combine(const std::vector<SourceScale>& scales) const;
  [[nodiscard]] IntensityGrid nominal() const { return combine(std::vector<SourceScale>(sources_)); }
  // As FarFieldAccumulator::noiseAtBrightest, of the nominal far field, or of a combination.
  [[nodiscard]] double noiseAtBrightest() const;
  [[nodiscard]] double noiseAtBrightest(const std::vector<SourceScale>& scales) const;
  // Per bin, the combination's Y intensity and its standard error (cd), for any scales, also
  // negative ones: the difference of two correlated combinations (a ratio rule's A − k·B) has
  // the error of that difference, not of either part.
  [[nodiscard]] std::vector<BinMean> meanAndError(const std::vector<SourceScale>& scales) const;
  // Everything it holds as numbers (a checkpoint), and back: restore fails on numbers of
  // another grid or source count.
  [[nodiscard]] std::vector<double> state() const;
  [[nodiscard]] bool restore(const std::vector<double>& numbers);

 private:
  [[nodiscard]] FarFieldAccumulator combined(const std::vector<SourceScale>& scales) const;
  void addBatchesTo(FarFieldAccumulator::State& state, const std::vector<SourceScale>& scales) const;
  [[nodiscard]] size_t pair(size_t s, size_t t) const { return s * sources_ + t - s * (s + 1) / 2; }  // s ≤ t
  FarFieldAccumulator shape_;  // the grid, its solid angles and the combination's arithmetic
  size_t sources_;
  long passes_ = 0;
  std::vector<std::vector<double>> sumX_, sumY_, sumZ_;  // [source][bin], per-pass intensities
  std::vector<std::vector<double>> sumYY_;               // [pair(s, t)][bin]
  std::vector<double> totalSum_;                         // [3s + c]: Σ over passes of source s's total
  std::vector<std::vector<double>> totalProducts_;       // [3s + c][3t + d]
  std::vector<std::vector<double>> sumQ_;                // [pair(s, t)][bin]: the batches' products, cd²
  std::vector<double> totalQ_;                           // [(3s + c) · 3S + 3t + d]: the same of the totals, lm²
  long photons_ = 0, batches_ = 0, batchedPasses_ = 0;
};

// A pass's per-source tallies as values (bins, batches, totals' squares), appended; and the
// same read back into `acc` from `v`, returning where they end.
void packSourceTallies(const ForwardPass& pass, std::vector<double>& values);
const double* addSourceTallies(const double* v, SourceFarFieldAccumulator& acc);
// How many values packSourceTallies appends.
size_t sourceTallyFields(size_t sources, size_t bins);

// The far field by forward passes that keep every source apart. The tracer must keep per-source
// tallies (ForwardTracer::keepPerSource) when the scene has more than one source.
class SourceFarFieldEstimate final : public ProgressiveEstimate {
 public:
  SourceFarFieldEstimate(const ForwardTracer& tracer, SourceFarFieldAccumulator& acc, uint64_t seed,
                         long photonsPerPass);
  PassTally trace(long pass) override;
  void add(const PassTally& pass) override;
  [[nodiscard]] long passes() const override { return acc_.passes(); }
  [[nodiscard]] long photons() const override { return photons_; }
  [[nodiscard]] double noise() const override { return noise_; }
  [[nodiscard]] const EnergyBalance& energy() const { return energy_; }

 private:
  const ForwardTracer& tracer_;
  SourceFarFieldAccumulator& acc_;
  uint64_t seed_;
  long photonsPerPass_;
  long photons_ = 0;
  EnergyBalance energy_;
  double noise_ = INFINITY;
};

// Runs the driver on the far field of `tracer` keeping every source apart (it switches the
// tracer's per-source tallies on); a stop rule in `driver` may read acc.nominal().
ProgressiveSummary runSourceFarField(ForwardTracer& tracer, SourceFarFieldAccumulator& acc, uint64_t seed,
                                     long photonsPerPass, const DriverOptions& driver);

}  // namespace lampyris
