// Stress: extreme refractive indices. A clear slab of index 1.0001 (almost nothing to
// refract or reflect: R = 2.5e-9) and of index 4.0 (R = 0.36, so the multiple reflections
// between the faces carry a third of the transmitted light) in front of a 1°-wide beam: the
// transmitted flux is (1−R)/(1+R) of the emitted with R = ((n−1)/(n+1))² (normal incidence,
// all the multiple reflections summed), within the tracer's own noise (t-distributed over the
// passes, false alarm 1e-3); no NaN, and every photon's weight accounted for.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lampyris/core/statistics.h"
#include "trace_harness.h"

namespace lampyris {

TEST(StressIor, SlabTransmittanceAtIndices10001And4) {
  const auto dir = testing::testDir("stress_ior");
  // LM-63-2002 type C: 1000 cd from γ = 0° to 1°, none from 1.5°.
  testing::writeText(dir / "cone.ies",
                     "IESNA:LM-63-2002\n[TEST] narrow cone\nTILT=NONE\n1 -1 1 4 1 1 2 0 0 0\n1 1 0\n0 0.5 1 "
                     "1.5\n0\n1000 1000 1000 0\n");
  for (double n : {1.0001, 4.0}) {
    char ior[32];
    std::snprintf(ior, sizeof ior, "%.6g", n);
    const std::string yaml =
        std::string("version: 1\n") +
        "geometry:\n  - {name: slab, shape: {type: box, min: [-50, -50, 2], max: [50, 50, 6]}, material: clear}\n"
        "materials:\n  clear: {type: dielectric, ior: " +
        ior +
        "}\n"
        "sources:\n  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [0.1, 0.1], "
        "flux_lm: 10,\n"
        "     distribution: {ies: cone.ies}, spectrum: {peak_nm: 590, fwhm_nm: 20}}\n"
        "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [0, 0, 180], v_deg: [0, 0, 180]}\n"
        "trace: {max_bounces: 10000}\n";
    const long passes = 12;
    const auto r = testing::traceScene(dir, yaml, 100000, passes);
    const double R = std::pow((n - 1) / (n + 1), 2), T = (1 - R) / (1 + R);
    const double forward = r.grid.intensity(0, 0) * r.grid.binSolidAngle(0, 0);
    const EnergyBalance& e = r.summary.energy;
    const double emitted = e.emitted / passes;
    ASSERT_TRUE(std::isfinite(forward)) << "n = " << n;
    const double sigma = r.grid.relNoise[0] * forward;
    EXPECT_LE(std::abs(forward - T * emitted), familyThreshold(2, passes - 1) * sigma)
        << "n = " << n << ": transmitted " << forward / emitted << ", expected " << T;
    // Clear glass absorbs nothing: what is not transmitted is reflected back (out of the bin).
    EXPECT_NEAR(e.escaped, e.emitted, 1e-9 * e.emitted) << "n = " << n;
    EXPECT_EQ(e.absorbed + e.leaked + e.bounceLimit, 0.0) << "n = " << n;
  }
}

}  // namespace lampyris
