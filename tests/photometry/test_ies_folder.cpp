// Every file in tests/data/real/photometry/ is read (or refused with its reason), with the
// counts, version and quirks seen by reading the files by eye; and the flux each file states
// equals the integral of its candela table within the file's own rounding, or is a listed
// exception with its reason.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>

#include "lampyris/photometry/eulumdat.h"
#include "lampyris/photometry/ies.h"

namespace lampyris {

namespace {

const std::string kFolder = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/photometry/";

struct Expect {
  std::string format;
  size_t nv, nh;
  double firstCandela;                // first value of the file × candela multiplier × ballast factor
  std::vector<std::string> warnings;  // substrings that must appear among the warnings
};

// From the files' own text (version line, counts line, first candela value).
const std::map<std::string, Expect> kExpected = {
    {"defined_diffuse.ies", {"LM-63-1986", 19, 1, 681.879276637 * 2.2, {"0x1A", "'END'"}}},
    {"vee.ies", {"LM-63-1986", 19, 1, 270.9 * 2.35, {"Latin-1"}}},
    {"defined.ies", {"LM-63-1991", 37, 1, 8379, {}}},
    {"star_focused.ies", {"LM-63-1991", 37, 5, 166, {}}},
    {"soft_arrow.ies", {"LM-63-1991", 36, 1, 1512, {}}},
    {"defined_spot.ies", {"LM-63-1995", 19, 1, 7399.9, {"Latin-1"}}},
    {"comet.ies", {"LM-63-1995", 19, 5, 9085.62, {}}},
    {"cylinder_narrow.ies", {"LM-63-1995", 19, 1, 8183, {}}},
    {"x_arrow.ies", {"LM-63-1995", 73, 1, 167.3 * 1.75, {"characters long"}}},
    {"area_light.ies", {"LM-63-1995", 35, 35, 7417 * 1.27, {}}},
    {"overhead.ies", {"LM-63-1995", 19, 5, 19229, {}}},
    {"examp1.ies", {"LM-63-1995", 73, 5, 778.4, {"IESNA95", "outside a [KEYWORD]"}}},
    {"IES_C_DETECTOR.ies", {"LM-63-1995", 37, 73, 658.578, {"IESNA:LM-63-95"}}},
    {"medium_scatter.ies", {"LM-63-2002", 37, 73, 174.408695, {}}},
    {"ASA_15M_R2.ies", {"LM-63-2002", 37, 73, 0, {}}},
    // EULUMDAT: first intensity (cd/klm) × lamp flux / 1000.
    {"sample_01.ldt", {"EULUMDAT", 37, 7, 0, {}}},
    {"sample_03.ldt", {"EULUMDAT", 37, 7, 0, {}}},
    {"sample_05.ldt", {"EULUMDAT", 37, 1, 5089.3 * 1.014, {"100.1 %"}}},
    {"sample_11.ldt", {"EULUMDAT", 37, 7, 0, {}}},
};

// Files that are not photometric distributions: refused by describe with the extension message.
const std::set<std::string> kNotPhotometric = {"ugr_table_01_Dialux.csv", "ugr_table_01_Relux.csv",
                                               "ugr_table_11_Relux.csv", "ugr_table_11_cie190.csv"};

Result<PhotometricTable> readAny(const std::string& path) {
  return std::filesystem::path(path).extension() == ".ldt" ? readEulumdat(path) : readIes(path);
}

// The table with every other vertical angle (the last kept): half the angular sampling.
PhotometricTable halfSampled(const PhotometricTable& t) {
  PhotometricTable s = t;
  s.verticalDeg.clear();
  s.candela.clear();
  std::vector<size_t> keep;
  for (size_t i = 0; i < t.verticalDeg.size(); i += 2) keep.push_back(i);
  if (keep.back() != t.verticalDeg.size() - 1) keep.push_back(t.verticalDeg.size() - 1);
  for (size_t i : keep) s.verticalDeg.push_back(t.verticalDeg[i]);
  for (size_t h = 0; h < t.horizontalDeg.size(); ++h)
    for (size_t i : keep) s.candela.push_back(t.candela[t.index(h, i)]);
  return s;
}

double solidAngle(const PhotometricTable& t) {
  PhotometricTable one = t;
  for (double& c : one.candela) c = 1;
  return one.integratedLumens();
}

struct FluxCheck {
  enum Kind {
    Equal,           // |integral − expected| ≤ rounding + sampling
    CoarseSampling,  // |integral − expected| ≤ |I(h) − I(2h)|: the table cannot resolve it better
    LampLumens,      // relative photometry, LOR not stated: 0 < integral ≤ lamp lumens (+ tolerance)
  } kind;
  double expectedLumens;  // < 0: the table's own expectedLumens()
  double statedRelative;  // half a unit of the last digit of the stated figures, relative
  std::string reason;
};

// Per file: what the stated flux means and so what the integral must match.
const std::map<std::string, FluxCheck> kFlux = {
    {"sample_01.ldt", {FluxCheck::Equal, -1, 0.5 / 12334, "LED luminaire, LORL 100 %: 12334 lm"}},
    {"sample_03.ldt", {FluxCheck::Equal, -1, 0.5 / 357, "LED luminaire, LORL 100 %: 357 lm"}},
    {"sample_11.ldt", {FluxCheck::Equal, -1, 0.005 / 64.97, "CIE 190 example: 1000 lm x LORL 64.97 %"}},
    {"defined.ies", {FluxCheck::Equal, -1, 0.005 / 13172.61, "13172.61 lm is the luminaire's own flux"}},
    {"sample_05.ldt",
     {FluxCheck::CoarseSampling, -1, 0,
      "5 deg gamma steps do not resolve the beam (5089 -> 1571 cd/klm from 0 to 10 deg); the "
      "bilinear integral is 2.4 % above 1014 lm x 100.1 %"}},
    {"defined_diffuse.ies",
     {FluxCheck::CoarseSampling, 2200 * 0.5912, 0,
      "header line 7 states LOR 0.5912; the maker's figure comes from another rule on "
      "this 5 deg table (bilinear gives 0.5933)"}},
    {"vee.ies", {FluxCheck::LampLumens, -1, 0, "ERCO downlight: lamp lumens; LOR not in the file"}},
    {"star_focused.ies", {FluxCheck::LampLumens, -1, 0, "68 lm lamp rating; LOR not in the file"}},
    {"soft_arrow.ies", {FluxCheck::LampLumens, -1, 0, "lamp lumens (75 W R-30); LOR not in the file"}},
    {"defined_spot.ies", {FluxCheck::LampLumens, -1, 0, "lamp lumens (35 W HIPAR); LOR not in the file"}},
    {"comet.ies", {FluxCheck::LampLumens, -1, 0, "2 x 11000 lm lamps; LOR not in the file"}},
    {"cylinder_narrow.ies", {FluxCheck::LampLumens, -1, 0, "5000 lm halogen lamp; LOR not in the file"}},
    {"x_arrow.ies", {FluxCheck::LampLumens, -1, 0, "100 W A-19 lamp lumens; LOR not in the file"}},
    {"area_light.ies", {FluxCheck::LampLumens, -1, 0, "41000 lm lamp rating (in [LAMP]); LOR not in the file"}},
    {"overhead.ies", {FluxCheck::LampLumens, -1, 0, "8 x 5000 lm T5HO lamps; LOR not in the file"}},
    {"examp1.ies", {FluxCheck::LampLumens, -1, 0, "2 x 2900 lm FO32T8 lamps; LOR not in the file"}},
    {"medium_scatter.ies", {FluxCheck::LampLumens, -1, 0, "HIT 20 W lamp lumens; LOR not in the file"}},
    {"ASA_15M_R2.ies", {FluxCheck::LampLumens, -1, 0, "13000 lm lamp ([_LAMPLUMENS]); LOR not in the file"}},
    {"IES_C_DETECTOR.ies",
     {FluxCheck::LampLumens, -1, 0,
      "simulated detector export: the stated 5610.84 lm is not the table's integral "
      "(0.707 of it); source unknown, only the upper bound is checked"}},
};

}  // namespace

TEST(IesFolder, EveryFileIsReadOrRefusedWithItsReason) {
  std::set<std::string> seen;
  for (const auto& entry : std::filesystem::directory_iterator(kFolder)) {
    const std::string name = entry.path().filename().string();
    seen.insert(name);
    if (kNotPhotometric.count(name)) continue;  // checked in IesDescribe
    const auto it = kExpected.find(name);
    ASSERT_NE(it, kExpected.end()) << name << " is new in the folder: add it to the table";
    const Expect& e = it->second;
    auto t = readAny(entry.path().string());
    ASSERT_TRUE(t.ok()) << name << ": " << t.error().toString();
    EXPECT_EQ(t->format, e.format) << name;
    EXPECT_EQ(t->type, PhotometricType::C) << name;
    EXPECT_EQ(t->verticalDeg.size(), e.nv) << name;
    EXPECT_EQ(t->horizontalDeg.size(), e.nh) << name;
    if (e.firstCandela > 0) {
      EXPECT_NEAR(t->candela[0], e.firstCandela, 1e-9 * e.firstCandela) << name;
    }
    for (const auto& w : e.warnings) {
      bool found = false;
      for (const auto& have : t->warnings) found |= have.find(w) != std::string::npos;
      EXPECT_TRUE(found) << name << ": no warning mentions '" << w << "'";
    }
  }
  for (const auto& [name, e] : kExpected) EXPECT_TRUE(seen.count(name)) << name << " is listed but missing";
}

// Negative luminous dimensions (round or shaped openings) are read and reported, not refused.
TEST(IesFolder, NegativeLuminousDimensionsAreReported) {
  for (const char* name : {"soft_arrow.ies", "defined_spot.ies", "vee.ies", "x_arrow.ies"}) {
    auto t = readIes(kFolder + name);
    ASSERT_TRUE(t.ok()) << t.error().toString();
    bool noted = false;
    for (const auto& [k, v] : t->keywords) noted |= k == "_LUMINOUS_OPENING" && v.find("negative") != std::string::npos;
    EXPECT_TRUE(noted) << name;
  }
}

// Tolerances: rounding = half the candela quantum over the table's solid angle, plus half a
// unit of the stated figures' last digit; sampling = |I(h) − I(2h)| / 3, the Richardson error
// estimate of a second-order rule (the bilinear integral is second order in the angle step).
TEST(IesFolder, StatedFluxEqualsTheIntegralOfTheCandelaTable) {
  for (const auto& [name, check] : kFlux) {
    SCOPED_TRACE(name + ": " + check.reason);
    auto t = readAny(kFolder + name);
    ASSERT_TRUE(t.ok()) << t.error().toString();
    const double integral = t->integratedLumens();
    const double expected = check.expectedLumens > 0 ? check.expectedLumens : t->expectedLumens();
    const double coarse = std::abs(integral - halfSampled(*t).integratedLumens());
    const double rounding = 0.5 * t->candelaQuantum * solidAngle(*t) + check.statedRelative * expected;
    const double tolerance = rounding + coarse / 3;
    ASSERT_GT(expected, 0);
    switch (check.kind) {
      case FluxCheck::Equal:
        EXPECT_NEAR(integral, expected, tolerance);
        break;
      case FluxCheck::CoarseSampling:
        EXPECT_GT(std::abs(integral - expected), tolerance) << "now within the strict tolerance: move to Equal";
        EXPECT_NEAR(integral, expected, coarse + rounding);
        break;
      case FluxCheck::LampLumens:
        EXPECT_GT(integral, 0.05 * expected);
        EXPECT_LE(integral, expected + tolerance) << "a luminaire cannot emit more than its lamps";
        break;
    }
  }
}

}  // namespace lampyris
