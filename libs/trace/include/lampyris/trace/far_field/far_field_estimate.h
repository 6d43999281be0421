#pragma once
// The far field as a progressive estimate: forward photon passes binned into the intensity
// grid (FarFieldAccumulator), with the passes' energy balance. A pass's tallies travel as the
// per-bin XYZ followed by the energy balance, the pass's batches (packBatches) and, with path
// classes, the grid's PathTally.
#include <functional>

#include "lampyris/trace/far_field/forward_tracer.h"
#include "lampyris/trace/path/progressive.h"

namespace lampyris {

class SourceFarFieldAccumulator;

// The energy balance as the last values of a pass's tallies.
constexpr size_t kEnergyFields = 7;
void packEnergy(const EnergyBalance& e, std::vector<double>& values);
EnergyBalance unpackEnergy(const double* values);

// A pass's batches as values: photons, batches, the 9 total squares, then one square per bin.
constexpr size_t batchFields(size_t bins) { return 11 + bins; }
void packBatches(const PassBatches& b, std::vector<double>& values);
PassBatches unpackBatches(const double* values, size_t bins);

class FarFieldEstimate final : public ProgressiveEstimate {
 public:
  // `start`: the energy of the passes `acc` already holds (a resumed run's checkpoint).
  FarFieldEstimate(const ForwardTracer& tracer, FarFieldAccumulator& acc, uint64_t seed, long photonsPerPass,
                   EnergyBalance start = {});
  // After the accumulator was restored from a checkpoint: continue from what it holds, with the
  // energy balance of its passes.
  void resume(const EnergyBalance& start);
  // Also keeps the passes' per-source (or per-group) tallies in `perSource`, which must hold as
  // many passes as the far field's accumulator; the tracer must keep them apart
  // (ForwardTracer::keepPerSource or keepPerGroup). A pass carries them after its batches.
  void keepPerSource(SourceFarFieldAccumulator* perSource) { perSource_ = perSource; }
  PassTally trace(long pass) override;
  // A pass traced elsewhere (a photon pass shared with the receivers) as this estimate's tallies.
  [[nodiscard]] PassTally pack(const ForwardPass& pass);
  void add(const PassTally& pass) override;
  [[nodiscard]] const ForwardTracer& tracer() const { return tracer_; }
  [[nodiscard]] uint64_t seed() const { return seed_; }
  [[nodiscard]] long photonsPerPass() const { return photonsPerPass_; }
  [[nodiscard]] long passes() const override { return acc_.passes(); }
  [[nodiscard]] long photons() const override { return photons_; }
  [[nodiscard]] double noise() const override { return noise_; }
  [[nodiscard]] const EnergyBalance& energy() const { return energy_; }
  // Ray segments this process traced itself (run.json shows how the ranks shared the work).
  [[nodiscard]] long ownSegments() const { return ownSegments_; }
  // The grid's light by path class (no pass when the tracer keeps none); a checkpoint restores it.
  [[nodiscard]] PathClassAccumulator& pathClasses() { return paths_; }
  [[nodiscard]] const PathClassAccumulator& pathClasses() const { return paths_; }

 private:
  const ForwardTracer& tracer_;
  FarFieldAccumulator& acc_;
  PathClassAccumulator paths_;
  SourceFarFieldAccumulator* perSource_ = nullptr;
  uint64_t seed_;
  long photonsPerPass_;
  long photons_ = 0, ownSegments_ = 0;
  EnergyBalance energy_;
  double noise_ = INFINITY;  // of the passes added so far (the noise measure is not free)
};

// Convenience for tests and studies: the far field of `tracer` pass after pass on one process.
struct ProgressiveOptions {
  uint64_t seed = 1;
  long photonsPerPass = 1'000'000;
  StageLimits limits;
  std::function<bool(const IntensityGrid&)> stopRule;  // optional: true = stop now
};

struct ProgressiveSummary {
  long passes = 0, photons = 0;
  double noise = INFINITY, seconds = 0;  // noise: at the brightest 10 % of bins
  StopReason reason = StopReason::PassLimit;
  EnergyBalance energy;
  double secondsToTarget = 0;
};

ProgressiveSummary runForwardProgressive(const ForwardTracer& tracer, FarFieldAccumulator& acc,
                                         const ProgressiveOptions& options);

}  // namespace lampyris
