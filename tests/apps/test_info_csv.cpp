// `lampyris info` on the repository's own CSV files: a spectrum (data/materials) is described as
// a spectrum table, a BSDF table in the contract's columns as a BSDF, each also as valid JSON.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "cli.h"
#include "test_dir.h"

namespace lampyris {
namespace {

// `scratch`: a folder of the test's own (ctest runs the tests side by side, and a test folder is
// emptied when it is made).
void expectDescribed(const std::string& scratch, const std::string& file, const std::string& says) {
  const auto dir = testing::testDir(scratch);
  const auto text = testing::runLampyris("info " + file, dir);
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find(says), std::string::npos) << text.out;
  const auto json = testing::runLampyris("info " + file + " --json", dir);
  ASSERT_EQ(json.exitCode, 0) << json.err;
  EXPECT_NO_THROW((void)YAML::Load(json.out)) << json.out;  // JSON is YAML
  EXPECT_TRUE(YAML::Load(json.out).IsMap()) << json.out;
}

TEST(InfoCsv, ASpectrumCsvIsASpectrumTable) {
  expectDescribed("info_csv_spectrum", std::string(LAMPYRIS_SOURCE_DIR) + "/data/materials/red_pmma_3mm.csv",
                  "samples");
}

TEST(InfoCsv, ABsdfCsvIsABsdfTable) {
  expectDescribed("info_csv_bsdf", std::string(LAMPYRIS_TEST_DATA_DIR) + "/closed_form_bsdf/abg.csv",
                  "BRDF incidence 0°");
}

}  // namespace
}  // namespace lampyris
