#pragma once
// A far-field luminous-intensity table on a regular (H, V) grid in a stated convention.
// Grid point i of an axis is start + i·step; its bin spans ±step/2 around it (so a regulation
// test point on the grid is measured by the bin centred on it). Values in cd; X, Z are the
// tristimulus companions of Y = intensity, for chromaticity.
#include <cmath>
#include <string>
#include <vector>

#include "lampyris/core/error.h"
#include "lampyris/core/statistics.h"
#include "lampyris/photometry/goniometer.h"

namespace lampyris {

struct GridAxis {
  double start = 0, stop = 0, step = 1;  // degrees
  [[nodiscard]] int count() const;
  [[nodiscard]] double at(int i) const { return start + i * step; }
  // Index of the bin containing angle a, or -1 outside.
  [[nodiscard]] int binOf(double a) const;
  [[nodiscard]] std::string toString() const;
};

// How a grid's noise was estimated: not at all (a measured file, judged without noise), from the
// chunks of every pass as independent batches, or from the spread of the passes.
enum class NoiseMethod { None, Batches, PassSpread };
std::string toString(NoiseMethod m);  // "none", "batches", "pass_spread"

struct IntensityGrid {
  GridAxis h, v;
  AngleConvention convention = AngleConvention::VerticalPolar;
  std::vector<double> X, Y, Z;   // cd, index v * h.count() + h
  std::vector<double> relNoise;  // relative standard error of Y per bin (0 when unknown)
  // Standard error of the lamp's chromaticity (x, y of all light in the grid) in its worst
  // direction of the xy plane, so a bound for its distance to any line; infinite while a run
  // cannot tell yet (one pass); 0 when the grid has none (a measured file: judged without one).
  double chromaticitySigma = 0;
  // The degrees of freedom of relNoise and chromaticitySigma (every bin's the same): intervals
  // are value ± t·σ with t the Student factor of these (core/statistics.h intervalFactor).
  double noiseDof = INFINITY;
  NoiseMethod noiseMethod = NoiseMethod::None;

  void resize();
  // The far field of the same lamp with every source's flux times `factor` (intensity is linear
  // in flux; relative noise and colour stay).
  void scaleFlux(double factor);
  [[nodiscard]] size_t index(int ih, int iv) const { return size_t(iv) * size_t(h.count()) + size_t(ih); }
  [[nodiscard]] double binSolidAngle(int ih, int iv) const;
  [[nodiscard]] double intensity(int ih, int iv) const { return Y[index(ih, iv)]; }
  // Bin i's interval at `confidence`: value ± t·rel_noise·value, the low end at least 0;
  // [0, ∞] where the noise is unknown (rel_noise infinite).
  [[nodiscard]] Interval interval(size_t i, double confidence = 0.95) const;
};

// The contract's intensity.csv: header h_deg,v_deg,intensity_cd,x,y,rel_noise,ci95_low_cd,ci95_high_cd
// (the interval the verdicts use at 95 %). The reader takes it, or the six columns before the
// intervals were added; with the intervals it recovers the degrees of freedom they were made
// with (so a check of the file judges with the same intervals).
std::string intensityCsv(const IntensityGrid& g);
Result<IntensityGrid> readIntensityCsv(const std::string& path, AngleConvention convention);

}  // namespace lampyris
