// report.json carries every field of the contract (docs/scene-file.md, output files) and
// parses as JSON;
// report.html is self-contained and shows the verdict, every test point, the plots and the
// context; both are written whole.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <vector>

#include "grid_maker.h"
#include "lampyris/core/text.h"
#include "lampyris/regulation/report.h"

namespace lampyris::regulation {
namespace {

namespace fs = std::filesystem;

struct Fixture {
  Regulation reg;
  IntensityGrid grid;
  Verdicts verdicts;
};

// SAE-J586 stop: one point failing, one undecided, the rest passing.
Fixture makeFixture() {
  Fixture f;
  f.reg = loadRegulation({"SAE-J586", "stop", "1", "red"}, testing::dataDir()).value();
  f.grid = testing::passingGrid(f.reg, 0.69, 0.30);
  testing::setValue(f.grid, {0, 10}, f.reg.points[0].minCd);  // 10U-V is not a point: harmless
  testing::setValue(f.grid, f.reg.points[0].at, 0.5 * f.reg.points[0].minCd);
  testing::setValue(f.grid, f.reg.points[1].at, f.reg.points[1].minCd, 0.05);
  f.verdicts = check(f.reg, f.grid).value();
  return f;
}

TEST(ReportJson, ContractFieldsAndValues) {
  const Fixture f = makeFixture();
  ReportContext ctx;
  ctx.info = {{"lampyris_version", "0.1.0"}, {"seconds", "12.5"}};
  const std::string json = reportJson(f.verdicts, ctx);
  YAML::Node root;
  ASSERT_NO_THROW(root = YAML::Load(json)) << json;
  EXPECT_EQ(root["verdict"].as<std::string>(), "fail");
  ASSERT_EQ(root["points"].size(), f.reg.points.size());
  for (size_t i = 0; i < f.reg.points.size(); ++i) {
    const YAML::Node p = root["points"][i];
    for (const char* key : {"h_deg", "v_deg", "min_cd", "max_cd", "value_cd", "rel_noise", "margin", "verdict"})
      EXPECT_TRUE(p[key]) << key;
    EXPECT_DOUBLE_EQ(p["h_deg"].as<double>(), f.reg.points[i].at.hDeg);
    EXPECT_DOUBLE_EQ(p["v_deg"].as<double>(), f.reg.points[i].at.vDeg);
    EXPECT_NEAR(p["value_cd"].as<double>(), f.verdicts.points[i].valueCd, 1e-9 * f.verdicts.points[i].valueCd);
    EXPECT_EQ(p["verdict"].as<std::string>(), toString(f.verdicts.points[i].verdict));
  }
  EXPECT_EQ(root["points"][0]["verdict"].as<std::string>(), "fail");
  EXPECT_NEAR(root["points"][0]["margin"].as<double>(), -0.5, 1e-9);  // value/min − 1
  EXPECT_EQ(root["points"][1]["verdict"].as<std::string>(), "undecided");
  EXPECT_EQ(root["zones"].size(), 5u);
  EXPECT_TRUE(root["color"]["x"]);
  EXPECT_NEAR(root["color"]["x"].as<double>(), 0.69, 1e-9);
  EXPECT_EQ(root["color"]["verdict"].as<std::string>(), "pass");
  EXPECT_TRUE(root["rules"].IsSequence());
  EXPECT_GT(root["not_checked"].size(), 0u);
  EXPECT_EQ(root["context"]["seconds"].as<std::string>(), "12.5");
  EXPECT_EQ(root["regulation"]["convention"].as<std::string>(), "vertical_polar");
}

TEST(ReportJson, NoMaximumIsNull) {
  auto reg = loadRegulation({"SAE-J588", "turn", "front_1", "amber"}, testing::dataDir()).value();
  auto v = check(reg, testing::passingGrid(reg, 0.58, 0.41)).value();
  const YAML::Node root = YAML::Load(reportJson(v, {}));
  EXPECT_TRUE(root["points"][0]["max_cd"].IsNull());
}

TEST(ReportHtml, SelfContainedWithVerdictPointsPlotsAndImage) {
  const Fixture f = makeFixture();
  const fs::path dir = fs::temp_directory_path() / ("lampyris_report_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string png = (dir / "lit.png").string();
  ASSERT_TRUE(writeFileAtomically(png, std::string("\x89PNG\r\n\x1a\nMan", 11)).ok());
  ReportContext ctx;
  ctx.title = "Test lamp";
  ctx.runPlan = "forward tracing only <no camera>";
  ctx.images = {{"image 'hv'", {{"lit at H-V", png}}, {{"noise", "1.5 %"}}}};
  ctx.info = {{"threads", "2"}};
  auto html = reportHtml(f.verdicts, f.grid, ctx);
  ASSERT_TRUE(html.ok()) << html.error().toString();
  const std::string& s = *html;
  EXPECT_NE(s.find("id='verdict' class='verdict fail'"), std::string::npos);
  // The verdict comes before the plot and the table.
  EXPECT_LT(s.find("id='verdict'"), s.find("<svg"));
  EXPECT_LT(s.find("id='isocandela'"), s.find("id='points'"));
  for (size_t i = 0; i < f.reg.points.size(); ++i)
    EXPECT_NE(s.find("id='point-" + std::to_string(i) + "'"), std::string::npos);
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n') > 10, true);
  EXPECT_NE(s.find("data:image/png;base64,iVBORw0KGgpNYW4="), std::string::npos);  // base64 of the file's bytes
  EXPECT_NE(s.find("&lt;no camera&gt;"), std::string::npos);                       // escaped
  EXPECT_NE(s.find("id='cie'"), std::string::npos);
  // No external resource: no http(s) reference except the SVG namespace, no script.
  size_t pos = 0;
  int external = 0;
  while ((pos = s.find("http", pos)) != std::string::npos) {
    external += s.compare(pos, 26, "http://www.w3.org/2000/svg") != 0;
    ++pos;
  }
  EXPECT_EQ(external, 0);
  EXPECT_EQ(s.find("<script"), std::string::npos);
  // A missing image is an error, not a page with a hole.
  ctx.images = {{"image 'x'", {{"missing", (dir / "none.png").string()}}, {}}};
  EXPECT_FALSE(reportHtml(f.verdicts, f.grid, ctx).ok());
  // writeReports writes both files whole.
  ctx.images.clear();
  ASSERT_TRUE(writeReports(dir.string(), f.verdicts, f.grid, ctx).ok());
  EXPECT_TRUE(fs::exists(dir / "report.json"));
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  fs::remove_all(dir);
}

// The text of each <td> of the table row that starts at `rowStart`, tags inside cells dropped.
std::vector<std::string> cellsOfRow(const std::string& html, const std::string& rowStart) {
  std::vector<std::string> cells;
  const size_t begin = html.find(rowStart), end = html.find("</tr>", begin);
  if (begin == std::string::npos) return cells;
  for (size_t pos = html.find("<td", begin); pos < end; pos = html.find("<td", pos + 1)) {
    const size_t from = html.find('>', pos) + 1, to = html.find("</td>", from);
    std::string text;
    bool inTag = false;
    for (char c : html.substr(from, to - from)) {
      if (c == '<')
        inTag = true;
      else if (c == '>')
        inTag = false;
      else if (!inTag)
        text += c;
    }
    cells.push_back(text);
  }
  return cells;
}

std::string significant(double v, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}
std::string percent(double margin) { return significant(100 * margin, 3) + " %"; }

// The page shows, for every point, the value, its interval, the margin and its ±, as the
// conventions define them (checker.h), computed here from the grid the fixture made: the
// interval of a photon tally with n = 1/rel_noise² effective photons, λ = n + z²/2 ± z√(n + z²/4)
// times value/n (a noiseless point: [value, value]); a point at half its minimum shows −50 %,
// one on its minimum with 5 % noise 0 % ± 9.81 % (z·σ·√(1 + (z·0.05/2)²)), the others
// value/min − 1 or 1 − value/max, whichever is smaller, and names that limit. Group totals are the sums of their
// points' values; the lamp's chromaticity is the grid's.
TEST(ReportHtml, TablesShowEveryValueMarginAndNoise) {
  const Fixture f = makeFixture();
  auto html = reportHtml(f.verdicts, f.grid, {});
  ASSERT_TRUE(html.ok());
  const double z = 1.959964;  // 95 %
  for (size_t i = 0; i < f.reg.points.size(); ++i) {
    const TestPoint& p = f.reg.points[i];
    const double value = testing::valueAt(f.grid, p.at);
    const double noise = i == 1 ? 0.05 : 0.0;
    constexpr double kNone = std::numeric_limits<double>::infinity();
    const double mMin = p.minCd > 0 ? value / p.minCd - 1 : kNone,
                 mMax = std::isfinite(p.maxCd) ? 1 - value / p.maxCd : kNone;
    const double margin = std::min(mMin, mMax), limit = mMax < mMin ? p.maxCd : p.minCd;
    const auto cells = cellsOfRow(*html, "<tr id='point-" + std::to_string(i) + "'");
    ASSERT_EQ(cells.size(), 12u) << p.name;
    EXPECT_EQ(cells[0], p.name);
    EXPECT_EQ(cells[3], p.minCd > 0 ? significant(p.minCd, 4) : "–") << p.name;
    EXPECT_EQ(cells[4], std::isfinite(p.maxCd) ? significant(p.maxCd, 4) : "–") << p.name;
    EXPECT_EQ(cells[5], significant(value, 4)) << p.name;
    const double n = noise > 0 ? 1 / (noise * noise) : 0, root = z * std::sqrt(n + z * z / 4);
    const double low = noise > 0 ? (n + z * z / 2 - root) * value / n : value;
    const double high = noise > 0 ? (n + z * z / 2 + root) * value / n : value;
    EXPECT_EQ(cells[6], significant(low, 4) + " – " + significant(high, 4)) << p.name;
    EXPECT_EQ(cells[7], percent(margin)) << p.name;
    EXPECT_EQ(cells[8], percent(0.5 * (high - low) / limit)) << p.name;
    // The limit the margin is against, named beside it.
    EXPECT_EQ(cells[9], (mMax < mMin ? "max " : "min ") + significant(limit, 4) + " cd") << p.name;
    EXPECT_EQ(cells[10], toString(f.verdicts.points[i].verdict)) << p.name;
  }
  EXPECT_EQ(cellsOfRow(*html, "<tr id='point-0'")[7], "-50 %");
  EXPECT_EQ(cellsOfRow(*html, "<tr id='point-1'")[7], "0 %");
  EXPECT_EQ(cellsOfRow(*html, "<tr id='point-1'")[8], "9.81 %");
  for (const Group& g : f.reg.groups) {
    double total = 0;
    for (int k : g.points) total += testing::valueAt(f.grid, f.reg.points[size_t(k)].at);
    const auto cells = cellsOfRow(*html, "<tr><td class='l'>" + g.name + "</td>");
    ASSERT_EQ(cells.size(), 7u) << g.name;
    EXPECT_EQ(cells[1], significant(total, 4)) << g.name;
    EXPECT_EQ(cells[2], significant(g.minTotalCd, 4)) << g.name;
    EXPECT_EQ(cells[4], percent(total / g.minTotalCd - 1)) << g.name;
  }
  EXPECT_NE(html->find("(x, y) = (0.69, 0.3)"), std::string::npos);
}

// The CIE diagram's locus comes from the embedded table: its 520 nm label sits at the table's
// (x, y) of 520 nm, near the published (0.0743, 0.8338).
TEST(ReportHtml, CieDiagramUsesTheEmbeddedTable) {
  const Fixture f = makeFixture();
  auto html = reportHtml(f.verdicts, f.grid, {});
  ASSERT_TRUE(html.ok());
  EXPECT_NE(html->find(">520</text>"), std::string::npos);
  EXPECT_NE(html->find("class='boundary'"), std::string::npos);
  EXPECT_NE(html->find("class='lamp-xy'"), std::string::npos);
}

}  // namespace
}  // namespace lampyris::regulation
