#include "far_field/source_batches.h"

#include <algorithm>

#include "lampyris/trace/path/photon_engine.h"

namespace lampyris {

SourceBatches::SourceBatches(size_t sources, size_t bins)
    : sources_(sources), value_(sources * bins, 0.0), seen_(bins, 0), totals_(3 * sources, 0.0) {}

void SourceBatches::add(const FarFieldDeposit& e) {
  if (!seen_[size_t(e.bin)]) {
    seen_[size_t(e.bin)] = 1;
    touched_.push_back(uint32_t(e.bin));
  }
  value_[size_t(e.bin) * sources_ + e.source] += e.Y;
  double* t = &totals_[3 * e.source];
  t[0] += e.X;
  t[1] += e.Y;
  t[2] += e.Z;
}

void SourceBatches::endBatch(double n, ForwardPass& out) {
  for (const uint32_t bin : touched_) {
    double* v = &value_[size_t(bin) * sources_];
    size_t pair = 0;
    for (size_t a = 0; a < sources_; ++a)
      for (size_t b = a; b < sources_; ++b) out.sourcePairSquares[pair++][bin] += v[a] * v[b] / n;
    std::fill(v, v + sources_, 0.0);
    seen_[bin] = 0;
  }
  touched_.clear();
  const size_t m = totals_.size();
  for (size_t i = 0; i < m; ++i)
    for (size_t j = 0; j < m; ++j) out.sourceTotalSquares[i * m + j] += totals_[i] * totals_[j] / n;
  std::fill(totals_.begin(), totals_.end(), 0.0);
}

void SourceBatches::addChunk(const std::vector<FarFieldDeposit>& deposits, const std::vector<uint32_t>& batchEnds,
                             long photons, ForwardPass& out) {
  size_t d = 0;
  for (size_t b = 0; b < batchEnds.size(); ++b) {
    for (; d < batchEnds[b]; ++d) {
      const FarFieldDeposit& e = deposits[d];
      out.sourceBinLumens[e.source][size_t(e.bin)] += XYZ{e.X, e.Y, e.Z};
      add(e);
    }
    endBatch(double(batchPhotons(b, batchEnds.size(), photons)), out);
  }
}

}  // namespace lampyris
