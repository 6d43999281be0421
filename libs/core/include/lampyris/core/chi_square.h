#pragma once
// One chi-square goodness-of-fit harness for every sampler (Mitsuba 3's `chi2` test, in C++):
// a sampler draws points, a density says where they should fall, and Pearson's statistic over a
// grid of cells says whether they do. Warps, Distribution1D/2D, the phase function, emission
// profiles and BSDFs (bsdf/testing.h) are all instances.
//
// The test, stated once:
// - A domain is a grid of cellsX × cellsY cells, equal in cell coordinates s ∈ [0, 1]², over a
//   parameter rectangle the pdf is integrated in: a separable map from cell coordinates to
//   parameters, one from parameters to points, the Jacobian (the points' measure per unit
//   parameter area) and the cell coordinates of a point. Directions have cells uniform in
//   (φ, cos θ), equal in solid angle, and are integrated in (φ, θ) with dω = sin θ dθ dφ, so
//   narrow lobes at the pole stay wide in the quadrature.
// - The expected count of a cell is N ∫ pdf·J over it: adaptive 3×3 Simpson, refined into
//   quarters while a split changes it by more than 1e-7 absolute (a fraction of the unit total)
//   or 1e-5 relative, at most 6 times. The rule includes its corners, so a jump of a
//   piecewise-constant pdf inside a rectangle makes its nodes disagree and refines it; after 6
//   levels a jump is located within 1/(64·subdivisions) of a cell, far below the counts' noise.
// - Draws the sampler reports as outside the density (failures, delta lobes) share one extra
//   cell expecting N(1 − ∫pdf), unless none occurred and 1 − ∫pdf is within the quadrature's
//   reach of a discontinuous pdf (1e-3): a Klems BSDF integrates to 1 − 7e-5 by quadrature
//   error alone, which would add 139 to χ² at 2·10⁶ draws of a sampler that never fails.
// - Cells expecting fewer than `minExpected` (5) draws are pooled into one; draws where the
//   density says none can be make χ² infinite. Pearson's statistic has (cells used − 1) dof.
// - A test at family-wise significance α over K tests (incidence angles, parameters) passes
//   when p > sidakThreshold(α, K) (statistics.h). The caller fixes the seed.
// - Each draw may report its own pdf and weight; they must equal pdf(point) and
//   expectedWeight(point) to 1e-6 relative (the first disagreement is kept).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lampyris/core/rng.h"
#include "lampyris/core/vec.h"

namespace lampyris::testing {

struct ChiSquareDomain {
  std::string name;
  // Cell coordinates → parameters, separable (x from s.x, y from s.y) and monotone in each.
  std::function<Vec2d(const Vec2d&)> parametersOfCell;
  std::function<Vec2d(const Vec3d&)> cellOf;     // point → cell coordinates in [0, 1]²
  std::function<Vec3d(const Vec2d&)> toPoint;    // parameters → point
  std::function<double(const Vec2d&)> jacobian;  // measure of points per unit parameter area
};

// Unit directions, z the axis; cells uniform in (φ, cos θ), integrated in (φ, θ). Densities
// per steradian.
ChiSquareDomain sphereDomain();
// Points (x, y, 0) of the unit square; densities per unit area.
ChiSquareDomain squareDomain();
// Points (x, 0, 0) of [a, b] (parameter y is a dummy on [0, 1]: use cellsY = 1).
ChiSquareDomain intervalDomain(double a, double b);

constexpr double kNotReported = -1;

struct ChiSquareDraw {
  Vec3d point;
  double pdf = kNotReported;     // the sampler's own density of `point`
  double weight = kNotReported;  // the sampler's own weight (f/pdf of its integrand)
};

struct SamplerUnderTest {
  std::string name;
  ChiSquareDomain domain;
  // One draw from the random stream; nothing for a draw outside the density (a failure, a
  // delta lobe).
  std::function<std::optional<ChiSquareDraw>(Rng&)> sample;
  std::function<double(const Vec3d&)> pdf;
  std::function<double(const Vec3d&)> expectedWeight;  // optional: checks ChiSquareDraw::weight
};

struct ChiSquareOptions {
  int cellsX = 32, cellsY = 16;
  int64_t samples = 200000;
  uint64_t seed = 1;
  int subdivisions = 2;    // initial split of each cell per axis before adaptive refinement
  double minExpected = 5;  // cells expecting fewer draws are pooled
};

struct ChiSquareResult {
  double statistic = 0;
  int degreesOfFreedom = 0;
  double pValue = 0;
  int pooledCells = 0;
  double integratedPdf = 0;   // ∫ pdf over the domain
  int64_t outside = 0;        // draws outside the density
  std::string worstCell;      // the cell farthest from its expectation, in σ
  std::string inconsistency;  // first draw whose pdf or weight disagrees; empty if none
  [[nodiscard]] bool passes(double threshold) const { return inconsistency.empty() && pValue > threshold; }
  [[nodiscard]] std::string toString() const;
};

ChiSquareResult chiSquareTest(const SamplerUnderTest& s, const ChiSquareOptions& options = {});

// ∫ f·J over each cell of the options' grid (the harness's quadrature), row by row (cellsX per
// row): e.g. to check that a density integrates to 1.
std::vector<double> cellIntegrals(const ChiSquareDomain& domain, const std::function<double(const Vec3d&)>& f,
                                  const ChiSquareOptions& options = {});

}  // namespace lampyris::testing
