#pragma once
// Forward photon tracing for the far field. A pass traces N photons in fixed chunks on all
// cores (oneTBB); each chunk's deposits are merged in chunk order, and photon i of pass p always
// uses the random stream (seed, kForwardStream, p·N + i): a pass is bit-identical for any
// thread count, and whichever process traces it.
#include <cstdint>
#include <vector>

#include "lampyris/trace/far_field.h"
#include "lampyris/trace/light.h"
#include "lampyris/trace/path_class.h"
#include "lampyris/trace/photon_walk.h"

namespace lampyris {

constexpr uint64_t kForwardStream = 1;

struct ForwardPass {
  std::vector<XYZ> binLumens;  // per bin of the grid
  // Per source (the scene's order), per bin: only when the tracer keeps them
  // (keepPerSource) and the scene has more than one source; binLumens is their sum.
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

// A pass is cut into chunks of kForwardChunk photons traced in parallel; their deposits are
// added in chunk order. Within a chunk, every kBatchPhotons photons are a batch of the pass's
// noise estimate (batch_moments.h): 78 batches in a pass of 20 000 photons.
constexpr long kForwardChunk = 4096;
constexpr long kBatchPhotons = 256;
static_assert(kForwardChunk % kBatchPhotons == 0, "batches must not straddle chunks");

class ForwardTracer final {
 public:
  ForwardTracer(const Scene& scene, const EmbreeScene& embree, const FarFieldAccumulator& binning);
  [[nodiscard]] ForwardPass tracePass(uint64_t seed, long pass, long photons) const;
  [[nodiscard]] size_t binCount() const { return binning_.binCount(); }
  [[nodiscard]] size_t sourceCount() const { return lights_.size(); }
  // Passes also tally each source's light apart (ForwardPass::sourceBinLumens). With one
  // source the total is that source's tally and nothing more is kept.
  void keepPerSource(bool keep) { perSource_ = keep && lights_.size() > 1; }
  [[nodiscard]] bool keepsPathClasses() const { return pathVisits_ > 0; }
  // Trace one chunk [first, first + count) of a pass of `photonsInPass` photons into `out` (and,
  // when given, its lumens into the grid by path class into `classes`, and the size of `out`
  // after every kBatchPhotons photons and after the last into `batchEnds`).
  void traceChunk(uint64_t seed, uint64_t firstIndex, long count, double photonsInPass,
                  std::vector<FarFieldDeposit>& out, EnergyBalance& energy, PathTally* classes = nullptr,
                  std::vector<uint32_t>* batchEnds = nullptr) const;

 private:
  const Scene& scene_;
  const EmbreeScene& embree_;
  const FarFieldAccumulator& binning_;
  LightSampler lights_;
  WalkSettings walk_;
  bool perSource_ = false;
  int pathVisits_ = 0;  // 0: no path classes
};

}  // namespace lampyris
