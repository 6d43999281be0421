#pragma once
// Far-field tallies: photons leaving the lamp binned by direction in the intensity grid.
// I = ΣY / ΔΩ per bin per pass (lumens per steradian = cd). Passes are independent estimates;
// their mean is the result. Its noise comes from the passes' chunks as independent batches
// (batch_moments.h: B − 1 degrees of freedom, hundreds after one pass) when every pass brought
// its batches, else from the spread of the passes (P − 1 degrees of freedom); the grid says
// which and its degrees of freedom, and every interval uses the Student t factor of those.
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

// One pass's chunks as batches (batch_moments.h), in lumens².
struct PassBatches {
  long photons = 0, batches = 0;
  std::vector<double> binSquares;                       // per bin, Σ_c S_c² / n_c of Y
  std::array<std::array<double, 3>, 3> totalSquares{};  // Σ_c t_c t_cᵀ / n_c, t_c a chunk's grid totals X, Y, Z
};

// A bin's mean and its standard error, in the unit of what is binned (cd).
struct BinMean {
  double value = 0, sigma = 0;
};

class FarFieldAccumulator {
 public:
  explicit FarFieldAccumulator(const IntensityDetector& detector);
  // Adds one pass given as per-bin lumens (X, Y, Z), in bin order, with its batches when the
  // tracer kept them (without, the noise falls back to the spread of the passes).
  void addPass(const std::vector<XYZ>& passLumens, const PassBatches* batches = nullptr);
  [[nodiscard]] long passes() const { return passes_; }
  // Mean intensity (cd) per bin with rel_noise, its method and degrees of freedom.
  [[nodiscard]] IntensityGrid result() const;
  // True when the noise comes from the batches (every pass brought them).
  [[nodiscard]] bool batched() const { return passes_ > 0 && batchedPasses_ == passes_ && batches_ >= 2; }
  // Degrees of freedom of every bin's noise and of the chromaticity's.
  [[nodiscard]] double noiseDof() const;
  // A bin's standard error of the mean Y intensity (cd), whatever its sign; infinite while
  // the noise has no degree of freedom.
  [[nodiscard]] double standardError(size_t bin) const;
  // Root mean square of rel_noise over the brightest 10% of lit bins (the stop criterion).
  [[nodiscard]] double noiseAtBrightest() const;
  [[nodiscard]] const IntensityDetector& detector() const { return detector_; }
  [[nodiscard]] int binOf(const Vec3d& dirWorld) const;
  [[nodiscard]] size_t binCount() const { return solidAngle_.size(); }
  [[nodiscard]] double solidAngle(size_t bin) const { return solidAngle_[bin]; }  // sr

  // Standard errors of the lamp's chromaticity (x, y of all light in the grid) from the
  // covariance of the grid totals (batches, or the passes' spread; delta method); infinite
  // while it cannot be told or without light.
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
    // The batches (all empty or 0 when the passes brought none): per bin Σ S_c²/n_c of the
    // intensity (cd²), the same of the grid totals (lm²), photons and batches in all, and how
    // many passes brought theirs.
    std::vector<double> sumQ;
    std::array<std::array<double, 3>, 3> totalsQ{};
    long photons = 0, batches = 0, batchedPasses = 0;
  };
  [[nodiscard]] State state() const;
  void restore(const State& s);

 private:
  IntensityDetector detector_;
  std::vector<double> solidAngle_;
  [[nodiscard]] double varianceOfMean(size_t bin, double mean) const;  // cd²
  std::vector<double> sumX_, sumY_, sumZ_, sumYY_;                     // per-pass intensities and their squares
  TotalSums totals_{};
  long passes_ = 0;
  std::vector<double> sumQ_;                        // per bin, the batches' Σ S_c²/n_c (cd²)
  std::array<std::array<double, 3>, 3> totalsQ_{};  // the same of the grid totals (lm²)
  long photons_ = 0, batches_ = 0, batchedPasses_ = 0;
};

}  // namespace lampyris
