// Acceptance 4, prepared: a report.html made from a hand-made grid opened in headless Chromium
// (Debian's /usr/bin/chromium). The page's DOM, as Chromium builds it, must show the verdict and
// every test point, and Chromium must log no console error. Skipped when Chromium is missing.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "grid_maker.h"
#include "lampyris/core/text.h"
#include "lampyris/regulation/report.h"

namespace lampyris::regulation {
namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int status = -1;
  std::string out, err;
};

// Runs a shell command with a time limit, capturing stdout and stderr to files.
CommandRun runCommand(const std::string& cmd, const fs::path& dir) {
  const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
  CommandRun r;
  r.status = std::system(("timeout 120 " + cmd + " > '" + out + "' 2> '" + err + "'").c_str());
  r.out = readWholeFile(out).ok() ? readWholeFile(out).value() : "";
  r.err = readWholeFile(err).ok() ? readWholeFile(err).value() : "";
  return r;
}

std::string chromium(const fs::path& profile) {
  return std::string(CHROMIUM_PATH) +
         " --headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update"
         " --disable-sync --no-first-run --user-data-dir='" +
         profile.string() + "'";
}

TEST(ReportInChromium, VerdictAndEveryPointWithoutConsoleErrors) {
  if (!fs::exists(CHROMIUM_PATH))
    GTEST_SKIP() << CHROMIUM_PATH << " is missing (Debian package chromium): cannot render report.html";
  auto reg = loadRegulation({"UN-R148", "stop", "S1", "red"}, testing::dataDir());
  ASSERT_TRUE(reg.ok());
  IntensityGrid g = testing::passingGrid(*reg, 0.69, 0.30);
  testing::setValue(g, reg->points[3].at, 0.5 * reg->points[3].minCd);  // one failing point
  testing::setValue(g, reg->points[5].at, reg->points[5].minCd, 0.02);  // one undecided
  auto v = check(*reg, g);
  ASSERT_TRUE(v.ok());
  ASSERT_EQ(v->verdict, Verdict::Fail);
  const fs::path dir = fs::temp_directory_path() / ("lampyris_chromium_" + std::to_string(::getpid()));
  fs::create_directories(dir / "profile");
  ASSERT_TRUE(writeReports(dir.string(), *v, g, {}).ok());
  const std::string url = "file://" + (dir / "report.html").string();
  const CommandRun dom =
      runCommand(chromium(dir / "profile") + " --enable-logging=stderr --v=0 --dump-dom '" + url + "'", dir);
  ASSERT_EQ(dom.status, 0) << dom.err;
  ASSERT_FALSE(dom.out.empty()) << dom.err;
  // The verdict element as parsed by the browser (attributes are re-serialised with ").
  EXPECT_NE(dom.out.find("id=\"verdict\""), std::string::npos) << dom.out.substr(0, 2000);
  EXPECT_NE(dom.out.find("data-verdict=\"fail\""), std::string::npos);
  EXPECT_NE(dom.out.find(">FAIL<"), std::string::npos);
  // Every test point: a table row with its H and V, and a circle in the plot.
  for (size_t i = 0; i < v->points.size(); ++i) {
    char row[120];
    std::snprintf(row, sizeof row, "id=\"point-%zu\" class=\"testpoint\" data-h=\"%g\" data-v=\"%g\"", i,
                  v->points[i].point.at.hDeg, v->points[i].point.at.vDeg);
    EXPECT_NE(dom.out.find(row), std::string::npos) << row;
  }
  size_t circles = 0;
  for (size_t pos = 0; (pos = dom.out.find("<circle class=\"testpoint\"", pos)) != std::string::npos; ++pos) ++circles;
  EXPECT_EQ(circles, v->points.size());
  // Console messages are logged as "CONSOLE(...)" / ":CONSOLE" lines at --v=0.
  std::istringstream lines(dom.err);
  for (std::string line; std::getline(lines, line);)
    EXPECT_EQ(line.find("CONSOLE"), std::string::npos) << "console message: " << line;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lampyris::regulation
