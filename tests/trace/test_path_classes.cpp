// Stray-light path classes (path_class.h). How hits make classes and names; that tallies
// survive their trip through a pass's numbers and a checkpoint; and the physics: sunlight at
// 60° on a glass slab (n = 1.5, no absorption) under which an illuminance receiver lies. The
// tracer is unpolarised, so each interface reflects R = (Rs + Rp)/2 (Fresnel), the same inside
// and outside at the matching angles. Light straight through, class "Slab", brings
// Eₙ cos θ A T² (T = 1 − R); the ghost reflected at the bottom and then the top, class
// "Slab [T R R T]", brings Eₙ cos θ A T² R². With a one-cell spectrum every photon carries the same
// lumens, so each class's flux is a binomial count: checked at 5 of its standard errors (false
// alarm < 6e-7 each), fixed seeds. Classes add up to the receiver's total in every pass.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fresnel_formula.h"
#include "lampyris/trace/lights/light.h"
#include "lampyris/trace/receivers/illuminance.h"
#include "trace_harness.h"

namespace lampyris {

namespace {

constexpr unsigned kReflect = 1u, kTransmit = 2u;  // bsdf.h's kReflection, kTransmission

PathClass follow(int maxVisits, const std::vector<std::pair<uint32_t, unsigned>>& hits) {
  PathTracker t(maxVisits);
  for (const auto& [part, lobe] : hits) {
    t.hit(part);
    t.scattered(lobe);
  }
  return t.current();
}

const std::vector<std::string> kNames = {"Lens", "Reflector", "Bezel"};
const std::vector<bool> kDielectric = {true, false, false};

}  // namespace

TEST(PathClasses, EnteringAndLeavingALensIsOneVisit) {
  // Into the lens, out, off the reflector, into the lens again and out.
  const PathClass c = follow(6, {{0, kTransmit}, {0, kTransmit}, {1, kReflect}, {0, kTransmit}, {0, kTransmit}});
  EXPECT_EQ(c.visits, 3);
  EXPECT_EQ(pathClassName(c, kNames, kDielectric), "Lens → Reflector → Lens");
  // A ghost inside the lens (in, two internal reflections, out) is apart from the straight path.
  const PathClass ghost = follow(6, {{0, kTransmit}, {0, kReflect}, {0, kReflect}, {0, kTransmit}});
  EXPECT_EQ(pathClassName(ghost, kNames, kDielectric), "Lens [T R R T]");
  EXPECT_NE(ghost, follow(6, {{0, kTransmit}, {0, kTransmit}}));
  // Reflected off the front, or off the back from inside: two classes.
  EXPECT_EQ(pathClassName(follow(6, {{0, kReflect}}), kNames, kDielectric), "Lens [R]");
  EXPECT_EQ(pathClassName(follow(6, {{0, kTransmit}, {0, kReflect}, {0, kTransmit}}), kNames, kDielectric),
            "Lens [T R T]");
  // A mirror hit twice in a row says so; once, it need not.
  EXPECT_EQ(pathClassName(follow(6, {{1, kReflect}, {1, kReflect}}), kNames, kDielectric), "Reflector [R R]");
  // Total internal reflections along a light guide: a run, and past 16 events "…".
  std::vector<std::pair<uint32_t, unsigned>> guide{{0, kTransmit}};
  for (int i = 0; i < 5; ++i) guide.push_back({0, kReflect});
  guide.push_back({0, kTransmit});
  EXPECT_EQ(pathClassName(follow(6, guide), kNames, kDielectric), "Lens [T R×5 T]");
  guide.insert(guide.end() - 1, 20, {0, kReflect});
  EXPECT_EQ(pathClassName(follow(6, guide), kNames, kDielectric), "Lens [T R×15 …]");
  EXPECT_EQ(pathClassName(PathClass{}, kNames, kDielectric), "direct (no part)");
}

TEST(PathClasses, VisitsPastTheCapEndInMore) {
  const PathClass c = follow(2, {{0, kTransmit}, {0, kTransmit}, {1, kReflect}, {2, kReflect}, {0, kTransmit}});
  EXPECT_EQ(c.visits, 2);
  EXPECT_TRUE(c.more);
  EXPECT_EQ(pathClassName(c, kNames, kDielectric), "Lens → Reflector → + more");
  // All longer paths with the same first visits are one class.
  EXPECT_EQ(c, follow(2, {{0, kTransmit}, {0, kTransmit}, {1, kReflect}, {0, kTransmit}, {2, kReflect}}));
}

TEST(PathClasses, TalliesSurviveAPassesNumbersAndACheckpoint) {
  PathTally pass;
  pass[follow(6, {{0, kTransmit}, {0, kTransmit}})].add(2.5, 1, -3);
  pass[follow(6, {{2, kReflect}, {1, kReflect}, {1, kReflect}})].add(0.25, 7, 8);
  pass[PathClass{}].add(1, 0, 0);
  std::vector<double> values{42};  // the numbers travel after others
  packPathTally(pass, values);
  size_t at = 1;
  PathTally back;
  ASSERT_TRUE(readPathTally(values, at, back));
  EXPECT_EQ(at, values.size());
  ASSERT_EQ(back.size(), pass.size());
  for (const auto& [key, flux] : pass) EXPECT_EQ(back[key].lmU, flux.lmU);
  PathClassAccumulator acc;
  acc.addPass(pass);
  acc.addPass(back);
  PathClassAccumulator restored;
  ASSERT_TRUE(restored.restore(acc.state()));
  EXPECT_EQ(restored.passes(), 2);
  const auto a = acc.results(), b = restored.results();
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].key, b[i].key);
    EXPECT_EQ(a[i].lm, b[i].lm);
  }
  EXPECT_EQ(a[0].lm, 2.5);  // the brightest first
  EXPECT_NEAR(a[0].share, 2.5 / 3.75, 1e-15);
  EXPECT_NEAR(a[0].uMm, 1, 1e-15);
  values[1] = -1;  // a count that is no count: not a tally
  at = 1;
  EXPECT_FALSE(readPathTally(values, at, back));
  std::vector<double> state = acc.state();
  state.pop_back();
  EXPECT_FALSE(restored.restore(state));
}

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSunLx = 100000, kIncidenceDeg = 60, kIor = 1.5;

// A 200 × 200 × 10 mm slab, its top at z = 0; sunlight along (sin θ, 0, −cos θ); a 150 × 150 mm
// receiver facing up 5 mm under the slab's centre (past the slab's edges no light reaches it
// but through the top face), and one beside the slab in the open sun.
std::string slabScene() {
  char sun[200];
  std::snprintf(sun, sizeof sun, "[%.15f, 0, %.15f]", std::sin(kIncidenceDeg * kPi / 180),
                -std::cos(kIncidenceDeg * kPi / 180));
  return std::string("version: 1\nmaterials:\n  glass: {type: dielectric, ior: 1.5}\n") +
         "geometry:\n  - {name: Slab, shape: {type: box, min: [-100, -100, -10], max: [100, 100, 0]}, material: "
         "glass}\n"
         "sources:\n  - {name: sun, type: sun, direction: " +
         sun +
         ", illuminance_lx: 100000, angular_diameter_deg: 0.01,\n"
         "     spectrum: {file: line.csv}}\n"
         "detectors:\n  illuminance:\n"
         "    - {name: under, rectangle: {center: [0, 0, -15], normal: [0, 0, 1], up: [0, 1, 0], size: [150, 150]},\n"
         "       pixels: [3, 3]}\n"
         "    - {name: beside, rectangle: {center: [0, 130, -15], normal: [0, 0, 1], up: [1, 0, 0], size: [40, 40]},\n"
         "       pixels: [1, 1]}\n"
         "trace: {path_classes: true}\n";
}

testing::LoadedScene loadSlab(const std::string& name) {
  const auto dir = testing::testDir(name);
  testing::writeText(dir / "line.csv", "nm,value\n555,1\n555.25,1\n");
  return testing::loadInline(dir, slabScene());
}

double receiverFlux(const ReceiverSet& rs, const IlluminancePass& pass, size_t r) {
  double f = 0;
  for (size_t c = rs.firstCell(r); c < rs.firstCell(r + 1); ++c) f += pass.cellLumens[c].Y;
  return f;
}

double classFlux(const PathTally& t, const PathClass& key) {
  const auto it = t.find(key);
  return it == t.end() ? 0 : it->second.lm;
}

}  // namespace

TEST(PathClasses, SlabGhostCarriesItsFresnelShareUnderItsClass) {
  auto s = loadSlab("path_classes_slab");
  ASSERT_TRUE(s.embree);
  const ReceiverSet rs(s.scene.illuminance);
  const IlluminanceTracer tracer(s.scene, *s.embree, rs);
  ASSERT_TRUE(tracer.keepsPathClasses());
  const long n = 2'000'000;
  const IlluminancePass pass = tracer.tracePass(3, 0, n);
  ASSERT_EQ(pass.classes.size(), 2u);
  const double photonLumens = LightSampler(s.scene).totalFluxLm() / double(n);
  const double R = testing::unpolarisedFresnel(kIncidenceDeg, kIor), T = 1 - R;
  const double incident = kSunLx * std::cos(kIncidenceDeg * kPi / 180) * 0.15 * 0.15;  // lm without the slab
  auto expectBinomial = [&](double observed, double expected, const char* what) {
    const double p = expected / (photonLumens * double(n));
    const double sigma = photonLumens * std::sqrt(double(n) * p * (1 - p));
    EXPECT_NEAR(observed, expected, 5 * sigma) << what << " (σ " << sigma << " lm)";
  };
  const PathClass direct = follow(6, {{0, kTransmit}, {0, kTransmit}});
  const PathClass ghost = follow(6, {{0, kTransmit}, {0, kReflect}, {0, kReflect}, {0, kTransmit}});
  expectBinomial(classFlux(pass.classes[0], direct), incident * T * T, "Slab: T²");
  expectBinomial(classFlux(pass.classes[0], ghost), incident * T * T * R * R, "Slab [T R R T]: T²R²");
  EXPECT_EQ(pathClassName(ghost, partNames(s.scene), dielectricParts(s.scene)), "Slab [T R R T]");
  // Beside the slab only the open sun: one class, of no part, with all the receiver's light.
  ASSERT_EQ(pass.classes[1].size(), 1u);
  EXPECT_EQ(pass.classes[1].begin()->first, PathClass{});
  expectBinomial(pass.classes[1].begin()->second.lm, kSunLx * std::cos(kIncidenceDeg * kPi / 180) * 0.04 * 0.04,
                 "beside: Eₙ cos θ A");
}

// Every pass: the classes of a receiver add up to its total (to rounding: the same lumens summed
// in another order), and the estimate's classes to the map's flux over the passes.
TEST(PathClasses, ClassesAddUpToTheReceiversTotalInEveryPass) {
  auto s = loadSlab("path_classes_sum");
  ASSERT_TRUE(s.embree);
  const ReceiverSet rs(s.scene.illuminance);
  const IlluminanceTracer tracer(s.scene, *s.embree, rs);
  for (long p = 0; p < 3; ++p) {
    const IlluminancePass pass = tracer.tracePass(9, p, 100000);
    for (size_t r = 0; r < rs.size(); ++r) {
      double sum = 0;
      for (const auto& [key, flux] : pass.classes[r]) sum += flux.lm;
      EXPECT_NEAR(sum, receiverFlux(rs, pass, r), 1e-12 * receiverFlux(rs, pass, r)) << "pass " << p << " r " << r;
      EXPECT_GT(sum, 0);
    }
  }
  IlluminanceEstimate est(tracer, 9, 20000);
  DriverOptions d;
  d.limits.minPasses = d.limits.maxPasses = 4;
  d.limits.targetNoise = 0;
  d.limits.maxSeconds = 1e9;
  runProgressive(est, d);
  for (size_t r = 0; r < rs.size(); ++r) {
    const IlluminanceMap m = illuminanceMap(rs, r, est.accumulators()[r]);
    EXPECT_EQ(est.pathClasses()[r].passes(), 4);
    EXPECT_NEAR(est.pathClasses()[r].totalLm(), m.fluxLm, 1e-12 * m.fluxLm);
  }
}

// Off (the default), the tracer keeps no classes and a pass carries none.
TEST(PathClasses, OffByDefault) {
  const auto dir = testing::testDir("path_classes_off");
  testing::writeText(dir / "line.csv", "nm,value\n555,1\n555.25,1\n");
  std::string yaml = slabScene();
  yaml.replace(yaml.find("trace: {path_classes: true}"), 27, "trace: {seed: 1}");
  auto s = testing::loadInline(dir, yaml);
  ASSERT_TRUE(s.embree);
  const ReceiverSet rs(s.scene.illuminance);
  const IlluminanceTracer tracer(s.scene, *s.embree, rs);
  EXPECT_FALSE(tracer.keepsPathClasses());
  EXPECT_TRUE(tracer.tracePass(1, 0, 1000).classes.empty());
}

}  // namespace lampyris

namespace lampyris {

// The far field keeps the same classes. The sunlight through a 1 mm slab leaves it parallel to
// itself, direct and ghost in the same bins: the classes tell them apart. The ghost carries
// Eₙ cos θ A_top T² R² (light entering the slab's sides, 0.9 % of the top's, adds about that
// share to it: below a third of the 5σ allowed); every pass the classes add up to the light in
// the grid.
TEST(PathClasses, FarFieldSeparatesTheGhostFromTheDirectLightInOneBin) {
  const auto dir = testing::testDir("path_classes_far_field");
  testing::writeText(dir / "line.csv", "nm,value\n555,1\n555.25,1\n");
  std::string yaml = slabScene();
  yaml.replace(yaml.find("min: [-100, -100, -10]"), 22, "min: [-100, -100, -1]");
  yaml.replace(yaml.find("detectors:"), yaml.find("trace:") - yaml.find("detectors:"),
               "detectors:\n  intensity: {axis: [0.866025403784, 0, -0.5], up: [0, 1, 0], h_deg: [-3, 3, 1],"
               " v_deg: [-3, 3, 1]}\n");
  auto s = testing::loadInline(dir, yaml);
  ASSERT_TRUE(s.embree);
  FarFieldAccumulator grid(*s.scene.intensity);
  const ForwardTracer tracer(s.scene, *s.embree, grid);
  ASSERT_TRUE(tracer.keepsPathClasses());
  const long n = 1'000'000;
  const ForwardPass pass = tracer.tracePass(4, 0, n);
  double sum = 0;
  for (const auto& [key, flux] : pass.classes) sum += flux.lm;
  EXPECT_NEAR(sum, pass.energy.escapedInGrid, 1e-12 * sum);
  double inGrid = 0;
  for (const XYZ& b : pass.binLumens) inGrid += b.Y;
  EXPECT_NEAR(sum, inGrid, 1e-12 * sum);
  const double photonLumens = LightSampler(s.scene).totalFluxLm() / double(n);
  const double R = testing::unpolarisedFresnel(kIncidenceDeg, kIor), T = 1 - R;
  const double top = kSunLx * std::cos(kIncidenceDeg * kPi / 180) * 0.2 * 0.2;
  const PathClass ghost = follow(6, {{0, kTransmit}, {0, kReflect}, {0, kReflect}, {0, kTransmit}});
  const double expected = top * T * T * R * R, p = expected / (photonLumens * double(n));
  const double sigma = photonLumens * std::sqrt(double(n) * p * (1 - p));
  EXPECT_NEAR(classFlux(pass.classes, ghost), expected, 5 * sigma);
  EXPECT_GT(classFlux(pass.classes, PathClass{}), 0) << "the sun's light beside the slab";
}

}  // namespace lampyris

namespace lampyris {

// The flare-lens sample (data/samples/flare-lens) loads, and its sensor's light comes by
// classes through the lens: with the sun outside the field nothing reaches the sensor but
// through Lens1 (the stop and barrel shade it), so every class begins with Lens1.
TEST(PathClasses, FlareLensSampleSortsTheSensorsLightThroughTheLens) {
  auto scene = loadScene(std::string(LAMPYRIS_SOURCE_DIR) + "/data/samples/flare-lens/scene.yaml");
  ASSERT_TRUE(scene.ok()) << scene.error().toString();
  auto embree = EmbreeScene::build(*scene);
  ASSERT_TRUE(embree.ok());
  const ReceiverSet rs(scene->illuminance);
  const IlluminanceTracer tracer(*scene, **embree, rs);
  const IlluminancePass pass = tracer.tracePass(1, 0, 200000);
  ASSERT_EQ(pass.classes.size(), 1u);
  ASSERT_FALSE(pass.classes[0].empty());
  const std::vector<std::string> names = partNames(*scene);
  for (const auto& [key, flux] : pass.classes[0]) {
    ASSERT_GT(key.visits, 0) << "light on the sensor that touched no part";
    EXPECT_EQ(names[key.part[0]], "Lens1") << pathClassName(key, names, dielectricParts(*scene));
  }
}

}  // namespace lampyris
