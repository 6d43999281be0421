// The single-function report.json and report.html stay the same bytes unless their contract
// changes on purpose: the JSON against a copy kept in golden/ (the data folder's path written
// as <data>), the page against the FNV-1a hash of its bytes. Regenerate only on purpose, and read
// the diff: LAMPYRIS_WRITE_GOLDEN=1 writes the JSON and prints the hashes. (Last on purpose:
// report.json's `summary` and the page's governing line and "against" column, issue 31.)
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "grid_maker.h"
#include "lampyris/core/text.h"
#include "lampyris/regulation/report.h"

namespace lampyris::regulation {
namespace {

std::string withoutDataDir(std::string s) {
  const std::string dir = testing::dataDir();
  for (size_t at = s.find(dir); at != std::string::npos; at = s.find(dir, at)) s.replace(at, dir.size(), "<data>");
  return s;
}

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

struct Case {
  const char* name;
  Request request;
  uint64_t htmlHash;
};

// A grid with a failing, an undecided and a noisy point, Student t with 9 degrees of freedom.
IntensityGrid gridFor(const Regulation& reg) {
  double x, y;
  testing::insideChromaticity(reg, x, y);
  IntensityGrid g = testing::passingGrid(reg, x, y);
  testing::setValue(g, reg.points[0].at, 0.5 * reg.points[0].minCd);
  testing::setValue(g, reg.points[1].at, reg.points[1].minCd, 0.05);
  testing::setValue(g, reg.points[2].at, 1.3 * reg.points[2].minCd, 0.02);
  g.noiseDof = 9;
  g.noiseMethod = NoiseMethod::Batches;
  g.chromaticitySigma = 0.002;
  return g;
}

class Unchanged : public ::testing::TestWithParam<Case> {};

TEST_P(Unchanged, JsonAndHtmlBytes) {
  const Case& c = GetParam();
  const Regulation reg = loadRegulation(c.request, testing::dataDir()).value();
  const IntensityGrid g = gridFor(reg);
  const Verdicts v = check(reg, g).value();
  ReportContext ctx;
  ctx.title = "Golden lamp";
  ctx.info = {{"lampyris_version", "0.1.0"}, {"seconds", "1.5"}};
  ctx.runPlan = "plan";
  const std::string json = withoutDataDir(reportJson(v, ctx));
  const std::string html = withoutDataDir(reportHtml(v, g, ctx).value());
  const std::string path = std::string(LAMPYRIS_SOURCE_DIR) + "/tests/regulation/golden/report_" + c.name + ".json";
  if (std::getenv("LAMPYRIS_WRITE_GOLDEN")) {
    ASSERT_TRUE(writeFileAtomically(path, json).ok());
    std::printf("%s html hash 0x%016llxull\n", c.name, static_cast<unsigned long long>(fnv1a(html)));
    return;
  }
  auto golden = readWholeFile(path);
  ASSERT_TRUE(golden.ok()) << golden.error().toString();
  EXPECT_EQ(json, *golden);
  EXPECT_EQ(fnv1a(html), c.htmlHash) << html.size() << " bytes";
}

Request request(const char* standard, const char* function, const char* category) {
  return Request{standard, function, category, ""};
}

INSTANTIATE_TEST_SUITE_P(Reports, Unchanged,
                         ::testing::Values(Case{"sae_stop_1", request("SAE-J586", "stop", "1"), 0xc24277f3a77ea530ull},
                                           Case{"un_stop_s2", request("UN-R148", "stop", "S2"), 0xf3beec96cf35a5eaull},
                                           Case{"un_rear_position_r1", request("UN-R148", "rear_position", "R1"),
                                                0x810795f71fbcc02eull}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace lampyris::regulation
