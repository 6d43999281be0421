#pragma once
// Checks every BSDF must pass, shipped with the interface (as Ceres ships GradientChecker) so
// that adding a model to the test suite is one line (tests/bsdf/bsdf_checks.h wraps these in
// GoogleTest). All draws come from the counter RNG with a fixed seed: results are reproducible.
//
// chiSquareSamplingTest (Mitsuba's design): the sphere is cut into cells equal in solid angle
// (uniform in cos θ and φ); the expected count of each cell is N times the integral of pdf()
// over it (adaptive 3×3 Simpson in θ and φ, refined until
// a quarter split changes it by less than 1e-7 absolute or 1e-5 relative, depth ≤ 6); sampled directions are binned; specular
// samples and failed samples share one extra cell whose expectation is N(1 − ∫pdf), unless no
// sample failed and 1 − ∫pdf is within the quadrature's reach (below 1e-3): a piecewise-constant
// pdf (Klems patches) integrates to 1 − 7e-5 there by quadrature error alone, and that cell
// alone then added 139 to χ² at 2·10⁶ samples of a sampler that never fails; cells
// expecting fewer than 5 samples are pooled; Pearson's statistic gives a p-value with
// (cells − 1) degrees of freedom. Each sample is also checked for consistency:
// sample.pdf == pdf(wo, wi) and weight == f·|cos|/pdf (relative 1e-6).
#include <cstdint>
#include <string>
#include <vector>

#include "lampyris/bsdf/bsdf.h"

namespace lampyris::testing {

// Direction at incidence θ (degrees) in the xz-plane, on the front side (z > 0) unless back.
Vec3d incidentDirection(double thetaDeg, bool back = false);

struct ChiSquareOptions {
  int thetaCells = 16;   // over cos θ in [-1, 1]
  int phiCells = 32;     // over φ in [0, 2π)
  int64_t samples = 200000;
  uint64_t seed = 1;
  double nm = 550;
  TransportMode mode = TransportMode::Importance;
  int subdivisions = 2;  // initial split of each cell per axis before adaptive refinement
};

struct ChiSquareResult {
  double statistic = 0;
  int degreesOfFreedom = 0;
  double pValue = 0;
  int pooledCells = 0;
  double integratedPdf = 0;       // ∫ pdf dω over the sphere
  int64_t specularOrFailed = 0;   // samples outside pdf()
  std::string inconsistency;      // first sample whose pdf or weight disagrees; empty if none
  [[nodiscard]] std::string toString() const;
};

ChiSquareResult chiSquareSamplingTest(const Bsdf& bsdf, const Vec3d& wo, const ChiSquareOptions& options = {});

// Per-test threshold keeping the family-wise significance `alpha` over `tests` independent
// tests (Šidák): 1 − (1 − alpha)^(1/tests).
double sidakThreshold(double alpha, int tests);

// Upper regularized incomplete gamma Q(a, x): the chi-square p-value is Q(dof/2, χ²/2).
double gammaQ(double a, double x);

// White furnace: ∫ f |cos θi| dωi estimated as the mean sample weight (failures count zero).
struct FurnaceResult {
  double albedo = 0;
  double standardError = 0;
  [[nodiscard]] std::string toString() const;
};
FurnaceResult whiteFurnace(const Bsdf& bsdf, const Vec3d& wo, int64_t samples = 200000, uint64_t seed = 7,
                           double nm = 550, TransportMode mode = TransportMode::Importance);

// Largest |f(a,b) − f(b,a)| / max(f(a,b), f(b,a)) over random pairs on the front hemisphere.
double reciprocityError(const Bsdf& bsdf, int pairs = 20000, uint64_t seed = 11, double nm = 550);

// Delta lobes: sampled directions tallied by lobe (reflection, transmission, other); Pearson's
// test against the expected probabilities given by the caller (from an independent formula).
struct DeltaLobeResult {
  double reflected = 0, transmitted = 0, failed = 0;  // observed fractions
  double pValue = 0;
  Vec3d reflectedDirection, transmittedDirection;     // the last ones seen
  [[nodiscard]] std::string toString() const;
};
DeltaLobeResult deltaLobeTest(const Bsdf& bsdf, const Vec3d& wo, double expectedReflected,
                              double expectedTransmitted, int64_t samples = 100000, uint64_t seed = 3,
                              double nm = 550);

}  // namespace lampyris::testing
