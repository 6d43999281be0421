// An LED inside a solid (an overmoulded LED, a source embedded in a light guide): the photon
// starts inside the dielectric, so its first flight is absorbed by it and it leaves through the
// solid's surface. At the centre of an absorbing sphere every ray meets the surface at normal
// incidence: a fraction (1 − R) leaves after the radius r, R goes back across the diameter, so
// the escaped share is (1 − R)τ / (1 − Rτ²) with τ = exp(−αr), R = ((n − 1)/(n + 1))².
// Statistics: each photon escapes or not (unit weights): binomial σ from the count; 4.4σ is a
// two-sided 1e-5 false-alarm bound. The tessellation (2e-5 of the radius) biases τ by < 1e-5.
#include <gtest/gtest.h>

#include <cmath>

#include "trace_harness.h"

namespace lampyris {

TEST(SourceInsideMedium, LedAtTheCentreOfAnAbsorbingSphereLosesTheBeerLambertShare) {
  const double n = 1.5, r = 10, tau3 = 0.7;  // internal transmittance 0.7 over 3 mm
  const std::string yaml =
      "version: 1\n"
      "geometry:\n  - {name: ball, shape: {type: sphere, center: [0, 0, 0], radius: 10}, material: glass}\n"
      "materials:\n  glass: {type: dielectric, ior: 1.5, internal_transmittance: {value: 0.7, thickness_mm: 3}}\n"
      "sources:\n  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], emitter_mm: [0.001, 0.001], flux_lm: 1,\n"
      "     distribution: lambertian, spectrum: {peak_nm: 550, fwhm_nm: 20}}\n"
      "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [0, 0, 180], v_deg: [0, 0, 180]}\n";
  const long photons = 200000, passes = 2;
  auto run = testing::traceScene(testing::testDir("source_inside_medium"), yaml, photons, passes);
  const double alpha = -std::log(tau3) / 3, tau = std::exp(-alpha * r);
  const double R = std::pow((n - 1) / (n + 1), 2);
  const double predicted = (1 - R) * tau / (1 - R * tau * tau);
  const auto& e = run.summary.energy;
  const double escaped = e.escaped / e.emitted;
  const double sigma = std::sqrt(predicted * (1 - predicted) / double(photons * passes));
  EXPECT_NEAR(escaped, predicted, 4.4 * sigma)
      << "escaped share " << escaped << ", Beer–Lambert and Fresnel " << predicted;
  EXPECT_EQ(e.leaked, 0.0) << "a photon counted as outside while inside the ball";
}

}  // namespace lampyris
