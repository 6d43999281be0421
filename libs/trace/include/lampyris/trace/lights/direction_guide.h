#pragma once
// Photons aimed where they count (after Vorba et al. 2014, on-line learning of guiding
// distributions, here in primary sample space): an LED draws its two direction numbers
// (u1, u2), which its emission profile warps into a direction, from a piecewise-constant
// density over [0, 1)² learnt from where a pilot's photons reached visibility points, mixed with
// a uniform floor so that every direction keeps a photon density. The photon's weight is divided
// by that density, so the estimate stays unbiased whatever was learnt.
#include <span>
#include <vector>

#include "lampyris/core/sampling.h"

namespace lampyris {

class DirectionGuide {
 public:
  static constexpr int kCellsPerAxis = 32;
  static constexpr int kCells = kCellsPerAxis * kCellsPerAxis;
  DirectionGuide() = default;  // inactive: (u1, u2) uniform
  // From what the photons of each cell (cellOf) brought to the visibility points; `floor` in
  // (0, 1] is the uniform share. Inactive when nothing was brought.
  DirectionGuide(std::span<const double> usefulness, double floor);
  [[nodiscard]] bool active() const { return active_; }
  // Two uniform numbers to guided direction numbers; returns the weight factor (1/density).
  double warp(double a, double b, double& u1, double& u2) const;
  static int cellOf(double u1, double u2);
  // The share of [0, 1)² that holds 90 % of the guided density (1 when inactive).
  [[nodiscard]] double areaOfNinetyPercent() const { return area90_; }

 private:
  Distribution2D density_;
  bool active_ = false;
  double area90_ = 1;
};

}  // namespace lampyris
