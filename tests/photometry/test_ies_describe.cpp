// describePhotometricFile: what `lampyris info` prints for IES and EULUMDAT files.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "lampyris/core/text.h"
#include "lampyris/photometry/describe.h"
#include "lampyris/photometry/ies.h"

namespace lampyris {

namespace {
const std::string kFolder = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/photometry/";

// The number after `"key": ` in a JSON text (enough for this flat test).
double jsonNumber(const std::string& json, const std::string& key) {
  const size_t at = json.find("\"" + key + "\": ");
  EXPECT_NE(at, std::string::npos) << key;
  return std::stod(json.substr(at + key.size() + 4));
}
}  // namespace

TEST(IesDescribe, TextNamesVersionTypeAnglesSymmetryAndWarnings) {
  auto d = describePhotometricFile(kFolder + "examp1.ies", false);
  ASSERT_TRUE(d.ok()) << d.error().toString();
  for (const char* s : {"LM-63-1995", "C (C-gamma", "73, 0 to 180 deg", "5, 0 to 90 deg", "quadrant", "5800 lm",
                        "[LUMCAT]:", "251602SN-12EO", "warning:", "IESNA95"})
    EXPECT_NE(d->find(s), std::string::npos) << s << "\n" << *d;
}

// The JSON numbers equal what the reader and the table compute (and the file states).
TEST(IesDescribe, JsonCarriesTheTableFigures) {
  for (const char* name : {"ASA_15M_R2.ies", "sample_11.ldt"}) {
    auto d = describePhotometricFile(kFolder + name, true);
    ASSERT_TRUE(d.ok()) << d.error().toString();
    const std::string& j = *d;
    EXPECT_EQ(j.front(), '{');
    EXPECT_NE(j.find("\"photometric_type\": \"C\""), std::string::npos);
    if (std::string(name) == "ASA_15M_R2.ies") {
      EXPECT_EQ(jsonNumber(j, "stated_lm"), 13000);  // counts line: 1 lamp x 13000 lm
      EXPECT_NE(j.find("\"light_output_ratio\": null"), std::string::npos);
      EXPECT_NE(j.find("\"horizontal_deg\": {\"count\": 73, \"first\": 0, \"last\": 180}"), std::string::npos);
      EXPECT_NEAR(jsonNumber(j, "integrated_lm"), readIes(kFolder + name)->integratedLumens(), 1e-9);
    } else {
      EXPECT_DOUBLE_EQ(jsonNumber(j, "light_output_ratio"), 0.6497);  // LORL 64.97 %
      EXPECT_NEAR(jsonNumber(j, "integrated_lm"), 649.7, 0.2);        // CIE 190: 1000 lm x 64.97 %
    }
  }
}

// The refusal goes by the extension, so the test first reads each file and checks it is what it
// claims to refuse, a UGR table of 19 rows × 10 values: without the file it fails, naming it.
TEST(IesDescribe, RefusesWhatIsNotAPhotometricFile) {
  for (const char* name :
       {"ugr_table_01_Dialux.csv", "ugr_table_01_Relux.csv", "ugr_table_11_Relux.csv", "ugr_table_11_cie190.csv"}) {
    auto text = readWholeFile(kFolder + name);
    ASSERT_TRUE(text.ok()) << text.error().toString();
    size_t rows = 0;
    for (auto line : splitLines(*text))
      if (!trim(line).empty()) {
        ++rows;
        EXPECT_EQ(splitAny(line, ",", false).size(), 10u) << name << ": " << line;
      }
    EXPECT_EQ(rows, 19u) << name;
    auto d = describePhotometricFile(kFolder + name, false);
    ASSERT_FALSE(d.ok()) << name;
    EXPECT_NE(d.error().message.find("found extension '.csv', expected .ies or .ldt"), std::string::npos)
        << d.error().toString();
  }
  auto missing = describePhotometricFile("/nonexistent/x.ies", false);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().file, "/nonexistent/x.ies");
}

}  // namespace lampyris
