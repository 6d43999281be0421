// `lampyris compare MEASURED RESULTS_DIR --out DIR` (docs/cli.md, "compare") on a Lambertian LED
// evaluated against UN R148 stop S1: the run's own intensity.ies against its results gives ratio 1
// in every lit bin and the same verdicts; a file with one region scaled by 0.7 shows 1/0.7 in that
// region's bins and points and 1 elsewhere; a turned file is read at the turned angles; the run's
// own intensity.ldt holds the grid's values on the axes; bad input exits 2 with file:line.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "cli.h"
#include "lampyris/photometry/eulumdat.h"
#include "lampyris/photometry/ies.h"
#include "test_dir.h"

namespace lampyris {

namespace {

namespace fs = std::filesystem;

// 250 lm Lambertian: about 80 cd on the axis, every UN R148 S1 point passes with a wide margin.
const char* kScene =
    "version: 1\ngeometry: []\nmaterials: {}\n"
    "sources:\n  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [1, 1], flux_lm: 250,\n"
    "     distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}\n"
    "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], right: [1, 0, 0], h_deg: [-45, 45, 5], v_deg: [-15, 15, "
    "5]}\n"
    "regulation: {standard: UN-R148, function: stop, category: S1, color: red}\n"
    "trace: {photons_per_pass: 100000, min_passes: 2, max_passes: 4, max_seconds: 60}\n";

// intensity.csv is written with 10 significant digits, the IES file with the shortest exact
// decimals: the same value read from both agrees to a few parts in 1e10.
constexpr double kTextPrecision = 1e-8;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// One evaluate run shared by the tests (about 0.2 s).
struct Evaluated {
  fs::path dir, results;
};

const Evaluated& evaluated() {
  static const Evaluated e = [] {
    // One folder per process: ctest runs these tests in parallel processes, each evaluating once.
    Evaluated r{testing::testDir("compare_shared_" + std::to_string(::getpid())), {}};
    r.results = r.dir / "results";
    const std::string scene = testing::writeText(r.dir / "lamp.yaml", kScene);
    const auto run = testing::runLampyris("evaluate " + scene + " --seed 7 --out " + r.results.string(), r.dir);
    EXPECT_EQ(run.exitCode, 0) << run.out << run.err;  // passes
    return r;
  }();
  return e;
}

YAML::Node compare(const std::string& measured, const fs::path& out, const std::string& extra = "") {
  const auto r = testing::runLampyris(
      "compare " + measured + " " + evaluated().results.string() + " --out " + out.string() + " " + extra,
      out.parent_path());
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_TRUE(fs::exists(out / "compare.html"));
  return YAML::LoadFile((out / "compare.json").string());
}

// Every bin of the map as (h, v, ratio).
template <typename F>
void forEachBin(const YAML::Node& c, F f) {
  const YAML::Node m = c["ratio_map"];
  const double h0 = m["h_deg"]["start"].as<double>(), hs = m["h_deg"]["step"].as<double>();
  const double v0 = m["v_deg"]["start"].as<double>(), vs = m["v_deg"]["step"].as<double>();
  for (size_t iv = 0; iv < m["ratio"].size(); ++iv)
    for (size_t ih = 0; ih < m["ratio"][iv].size(); ++ih) {
      const YAML::Node r = m["ratio"][iv][ih];
      f(h0 + double(ih) * hs, v0 + double(iv) * vs, r.IsNull() ? kNan : r.as<double>());
    }
}

std::string verdictFromLimits(const YAML::Node& p) {  // a measurement has no noise: always decided
  const double cd = p["measured_cd"].as<double>(), lo = p["min_cd"].as<double>();
  const bool belowMax = p["max_cd"].IsNull() || cd <= p["max_cd"].as<double>();
  return cd >= lo && belowMax ? "pass" : "fail";
}

}  // namespace

TEST(Compare, OwnIesGivesRatioOneInEveryLitBinAndTheSameVerdicts) {
  const auto& e = evaluated();
  const auto out = testing::testDir("compare_own_ies");
  const YAML::Node c = compare((e.results / "intensity.ies").string(), out / "c");
  int lit = 0;
  forEachBin(c, [&](double h, double v, double r) {
    ASSERT_TRUE(std::isfinite(r)) << "H " << h << " V " << v;  // a Lambertian lights all of ±45 deg
    EXPECT_NEAR(r, 1, kTextPrecision) << "H " << h << " V " << v;
    ++lit;
  });
  EXPECT_EQ(lit, 19 * 7);
  EXPECT_EQ(c["ratio_map"]["lit_bins"].as<int>(), lit);
  // Both sides' verdicts, and the simulated side's the same as evaluate's report.json.
  const YAML::Node report = YAML::LoadFile((e.results / "report.json").string());
  std::map<std::string, YAML::Node> reported;
  for (size_t i = 0; i < report["points"].size(); ++i)
    reported[report["points"][i]["name"].as<std::string>()] = report["points"][i];
  ASSERT_EQ(c["points"].size(), report["points"].size());
  for (const auto& p : c["points"]) {
    const std::string name = p["name"].as<std::string>();
    EXPECT_EQ(p["measured_verdict"].as<std::string>(), p["simulated_verdict"].as<std::string>()) << name;
    EXPECT_EQ(p["simulated_verdict"].as<std::string>(), reported[name]["verdict"].as<std::string>()) << name;
    EXPECT_NEAR(p["simulated_cd"].as<double>(), reported[name]["value_cd"].as<double>(),
                kTextPrecision * p["simulated_cd"].as<double>())
        << name;
    EXPECT_NEAR(p["ratio"].as<double>(), 1, kTextPrecision) << name;
  }
  EXPECT_EQ(c["verdict"]["measured"].as<std::string>(), "pass");
  EXPECT_EQ(c["verdict"]["simulated"].as<std::string>(), report["verdict"].as<std::string>());
  // The flux in the grid, against the run's own energy account of the light that reached it.
  const double intoGrid =
      YAML::LoadFile((e.results / "run.json").string())["energy_lm_per_pass"]["escaped_into_grid"].as<double>();
  EXPECT_NEAR(c["flux_lm"]["simulated_in_grid"].as<double>(), intoGrid, 1e-6 * intoGrid);
  EXPECT_NEAR(c["flux_lm"]["measured_in_grid"].as<double>(), intoGrid, 1e-6 * intoGrid);
  EXPECT_NE(c["alignment"]["text"].as<std::string>().find("measured axis (H 0, V 0) is at simulated H +0, V +0"),
            std::string::npos);
  const std::string html = testing::slurp(out / "c" / "compare.html");
  for (const char* id : {"id='isocandela-measured'", "id='isocandela-simulated'", "id='ratio-map'", "id='points'"})
    EXPECT_NE(html.find(id), std::string::npos) << id;
}

TEST(Compare, PerturbedRegionIsFoundAtItsBinsAndPoints) {
  const auto& e = evaluated();
  const auto out = testing::testDir("compare_perturbed");
  // The measured lamp's centre row H -5 … 5, V 0 at 0.7 of the simulation (type A, own angles).
  auto table = readIes((e.results / "intensity.ies").string());
  ASSERT_TRUE(table.ok()) << table.error().toString();
  auto inRegion = [](double h, double v) { return std::abs(h) <= 5 && v == 0; };
  for (size_t ih = 0; ih < table->horizontalDeg.size(); ++ih)
    for (size_t iv = 0; iv < table->verticalDeg.size(); ++iv)
      if (inRegion(table->horizontalDeg[ih], table->verticalDeg[iv])) table->candela[table->index(ih, iv)] *= 0.7;
  const std::string perturbed = testing::writeText(out / "perturbed.ies", writeIes(*table, IesWriteOptions{}));
  const YAML::Node c = compare(perturbed, out / "c");
  int scaled = 0;
  forEachBin(c, [&](double h, double v, double r) {
    EXPECT_NEAR(r, inRegion(h, v) ? 1 / 0.7 : 1.0, kTextPrecision * 2) << "H " << h << " V " << v;
    scaled += inRegion(h, v);
  });
  EXPECT_EQ(scaled, 3);
  int differing = 0;
  for (const auto& p : c["points"]) {
    const std::string name = p["name"].as<std::string>();
    const bool there = inRegion(p["h_deg"].as<double>(), p["v_deg"].as<double>());
    EXPECT_NEAR(p["ratio"].as<double>(), there ? 1 / 0.7 : 1.0, kTextPrecision * 2) << name;
    EXPECT_NEAR(p["measured_cd"].as<double>(), (there ? 0.7 : 1.0) * p["simulated_cd"].as<double>(),
                kTextPrecision * p["simulated_cd"].as<double>())
        << name;
    EXPECT_EQ(p["measured_verdict"].as<std::string>(), verdictFromLimits(p)) << name;
    if (!there) {
      EXPECT_EQ(p["measured_verdict"].as<std::string>(), p["simulated_verdict"].as<std::string>()) << name;
    }
    differing += p["measured_verdict"].as<std::string>() != p["simulated_verdict"].as<std::string>();
  }
  // H-V needs 60 cd: 0.7 of the Lambertian's 250/pi = 80 cd is 56 cd, well below even with the
  // run's few-percent noise, so at least that point's verdicts differ.
  EXPECT_GE(differing, 1);
  EXPECT_EQ(c["verdict"]["measured"].as<std::string>(), "fail");
}

TEST(Compare, RotateHReadsTheMeasuredFileAtTheTurnedAngles) {
  const auto& e = evaluated();
  const auto out = testing::testDir("compare_rotated");
  const YAML::Node c = compare((e.results / "intensity.ies").string(), out / "c", "--rotate-h 5");
  // Turned 5 deg toward +H, the measured value at simulated (H, V) is the file's at (H - 5, V),
  // which is the simulation's own: the ratio is I(H, V) / I(H - 5, V) of intensity.csv. At
  // H = -45 the file has no angle -50: measured 0, no ratio.
  auto grid = readIntensityCsv((e.results / "intensity.csv").string(), AngleConvention::VerticalPolar);
  ASSERT_TRUE(grid.ok()) << grid.error().toString();
  int checked = 0;
  forEachBin(c, [&](double h, double v, double r) {
    const int ih = grid->h.binOf(h), iv = grid->v.binOf(v), from = grid->h.binOf(h - 5);
    if (from < 0) {
      EXPECT_TRUE(std::isnan(r)) << "H " << h << " V " << v;
      return;
    }
    EXPECT_NEAR(r, grid->intensity(ih, iv) / grid->intensity(from, iv), 2 * kTextPrecision) << "H " << h << " V " << v;
    ++checked;
  });
  EXPECT_EQ(checked, 18 * 7);
  EXPECT_NE(c["alignment"]["text"].as<std::string>().find("measured axis (H 0, V 0) is at simulated H +5, V +0"),
            std::string::npos)
      << c["alignment"]["text"].as<std::string>();
  EXPECT_DOUBLE_EQ(c["alignment"]["rotate_h_deg"].as<double>(), 5);
}

TEST(Compare, RotateVTiltsTheMeasuredAxisUp) {
  const auto& e = evaluated();
  const auto out = testing::testDir("compare_tilted");
  const YAML::Node c = compare((e.results / "intensity.ies").string(), out / "c", "--rotate-v 5");
  // Tilted 5 deg about the right axis, the meridian H = 0 turns into itself: the measured value
  // at simulated (0, V) is the file's at (0, V - 5), read through the direction (not the file's
  // own angles), so the ratio there is I(0, V) / I(0, V - 5) of intensity.csv.
  auto grid = readIntensityCsv((e.results / "intensity.csv").string(), AngleConvention::VerticalPolar);
  ASSERT_TRUE(grid.ok()) << grid.error().toString();
  int checked = 0;
  forEachBin(c, [&](double h, double v, double r) {
    if (h != 0) return;
    const int ih = grid->h.binOf(0), iv = grid->v.binOf(v), from = grid->v.binOf(v - 5);
    if (from < 0) return;  // below V = -15 the file has no angle
    EXPECT_NEAR(r, grid->intensity(ih, iv) / grid->intensity(ih, from), 1e-9) << "V " << v;
    ++checked;
  });
  EXPECT_EQ(checked, 6);
  EXPECT_NE(c["alignment"]["text"].as<std::string>().find("measured axis (H 0, V 0) is at simulated H +0, V +5"),
            std::string::npos)
      << c["alignment"]["text"].as<std::string>();
}

TEST(Compare, RunsOwnLdtHoldsTheGridOnTheAxes) {
  const auto& e = evaluated();
  ASSERT_TRUE(fs::exists(e.results / "intensity.ldt"));
  const auto out = testing::testDir("compare_own_ldt");
  const YAML::Node c = compare((e.results / "intensity.ldt").string(), out / "c");
  // intensity.ldt is a C-gamma resampling (eulumdat_grid.h); on the half-planes C 0, 90, 180, 270
  // its nodes are the grid's points, so the test points on the H and V axes come back exactly.
  int onAxes = 0;
  for (const auto& p : c["points"])
    if (p["h_deg"].as<double>() == 0 || p["v_deg"].as<double>() == 0) {
      EXPECT_NEAR(p["ratio"].as<double>(), 1, kTextPrecision) << p["name"].as<std::string>();
      ++onAxes;
    }
  EXPECT_GE(onAxes, 7);  // H-10L … H-10R and 5U-V, 5D-V
}

// With `functions:`, run writes intensity_<f>.ldt beside intensity_<f>.ies; its gamma = 0 node is
// the lamp axis, the function grid's point H 0, V 0. A lamp report names no single regulation:
// compare refuses it.
TEST(Compare, FunctionsGetTheirLdtAndALampReportIsRefused) {
  const auto dir = testing::testDir("compare_functions");
  const std::string led =
      ", position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [1, 1], distribution: "
      "lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}\n";
  const std::string scene = testing::writeText(
      dir / "lamp.yaml",
      "version: 1\nsources:\n  - {name: stopled, flux_lm: 300" + led + "  - {name: tailled, flux_lm: 60" + led +
          "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-45, 80, 5], v_deg: [-15, 15, 5]}\n"
          "functions:\n  - name: stop\n    regulation: {standard: UN-R148, function: stop, category: S1}\n"
          "    sources: {stopled: 1}\n  - name: tail\n    regulation: {standard: UN-R148, function: rear_position, "
          "category: R1}\n    sources: {tailled: 1}\n"
          "trace: {seed: 3, photons_per_pass: 50000, min_passes: 2, max_passes: 2}\n");
  const auto run = testing::runLampyris("evaluate " + scene + " --out " + (dir / "out").string(), dir);
  ASSERT_TRUE(run.exitCode == 0 || run.exitCode == 1) << run.out << run.err;
  for (const std::string f : {"stop", "tail"}) {
    const auto ldt = readEulumdat((dir / "out" / ("intensity_" + f + ".ldt")).string());
    ASSERT_TRUE(ldt.ok()) << ldt.error().toString();
    auto grid = readIntensityCsv((dir / "out" / ("intensity_" + f + ".csv")).string(), AngleConvention::VerticalPolar);
    ASSERT_TRUE(grid.ok()) << grid.error().toString();
    const double axis = grid->intensity(grid->h.binOf(0), grid->v.binOf(0));
    EXPECT_NEAR(ldt->intensityAt(0, 0), axis, kTextPrecision * axis) << f;
  }
  const auto r = testing::runLampyris("compare " + (dir / "out" / "intensity_stop.ies").string() + " " +
                                          (dir / "out").string() + " --out " + (dir / "c").string(),
                                      dir);
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("report.json:1: found a lamp report of 2 functions"), std::string::npos) << r.err;
}

TEST(Compare, BadInputExitsTwoWithFileAndLine) {
  const auto& e = evaluated();
  const auto dir = testing::testDir("compare_bad");
  const std::string ies = (e.results / "intensity.ies").string(), results = e.results.string();
  const std::string bad = testing::writeText(dir / "bad.ies", "IES:LM-63-2019\nTILT=NONE\n1 -1 1 three 2 3 2 0 0 0\n");
  struct Case {
    std::string args, needle;
  };
  const std::vector<Case> cases = {
      {bad + " " + results + " --out " + (dir / "o1").string(), "bad.ies:3"},
      {ies + " " + (dir / "nowhere").string() + " --out " + (dir / "o2").string(), "report.json"},
      {(dir / "bad.txt").string() + " " + results + " --out " + (dir / "o3").string(), "expected a measured file"},
      {ies + " " + results + " --out " + (dir / "o4").string() + " --rotate-h east", "--rotate-h"},
      {ies + " " + results, "no --out"},
  };
  for (const auto& k : cases) {
    const auto r = testing::runLampyris("compare " + k.args, dir);
    EXPECT_EQ(r.exitCode, 2) << k.args << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(k.needle), std::string::npos) << k.args << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  }
  for (const char* o : {"o1", "o2", "o3", "o4"}) EXPECT_FALSE(fs::exists(dir / o / "compare.json")) << o;
}

}  // namespace lampyris
