// `lampyris evaluate` on the sample lamp writes every file of the
// contract and a report page that shows the verdict and every test point in a real browser;
// the early stop ends a clearly passing lamp before the noise target with the verdicts of the
// full run.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "chromium.h"
#include "cli.h"
#include "sample_lamp.h"
#include "trace_harness.h"

namespace lampyris {

namespace fs = std::filesystem;

namespace {

const fs::path kLamp = testing::kSampleLamp;
using testing::lampWithoutImage;

// The answer at a glance: report.json's summary names the item of smallest margin over its
// points, zones and rules (found again here from those lists), the limit it is against, and the
// summary line on stdout says the same with the command's total time.
void expectSummaryGivesTheSmallestMargin(const YAML::Node& report, const std::string& out) {
  const YAML::Node summary = report["summary"];
  ASSERT_TRUE(summary && summary["governing"]) << "no summary in report.json";
  double smallest = INFINITY;
  std::string name;
  for (const char* list : {"points", "zones", "rules"})
    for (const auto& item : report[list])
      if (item["margin"].IsScalar() && item["margin"].as<double>() < smallest) {
        smallest = item["margin"].as<double>();
        name = item["name"].as<std::string>();
      }
  EXPECT_EQ(summary["verdict"].as<std::string>(), report["verdict"].as<std::string>());
  EXPECT_DOUBLE_EQ(summary["min_margin"].as<double>(), smallest);
  EXPECT_EQ(summary["governing"]["name"].as<std::string>(), name);
  const std::string limit = summary["governing"]["limit"].as<std::string>();
  EXPECT_TRUE(limit.starts_with("min ") || limit.starts_with("max ")) << limit;
  EXPECT_NE(out.find("smallest margin"), std::string::npos) << out;
  EXPECT_NE(out.find("at " + summary["governing"]["kind"].as<std::string>() + " " + name + " (" + limit + ")"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find(" s in all"), std::string::npos) << out;
}

}  // namespace

TEST(EvaluateSampleLamp, WritesEveryContractFileAndThePageShowsVerdictAndPoints) {
  const auto dir = testing::testDir("evaluate_sample");
  const auto out = dir / "out";
  const auto r = testing::runLampyris("evaluate " + kLamp.string() + " --max-seconds 30 --out " + out.string(), dir);
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;  // the sample lamp passes UN R148 S1
  for (const char* f :
       {"intensity.csv", "intensity.ies", "image_hv.exr", "image_hv.png", "report.json", "report.html", "run.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const YAML::Node report = YAML::LoadFile((out / "report.json").string());
  EXPECT_EQ(report["verdict"].as<std::string>(), "pass");
  ASSERT_GT(report["points"].size(), 10u);
  expectSummaryGivesTheSmallestMargin(report, r.out);
  if (!fs::exists(testing::kChromium)) GTEST_SKIP() << "Debian's chromium is not installed: the page was not rendered";
  const auto page = testing::renderInChromium(out / "report.html", dir);
  ASSERT_EQ(page.status, 0) << page.log;
  EXPECT_NE(page.dom.find("data-verdict=\"pass\""), std::string::npos);
  for (const auto& p : report["points"]) {
    std::ostringstream needle;
    needle << "data-h=\"" << p["h_deg"].as<double>() << "\" data-v=\"" << p["v_deg"].as<double>() << "\"";
    EXPECT_NE(page.dom.find(needle.str()), std::string::npos)
        << "point " << p["name"].as<std::string>() << " not in the page";
  }
  std::istringstream lines(page.log);
  for (std::string line; std::getline(lines, line);) EXPECT_EQ(line.find("CONSOLE"), std::string::npos) << line;
}

TEST(EvaluateSampleLamp, EarlyStopGivesTheVerdictsOfTheFullRun) {
  const auto dir = testing::testDir("early_stop");
  const std::string scene = testing::writeText(dir / "lamp.yaml", lampWithoutImage());
  const auto early = testing::runLampyris("evaluate " + scene + " --out " + (dir / "early").string(), dir);
  ASSERT_EQ(early.exitCode, 0) << early.err;
  const YAML::Node earlyRun = YAML::LoadFile((dir / "early" / "run.json").string());
  EXPECT_EQ(earlyRun["stopped_by"].as<std::string>(), "verdicts_decided");
  EXPECT_GT(earlyRun["noise_reached"].as<double>(), earlyRun["settings"]["target_noise"].as<double>());
  // The full run: to the noise target, then checked as finished results.
  const auto full = testing::runLampyris("run " + scene + " --out " + (dir / "full").string(), dir);
  ASSERT_EQ(full.exitCode, 0) << full.err;
  const YAML::Node fullRun = YAML::LoadFile((dir / "full" / "run.json").string());
  EXPECT_EQ(fullRun["stopped_by"].as<std::string>(), "noise_target_reached");
  EXPECT_GT(fullRun["passes"].as<long>(), earlyRun["passes"].as<long>());
  const auto check = testing::runLampyris(
      "check --results " + (dir / "full").string() + " --scene " + scene + " --out " + (dir / "check").string(), dir);
  ASSERT_EQ(check.exitCode, 0) << check.err;
  const YAML::Node a = YAML::LoadFile((dir / "early" / "report.json").string());
  const YAML::Node b = YAML::LoadFile((dir / "check" / "report.json").string());
  EXPECT_EQ(a["verdict"].as<std::string>(), b["verdict"].as<std::string>());
  ASSERT_EQ(a["points"].size(), b["points"].size());
  for (size_t i = 0; i < a["points"].size(); ++i)
    EXPECT_EQ(a["points"][i]["verdict"].as<std::string>(), b["points"][i]["verdict"].as<std::string>())
        << a["points"][i]["name"].as<std::string>();
  // The colour is judged with the run's own chromaticity noise, in evaluate and when re-checked
  // from the results (read back from run.json); the longer run's is smaller.
  const double earlySigma = earlyRun["intensity"]["chromaticity_sigma"].as<double>();
  const double fullSigma = fullRun["intensity"]["chromaticity_sigma"].as<double>();
  EXPECT_GT(earlySigma, 0);
  EXPECT_LT(fullSigma, earlySigma);
  EXPECT_DOUBLE_EQ(a["color"]["sigma"].as<double>(), earlySigma);
  EXPECT_DOUBLE_EQ(b["color"]["sigma"].as<double>(), fullSigma);
  EXPECT_EQ(a["color"]["verdict"].as<std::string>(), b["color"]["verdict"].as<std::string>());
}

}  // namespace lampyris
