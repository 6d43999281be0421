#include "lampyris/trace/path/batch_moments.h"

#include <algorithm>

namespace lampyris {

BatchSquares::BatchSquares(size_t cells) : squares_(cells, 0.0), current_(cells, 0.0), seen_(cells, 0) {}

void BatchSquares::endChunk(long photons) {
  const double n = double(std::max(1L, photons));
  for (const uint32_t c : touched_) {
    squares_[c] += current_[c] * current_[c] / n;
    current_[c] = 0;
    seen_[c] = 0;
  }
  touched_.clear();
  ++batches_;
}

double batchVarianceOfMean(double sum, double squares, double photons, double batches, double passes) {
  if (batches < 2 || !(photons > 0) || !(passes > 0)) return 0;
  const double perPhoton = std::max(0.0, squares - sum * sum / photons) / (batches - 1);
  return photons * perPhoton / (passes * passes);
}

}  // namespace lampyris
