#pragma once
// Forward photon tracing for the far field: a pass is a photon pass of the engine
// (photon_engine.h) on the forward stream (seed, kForwardStream, p·N + i), bit-identical for
// any thread count and whichever process traces it. The receivers' tracer (illuminance.h) can
// share it (traceForwardAndReceivers).
#include <cstdint>
#include <vector>

#include "lampyris/trace/far_field/far_field.h"
#include "lampyris/trace/lights/light.h"
#include "lampyris/trace/path/path_class.h"
#include "lampyris/trace/path/photon_engine.h"
#include "lampyris/trace/path/rng_streams.h"

namespace lampyris {

struct ForwardPass {
  std::vector<XYZ> binLumens;  // per bin of the grid
  // Per source (the scene's order), or per source group (keepPerGroup), per bin: only when the
  // tracer keeps them and the scene has more than one source; binLumens is their sum.
  std::vector<std::vector<XYZ>> sourceBinLumens;
  EnergyBalance energy;
  long photons = 0;
  // With `trace: path_classes`: the lumens into the grid by path class (u, v unused); else empty.
  PathTally classes;
  // The pass's chunks as batches, for its noise from this pass alone (batch_moments.h).
  PassBatches batches;
  // With sourceBinLumens, their batches: per pair of sources s ≤ t (in the order (0,0), (0,1),
  // …, (1,1), …), per bin, Σ_c S_c^s S_c^t / n_c of Y; and of the batches' per-source grid totals
  // (X, Y, Z of each source: 3S × 3S, row-major). Empty otherwise.
  std::vector<std::vector<double>> sourcePairSquares;
  std::vector<double> sourceTotalSquares;
};

class ForwardTracer final {
 public:
  ForwardTracer(const Scene& scene, const EmbreeScene& embree, const FarFieldAccumulator& binning);
  [[nodiscard]] ForwardPass tracePass(uint64_t seed, long pass, long photons) const;
  [[nodiscard]] size_t binCount() const { return binning_.binCount(); }
  [[nodiscard]] size_t sourceCount() const { return lights_.size(); }
  // Passes also tally each source's light apart (ForwardPass::sourceBinLumens). With one
  // source the total is that source's tally and nothing more is kept.
  void keepPerSource(bool keep);
  // The same per group of sources: source s tallies into group groupOfSource[s] < groups (a
  // lamp's functions need one tally per set of sources they all drive alike, not per source).
  void keepPerGroup(std::vector<uint32_t> groupOfSource, size_t groups);
  // Tallies kept apart: 0 when none (ForwardPass::sourceBinLumens is empty then).
  [[nodiscard]] size_t talliesKeptApart() const { return groups_; }
  [[nodiscard]] const std::vector<uint32_t>& groupOfSource() const { return groupOf_; }
  // Photons pick source i ∝ flux_i · emphasis[i] (LightSampler::emphasise).
  void emphasiseSources(const std::vector<double>& emphasis) { lights_.emphasise(emphasis); }
  [[nodiscard]] bool keepsPathClasses() const { return pathVisits_ > 0; }
  [[nodiscard]] const Scene& scene() const { return scene_; }
  [[nodiscard]] const EmbreeScene& embree() const { return embree_; }
  [[nodiscard]] const FarFieldAccumulator& binning() const { return binning_; }
  [[nodiscard]] const LightSampler& lights() const { return lights_; }
  [[nodiscard]] const WalkSettings& walk() const { return walk_; }
  [[nodiscard]] bool keepsPerSource() const { return groups_ > 0; }
  [[nodiscard]] int pathVisits() const { return pathVisits_; }

 private:
  const Scene& scene_;
  const EmbreeScene& embree_;
  const FarFieldAccumulator& binning_;
  LightSampler lights_;
  WalkSettings walk_;
  std::vector<uint32_t> groupOf_;  // per source: its tally (empty: none kept apart)
  size_t groups_ = 0;
  int pathVisits_ = 0;  // 0: no path classes
};

}  // namespace lampyris
