#include "lampyris/trace/path/packed_spectrum.h"

#include <algorithm>

namespace lampyris {

PackedSpectrum PackedSpectrum::pack(const SpectralValues& values) {
  PackedSpectrum out;
  for (size_t k = 0; k < values.size(); ++k) {
    const double v = double(values[k]);
    if (!(v > 0)) continue;  // zero (and, defensively, negative or NaN): code 0
    const double code = std::round((std::log2(v) + kOffset) / kStep);
    out.code_[k] = code < 1 ? 0 : uint16_t(std::min(code, 65535.0));
  }
  return out;
}

}  // namespace lampyris
