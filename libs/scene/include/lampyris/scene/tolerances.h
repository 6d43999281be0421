#pragma once
// The scene's `tolerances:` block, read by `lampyris tolerance`: how
// many Monte Carlo samples of the built lamp to draw, and per source the spread of its flux and
// chromaticity (LED makers' flux and colour bins). Draws take uniform random numbers in [0, 1),
// so a caller chooses the random streams (one per sample: common random numbers).
//
// Position, tilt, material and part tolerances are part of the contract but need re-tracing
// per sample; this version reads flux and chromaticity, and refuses the others with a message.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace lampyris {

// A scalar drawn per sample: uniform in [lo, hi], normal (mean, sigma), or from bins (each a
// range [lo, hi] with its share of the parts; uniform inside a bin).
struct ScalarTolerance {
  enum class Kind { Uniform, Normal, Bins };
  struct Bin {
    double lo = 0, hi = 0, share = 1;
  };
  Kind kind = Kind::Uniform;
  double lo = 0, hi = 0;       // uniform
  double mean = 0, sigma = 0;  // normal
  std::vector<Bin> bins;       // shares sum to 1
  // u1 picks the bin (bins only), u2 the value; normal uses both (Box–Muller).
  [[nodiscard]] double draw(double u1, double u2) const;
  [[nodiscard]] std::string toString() const;
};

// CIE 1931 xy drawn per sample: uniform over a convex quadrilateral (a colour bin of an LED
// maker's table), or from several such bins with shares.
struct ChromaticityTolerance {
  using Quad = std::array<std::array<double, 2>, 4>;
  struct Bin {
    Quad quad{};
    double share = 1;
  };
  std::vector<Bin> bins;  // one for a single quad; shares sum to 1
  // u1 picks the bin, u2 and u3 the point in it. Returns {x, y}.
  [[nodiscard]] std::array<double, 2> draw(double u1, double u2, double u3) const;
};

struct SourceTolerance {
  std::string source;  // the source's name
  size_t sourceIndex = 0;
  bool hasFlux = false, hasChromaticity = false;
  ScalarTolerance fluxLm;
  ChromaticityTolerance chromaticity;
};

struct Tolerances {
  long samples = 1000;  // ≥ 1
  uint64_t seed = 1;
  std::vector<SourceTolerance> sources;  // in the order of the file
};

// The area of a quadrilateral (shoelace; positive for either orientation when convex).
double quadArea(const ChromaticityTolerance::Quad& q);

}  // namespace lampyris
