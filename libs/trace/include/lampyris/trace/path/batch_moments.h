#pragma once
// Within-pass batches: the error of a photon tally from one pass alone.
//
// A pass's photons are traced in chunks, and every photon draws from its own random stream, so
// each chunk is an independent batch of the same distribution. Per cell (a far-field bin, a
// receiver cell, a part patch), a pass keeps Q = Σ_c S_c² / n_c over its chunks c of n_c photons,
// S_c the chunk's sum in the cell. Over P passes of N photons (M = P·N photons, B batches in all,
// S the cell's sum over every pass, so that S / P is the cell's mean), the per-photon variance is
// σ̂² = (Q − S²/M) / (B − 1), and the variance of the cell's mean is
//     Var(S / P) = M σ̂² / P²,   with B − 1 degrees of freedom.
// B is in the hundreds after one pass, where the spread of P passes has P − 1: intervals from it
// hold their confidence from the first pass on. The passes must have the same photon count
// (a checkpoint refuses another photons_per_pass).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lampyris {

// Collects Q per cell over the chunks of one pass; the chunks are added in chunk order.
class BatchSquares final {
 public:
  explicit BatchSquares(size_t cells = 0);
  // A deposit of the chunk being added.
  void add(size_t cell, double value) {
    if (!seen_[cell]) {
      seen_[cell] = 1;
      touched_.push_back(uint32_t(cell));
    }
    current_[cell] += value;
  }
  // Closes the chunk being added, of `photons` photons.
  void endChunk(long photons);
  [[nodiscard]] const std::vector<double>& squares() const { return squares_; }
  [[nodiscard]] long batches() const { return batches_; }

 private:
  std::vector<double> squares_, current_;
  std::vector<char> seen_;
  std::vector<uint32_t> touched_;
  long batches_ = 0;
};

// Var(S / P) of a cell from its sum S over P passes and its batch squares Q (same units
// squared), M photons and B batches in all; 0 when B < 2.
double batchVarianceOfMean(double sum, double squares, double photons, double batches, double passes);

}  // namespace lampyris
