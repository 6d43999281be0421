// Bidirectional illuminance receivers (receiver_camera_pass.h) against analytic answers and
// against photon binning of the same scenes: direct light alone (shadow rays), the integrating
// sphere's multiple reflections (visibility points), and a receiver lit only through a diffuse
// ceiling. Each check is a z-score against the run's own standard errors (Student t with the
// passes' degrees of freedom), its false-alarm rate stated; fixed seeds throughout.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "ceiling_lit.h"
#include "illuminance_scenes.h"
#include "lampyris/trace/receivers/receiver_camera_pass.h"

namespace lampyris {

namespace {

using testing::kFlux;
using testing::runPasses;

// A scene traced with one method, exactly `passes` passes of `photons`.
// (Held by pointer: the tracer keeps references to the scene and the receivers.)
struct Traced {
  std::unique_ptr<testing::LoadedScene> s;
  std::unique_ptr<ReceiverSet> rs;
  std::unique_ptr<IlluminanceTracer> tracer;
  std::unique_ptr<IlluminanceEstimate> est;
  [[nodiscard]] IlluminanceMap map(size_t r) const { return illuminanceMap(*rs, r, est->accumulators()[r]); }
};
Traced traceScene(const std::string& name, const std::string& yaml, uint64_t seed, long photons, long passes) {
  Traced t{std::make_unique<testing::LoadedScene>(testing::loadWithLine(name, yaml)), nullptr, nullptr, nullptr};
  if (!t.s->embree) return t;
  t.rs = std::make_unique<ReceiverSet>(t.s->scene.illuminance);
  t.tracer = std::make_unique<IlluminanceTracer>(t.s->scene, *t.s->embree, *t.rs);
  t.est = std::make_unique<IlluminanceEstimate>(*t.tracer, seed, photons);
  runPasses(*t.est, passes);
  return t;
}

std::string ceilingScene(const std::string& method) {
  return testing::ceilingLitScene(testing::deskReceiver(method), "{file: line.csv}");
}

}  // namespace

// The LED over a plane, the receiver laid on an absorbing floor (its paths start off the floor,
// which must neither hide nor block them); nothing scatters, so the plan traces shadow rays
// alone, no photons. 32 passes; each of the 80 cells within 5 of its standard errors of Φ·share/A_cell
// (t with 31 degrees of freedom: P(|t| > 5) = 2e-5 per cell, 2e-3 over the map), and the errors
// honest: the cells' mean z² within [0.5, 2] (its expectation 31/29 = 1.07).
TEST(IlluminanceBidirectional, LambertianLedOverAPlaneByShadowRays) {
  const std::string ground =
      "materials:\n  black: {type: absorber}\n"
      "geometry:\n  - {name: ground, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0],"
      " size: [3000, 3000]}, material: black}\n";
  auto s = testing::loadWithLine("illuminance_bidir_cos4",
                                 testing::ledScene(testing::floorReceiver("bidirectional"), ground));
  ASSERT_TRUE(s.embree);
  const ReceiverSet rs(s.scene.illuminance);
  ASSERT_FALSE(rs.binned(0));
  const IlluminanceTracer tracer(s.scene, *s.embree, rs);
  IlluminanceEstimate est(tracer, 3, 25000);
  ASSERT_NE(est.cameraPasses(), nullptr);
  ASSERT_NE(est.cameraPasses()->plan(0), nullptr);
  EXPECT_EQ(est.cameraPasses()->plan(0)->method, ImageMethod::BackwardOnly) << "nothing scatters: shadow rays alone";
  runPasses(est, 32);
  EXPECT_EQ(est.photons(), 0) << "no photon pass";
  const IlluminanceMap m = illuminanceMap(rs, 0, est.accumulators()[0]);
  EXPECT_EQ(m.method, ReceiverMethod::Bidirectional);
  const std::vector<double> p = testing::floorShares();
  ASSERT_EQ(m.Y.size(), p.size());
  double z2 = 0, zMax = 0, relMax = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const double expectedLx = kFlux * p[i] / rs.cellAreaM2(0), sigma = m.relNoise[i] * m.Y[i];
    ASSERT_GT(sigma, 0) << "cell " << i;
    const double z = (m.Y[i] - expectedLx) / sigma;
    EXPECT_LT(std::abs(z), 5) << "cell " << i << ": " << m.Y[i] << " lx, expected " << expectedLx;
    z2 += z * z / double(p.size());
    zMax = std::max(zMax, std::abs(z));
    relMax = std::max(relMax, m.relNoise[i]);
  }
  EXPECT_GT(z2, 0.5);
  EXPECT_LT(z2, 2.0);
  std::printf("LED over a plane by shadow rays: mean z² %.3g, largest |z| %.3g, largest rel. noise %.2g\n", z2, zMax,
              relMax);
}

// The integrating sphere traced bidirectionally. On the wall of an ideal sphere
// E = E_direct + E_r, E_r = ρΦ/(A(1 − ρ)) the multiple reflections' (A the tessellated sphere's
// area); the receivers lie 1 mm inside the wall, where the reflections beyond the first, uniform
// on the wall, still give ρ·E_r, and the first reflection off the directly lit hemisphere (ρΦ/A
// on the wall) is integrated by quadrature (sphereFirstReflectionLx: +1 % below the LED's plane,
// −3 % at the top pole); E_direct = 0 below the LED's plane (w0 at the bottom pole, w1 at 30°
// south), Φ·share/A_cell at the top pole (the view factor of its 10 × 10 mm cell from the LED
// 99 mm away). 10 passes of 6000 photons; each receiver within 5 of its standard errors of E (t
// with 9 degrees of freedom: false alarm 2e-3 over the three), and within 5 combined standard
// errors of photon binning's estimate of the same scene with the same photons.
TEST(IlluminanceBidirectional, IntegratingSphereGainMatchesTheoryAndPhotonBinning) {
  constexpr double kRho = 0.8, kRadius = 100;
  const double onWall =
      testing::sphereFirstReflectionLx({0, 0, -kRadius * (1 - 1e-9)}, {0, 0, 1}, kRadius, kRho, kFlux);
  ASSERT_NEAR(onWall, kRho * kFlux / (4 * std::numbers::pi * kRadius * kRadius * 1e-6), 1e-3 * onWall)
      << "the quadrature against the ideal sphere's first reflection on its wall";
  const Traced b = traceScene("illuminance_bidir_sphere", testing::sphereScene("bidirectional", true, 2), 13, 6000, 10);
  const Traced p = traceScene("illuminance_photon_sphere", testing::sphereScene("photons", true, 2), 13, 6000, 10);
  ASSERT_TRUE(b.est && p.est);
  ASSERT_EQ(b.rs->size(), 3u);
  ASSERT_NE(b.est->cameraPasses(), nullptr);
  EXPECT_EQ(b.est->cameraPasses()->plan(0)->method, ImageMethod::Bidirectional);
  const double multiple = kFlux * kRho / (testing::partAreaM2(b.s->scene.parts[0]) * (1 - kRho));
  const double direct = kFlux * testing::rectangleShare(-5, 5, -5, 5, 99) / b.rs->cellAreaM2(2);
  for (size_t r = 0; r < b.rs->size(); ++r) {
    const IlluminanceMap mb = b.map(r), mp = p.map(r);
    const IlluminanceReceiver& q = b.rs->receiver(r);
    const double expected = (mb.name == "top" ? direct : 0.0) + kRho * multiple +
                            testing::sphereFirstReflectionLx(q.center, q.frame.z, kRadius, kRho, kFlux);
    const double sb = mb.relNoise[0] * mb.Y[0], sp = mp.relNoise[0] * mp.Y[0];
    EXPECT_NEAR(mb.Y[0], expected, 5 * sb) << mb.name << ": bidirectional against theory";
    EXPECT_NEAR(mb.Y[0], mp.Y[0], 5 * std::hypot(sb, sp)) << mb.name << ": bidirectional against photon binning";
    std::printf("%s: bidirectional %.5g lx ± %.2g %%, photons %.5g lx ± %.2g %%, theory %.5g lx (ideal wall %.5g lx)\n",
                mb.name.c_str(), mb.Y[0], 100 * mb.relNoise[0], mp.Y[0], 100 * mp.relNoise[0], expected,
                (mb.name == "top" ? direct : 0.0) + multiple);
  }
}

// A receiver lit only through a diffuse ceiling, both ways with the same photons per pass and
// passes (24: t with 23 degrees of freedom). They agree: the flux on the receiver within 5
// combined standard errors, and per cell the mean over the 100 cells of the squared difference
// in combined standard errors within [0.5, 2] (its expectation 23/21 = 1.10 if both errors are
// honest and neither method biased). At equal photons the bidirectional map is the less noisy
// (the ratio is printed; its cost per pass is the bench's, tests/bench/illuminance).
TEST(IlluminanceBidirectional, CeilingLitReceiverAgreesWithPhotonBinningAndIsLessNoisy) {
  const Traced b = traceScene("illuminance_bidir_ceiling", ceilingScene("bidirectional"), 21, 20000, 24);
  const Traced p = traceScene("illuminance_photon_ceiling", ceilingScene("photons"), 21, 20000, 24);
  ASSERT_TRUE(b.est && p.est);
  const IlluminanceMap mb = b.map(0), mp = p.map(0);
  EXPECT_NEAR(mb.fluxLm, mp.fluxLm, 5 * std::hypot(mb.fluxSigmaLm, mp.fluxSigmaLm));
  double z2 = 0;
  for (size_t i = 0; i < mb.Y.size(); ++i) {
    const double sb = mb.relNoise[i] * mb.Y[i], sp = mp.relNoise[i] * mp.Y[i];
    ASSERT_GT(sb * sp, 0) << "cell " << i;
    z2 += std::pow((mb.Y[i] - mp.Y[i]) / std::hypot(sb, sp), 2) / double(mb.Y.size());
  }
  EXPECT_GT(z2, 0.5);
  EXPECT_LT(z2, 2.0);
  EXPECT_LT(mb.noise, mp.noise);
  std::printf(
      "ceiling-lit receiver: flux %.5g ± %.2g lm bidirectional, %.5g ± %.2g lm photons; noise %.3g %% against "
      "%.3g %% (ratio %.3g), mean z² %.3g\n",
      mb.fluxLm, mb.fluxSigmaLm, mp.fluxLm, mp.fluxSigmaLm, 100 * mb.noise, 100 * mp.noise, mp.noise / mb.noise, z2);
}

}  // namespace lampyris
