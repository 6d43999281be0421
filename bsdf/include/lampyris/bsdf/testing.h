#pragma once
// Checks every BSDF must pass, shipped with the interface (as Ceres ships GradientChecker) so
// that adding a model to the test suite is one line (tests/bsdf/bsdf_checks.h wraps these in
// GoogleTest). All draws come from the counter RNG with a fixed seed: results are reproducible.
//
// chiSquareSamplingTest is the generic harness of core/chi_square.h (its conventions: cells,
// quadrature, pooling, the outside cell) on the sphere domain, cells equal in solid angle
// (uniform in cos θ and φ); specular and failed samples fall in the outside cell. Each sample is
// also checked for consistency: sample.pdf == pdf(wo, wi) and weight == f·|cos|/pdf (relative
// 1e-6). Significance levels live with the callers (bsdf_checks.h states them).
#include <cstdint>
#include <string>
#include <vector>

#include "lampyris/bsdf/bsdf.h"
#include "lampyris/core/chi_square.h"

namespace lampyris::testing {

// Direction at incidence θ (degrees) in the xz-plane, on the front side (z > 0) unless back.
Vec3d incidentDirection(double thetaDeg, bool back = false);

struct BsdfChiSquareOptions {
  ChiSquareOptions grid{};  // 32 φ × 16 cos θ cells, 200 000 samples, seed 1
  double nm = 550;
  TransportMode mode = TransportMode::Importance;
};

// The BSDF's sampling of wi given wo as a sampler of the generic harness.
SamplerUnderTest bsdfSampler(const Bsdf& bsdf, const Vec3d& wo, double nm = 550,
                             TransportMode mode = TransportMode::Importance);
ChiSquareResult chiSquareSamplingTest(const Bsdf& bsdf, const Vec3d& wo, const BsdfChiSquareOptions& options = {});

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
  Vec3d reflectedDirection, transmittedDirection;  // the last ones seen
  [[nodiscard]] std::string toString() const;
};
DeltaLobeResult deltaLobeTest(const Bsdf& bsdf, const Vec3d& wo, double expectedReflected, double expectedTransmitted,
                              int64_t samples = 100000, uint64_t seed = 3, double nm = 550);

}  // namespace lampyris::testing
