#pragma once
// Counter-based random numbers (Philox-4x32-10, Salmon et al. 2011). A stream of numbers is
// named by (seed, stream, index): photon i of source s in pass p always sees the same numbers,
// however the work is split over threads or MPI ranks. Each Rng yields 2^32 blocks of four.
#include <array>
#include <cstdint>

namespace lampyris {

class Rng {
 public:
  Rng(uint64_t seed, uint64_t stream, uint64_t index)
      : key_{uint32_t(seed), uint32_t(seed >> 32)}, ctr_{0, uint32_t(index), uint32_t(index >> 32), uint32_t(stream)} {}

  // Uniform in [0, 1), 53 random bits... from two 32-bit words.
  double uniform() {
    const uint64_t hi = next32(), lo = next32();
    return double(((hi << 32) | lo) >> 11) * 0x1.0p-53;
  }
  uint32_t next32() {
    if (used_ == 4) refill();
    return block_[used_++];
  }

 private:
  void refill();
  std::array<uint32_t, 2> key_;
  std::array<uint32_t, 4> ctr_;
  std::array<uint32_t, 4> block_{};
  int used_ = 4;
};

// Philox-4x32-10 of one counter under one key: the raw bijection, for tests and hashing.
std::array<uint32_t, 4> philox4x32(std::array<uint32_t, 4> ctr, std::array<uint32_t, 2> key);

}  // namespace lampyris
