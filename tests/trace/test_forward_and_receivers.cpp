// The far field and the receivers from one photon pass (forward_and_receivers.h): each result
// equals, bit for bit, its own tracer's pass with the same seed and pass (they share the forward
// stream), and the joint pass casts the rays of one photon pass, not of two.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "illuminance_scenes.h"
#include "lampyris/trace/far_field/forward_and_receivers.h"

namespace lampyris {
namespace {

// The LED over a half-mirror plate (ρ = 0.5 Lambertian, tilted so light leaves to the far
// field) with a floor receiver crossing its beam, part irradiance on the plate, and a far field.
std::string jointScene() {
  return "version: 1\n"
         "materials:\n  grey: {type: lambert, reflectance: 0.5}\n"
         "geometry:\n"
         "  - {name: plate, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0.5, 0.866025403784], up: [0, 1, "
         "0],"
         " size: [800, 800]}, material: grey}\n"
         "sources:\n"
         "  - {name: led, position: [0, 0, 500], axis: [0, 0, -1], flux_lm: 1000, distribution: lambertian,\n"
         "     spectrum: {file: line.csv}}\n"
         "  - {name: led2, position: [100, 0, 400], axis: [0, 0, -1], flux_lm: 300, distribution: lambertian,\n"
         "     spectrum: {file: line.csv}}\n"
         "detectors:\n"
         "  intensity: {axis: [0, 1, 0], up: [0, 0, 1], right: [1, 0, 0], h_deg: [-175, 175, 10], v_deg: [-85, 85, "
         "10]}\n"
         "  illuminance:\n"
         "    - {name: floor, rectangle: {center: [0, 0, 200], normal: [0, 0, 1], up: [0, 1, 0], size: [600, 600]},"
         " pixels: [6, 6], method: photons}\n"
         "  part_irradiance: {parts: [plate], patch_mm: 100}\n";
}

void expectSameXyz(const std::vector<XYZ>& a, const std::vector<XYZ>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].X, b[i].X) << what << " " << i;
    EXPECT_EQ(a[i].Y, b[i].Y) << what << " " << i;
    EXPECT_EQ(a[i].Z, b[i].Z) << what << " " << i;
  }
}

TEST(ForwardAndReceivers, OnePassGivesEachTracersOwnPassBitForBitAtTheRaysOfOne) {
  const tbb::global_control oneThread(tbb::global_control::max_allowed_parallelism, 1);  // rays counted here
  auto s = testing::loadWithLine("forward_and_receivers", jointScene());
  ASSERT_TRUE(s.embree);
  FarFieldAccumulator binning(*s.scene.intensity);
  ForwardTracer far(s.scene, *s.embree, binning);
  far.keepPerSource(true);
  const ReceiverSet receivers(s.scene.illuminance);
  const PartPatches parts(s.scene, *s.scene.partIrradiance);
  const IlluminanceTracer lit(s.scene, *s.embree, receivers, &parts);
  const long photons = 10'000, pass = 3;
  const uint64_t seed = 11;

  const long r0 = EmbreeScene::raysCastOnThisThread();
  const ForwardPass farAlone = far.tracePass(seed, pass, photons);
  const long r1 = EmbreeScene::raysCastOnThisThread();
  const IlluminancePass litAlone = lit.tracePass(seed, pass, photons);
  const long r2 = EmbreeScene::raysCastOnThisThread();
  const auto [farJoint, litJoint] = traceForwardAndReceivers(far, lit, seed, pass, photons);
  const long r3 = EmbreeScene::raysCastOnThisThread();

  expectSameXyz(farJoint.binLumens, farAlone.binLumens, "far-field bins");
  ASSERT_EQ(farJoint.sourceBinLumens.size(), 2u);
  for (size_t k = 0; k < 2; ++k) expectSameXyz(farJoint.sourceBinLumens[k], farAlone.sourceBinLumens[k], "per source");
  EXPECT_EQ(farJoint.batches.binSquares, farAlone.batches.binSquares);
  EXPECT_EQ(farJoint.sourcePairSquares, farAlone.sourcePairSquares);
  EXPECT_EQ(farJoint.energy.emitted, farAlone.energy.emitted);
  EXPECT_EQ(farJoint.energy.absorbed, farAlone.energy.absorbed);
  expectSameXyz(litJoint.cellLumens, litAlone.cellLumens, "receiver cells");
  EXPECT_EQ(litJoint.patchWatts, litAlone.patchWatts);
  EXPECT_EQ(litJoint.cellSquares, litAlone.cellSquares);
  EXPECT_EQ(litJoint.patchSquares, litAlone.patchSquares);
  EXPECT_EQ(litJoint.segments, litAlone.segments);

  // Something reached every detector, and the joint pass walked each photon once.
  double inGrid = 0, onFloor = 0, onPlate = 0;
  for (const XYZ& b : farJoint.binLumens) inGrid += b.Y;
  for (const XYZ& c : litJoint.cellLumens) onFloor += c.Y;
  for (double w : litJoint.patchWatts) onPlate += w;
  EXPECT_GT(inGrid, 0);
  EXPECT_GT(onFloor, 0);
  EXPECT_GT(onPlate, 0);
  EXPECT_EQ(r3 - r2, r1 - r0) << "the joint pass casts the far field's rays alone";
  EXPECT_EQ(r2 - r1, r1 - r0) << "the receivers' own pass walks the same photons";
}

// The joint estimate through the driver: after 3 passes its far field and receivers hold what
// each estimate run alone holds, and its noise is the larger of theirs.
TEST(ForwardAndReceivers, JointEstimateHoldsWhatEachEstimateAloneHolds) {
  auto s = testing::loadWithLine("forward_and_receivers_estimate", jointScene());
  ASSERT_TRUE(s.embree);
  const ReceiverSet receivers(s.scene.illuminance);
  const PartPatches parts(s.scene, *s.scene.partIrradiance);
  const IlluminanceTracer lit(s.scene, *s.embree, receivers, &parts);
  const long photons = 8'000, passes = 3;
  const uint64_t seed = 5;
  FarFieldAccumulator aloneGrid(*s.scene.intensity), jointGrid(*s.scene.intensity);
  ForwardTracer aloneTracer(s.scene, *s.embree, aloneGrid), jointTracer(s.scene, *s.embree, jointGrid);
  FarFieldEstimate farAlone(aloneTracer, aloneGrid, seed, photons), farJoint(jointTracer, jointGrid, seed, photons);
  IlluminanceEstimate litAlone(lit, seed, photons), litJoint(lit, seed, photons);
  ForwardAndReceiversEstimate joint(farJoint, litJoint);
  DriverOptions d;
  d.limits.minPasses = d.limits.maxPasses = passes;
  d.limits.targetNoise = 0;
  d.limits.maxSeconds = 1e9;
  runProgressive(farAlone, d);
  runProgressive(litAlone, d);
  const DriverSummary js = runProgressive(joint, d);
  EXPECT_EQ(js.passes, passes);
  EXPECT_EQ(js.photons, passes * photons);
  const IntensityGrid a = aloneGrid.result(), j = jointGrid.result();
  EXPECT_EQ(j.X, a.X);
  EXPECT_EQ(j.Y, a.Y);
  EXPECT_EQ(j.relNoise, a.relNoise);
  for (size_t k = 0; k < litAlone.accumulators().size(); ++k) {
    EXPECT_EQ(litJoint.accumulators()[k].tallies().sumY, litAlone.accumulators()[k].tallies().sumY) << k;
    EXPECT_EQ(litJoint.accumulators()[k].noise(), litAlone.accumulators()[k].noise()) << k;
  }
  EXPECT_EQ(farJoint.energy().absorbed, farAlone.energy().absorbed);
  EXPECT_EQ(joint.noise(), std::max(farAlone.noise(), litAlone.noise()));
}

}  // namespace
}  // namespace lampyris
