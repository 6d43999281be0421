#pragma once
// A visibility point's throughput at the spectral nodes in 2 bytes per node: log2 of the value
// in steps of 1/512 over 2^-64 … 2^64 (0 codes an exact zero). Every value keeps the same
// relative precision, ±0.07 % (2^(1/1024) − 1), which a linear code scaled to the largest node
// would not give the small nodes of a strongly coloured path.
#include <array>
#include <cmath>
#include <cstdint>

#include "lampyris/trace/path/spectral_nodes.h"

namespace lampyris {

class PackedSpectrum {
 public:
  PackedSpectrum() = default;
  // Values ≥ 0 (the camera path's throughput); below 2^-64 they code as 0, above 2^64 as 2^64.
  static PackedSpectrum pack(const SpectralValues& values);
  [[nodiscard]] double operator[](size_t k) const {
    return code_[k] == 0 ? 0.0 : std::exp2(double(code_[k]) * kStep - kOffset);
  }
  static constexpr double kStep = 1.0 / 512, kOffset = 64;

 private:
  std::array<uint16_t, kSpectralNodes> code_{};
};

}  // namespace lampyris
