// The lamp's report.json and report.html (report.h, DESIGN.md section 9): each function with
// exactly the single-function report's fields and values, its failed-lamp checks, the ratios
// with their worst direction, one page with a section per function, unique ids and the images
// once; both files written whole.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "grid_maker.h"
#include "lampyris/core/text.h"
#include "lampyris/regulation/report.h"

namespace lampyris::regulation {
namespace {

namespace fs = std::filesystem;

struct LampFixture {
  std::vector<IntensityGrid> grids;
  LampVerdicts lamp;
};

// A UN rear lamp: stop S2 marked D (with a failed-lamp check) and tail R2 at 10 cd; the stop
// 4.9 × the tail at H-V (the ratio fails there, and the H-V minimum 60 cd), at least 6 × elsewhere
// in the field.
LampFixture makeLamp() {
  LampFixture f;
  Request stopReq{"UN-R148", "stop", "S2", ""};
  stopReq.markedD = true;
  const Regulation stop = loadRegulation(stopReq, testing::dataDir()).value();
  const Regulation tail = loadRegulation({"UN-R148", "rear_position", "R2", ""}, testing::dataDir()).value();
  // The tail's bins (its field reaches 80 deg outboard) for both; the stop's values where it has
  // a bin, 2 cd elsewhere, at least 60 cd in the ratio field.
  IntensityGrid tailGrid = testing::passingGrid(tail, 0.69, 0.30);
  IntensityGrid stopGrid = tailGrid;
  const IntensityGrid stopValues = testing::passingGrid(stop, 0.69, 0.30);
  for (int iv = 0; iv < tailGrid.v.count(); ++iv)
    for (int ih = 0; ih < tailGrid.h.count(); ++ih) {
      const HV at{tailGrid.h.at(ih), tailGrid.v.at(iv)};
      testing::setValue(tailGrid, at, 10);
      const double own = testing::valueAt(stopValues, at);
      const bool inField = std::abs(at.hDeg) <= 10 && std::abs(at.vDeg) <= 5;
      testing::setValue(stopGrid, at, std::max(std::isnan(own) ? 2.0 : own, inField ? 60.0 : 0.0));
    }
  testing::setValue(stopGrid, {0, 0}, 49);  // below the H-V minimum 60 too: the stop fails
  f.grids = {stopGrid, tailGrid};
  const IntensityGrid &num = f.grids[0], &den = f.grids[1];
  auto diff = [&](double k) {
    std::vector<BinEstimate> out(num.Y.size());
    for (size_t i = 0; i < out.size(); ++i) out[i] = {num.Y[i] - k * den.Y[i], 0.01 * den.Y[i]};
    return out;
  };
  RatioResult ratio = checkRatio(stop.ratios[0], num, den, diff).value();
  ratio.numeratorName = "stop";
  ratio.denominatorName = "tail";
  FunctionVerdicts s{"stop", check(stop, stopGrid).value(), {}, {}, Verdict::Undecided};
  s.failedLamps = {{"inner", check(minimaOnly(stop), stopGrid).value()}};
  FunctionVerdicts t{"tail", check(tail, tailGrid).value(), {}, {}, Verdict::Undecided};
  f.lamp = combineLamp({s, t}, {ratio});
  return f;
}

std::set<std::string> keysOf(const YAML::Node& n) {
  std::set<std::string> out;
  for (const auto& kv : n) out.insert(kv.first.as<std::string>());
  return out;
}

TEST(LampReportJson, EachFunctionIsTheSingleReportsFields) {
  const LampFixture f = makeLamp();
  ReportContext ctx;
  ctx.info = {{"seconds", "3.5"}};
  const std::string json = lampReportJson(f.lamp, ctx);
  YAML::Node root;
  ASSERT_NO_THROW(root = YAML::Load(json)) << json;
  EXPECT_EQ(root["verdict"].as<std::string>(), "fail");
  EXPECT_EQ(root["confidence"].as<double>(), 0.95);
  EXPECT_NE(root["margin_definition"].as<std::string>().find("ratio/required_ratio - 1"), std::string::npos);
  EXPECT_EQ(root["context"]["seconds"].as<std::string>(), "3.5");
  ASSERT_EQ(root["functions"].size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const FunctionVerdicts& fv = f.lamp.functions[i];
    const YAML::Node fn = root["functions"][i];
    std::set<std::string> want{"name", "verdict", "regulation", "points", "zones", "rules", "not_checked", "color"};
    if (i == 0) want.insert("failed_lamps");
    EXPECT_EQ(keysOf(fn), want);
    EXPECT_EQ(fn["name"].as<std::string>(), fv.name);
    EXPECT_EQ(fn["verdict"].as<std::string>(), toString(fv.verdict));
    // The same content as the function's own report.json.
    const YAML::Node single = YAML::Load(reportJson(fv.verdicts, ctx));
    for (const char* key : {"regulation", "points", "zones", "rules", "color"})
      EXPECT_EQ(YAML::Dump(fn[key]), YAML::Dump(single[key])) << fv.name << " " << key;
    EXPECT_EQ(fn["not_checked"].size(), fv.notChecked.size());
    EXPECT_LT(fn["not_checked"].size(), single["not_checked"].size());  // the ratio entry is covered
  }
  EXPECT_EQ(root["functions"][0]["verdict"].as<std::string>(), "fail");
  const YAML::Node failed = root["functions"][0]["failed_lamps"];
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_EQ(keysOf(failed[0]), (std::set<std::string>{"lamp", "verdict", "points", "zones", "rules"}));
  EXPECT_EQ(failed[0]["lamp"].as<std::string>(), "inner");
  EXPECT_EQ(failed[0]["points"].size(), f.lamp.functions[0].failedLamps[0].second.points.size());
  ASSERT_EQ(root["ratios"].size(), 1u);
  const YAML::Node r = root["ratios"][0];
  for (const char* key :
       {"rule", "cite", "numerator", "denominator", "directions", "worst_h_deg", "worst_v_deg", "numerator_cd",
        "denominator_cd", "ratio", "required_ratio", "margin", "margin_half_width", "failed", "undecided", "verdict"})
    EXPECT_TRUE(r[key]) << key;
  EXPECT_EQ(r["numerator"].as<std::string>(), "stop");
  EXPECT_EQ(r["denominator"].as<std::string>(), "tail");
  EXPECT_EQ(r["directions"].as<int>(), 15);
  EXPECT_EQ(r["worst_h_deg"].as<double>(), 0);
  EXPECT_EQ(r["worst_v_deg"].as<double>(), 0);
  EXPECT_DOUBLE_EQ(r["numerator_cd"].as<double>(), 49);
  EXPECT_DOUBLE_EQ(r["denominator_cd"].as<double>(), 10);
  EXPECT_DOUBLE_EQ(r["ratio"].as<double>(), 4.9);
  EXPECT_DOUBLE_EQ(r["required_ratio"].as<double>(), 5);
  EXPECT_NEAR(r["margin"].as<double>(), -0.02, 1e-12);
  EXPECT_EQ(r["failed"].as<int>(), 1);
  EXPECT_EQ(r["verdict"].as<std::string>(), "fail");
}

TEST(LampReportHtml, OnePageSectionPerFunctionUniqueIdsImagesOnce) {
  const LampFixture f = makeLamp();
  const fs::path dir = fs::temp_directory_path() / ("lampyris_lamp_report_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string png = (dir / "lit.png").string();
  ASSERT_TRUE(writeFileAtomically(png, std::string("\x89PNG\r\n\x1a\nMan", 11)).ok());
  ReportContext ctx;
  ctx.title = "Rear lamp";
  ctx.images = {{"image 'hv'", {{"lit at H-V", png}}, {}}};
  auto html = lampReportHtml(f.lamp, f.grids, ctx);
  ASSERT_TRUE(html.ok()) << html.error().toString();
  const std::string& s = *html;
  EXPECT_NE(s.find("id='verdict' class='verdict fail'"), std::string::npos);
  EXPECT_LT(s.find("id='verdict'"), s.find("<section id='ratios'>"));
  EXPECT_LT(s.find("<section id='ratios'>"), s.find("<section class='function' id='function-stop'>"));
  EXPECT_LT(s.find("id='function-stop'"), s.find("<section class='function' id='function-tail'>"));
  for (const char* id : {"stop-points", "tail-points", "stop-isocandela", "tail-cie", "stop-failed-0-points"})
    EXPECT_NE(s.find(std::string("id='") + id + "'"), std::string::npos) << id;
  std::set<std::string> ids;
  for (size_t at = s.find("id='"); at != std::string::npos; at = s.find("id='", at + 1)) {
    const std::string id = s.substr(at + 4, s.find('\'', at + 4) - at - 4);
    EXPECT_TRUE(ids.insert(id).second) << "duplicate id " << id;
  }
  size_t images = 0;
  for (size_t at = s.find("data:image/png"); at != std::string::npos; at = s.find("data:image/png", at + 1)) ++images;
  EXPECT_EQ(images, 1u);
  EXPECT_EQ(s.find("<script"), std::string::npos);
  EXPECT_FALSE(lampReportHtml(f.lamp, {f.grids[0]}, ctx).ok());  // a grid per function
  ctx.images.clear();
  ASSERT_TRUE(writeLampReports(dir.string(), f.lamp, f.grids, ctx).ok());
  auto json = readWholeFile((dir / "report.json").string());
  ASSERT_TRUE(json.ok());
  EXPECT_EQ(*json, lampReportJson(f.lamp, ctx));
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lampyris::regulation
