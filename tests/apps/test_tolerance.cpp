// The `tolerances:` keys and `lampyris tolerance` on one Lambertian LED
// whose flux bin straddles the UN R148 S1 stop lamp's H-V minimum gives the analytic yield (the
// share of the bin table above the critical flux) within its 95 % interval; bad keys exit 2 with
// file:line and no tolerance.json. Seeds fixed (tracer 3, tolerance samples 5); the interval's
// nominal coverage is 95 % on each side, at these seeds a deterministic outcome.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <thread>

#include "bad_tolerances.h"
#include "cli.h"
#include "lambertian_grid.h"
#include "lampyris/core/cie.h"
#include "lampyris/regulation/checker.h"
#include "lampyris/scene/scene.h"
#include "test_dir.h"

namespace lampyris {

namespace fs = std::filesystem;

namespace {

using namespace lampyris::regulation;

// One Lambertian LED looking along the detector's axis, red (625 nm), with the regulation and
// `tolerances` given (190 lm: near the S1 stop lamp's H-V minimum).
std::string ledScene(const std::string& tolerances, long photons = 2'000'000, long passes = 10, double fluxLm = 190) {
  return R"(version: 1
sources:
  - {name: led1, type: led, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [1, 1],
     flux_lm: )" +
         std::to_string(fluxLm) + R"(, distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-45, 45, 5], v_deg: [-15, 15, 5], convention: vertical_polar}
regulation: {standard: UN-R148, function: stop, category: S1, color: red}
trace: {seed: 3, photons_per_pass: )" +
         std::to_string(photons) + ", min_passes: " + std::to_string(passes) +
         ", max_passes: " + std::to_string(passes) + ", target_noise: 1e-9, max_seconds: 1e9}\n" + tolerances;
}

// The smallest flux that meets every point minimum and group total, I ∝ Φ.
double criticalFlux(const Scene& scene, const Regulation& reg) {
  const IntensityGrid unit = testing::lambertianGrid(scene, 1);
  auto at = [&](const HV& hv) {
    int ih = 0, iv = 0;
    EXPECT_TRUE(binCentredOn(unit, hv, ih, iv));
    return unit.intensity(ih, iv);
  };
  double phi = 0;
  for (const auto& p : reg.points) phi = std::max(phi, p.minCd / at(p.at));
  for (const auto& g : reg.groups) {
    double sum = 0;
    for (int i : g.points) sum += at(reg.points[size_t(i)].at);
    phi = std::max(phi, g.minTotalCd / sum);
  }
  return phi;
}

}  // namespace

TEST(Tolerance, FluxBinsStraddlingTheHVMinimumGiveTheAnalyticYield) {
  const auto dir = testing::testDir("tolerance_flux_bins");
  const std::string base = testing::writeText(dir / "base.yaml", ledScene(""));
  auto scene = loadScene(base);
  ASSERT_TRUE(scene.ok()) << scene.error().toString();
  auto reg = loadRegulation({"UN-R148", "stop", "S1", "red"}, defaultRegulationsDir());
  ASSERT_TRUE(reg.ok()) << reg.error().toString();
  const double phiC = criticalFlux(*scene, *reg);
  // The critical flux is the whole story: just above it the exact lamp passes, just below fails
  // (no maximum, rule or colour binds in this flux range).
  EXPECT_EQ(check(*reg, testing::lambertianGrid(*scene, phiC * 1.0001))->verdict, Verdict::Pass);
  EXPECT_EQ(check(*reg, testing::lambertianGrid(*scene, phiC * 0.9999))->verdict, Verdict::Fail);
  EXPECT_EQ(check(*reg, testing::lambertianGrid(*scene, 1.4 * phiC))->verdict, Verdict::Pass);

  // Three bins: the middle one [0.9, 1.1]·Φc straddles it; analytic yield 0.3 + 0.5 · 0.5.
  char bins[256];
  std::snprintf(bins, sizeof bins,
                "tolerances:\n  samples: 2000\n  seed: 5\n  sources:\n    led1:\n      flux_lm: {bins: [{lm: [%.6f, "
                "%.6f], share: 0.2}, {lm: [%.6f, %.6f], share: 0.5}, {lm: [%.6f, %.6f], share: 0.3}]}\n",
                0.7 * phiC, 0.9 * phiC, 0.9 * phiC, 1.1 * phiC, 1.1 * phiC, 1.3 * phiC);
  const double expected = 0.3 + 0.5 * 0.5;
  const std::string path = testing::writeText(dir / "scene.yaml", ledScene(bins));
  const auto r = testing::runLampyris("tolerance " + path + " --min-yield 0.5 --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;  // the lower bound is above 0.5
  const YAML::Node t = YAML::LoadFile((dir / "out" / "tolerance.json").string());
  EXPECT_EQ(t["samples"].as<long>(), 2000);
  const double lo = t["yield_ci95"][0].as<double>(), hi = t["yield_ci95"][1].as<double>();
  EXPECT_LE(lo, expected) << r.out;
  EXPECT_GE(hi, expected) << r.out;
  // Narrow enough to tell the analytic 0.55 from a yield off by a tenth (sampling ±0.022, and
  // the samples within the tracer's noise of the critical flux, about 4 %).
  EXPECT_LT(hi - lo, 0.1) << "an interval this wide would contain any answer: " << r.out;
  EXPECT_EQ(t["passed"].as<long>() + t["failed"].as<long>() + t["undecided"].as<long>(), 2000);
  EXPECT_GT(t["undecided"].as<long>(), 0) << "samples at the critical flux are within the tracer's noise";
  EXPECT_EQ(t["first_to_fail"].as<std::string>(), "H-V");
  // The H-V intensity is Φ·I(Φc)/Φc with I(Φc) its minimum: its quantiles are the bin table's
  // (5 %: 0.75 Φc in the first bin, 50 %: 1.02 Φc in the second, 95 %: 1.2667 Φc in the third),
  // within 2 % (sampling and the tracer's noise, each about 0.5 %).
  bool seen = false;
  for (const auto& p : t["points"]) {
    if (p["name"].as<std::string>() != "H-V") continue;
    seen = true;
    const double minCd = p["min_cd"].as<double>();
    EXPECT_NEAR(p["p05_cd"].as<double>(), 0.75 * minCd, 0.02 * minCd);
    EXPECT_NEAR(p["p50_cd"].as<double>(), 1.02 * minCd, 0.02 * minCd);
    EXPECT_NEAR(p["p95_cd"].as<double>(), 1.2667 * minCd, 0.02 * minCd);
    EXPECT_GT(p["pass_fraction"].as<double>(), 0.5);
    EXPECT_LT(p["pass_fraction"].as<double>(), 0.6);
  }
  EXPECT_TRUE(seen) << "no H-V point in tolerance.json";
  ASSERT_GE(t["sensitivity"].size(), 1u);
  EXPECT_EQ(t["sensitivity"][0]["ranked"][0]["variable"].as<std::string>(), "led1 flux_lm");
  EXPECT_GT(t["sensitivity"][0]["ranked"][0]["effect_cd"].as<double>(), 0);
}

// A colour bin straddling UN R48's red/yellow line y = 0.335: a parallelogram of constant width
// in x from y 0.325 to 0.345 (all of it inside the purple line x + y ≥ 0.98), so half of its
// area is red. A bright LED passes every intensity: the yield is the colour's share, 0.5.
TEST(Tolerance, ColourBinStraddlingTheRedBoundaryGivesItsAreaShare) {
  const auto dir = testing::testDir("tolerance_colour_bin");
  const std::string tolerances =
      "tolerances:\n  samples: 1000\n  seed: 5\n  sources:\n    led1:\n      chromaticity: {quad: [[0.660, 0.325], "
      "[0.670, 0.325], [0.650, 0.345], [0.640, 0.345]]}\n";
  const std::string path = testing::writeText(dir / "scene.yaml", ledScene(tolerances, 200000, 4, 400));
  const auto r = testing::runLampyris("tolerance " + path + " --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.exitCode, 1) << r.out << r.err;  // the yield is far below 0.99
  const YAML::Node t = YAML::LoadFile((dir / "out" / "tolerance.json").string());
  const double lo = t["yield_ci95"][0].as<double>(), hi = t["yield_ci95"][1].as<double>();
  EXPECT_LE(lo, 0.5) << r.out;
  EXPECT_GE(hi, 0.5) << r.out;
  EXPECT_LT(hi - lo, 0.1) << r.out;
  EXPECT_EQ(t["first_to_fail"].as<std::string>(), "colour");
  for (const auto& p : t["points"]) EXPECT_EQ(p["pass_fraction"].as<double>(), 1) << p["name"].as<std::string>();
}

// Every wrong key of `tolerances` is refused with the scene's file:line, exit 2, and no output.
TEST(Tolerance, BadKeysExitTwoWithFileLineAndNoOutput) {
  const std::vector<testing::BadTolerance> cases = {
      {"tolerances:\n  sources:\n    led1:\n      flux_lumen: {uniform: [5, 6]}\n", ":12:", "did you mean 'flux_lm'"},
      {"tolerances:\n  sources:\n    led9:\n      flux_lm: {uniform: [5, 6]}\n", ":11:", "source 'led9'"},
      {"tolerances:\n  sources:\n    led1:\n      flux_lm: {uniform: [6, 5]}\n", ":12:", "0 < lo < hi"},
      {"tolerances:\n  sources:\n    led1:\n      flux_lm: {bins: [{lm: [5, 6], share: 0.5}, {lm: [6, 7], share: "
       "0.4}]}\n",
       ":12:", "summing to 0.9"},
      {"tolerances:\n  sources:\n    led1:\n      position_mm: {normal_sigma: 5}\n", ":12:", "4 sigma within ±10"},
      {"tolerances:\n  sources:\n    led1:\n      tilt_deg: {uniform: [-20, 1]}\n", ":12:", "−10 ≤ lo < hi ≤ 10"},
      {"tolerances:\n  parts:\n    Lens*:\n      translate_mm: {normal_sigma: 0.1}\n",
       ":11:", "expected a name or glob matching a part (the scene has no parts)"},
      {"tolerances:\n  materials:\n    al:\n      reflectance: {uniform: [0.8, 0.9]}\n", ":11:", "material 'al'"},
      {"tolerances:\n  sources:\n    led1:\n      chromaticity: {quad: [[0.68, 0.30], [0.70, 0.30], [0.68, 0.28], "
       "[0.70, 0.28]]}\n",
       ":12:", "not convex"},
      {"tolerances:\n  samples: 0\n", ":10:", "samples 0"},
  };
  testing::expectRefused(cases, [](const std::string& t) { return ledScene(t, 1000, 2); });
}

}  // namespace lampyris

namespace lampyris {

namespace {

// Whether process `pid` catches SIGINT (its SigCgt mask in /proc), i.e. the run is under way.
bool catchesSigint(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (SIGINT - 1)) & 1;
  return false;
}

}  // namespace

// Ctrl-C stops `tolerance` as it stops `run`: the nominal far field ends after its current pass,
// one line on stderr says where, nothing is written (no checkpoint to resume from) and the exit
// code is 130 (before, the signal killed the process).
TEST(Tolerance, CtrlCStopsTheNominalRunAndExits130) {
  const auto dir = testing::testDir("tolerance_sigint");
  const std::string tolerances =
      "tolerances:\n  samples: 10\n  seed: 5\n  sources:\n    led1:\n      flux_lm: {uniform: [180, 200]}\n";
  const std::string scene = testing::writeText(dir / "scene.yaml", ledScene(tolerances, 20000, 1'000'000));
  const fs::path out = dir / "out", err = dir / "bg_stderr.txt";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(e, 2);
    ::execl(LAMPYRIS_EXE, LAMPYRIS_EXE, "tolerance", scene.c_str(), "--threads", "1", "--out", out.c_str(), nullptr);
    ::_exit(127);
  }
  ASSERT_GT(pid, 0);
  bool caught = false;
  for (int i = 0; i < 18000 && !caught; ++i) {  // 3 minutes at most on a loaded machine
    caught = catchesSigint(pid);
    if (!caught) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::string stderrText = testing::slurp(err);
  ASSERT_TRUE(caught) << stderrText;
  ASSERT_TRUE(WIFEXITED(status)) << "SIGINT killed tolerance instead of stopping it";
  testing::failIfSanitizerStopped(WEXITSTATUS(status), "lampyris tolerance (SIGINT)", stderrText);
  EXPECT_EQ(WEXITSTATUS(status), 130) << stderrText;
  EXPECT_EQ(stderrText.rfind("lampyris: interrupted in the far field after pass ", 0), 0u) << stderrText;
  EXPECT_FALSE(fs::exists(out / "tolerance.json"));
}

}  // namespace lampyris
