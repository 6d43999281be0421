// Coverage of the intervals the program reports: over independent seeds, the 95 % interval
// of a bin (far field) or a cell (receiver) must hold the analytic answer 95 % of the time,
// at the few passes a run may stop at and at a later count. Each case also checks the mean of
// z² = ((value − exact) / σ)² with σ the reported standard error: 1 for an honest σ with many
// degrees of freedom, dof/(dof − 2) for a Student t with few.
//
// Bounds: the comparisons of one case are many thousands of (bin, seed) pairs, close to
// independent (bins of one run share only the multinomial constraint); the covered fraction of
// an honest interval lies within 3 binomial standard errors of 0.95 (99.7 %), and the issue's
// line is ≥ 94 %, the looser of the two at these counts. Fixed seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "coverage_tally.h"
#include "far_field_exact.h"
#include "illuminance_scenes.h"
#include "image_harness.h"
#include "lampyris/core/statistics.h"
#include "lit_plane.h"
#include "trace_harness.h"

namespace lampyris {

using testing::binAverage;
using testing::CoverageTally;
using testing::testDir;
using testing::traceScene;

namespace {

constexpr double kPi = std::numbers::pi;

// A bare Lambertian LED of 100 lm facing +z, and a far field of 5° bins over its hemisphere.
std::string bareLedScene() {
  return R"(version: 1
sources:
  - {name: led, type: led, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [0.5, 0.5],
     flux_lm: 100, distribution: lambertian, spectrum: {peak_nm: 590, fwhm_nm: 20}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-85, 85, 5], v_deg: [-85, 85, 5]}
)";
}

// Traces the bare LED over `seeds` seeds of `passes` passes and tallies every lit bin's interval
// (intensity.csv's ci95 columns) against the analytic bin average of I = (Φ/π) cos θ.
CoverageTally farFieldCoverage(long passes, int seeds) {
  CoverageTally tally;
  std::vector<double> exact;
  for (int seed = 0; seed < seeds; ++seed) {
    const auto r = traceScene(testDir("coverage_far_field"), bareLedScene(), 20000, passes, uint64_t(7000 + seed));
    const IntensityGrid& g = r.grid;
    if (exact.empty())
      for (int iv = 0; iv < g.v.count(); ++iv)
        for (int ih = 0; ih < g.h.count(); ++ih)
          exact.push_back(binAverage(g, r.scene.intensity->frame, ih, iv,
                                     [](const Vec3d& d) { return d.z > 0 ? 100 / kPi * d.z : 0.0; }));
    tally.dof = g.noiseDof;
    for (size_t i = 0; i < g.Y.size(); ++i) {
      const auto [low, high] = g.interval(i, 0.95);
      tally.add(exact[i], g.Y[i], g.relNoise[i] * g.Y[i], low, high);
    }
  }
  return tally;
}

// The floor receiver of illuminance_scenes.h (80 cells of a 1 m × 0.8 m plane under a 1000 lm
// Lambertian LED, a black ground beneath it) by `method`, over `seeds` seeds of `passes` passes:
// every cell's interval (illuminance_<name>.csv's ci95 columns) against Φ·share/A_cell.
CoverageTally receiverCoverage(const std::string& method, long passes, int seeds, long photons) {
  const std::string ground =
      "materials:\n  black: {type: absorber}\n"
      "geometry:\n  - {name: ground, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0],"
      " size: [3000, 3000]}, material: black}\n";
  auto s = testing::loadWithLine("coverage_receiver_" + method,
                                 testing::ledScene(testing::floorReceiver(method), ground));
  CoverageTally tally;
  if (!s.embree) return tally;
  const ReceiverSet rs(s.scene.illuminance);
  const IlluminanceTracer tracer(s.scene, *s.embree, rs);
  const std::vector<double> share = testing::floorShares();
  for (int seed = 0; seed < seeds; ++seed) {
    IlluminanceEstimate est(tracer, uint64_t(900 + seed), photons);
    testing::runPasses(est, passes);
    const IlluminanceMap m = illuminanceMap(rs, 0, est.accumulators()[0]);
    tally.dof = m.noiseDof;
    for (size_t i = 0; i < m.Y.size(); ++i) {
      const Interval in = m.interval(i);
      tally.add(testing::kFlux * share[i] / rs.cellAreaM2(0), m.Y[i], m.relNoise[i] * m.Y[i], in.low, in.high);
    }
  }
  return tally;
}

// Every pixel's interval value ± t·σ (t for the image's passes − 1 degrees of freedom).
CoverageTally imageCoverage(long passes, int seeds) {
  auto s = testing::loadInline(testDir("coverage_image"), testing::lit_plane::planeScene());
  CoverageTally tally;
  if (!s.embree) return tally;
  for (int seed = 0; seed < seeds; ++seed) {
    const auto r = testing::render(s, s.scene.images[0],
                                   testing::fixedPasses(ImageMethod::Bidirectional, passes, 2000, 1, uint64_t(50 + seed)));
    const double k = intervalFactor(0.95, r.noiseDof);
    tally.dof = r.noiseDof;
    for (int py = 0; py < 16; ++py)
      for (int px = 0; px < 16; ++px) {
        const size_t i = size_t(py * 16 + px);
        const double sigma = r.relNoise[i] * r.Y[i];
        tally.add(testing::lit_plane::exactLuminance(px, py), r.Y[i], sigma, r.Y[i] - k * sigma, r.Y[i] + k * sigma);
      }
  }
  return tally;
}

// The coverage lines of a tally: covered ≥ 94 % and within the binomial bound of 95 %; the mean
// z² at most 1.2 (many degrees of freedom) or 1.2·dof/(dof − 2) (a Student t; not checked at
// 4 dof or fewer, where its mean is not steady).
void expectHonest(const CoverageTally& t, const std::string& what) {
  t.print(what);
  EXPECT_GE(t.coveredFraction(), 0.94) << what;
  EXPECT_GE(t.coveredFraction(), t.lowestHonestFraction(0.95)) << what;
  if (t.dof > 30) EXPECT_LE(t.meanZ2(), 1.2) << what;
  else if (t.dof > 4) EXPECT_LE(t.meanZ2(), 1.2 * t.dof / (t.dof - 2)) << what;
}

}  // namespace

TEST(IntervalCoverage, FarFieldAtFourPasses) {
  const CoverageTally t = farFieldCoverage(4, 30);
  expectHonest(t, "far field, 4 passes of 20000");
  EXPECT_LE(t.meanZ2(), 1.2);
}

TEST(IntervalCoverage, FarFieldAtSixteenPasses) {
  const CoverageTally t = farFieldCoverage(16, 30);
  expectHonest(t, "far field, 16 passes of 20000");
  EXPECT_LE(t.meanZ2(), 1.2);
}

}  // namespace lampyris

namespace lampyris {

// Receivers by photons: the cells' errors come from the photon batches of every pass.
TEST(IntervalCoverage, PhotonBinnedReceiverAtFourAndSixteenPasses) {
  for (const long passes : {4L, 16L}) {
    const CoverageTally t = receiverCoverage("photons", passes, 30, 20000);
    expectHonest(t, "receiver by photons, " + std::to_string(passes) + " passes of 20000");
    EXPECT_LE(t.meanZ2(), 1.2);
  }
}

// Bidirectional receivers and images: only the passes are independent (a pass's visibility
// points share its photons), so σ has passes − 1 degrees of freedom and the intervals take
// Student's t. z² then has the mean dof/(dof − 2) (3 at four passes), so the mean is checked
// against that (within 20 %) at sixteen passes, where it is finite and steady.
TEST(IntervalCoverage, BidirectionalReceiverAtFourAndSixteenPasses) {
  for (const long passes : {4L, 16L}) {
    expectHonest(receiverCoverage("bidirectional", passes, 30, 20000),
                 "bidirectional receiver, " + std::to_string(passes) + " passes");
  }
}

TEST(IntervalCoverage, BidirectionalImagePerPixelAtFourAndSixteenPasses) {
  for (const long passes : {4L, 16L}) {
    expectHonest(imageCoverage(passes, 30), "bidirectional image, " + std::to_string(passes) + " passes");
  }
}

}  // namespace lampyris
