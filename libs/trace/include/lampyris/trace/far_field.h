#pragma once
// Far-field tallies: photons leaving the lamp binned by direction in the intensity grid.
// I = ΣY / ΔΩ per bin per pass (lumens per steradian = cd). Passes are independent estimates;
// their mean is the result and their spread the noise (standard error of the mean).
#include <array>
#include <vector>

#include "lampyris/core/cie.h"
#include "lampyris/photometry/intensity_grid.h"
#include "lampyris/scene/scene.h"

namespace lampyris {

// One photon's contribution to one bin (bin = −1: outside the grid, counted in totals only),
// with the index of the source that emitted it (for per-source tallies).
struct FarFieldDeposit {
  int32_t bin;
  uint32_t source = 0;
  double X, Y, Z;
};

// Energy bookkeeping of a pass, in lumens (Y).
struct EnergyBalance {
  double emitted = 0, escaped = 0, escapedInGrid = 0, absorbed = 0, bounceLimit = 0;
  double leaked = 0;  // left the scene while "inside" a solid: should be 0 for closed parts
  long segments = 0;  // ray segments traced (for throughput figures), not energy
  EnergyBalance& operator+=(const EnergyBalance& o);
};

class FarFieldAccumulator {
 public:
  explicit FarFieldAccumulator(const IntensityDetector& detector);
  // Adds one pass given as per-bin lumens (X, Y, Z), in bin order.
  void addPass(const std::vector<XYZ>& passLumens);
  [[nodiscard]] long passes() const { return passes_; }
  // Mean intensity (cd) per bin with rel_noise from the spread between passes.
  [[nodiscard]] IntensityGrid result() const;
  // Root mean square of rel_noise over the brightest 10% of lit bins (the stop criterion).
  [[nodiscard]] double noiseAtBrightest() const;
  [[nodiscard]] const IntensityDetector& detector() const { return detector_; }
  [[nodiscard]] int binOf(const Vec3d& dirWorld) const;
  [[nodiscard]] size_t binCount() const { return solidAngle_.size(); }
  [[nodiscard]] double solidAngle(size_t bin) const { return solidAngle_[bin]; }  // sr

  // Standard errors of the lamp's chromaticity (x, y of all light in the grid) from the spread
  // of the passes' grid totals (delta method); infinite before two passes or without light.
  struct ChromaticityNoise {
    double sigmaX, sigmaY, covXY, worst;
  };  // worst: √(largest eigenvalue)
  [[nodiscard]] ChromaticityNoise chromaticityNoise() const;

  // The passes' grid totals t = (X, Y, Z) in lumens: Σ t and Σ t tᵀ over passes.
  struct TotalSums {
    std::array<double, 3> sum{};
    std::array<std::array<double, 3>, 3> products{};
  };
  // Raw sums, for checkpoints.
  struct State {
    long passes;
    std::vector<double> sumX, sumY, sumZ, sumYY;
    TotalSums totals{};
  };
  [[nodiscard]] State state() const { return {passes_, sumX_, sumY_, sumZ_, sumYY_, totals_}; }
  void restore(const State& s);

 private:
  IntensityDetector detector_;
  std::vector<double> solidAngle_;
  std::vector<double> sumX_, sumY_, sumZ_, sumYY_;  // per-pass intensities and their squares
  TotalSums totals_{};
  long passes_ = 0;
};

}  // namespace lampyris
