// Acceptance 6: a measured IES file checked with `lampyris check --ies` gives the same verdicts
// as the same table checked as a simulation result (`--results DIR` with its intensity.csv);
// `--ies ... --results DIR` compares the two point by point; exit codes 0 / 1 / 2.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "../support/sanitizer_exit.h"
#include "grid_maker.h"
#include "lampyris/core/text.h"
#include "lampyris/photometry/ies.h"
#include "lampyris/regulation/checker.h"

namespace lampyris::regulation {
namespace {

namespace fs = std::filesystem;

struct Exit {
  int code = -1;
  std::string err;
};

Exit lampyris(const std::string& args, const fs::path& dir) {
  const std::string err = (dir / "stderr.txt").string();
  const int status = std::system(
      (std::string(LAMPYRIS_EXE) + " " + args + " > '" + (dir / "stdout.txt").string() + "' 2> '" + err + "'").c_str());
  Exit e;
  e.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto text = readWholeFile(err);
  e.err = text.ok() ? *text : "";
  lampyris::testing::failIfSanitizerStopped(e.code, "lampyris " + args, e.err);
  return e;
}

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("lampyris_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Point verdicts, values and the lamp verdict of two report.json files agree.
void expectSameVerdicts(const fs::path& a, const fs::path& b) {
  const YAML::Node ra = YAML::LoadFile((a / "report.json").string()), rb = YAML::LoadFile((b / "report.json").string());
  EXPECT_EQ(ra["verdict"].as<std::string>(), rb["verdict"].as<std::string>());
  ASSERT_EQ(ra["points"].size(), rb["points"].size());
  for (size_t i = 0; i < ra["points"].size(); ++i) {
    const YAML::Node pa = ra["points"][i], pb = rb["points"][i];
    EXPECT_EQ(pa["h_deg"].as<double>(), pb["h_deg"].as<double>());
    EXPECT_EQ(pa["v_deg"].as<double>(), pb["v_deg"].as<double>());
    EXPECT_EQ(pa["verdict"].as<std::string>(), pb["verdict"].as<std::string>()) << pa["name"].as<std::string>();
    EXPECT_NEAR(pa["value_cd"].as<double>(), pb["value_cd"].as<double>(),
                1e-6 * std::abs(pa["value_cd"].as<double>()) + 1e-9);
  }
  ASSERT_EQ(ra["rules"].size(), rb["rules"].size());
  for (size_t i = 0; i < ra["rules"].size(); ++i)
    EXPECT_EQ(ra["rules"][i]["verdict"].as<std::string>(), rb["rules"][i]["verdict"].as<std::string>());
}

const std::string kStopS1 = " --standard UN-R148 --function stop --category S1 --color red";

// A hand-made S1 lamp with one failing point and one passing by 5 %, no chromaticity (an IES file
// carries none, so both routes see the same data).
IntensityGrid handMadeStopLamp(const Regulation& reg, bool failing) {
  IntensityGrid g = testing::passingGrid(reg, 0.69, 0.30);
  std::fill(g.X.begin(), g.X.end(), 0.0);
  std::fill(g.Z.begin(), g.Z.end(), 0.0);
  if (failing) testing::setValue(g, reg.points[2].at, 0.8 * reg.points[2].minCd);
  testing::setValue(g, reg.points[7].at, 1.05 * reg.points[7].minCd);
  return g;
}

TEST(CheckCommand, IesAndResultsGiveTheSameVerdicts) {
  const auto reg = loadRegulation({"UN-R148", "stop", "S1", "red"}, testing::dataDir()).value();
  for (bool failing : {true, false}) {
    const fs::path dir = freshDir(failing ? "fail" : "pass");
    fs::create_directories(dir / "sim");
    const IntensityGrid g = handMadeStopLamp(reg, failing);
    ASSERT_TRUE(writeFileAtomically((dir / "sim" / "intensity.csv").string(), intensityCsv(g)).ok());
    ASSERT_TRUE(writeFileAtomically((dir / "lamp.ies").string(), writeIesLm63_2019(g, "hand-made S1 lamp")).ok());
    const int expected = failing ? 1 : 0;
    const Exit m = lampyris(
        "check --ies '" + (dir / "lamp.ies").string() + "'" + kStopS1 + " --out '" + (dir / "m").string() + "'", dir);
    EXPECT_EQ(m.code, expected) << m.err;
    const Exit s = lampyris(
        "check --results '" + (dir / "sim").string() + "'" + kStopS1 + " --out '" + (dir / "s").string() + "'", dir);
    EXPECT_EQ(s.code, expected) << s.err;
    expectSameVerdicts(dir / "m", dir / "s");
    // Measurement vs simulation point by point: the same table, so every ratio is 1.
    const Exit c = lampyris("check --ies '" + (dir / "lamp.ies").string() + "' --results '" + (dir / "sim").string() +
                                "'" + kStopS1 + " --out '" + (dir / "c").string() + "'",
                            dir);
    EXPECT_EQ(c.code, expected) << c.err;
    auto csv = readWholeFile((dir / "c" / "comparison.csv").string());
    ASSERT_TRUE(csv.ok());
    const auto lines = splitLines(*csv);
    ASSERT_EQ(lines.size(), reg.points.size() + 1);
    for (size_t i = 1; i < lines.size(); ++i) {
      const auto f = splitAny(lines[i], ",", false);
      ASSERT_EQ(f.size(), 8u);
      EXPECT_NEAR(parseDouble(f[6]).value(), 1.0, 1e-9) << lines[i];
    }
    fs::remove_all(dir);
  }
}

// A real manufacturer file (type C roadway luminaire) checked as a measurement, and the same
// table sampled here by hand at the regulation's directions, (cos V sin H, sin V, cos V cos H),
// then checked as a simulation result: same verdicts.
TEST(CheckCommand, RealIesFileAgreesWithItsOwnSampling) {
  const std::string path = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/photometry/ASA_15M_R2.ies";
  auto table = readIes(path);
  ASSERT_TRUE(table.ok()) << table.error().toString();
  const auto reg = loadRegulation({"UN-R148", "rear_position", "R1", "red"}, testing::dataDir()).value();
  const RequiredGrid req = requiredGrid(reg);
  IntensityGrid g;
  g.h = req.h;
  g.v = req.v;
  g.resize();
  const double deg = std::numbers::pi / 180;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const double h = g.h.at(ih) * deg, v = g.v.at(iv) * deg;
      g.Y[g.index(ih, iv)] = table->intensity({std::cos(v) * std::sin(h), std::sin(v), std::cos(v) * std::cos(h)});
    }
  const fs::path dir = freshDir("real");
  fs::create_directories(dir / "sim");
  ASSERT_TRUE(writeFileAtomically((dir / "sim" / "intensity.csv").string(), intensityCsv(g)).ok());
  const std::string r1 = " --standard UN-R148 --function rear_position --category R1";
  const Exit m = lampyris("check --ies '" + path + "'" + r1 + " --out '" + (dir / "m").string() + "'", dir);
  const Exit s =
      lampyris("check --results '" + (dir / "sim").string() + "'" + r1 + " --out '" + (dir / "s").string() + "'", dir);
  EXPECT_TRUE(m.code == 0 || m.code == 1) << m.err;
  EXPECT_EQ(m.code, s.code) << m.err << s.err;
  expectSameVerdicts(dir / "m", dir / "s");
  EXPECT_TRUE(fs::exists(dir / "m" / "report.html"));
  fs::remove_all(dir);
}

TEST(CheckCommand, BadInputIsOneLineAndExitCode2) {
  const fs::path dir = freshDir("bad");
  const Exit missing =
      lampyris("check --ies /nonexistent/lamp.ies" + kStopS1 + " --out '" + (dir / "o").string() + "'", dir);
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/lamp.ies"), std::string::npos) << missing.err;
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
  EXPECT_FALSE(fs::exists(dir / "o" / "report.json"));
  const Exit noStandard = lampyris("check --results '" + dir.string() + "' --function stop", dir);
  EXPECT_EQ(noStandard.code, 2);
  EXPECT_NE(noStandard.err.find("--standard"), std::string::npos) << noStandard.err;
  const Exit badCategory =
      lampyris("check --results '" + dir.string() + "' --standard UN-R148 --function stop --category S9", dir);
  EXPECT_EQ(badCategory.code, 2);
  EXPECT_NE(badCategory.err.find("S9"), std::string::npos) << badCategory.err;
  const Exit scene = lampyris("check --results '" + dir.string() + "' --scene lamp.yaml", dir);
  EXPECT_EQ(scene.code, 2);
  // Without intensity.csv the error is about that file, not the regulation ...
  const Exit override = lampyris("check --results '" + dir.string() + "'" + kStopS1, dir);
  EXPECT_EQ(override.code, 2);
  EXPECT_NE(override.err.find("intensity.csv"), std::string::npos) << override.err;
  // ... and LAMPYRIS_DATA_DIR overrides the compiled-in data directory.
  const std::string env = "LAMPYRIS_DATA_DIR='" + (dir / "nodata").string() + "' ";
  const int status = std::system((env + LAMPYRIS_EXE + " check --results '" + dir.string() + "'" + kStopS1 + " 2> '" +
                                  (dir / "e.txt").string() + "'")
                                     .c_str());
  const std::string err = readWholeFile((dir / "e.txt").string()).value();
  lampyris::testing::failIfSanitizerStopped(WEXITSTATUS(status), "lampyris check (LAMPYRIS_DATA_DIR set)", err);
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(err.find("nodata/regulations"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lampyris::regulation
