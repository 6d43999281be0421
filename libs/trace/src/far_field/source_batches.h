#pragma once
// The per-source batches of a far-field pass (ForwardPass::sourcePairSquares and
// sourceTotalSquares), with a scratch of S values per bin kept zero between batches.
#include <cstdint>
#include <vector>

#include "lampyris/trace/far_field/forward_tracer.h"

namespace lampyris {

class SourceBatches {
 public:
  SourceBatches(size_t sources, size_t bins);
  // One chunk's deposits, batch by batch (`batchEnds`: the deposits' count after each), into
  // the pass's per-source bins and batch squares.
  void addChunk(const std::vector<FarFieldDeposit>& deposits, const std::vector<uint32_t>& batchEnds, long photons,
                ForwardPass& out);

 private:
  void add(const FarFieldDeposit& e);
  void endBatch(double photons, ForwardPass& out);
  size_t sources_;
  std::vector<double> value_;  // [bin · S + source], the batch's Y
  std::vector<char> seen_;
  std::vector<uint32_t> touched_;
  std::vector<double> totals_;  // [3 · source + X/Y/Z]
};

}  // namespace lampyris
