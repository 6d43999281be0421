// Bad input gives one clear error naming where and what: unknown keys with their lines, a
// grid not covering a test point, the wrong convention, an unknown standard or category.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "grid_maker.h"
#include "lampyris/core/text.h"
#include "lampyris/regulation/checker.h"

namespace lampyris::regulation {
namespace {

namespace fs = std::filesystem;
using testing::dataDir;

TEST(Errors, UnknownStandardAndCategoryListWhatExists) {
  auto a = loadRegulation({"UN-R999", "stop", "S1", ""}, dataDir());
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("UN-R148 stop"), std::string::npos) << a.error().toString();
  auto b = loadRegulation({"UN-R148", "stop", "S9", ""}, dataDir());
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().message.find("S1, S2, S3, S4, MS"), std::string::npos) << b.error().toString();
  EXPECT_NE(b.error().file.find("un-r148_stop.yaml"), std::string::npos);
  auto c = loadRegulation({"UN-R148", "stop", "S1", "white"}, dataDir());
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("found colour 'white'"), std::string::npos) << c.error().toString();
  auto d = loadRegulation({"UN-R148", "stop", "S1", ""}, "/nonexistent/regulations");
  ASSERT_FALSE(d.ok());
  // No category asked of a function with several: the message says one is needed, not ''.
  auto e = loadRegulation({"SAE-J585", "tail", "", ""}, dataDir());
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("found no category for SAE-J585 tail, expected one of 1, 2, 3 (--category"),
            std::string::npos)
      << e.error().toString();
  EXPECT_EQ(e.error().message.find("''"), std::string::npos) << e.error().toString();
}

TEST(Errors, UnknownKeysAreReportedTogetherWithLines) {
  const fs::path dir = fs::temp_directory_path() / ("lampyris_reg_errors_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(dataDir()))
    fs::copy_file(e.path(), dir / e.path().filename(), fs::copy_options::overwrite_existing);
  // Misspell two keys of the stop file's S1 entry.
  auto text = readWholeFile((dir / "un-r148_stop.yaml").string());
  ASSERT_TRUE(text.ok());
  std::string s = *text;
  const std::string original = "    hv_min_cd: 60\n    max_cd: 260";
  const auto at = s.find(original);
  ASSERT_NE(at, std::string::npos);
  s.replace(at, original.size(), "    hv_min: 60\n    maxcd: 260");
  ASSERT_TRUE(writeFileAtomically((dir / "un-r148_stop.yaml").string(), s).ok());
  auto r = loadRegulation({"UN-R148", "stop", "S1", ""}, dir.string());
  ASSERT_FALSE(r.ok());
  const std::string m = r.error().toString();
  EXPECT_NE(m.find("un-r148_stop.yaml:"), std::string::npos) << m;
  EXPECT_NE(m.find("'hv_min' (line " + std::to_string(int(std::count(s.begin(), s.begin() + long(at), '\n')) + 1) +
                   ", did you mean 'hv_min_cd'?)"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("'maxcd' (line " + std::to_string(int(std::count(s.begin(), s.begin() + long(at), '\n')) + 2) +
                   ", did you mean 'max_cd'?)"),
            std::string::npos)
      << m;
  EXPECT_EQ(m.find("found no key"), std::string::npos) << m;  // not the missing hv_min_cd
  // The line given is that of the first unknown key.
  const int line = int(std::count(s.begin(), s.begin() + long(at), '\n')) + 1;
  EXPECT_EQ(r.error().line, line) << m;
  fs::remove_all(dir);
}

struct MisspeltTableKey {
  const char* file;  // in data/regulations
  const char* from;  // text of the file
  const char* to;    // the same with the key misspelt
  const char *key, *valid;
  Request request;
};

// One misspelt key per kind of map of the tables: requirement file, category, field of
// visibility, rule not checked, UN figure, colour boundary line, band of maxima, SAE group.
const MisspeltTableKey kMisspeltTableKeys[] = {
    {"un-r148_stop.yaml",
     "maximum_applies: everywhere",
     "maximum_aplies: everywhere",
     "maximum_aplies",
     "maximum_applies",
     {"UN-R148", "stop", "S1", ""}},
    {"un-r148_stop.yaml",
     "    hv_min_cd: 60\n    max_cd: 260",
     "    hv_min: 60\n    max_cd: 260",
     "hv_min",
     "hv_min_cd",
     {"UN-R148", "stop", "S1", ""}},
    {"un-r148_stop.yaml",
     "  step_deg: 5\n  low_mount",
     "  step: 5\n  low_mount",
     "step",
     "step_deg",
     {"UN-R148", "stop", "S1", ""}},
    {"un-r148_stop.yaml", "{rule: \"S2 / S4", "{rules: \"S2 / S4", "rules", "rule", {"UN-R148", "stop", "S1", ""}},
    {"un-r148_figures.yaml",
     "    unit: percent_of_hv_min",
     "    units: percent_of_hv_min",
     "units",
     "unit",
     {"UN-R148", "stop", "S1", ""}},
    {"un-r48_colours.yaml",
     "line: \"y = 0.335\", coef_x: 0",
     "line: \"y = 0.335\", coefx: 0",
     "coefx",
     "coef_x",
     {"UN-R148", "stop", "S1", "red"}},
    {"fmvss108_backup.yaml",
     "{v_min_deg: 0, max_cd: 300}",
     "{vmin_deg: 0, max_cd: 300}",
     "vmin_deg",
     "v_min_deg",
     {"FMVSS-108", "backup", "each_of_two", ""}},
    {"fmvss108_backup.yaml",
     "{name: \"2\", points:",
     "{nme: \"2\", points:",
     "nme",
     "name",
     {"FMVSS-108", "backup", "each_of_two", ""}},
};

TEST(Errors, AMisspeltKeyInAnyMapOfTheTablesIsReportedFirstWithTheValidKey) {
  int index = 0;
  for (const auto& c : kMisspeltTableKeys) {
    SCOPED_TRACE(std::string(c.file) + ": " + c.key);
    const fs::path dir =
        fs::temp_directory_path() / ("lampyris_reg_keys_" + std::to_string(::getpid()) + "_" + std::to_string(index++));
    fs::create_directories(dir);
    for (const auto& e : fs::directory_iterator(dataDir()))
      fs::copy_file(e.path(), dir / e.path().filename(), fs::copy_options::overwrite_existing);
    auto text = readWholeFile((dir / c.file).string());
    ASSERT_TRUE(text.ok());
    std::string s = *text;
    const auto at = s.find(c.from);
    ASSERT_NE(at, std::string::npos);
    s.replace(at, std::string(c.from).size(), c.to);
    ASSERT_TRUE(writeFileAtomically((dir / c.file).string(), s).ok());
    auto r = loadRegulation(c.request, dir.string());
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, std::string("unknown key '") + c.key + "' (did you mean '" + c.valid + "'?)")
        << r.error().toString();
    EXPECT_EQ(fs::path(r.error().file).filename(), c.file);
    const auto keyAt = s.find(std::string(c.key) + ":", at);
    EXPECT_EQ(r.error().line, int(std::count(s.begin(), s.begin() + long(keyAt), '\n')) + 1);
    fs::remove_all(dir);
  }
}

TEST(Errors, GridWithoutABinCentredOnAPoint) {
  auto reg = loadRegulation({"UN-R148", "stop", "S1", "red"}, dataDir());
  ASSERT_TRUE(reg.ok());
  IntensityGrid g;
  g.h = {-80.25, 80.25, 0.5};  // centres at ….25 and ….75: none on the 5-degree points
  g.v = {-15.25, 15.25, 0.5};
  g.resize();
  auto v = check(*reg, g);
  ASSERT_FALSE(v.ok());
  const std::string m = v.error().toString();
  EXPECT_NE(m.find("found no bin centred on test point"), std::string::npos) << m;
  EXPECT_NE(m.find("H = -5, V = 10"), std::string::npos) << m;  // the first point of Figure A3-I
  EXPECT_NE(m.find(g.h.toString()), std::string::npos) << m;
  // A grid too small for the field names a field direction.
  IntensityGrid small;
  small.h = {-20, 20, 5};
  small.v = {-10, 10, 5};
  small.resize();
  auto w = check(*reg, small);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().message.find("field-of-visibility direction"), std::string::npos) << w.error().toString();
  // The stop rule never stops on a grid that cannot be checked.
  EXPECT_FALSE(makeStopRule(*reg)(small));
}

TEST(Errors, ConventionMismatch) {
  auto reg = loadRegulation({"UN-R148", "stop", "S1", "red"}, dataDir());
  ASSERT_TRUE(reg.ok());
  double x, y;
  testing::insideChromaticity(*reg, x, y);
  IntensityGrid g = testing::passingGrid(*reg, x, y);
  g.convention = AngleConvention::HorizontalPolar;
  auto v = check(*reg, g);
  ASSERT_FALSE(v.ok());
  EXPECT_NE(v.error().message.find("found an intensity grid in horizontal_polar, expected vertical_polar"),
            std::string::npos);
}

TEST(StopRule, DecidedWhenNoiseIsSmallUndecidedWhenLarge) {
  auto reg = loadRegulation({"UN-R148", "rear_position", "R1", "red"}, dataDir());
  ASSERT_TRUE(reg.ok());
  double x, y;
  testing::insideChromaticity(*reg, x, y);
  IntensityGrid g = testing::passingGrid(*reg, x, y);
  const auto stop = makeStopRule(*reg);
  // The baseline has every point ≥ 10 % above its minimum: decided at 1 % noise ...
  std::fill(g.relNoise.begin(), g.relNoise.end(), 0.01);
  EXPECT_TRUE(stop(g));
  // ... not at 10 % (half width 19.6 % > the 10 % margin).
  std::fill(g.relNoise.begin(), g.relNoise.end(), 0.10);
  EXPECT_FALSE(stop(g));
  // An infinite noise estimate is undecided, never a pass.
  std::fill(g.relNoise.begin(), g.relNoise.end(), 0.0);
  g.relNoise[g.index(g.h.count() / 2, g.v.count() / 2)] = INFINITY;
  EXPECT_FALSE(stop(g));
}

}  // namespace
}  // namespace lampyris::regulation
