// Spectrum files: the real files in tests/data/real/spectra read in their layouts; the CIE
// LED illuminants' chromaticities computed with lampyris/core/cie.h match CIE 015:2018; the
// CIE tables read back their published checksums; malformed files are refused with a line.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "lampyris/core/cie.h"
#include "lampyris/photometry/spectrum_files.h"

namespace lampyris {
namespace {

const std::string kDir = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/spectra/";

SpectrumTable mustRead(const std::string& path) {
  auto t = readSpectrumTable(path);
  EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().toString());
  return t.ok() ? std::move(t).value() : SpectrumTable{};
}

// CIE 015:2018 (Colorimetry, 4th ed., doi:10.25039/TR.015.2018), table 12, CIE 1931 2° (x, y)
// of the typical LED illuminants, 4 decimals, as tabulated in colour-science
// (colour/colorimetry/datasets/illuminants/chromaticity_coordinates.py, which cites Carter
// et al. 2018, CIE 015:2018). The metadata JSON next to the CSV gives only the CCT.
const std::map<std::string, std::pair<double, double>> kCie015LedXy = {
    {"LED-B1", {0.4560, 0.4078}},   {"LED-B2", {0.4357, 0.4012}}, {"LED-B3", {0.3756, 0.3723}},
    {"LED-B4", {0.3422, 0.3502}},   {"LED-B5", {0.3118, 0.3236}}, {"LED-BH1", {0.4474, 0.4066}},
    {"LED-RGB1", {0.4557, 0.4211}}, {"LED-V1", {0.4548, 0.4044}}, {"LED-V2", {0.3781, 0.3775}},
};

}  // namespace

// Acceptance 5. The metadata's columnHeaders list the CSV's columns in order with the CIE
// names (the CSV's own header labels them differently: "2800K(CIE BH2)" is LED-RGB1). An (x, y)
// given in the metadata would be used; it has none, so CIE 015:2018's published values are.
TEST(SpectrumFiles, CieLedIlluminantChromaticitiesMatchCie015) {
  const YAML::Node meta = YAML::LoadFile(kDir + "CIE_illum_LEDs_1nm.csv_metadata.json");
  const YAML::Node headers = meta["datatableInfo"]["columnHeaders"];
  const SpectrumTable t = mustRead(kDir + "CIE_illum_LEDs_1nm.csv");
  ASSERT_EQ(headers.size(), t.columns.size() + 1);
  for (size_t k = 0; k < t.columns.size(); ++k) {
    const YAML::Node h = headers[k + 1];
    const std::string name = h["title"].as<std::string>();
    SCOPED_TRACE(name + " = CSV column '" + t.columns[k] + "'");
    std::pair<double, double> published;
    if (h["x"] && h["y"]) {
      published = {h["x"].as<double>(), h["y"].as<double>()};
    } else {
      ASSERT_TRUE(kCie015LedXy.count(name));
      published = kCie015LedXy.at(name);
    }
    auto s = readSpectrumColumn(kDir + "CIE_illum_LEDs_1nm.csv", t.columns[k]);
    ASSERT_TRUE(s.ok()) << s.error().toString();
    const XYZ c = spectrumToXYZ(*s);
    EXPECT_NEAR(c.x(), published.first, 0.0005);
    EXPECT_NEAR(c.y(), published.second, 0.0005);
  }
}

// The metadata's own validations: the sums of the columns of the original CSV (wavelength
// first) and the values of row 120. Both say every number was read, and into its column.
TEST(SpectrumFiles, CieLedTableReadsBackTheMetadataChecksums) {
  const YAML::Node meta = YAML::LoadFile(kDir + "CIE_illum_LEDs_1nm.csv_metadata.json");
  const SpectrumTable t = mustRead(kDir + "CIE_illum_LEDs_1nm.csv");
  std::vector<double> sums, row;
  for (const YAML::Node& v : meta["datatableInfo"]["validations"]) {
    const std::string type = v["validationType"].as<std::string>();
    std::string list = v["validationValue"].as<std::string>();
    if (type == "sumOfColumns") list = list.substr(1, list.size() - 2);
    std::vector<double>& into = type == "sumOfColumns" ? sums : row;
    for (size_t start = 0; start <= list.size();) {
      const size_t end = std::min(list.find(',', start), list.size());
      into.push_back(std::stod(list.substr(start, end - start)));
      start = end + 1;
    }
  }
  ASSERT_EQ(sums.size(), t.columns.size() + 1);
  double nmSum = 0;
  for (double nm : t.nm) nmSum += nm;
  EXPECT_DOUBLE_EQ(nmSum, sums[0]);
  for (size_t k = 0; k < t.columns.size(); ++k) {
    double s = 0;
    for (double v : t.values[k]) s += v;
    EXPECT_NEAR(s, sums[k + 1], 1e-9 * sums[k + 1]) << t.columns[k];
  }
  ASSERT_EQ(row.size(), t.columns.size() + 1);
  const size_t i = size_t(row[0] - t.nm.front());  // 1 nm steps from 380 nm
  EXPECT_EQ(t.nm[i], row[0]);
  for (size_t k = 0; k < t.columns.size(); ++k) EXPECT_DOUBLE_EQ(t.values[k][i], row[k + 1]);
}

// CIE 015 publishes the chromaticities of illuminants A (0.44758, 0.40745) and D65
// (0.31272, 0.32903); the CIE 1 nm tables in the folder give them within 0.0001.
TEST(SpectrumFiles, CieIlluminantsAAndD65GiveTheirPublishedChromaticity) {
  const std::pair<const char*, std::pair<double, double>> cases[] = {{"CIE_std_illum_A_1nm.csv", {0.44758, 0.40745}},
                                                                     {"CIE_std_illum_D65.csv", {0.31272, 0.32903}}};
  for (const auto& [file, xy] : cases) {
    SCOPED_TRACE(file);
    auto s = readSpectrum(kDir + file);
    ASSERT_TRUE(s.ok()) << s.error().toString();
    const XYZ c = spectrumToXYZ(*s);
    EXPECT_NEAR(c.x(), xy.first, 1e-4);
    EXPECT_NEAR(c.y(), xy.second, 1e-4);
  }
}

// Columns chosen by name: V(λ) of CIE_sle_photopic.csv and ȳ of CIE_xyz_1931_2deg.csv are the
// same function, and both equal core's embedded table.
TEST(SpectrumFiles, ColumnsByNameAgreeWithTheEmbeddedCieTable) {
  auto v = readSpectrumColumn(kDir + "CIE_sle_photopic.csv", "V");
  auto y = readSpectrumColumn(kDir + "CIE_xyz_1931_2deg.csv", " y ");  // case and blanks ignored
  auto z = readSpectrumColumn(kDir + "CIE_xyz_1931_2deg.csv", "Z");
  ASSERT_TRUE(v.ok() && y.ok() && z.ok());
  for (double nm = 360; nm <= 830; nm += 1) {
    EXPECT_NEAR((*v)(nm), photopicV(nm), 1e-12) << nm;
    EXPECT_NEAR((*y)(nm), photopicV(nm), 1e-12) << nm;
    EXPECT_NEAR((*z)(nm), cmf(nm).Z, 1e-12) << nm;
  }
  auto missing = readSpectrumColumn(kDir + "CIE_xyz_1931_2deg.csv", "W");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().toString().find("found no column 'W', expected one of 'X', 'Y', 'Z'"), std::string::npos)
      << missing.error().toString();
}

// The vendor layouts: Speos (name, stated count), LightTools dfat (name, keywords), and the
// OSRAM two-column halves of one white LED. Where core's two-column reader also reads the
// file, both readers give the same samples.
TEST(SpectrumFiles, VendorLayoutsAreRead) {
  const SpectrumTable green = mustRead(kDir + "Green Spectrum.spectrum");
  EXPECT_EQ(green.format, "Speos spectrum v1.0");
  EXPECT_EQ(green.name, "Green");
  EXPECT_EQ(green.nm.size(), 101u);
  const SpectrumTable r04 = mustRead(kDir + "R04.spectrum");
  EXPECT_EQ(r04.nm, (std::vector<double>{360, 830}));
  EXPECT_EQ(r04.values[0], (std::vector<double>{4, 4}));
  const SpectrumTable white = mustRead(kDir + "LEDWhite.txt");
  EXPECT_EQ(white.format, "LightTools spectral data (dfat 1.0)");
  EXPECT_EQ(white.name, "Some typical white LED spectrum");
  EXPECT_TRUE(white.warnings.empty());
  for (const char* f :
       {"LERTDUW_S2WP_binBQ_white-blue_20110706_spectrum.txt", "LERTDUW_S2WP_binBQ_white-yellow_20110706_spectrum.txt",
        "LEDWhite.txt", "Green Spectrum.spectrum", "CIE_std_illum_D65.csv"}) {
    SCOPED_TRACE(f);
    const SpectrumTable t = mustRead(kDir + f);
    auto core = readSpectrumFile(kDir + f, Spectrum::Outside::Zero);
    ASSERT_TRUE(core.ok()) << core.error().toString();
    EXPECT_EQ(core->wavelengths(), t.nm);
    EXPECT_EQ(core->values(), t.values[0]);
  }
  EXPECT_EQ(mustRead(kDir + "LERTDUW_S2WP_binBQ_white-blue_20110706_spectrum.txt").nm.back(), 510);
  EXPECT_EQ(mustRead(kDir + "LERTDUW_S2WP_binBQ_white-yellow_20110706_spectrum.txt").nm.front(), 510);
}

TEST(SpectrumFiles, DescribeListsEveryColumn) {
  auto json = describeSpectrumFile(kDir + "CIE_illum_LEDs_1nm.csv", true);
  ASSERT_TRUE(json.ok()) << json.error().toString();
  const YAML::Node j = YAML::Load(*json);
  EXPECT_EQ(j["samples"].as<int>(), 401);
  ASSERT_EQ(j["columns"].size(), 9u);
  EXPECT_NEAR(j["columns"][0]["x"].as<double>(), 0.4560, 0.0005);
  auto text = describeSpectrumFile(kDir + "Green Spectrum.spectrum", false);
  ASSERT_TRUE(text.ok());
  EXPECT_NE(text->find("Speos spectrum v1.0"), std::string::npos);
  EXPECT_NE(text->find("non-uniform"), std::string::npos);
}

namespace {
class SpectrumFileErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("lampyris_spectrum_errors_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::filesystem::path dir_;
};
}  // namespace

TEST_F(SpectrumFileErrors, EachProblemNamesItsLine) {
  const std::pair<std::string, std::vector<std::string>> cases[] = {
      {"OPTIS - Spectrum file v1.0\nRed\n4\n600\t1\n610\t2\n620\t1\n",
       {":6:", "found the end of the file after 3 samples", "expected the 4"}},
      {"OPTIS - Spectrum file v1.0\nRed\n2\n600\t1\n610\t2\n620\t1\n",
       {":6:", "after the 2 samples the header states", "expected the end"}},
      {"OPTIS - Spectrum file v1.0\nRed\nmany\n600\t1\n", {":3:", "found 'many'", "expected the sample count"}},
      {"OPTIS - Spectrum file v3.0\nRed\n2\n600\t1\n610\t2\n", {":1:", "expected version v1 or v1.0"}},
      {"nm,a,b\n500,1,2\n510,1\n", {":3:", "found 2 numbers, expected 3 like the first data row"}},
      {"nm,a\n500,1\n500,2\n", {":3:", "found wavelength 500 not above the previous one"}},
      {"nm,a\n500,1\n510,-0.5\n", {":3:", "found negative value -0.5 in column 2", "expected values >= 0"}},
      {"nm,a\n500,1\n510,x\n", {":3:", "found '510,x'", "expected 2 numbers"}},
      {"just a title\n", {"found no rows of numbers"}},
  };
  int i = 0;
  for (const auto& [text, expected] : cases) {
    const std::string path = write("case" + std::to_string(i++) + ".csv", text);
    SCOPED_TRACE(text);
    auto t = readSpectrumTable(path);
    ASSERT_FALSE(t.ok());
    const std::string msg = t.error().toString();
    EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;
    for (const auto& s : expected) EXPECT_NE(msg.find(s), std::string::npos) << "missing '" << s << "' in: " << msg;
  }
}

// The same table in µm (semicolon separated) and in nm (blank separated) reads the same.
TEST_F(SpectrumFileErrors, MicrometresAreConverted) {
  auto um = readSpectrumTable(write("um.txt", "lambda_um;a;b\n0.50;1;4\n0.55;2;5\n0.60;3;6\n"));
  auto nm = readSpectrumTable(write("nm.txt", "# same in nm\n500 1 4\n550 2 5\n600 3 6\n"));
  ASSERT_TRUE(um.ok() && nm.ok());
  EXPECT_TRUE(um->micrometres);
  EXPECT_EQ(um->columns, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(nm->columns, (std::vector<std::string>{"column 2", "column 3"}));
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(um->nm[i], nm->nm[i], 1e-9);
    EXPECT_EQ(um->values[1][i], nm->values[1][i]);
  }
}

}  // namespace lampyris
