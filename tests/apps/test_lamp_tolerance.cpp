// `lampyris tolerance` on a `functions:` scene: one Lambertian LED whose flux is uniform in
// [150, 230] lm, a stop (UN R148 S1, factor 1: it passes above its critical flux, about 189 lm)
// and a tail (R1, factor 0.25: it passes below the flux at which its 17 cd maximum is reached,
// about 214 lm). Each function's yield and the lamp's (both pass: the flux between the two) must
// hold the analytic shares of the flux range, found by bisection of the checker's verdict on the
// exact far field (I = f·Φ/π · cos θ), within their 95 % intervals. Seeds fixed (tracer 3,
// samples 5); the intervals' nominal coverage is 95 % on each side, at these seeds a
// deterministic outcome.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <numbers>

#include "cli.h"
#include "lambertian_grid.h"
#include "lampyris/core/cie.h"
#include "lampyris/regulation/checker.h"
#include "lampyris/scene/scene.h"
#include "test_dir.h"

namespace lampyris {
namespace {

using namespace lampyris::regulation;

const std::string kScene = R"(version: 1
sources:
  - {name: led1, type: led, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [1, 1],
     flux_lm: 190, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-45, 80, 5], v_deg: [-15, 15, 5], convention: vertical_polar}
functions:
  - name: stop
    regulation: {standard: UN-R148, function: stop, category: S1}
    sources: {led1: 1}
  - name: tail
    regulation: {standard: UN-R148, function: rear_position, category: R1}
    sources: {led1: 0.25}
trace: {seed: 3, photons_per_pass: 1000000, min_passes: 10, max_passes: 10, target_noise: 1e-9, max_seconds: 1e9}
tolerances:
  samples: 1000
  seed: 5
  sources:
    led1: {flux_lm: {uniform: [150, 230]}}
)";

// The flux at which the exact lamp's verdict changes between `lo` (verdict `atLo`) and `hi`.
double flip(const Regulation& reg, const Scene& scene, double factor, double lo, double hi) {
  auto passes = [&](double phi) {
    return check(reg, testing::lambertianGrid(scene, factor * phi))->verdict == Verdict::Pass;
  };
  const bool atLo = passes(lo);
  EXPECT_NE(atLo, passes(hi)) << reg.title() << ": no change of verdict in [" << lo << ", " << hi << "] lm";
  for (int i = 0; i < 40; ++i) {
    const double mid = (lo + hi) / 2;
    (passes(mid) == atLo ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

double share(double from, double to) { return std::clamp((to - from) / 80.0, 0.0, 1.0); }

// The interval must hold the analytic yield and be narrow enough to tell it from one off by a
// tenth: its width is the sampling's (Wilson, about ±0.03 at 1000 samples) plus, per flux limit,
// the samples the tracer's noise leaves undecided (2 · 1.96 · 0.7 % of 200 lm over the 80 lm
// range: 0.07; the lamp has two limits).
void expectCovers(const YAML::Node& t, double expected, int limits, const std::string& what) {
  const double lo = t["yield_ci95"][0].as<double>(), hi = t["yield_ci95"][1].as<double>();
  EXPECT_LE(lo, expected) << what;
  EXPECT_GE(hi, expected) << what;
  EXPECT_LT(hi - lo, 0.06 + 0.07 * limits) << what << ": wider than its sampling and noise make it";
}

TEST(LampTolerance, EachFunctionsYieldAndTheLampsAreTheAnalyticFluxShares) {
  const auto dir = testing::testDir("lamp_tolerance");
  const std::string path = testing::writeText(dir / "lamp.yaml", kScene);
  auto scene = loadScene(path);
  ASSERT_TRUE(scene.ok()) << scene.error().toString();
  auto stop = loadRegulation({"UN-R148", "stop", "S1", "red"}, defaultRegulationsDir());
  auto tail = loadRegulation({"UN-R148", "rear_position", "R1", "red"}, defaultRegulationsDir());
  ASSERT_TRUE(stop.ok() && tail.ok());
  const double stopFrom = flip(*stop, *scene, 1, 150, 230), tailTo = flip(*tail, *scene, 0.25, 150, 230);
  ASSERT_LT(stopFrom, tailTo) << "the test needs the two limits inside the flux range, in this order";

  const auto r = testing::runLampyris("tolerance " + path + " --min-yield 0 --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const YAML::Node t = YAML::LoadFile((dir / "out" / "tolerance.json").string());
  ASSERT_EQ(t["functions"].size(), 2u);
  EXPECT_EQ(t["functions"][0]["name"].as<std::string>(), "stop");
  expectCovers(t["functions"][0], share(stopFrom, 230), 1, "stop");
  expectCovers(t["functions"][1], share(150, tailTo), 1, "tail");
  expectCovers(t, share(stopFrom, tailTo), 2, "the lamp");
  EXPECT_EQ(t["passed"].as<long>() + t["failed"].as<long>() + t["undecided"].as<long>(), 1000);
  const YAML::Node report = YAML::LoadFile((dir / "out" / "report.json").string());
  EXPECT_EQ(report["functions"].size(), 2u) << "the nominal lamp's report, every function";
}

}  // namespace
}  // namespace lampyris
