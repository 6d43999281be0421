// `lampyris evaluate` on a `functions:` scene (DESIGN.md section 9) of bare Lambertian LEDs,
// whose far fields are known exactly (I = Φ/π · cos θ):
// - the UN R148 4.8.3.5 stop / position ratio passes just above 5:1 and fails just below, both
//   with shared LEDs (the ratio is exact: D = (1 − 5f)·I has one sign everywhere), and with a
//   stop and a tail on LEDs of their own (7:1 passes, 3.5:1 fails, decided through the noise of
//   the difference of two correlated far fields at 95 %);
// - the night condition, the "D" lamps and the ratio leave *Not checked* when the scene gives
//   them, and stay there for a single-function scene; a "D" lamp with one lamp failed is judged
//   on the minima only, so a lamp that meets them only with both lit fails;
// - exit 0 only when every function and ratio passes.
// Seeds fixed (3); 6 passes of 100 000 photons.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>

#include "cli.h"
#include "test_dir.h"

namespace lampyris {
namespace {

namespace fs = std::filesystem;

std::string led(const std::string& name, double xMm, double fluxLm) {
  return "  - {name: " + name + ", type: led, position: [" + std::to_string(xMm) +
         ", 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [1, 1], flux_lm: " + std::to_string(fluxLm) +
         ", distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}\n";
}

std::string scene(const std::string& sources, const std::string& rest, long photons = 100000) {
  return "version: 1\nsources:\n" + sources +
         "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-45, 80, 5], v_deg: [-15, 15, 5], "
         "convention: vertical_polar}\n" +
         rest + "trace: {seed: 3, photons_per_pass: " + std::to_string(photons) +
         ", min_passes: 6, max_passes: 6, target_noise: 1e-9}\n";
}

std::string function(const std::string& name, const std::string& regulation, const std::string& sources,
                     const std::string& extra = "") {
  return "  - name: " + name + "\n    regulation: {standard: UN-R148, " + regulation + "}\n    sources: {" + sources +
         "}\n" + extra;
}

std::string factorText(double f) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", f);
  return text;
}

const std::string kStop = "function: stop, category: S1";
const std::string kTail = "function: rear_position, category: R1";

struct Evaluated {
  int exitCode = -1;
  YAML::Node report;
  std::string out;
};

Evaluated evaluate(const fs::path& dir, const std::string& name, const std::string& text) {
  const std::string file = testing::writeText(dir / (name + ".yaml"), text);
  const auto r = testing::runLampyris("evaluate " + file + " --out " + (dir / name).string(), dir);
  Evaluated e{r.exitCode, {}, r.out};
  if (fs::exists(dir / name / "report.json")) e.report = YAML::LoadFile((dir / name / "report.json").string());
  EXPECT_TRUE(e.report) << name << ": " << r.err;
  return e;
}

YAML::Node ratio(const Evaluated& e) {
  if (!e.report || !e.report["ratios"] || e.report["ratios"].size() != 1) return {};
  return e.report["ratios"][0];
}

// 300 lm: the stop's H-V is 300/π = 95 cd (60 … 260); a tail at f ≈ 0.2 is 19 cd, above R1's 17
// cd maximum, so the tail is judged as R2 by day (4 … 42 cd), where only the ratio is at stake.
const std::string kTailDay = "function: rear_position, category: R2, condition: day";

TEST(LampEvaluate, SharedLedsRatioPassesAboveFiveToOneAndFailsBelow) {
  const auto dir = testing::testDir("lamp_evaluate_shared");
  auto lamp = [&](double tailFactor) {
    return scene(led("led1", 0, 300), "functions:\n" + function("stop", kStop, "led1: 1") +
                                          function("tail", kTailDay, "led1: " + factorText(tailFactor)));
  };
  const Evaluated above = evaluate(dir, "above", lamp(1 / 5.1)), below = evaluate(dir, "below", lamp(1 / 4.9));
  ASSERT_TRUE(ratio(above) && ratio(below));
  EXPECT_EQ(ratio(above)["verdict"].as<std::string>(), "pass");
  EXPECT_NEAR(ratio(above)["ratio"].as<double>(), 5.1, 1e-6) << "one tally: the ratio is the factors', exactly";
  EXPECT_EQ(ratio(above)["directions"].as<int>(), 5 * 3) << "the bins in ±10° H, ±5° V";
  EXPECT_EQ(ratio(below)["verdict"].as<std::string>(), "fail");
  EXPECT_EQ(ratio(below)["failed"].as<int>(), 15);
  EXPECT_EQ(above.report["verdict"].as<std::string>(), "pass");
  EXPECT_EQ(above.exitCode, 0);
  EXPECT_EQ(below.report["verdict"].as<std::string>(), "fail");
  EXPECT_EQ(below.exitCode, 1) << "every function passes, the ratio does not";
  for (const auto& f : below.report["functions"]) EXPECT_EQ(f["verdict"].as<std::string>(), "pass");
}

TEST(LampEvaluate, OwnLedsRatioIsDecidedThroughTheNoiseOfTheDifference) {
  const auto dir = testing::testDir("lamp_evaluate_own");
  auto lamp = [&](double stopLm) {
    return scene(led("stopled", 0, stopLm) + led("tailled", 0, 40),
                 "functions:\n" + function("stop", kStop, "stopled: 1") + function("tail", kTail, "tailled: 1"),
                 400000);
  };
  const Evaluated above = evaluate(dir, "above", lamp(7 * 40)), below = evaluate(dir, "below", lamp(3.5 * 40));
  ASSERT_TRUE(ratio(above) && ratio(below));
  EXPECT_EQ(ratio(above)["verdict"].as<std::string>(), "pass");
  // The worst of 15 directions, within 4 standard errors of the tail's noise (about 4 % a bin).
  EXPECT_NEAR(ratio(above)["ratio"].as<double>(), 7, 7 * 0.16);
  EXPECT_GT(ratio(above)["margin_half_width"].as<double>(), 0) << "two tallies: the ratio has noise";
  EXPECT_EQ(ratio(below)["verdict"].as<std::string>(), "fail");
  EXPECT_EQ(below.exitCode, 1);
}

std::vector<std::string> notChecked(const YAML::Node& function) {
  std::vector<std::string> rules;
  for (const auto& n : function["not_checked"]) rules.push_back(n["rule"].as<std::string>());
  return rules;
}

bool mentions(const std::vector<std::string>& rules, const std::string& what) {
  for (const auto& r : rules)
    if (r.find(what) != std::string::npos) return true;
  return false;
}

TEST(LampEvaluate, NotCheckedDropsWhatTheScenesFunctionsGive) {
  const auto dir = testing::testDir("lamp_evaluate_not_checked");
  // Two "D" lamps of 250 lm each: the stop S2 by day (both at 1: 159 cd at H-V, 80 cd with one
  // failed, 60 … 365 cd) and at night (0.5: 80 cd, under S1's 260 cd), the tail at 0.08 (12.7 cd).
  const std::string sources = led("upper", 0, 250) + led("lower", 10, 250);
  const std::string dLamps = "    d_lamps: [upper, lower]\n";
  const Evaluated lamp = evaluate(
      dir, "lamp",
      scene(sources, "functions:\n" +
                         function("stop_day", "function: stop, category: S2, condition: day, marked_d: true",
                                  "\"*\": 1", dLamps) +
                         function("stop_night", "function: stop, category: S2, condition: night", "\"*\": 0.5") +
                         function("tail", kTail, "\"*\": 0.08")));
  const Evaluated single = evaluate(
      dir, "single", scene(sources, "regulation: {standard: UN-R148, function: stop, category: S2, marked_d: true}\n"));
  ASSERT_TRUE(lamp.report && single.report);
  const auto stopDay = notChecked(lamp.report["functions"][0]);
  const auto alone = notChecked(single.report);
  for (const char* rule : {"ratio 5:1", "night maximum", "either lamp failed"}) {
    EXPECT_TRUE(mentions(alone, rule)) << rule << ": a single-function scene cannot check it";
    EXPECT_FALSE(mentions(stopDay, rule)) << rule << ": the lamp's functions give it";
  }
  EXPECT_FALSE(mentions(notChecked(lamp.report["functions"][2]), "ratio 5:1")) << "the tail is in the ratio";
  ASSERT_TRUE(lamp.report["functions"][0]["failed_lamps"]);
  EXPECT_EQ(lamp.report["functions"][0]["failed_lamps"].size(), 2u);
  EXPECT_EQ(lamp.report["verdict"].as<std::string>(), "pass") << lamp.out;
  EXPECT_EQ(lamp.exitCode, 0);
}

TEST(LampEvaluate, ADLampWithOneLampFailedIsJudgedOnTheMinima) {
  const auto dir = testing::testDir("lamp_evaluate_d_failed");
  // 250 lm: 80 cd at H-V lit, but 32 and 48 cd (under the 60 cd minimum) with one lamp failed.
  const Evaluated lamp =
      evaluate(dir, "lamp",
               scene(led("big", 0, 150) + led("small", 10, 100),
                     "functions:\n" + function("stop", "function: stop, category: S1, marked_d: true", "\"*\": 1",
                                               "    d_lamps: [big, small]\n")));
  ASSERT_TRUE(lamp.report);
  const YAML::Node stop = lamp.report["functions"][0];
  ASSERT_EQ(stop["failed_lamps"].size(), 2u);
  EXPECT_EQ(stop["failed_lamps"][0]["lamp"].as<std::string>(), "big");
  EXPECT_EQ(stop["failed_lamps"][0]["verdict"].as<std::string>(), "fail");
  EXPECT_EQ(stop["verdict"].as<std::string>(), "fail");
  EXPECT_EQ(lamp.exitCode, 1);
}

}  // namespace
}  // namespace lampyris
