// Measured tables: the real files load (or are refused with a clear reason), the tabulated
// BSDFs pass the shared checks, a Lambertian table reproduces Lambert, malformed tables give
// one error naming file, line and problem.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "bsdf_checks.h"
#include "lampyris/bsdf/measured.h"
#include "lampyris/bsdf/models.h"
#include "lampyris/core/rng.h"
#include "lampyris/core/sampling.h"
#include "lampyris/core/text.h"

namespace lampyris {
namespace {

const std::string kReal = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/bsdf/";

std::string tempFile(const std::string& name, const std::string& content) {
  const auto dir = std::filesystem::temp_directory_path() / "lampyris_bsdf_tests";
  std::filesystem::create_directories(dir);
  const auto path = (dir / name).string();
  std::ofstream(path) << content;
  return path;
}

TEST(RealTables, LoadAndDescribe) {
  for (const char* name :
       {"test_13_planesymmetric_brdf_zemax.bsdf", "test_brdf_viewer_2D_data.csv", "2011-SA1.XML", "sawtooth.xml"}) {
    const auto d = describeBsdfFile(kReal + name, false);
    ASSERT_TRUE(d.ok()) << d.error().toString();
    std::cout << *d;
    const auto b = loadMeasuredBsdf(kReal + name);
    ASSERT_TRUE(b.ok()) << b.error().toString();
  }
}

// Files that are not Klems matrices or not complete are refused with their reason.
TEST(RealTables, RefusedWithReason) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"testBSDF.xml", "tensor-tree BSDFs are not supported"},
      {"2011-SA1-Small-TabSeparated.XML", "expected 21025 (145 × 145 Klems patches)"},
      {"2011-SA1-Small-CommaSeparated-SingleColumnScattering.XML", "expected 21025"},
      {"THMZ-Geometry-DifferentCapsAttributes.XML", "expected 21025"},
      {"R_test.anisotropicbsdf", "Speos BSDF files are not supported"},
      {"test_13_planesymmetric_brdf_speos_reference.anisotropicbsdf", "Speos BSDF files are not supported"},
  };
  for (const auto& [name, reason] : cases) {
    const auto b = loadMeasuredBsdf(kReal + name);
    ASSERT_FALSE(b.ok()) << name;
    EXPECT_NE(b.error().toString().find(reason), std::string::npos) << b.error().toString();
    EXPECT_NE(b.error().toString().find(name), std::string::npos) << b.error().toString();
  }
}

// The tabulated BSDFs through the shared checks (not reciprocal: measured data).
TEST(TabulatedBsdf, RealTablesPassTheChecks) {
  BsdfCheckSpec spec;
  spec.reciprocal = false;
  for (const char* name : {"test_13_planesymmetric_brdf_zemax.bsdf", "test_brdf_viewer_2D_data.csv"}) {
    const auto b = loadMeasuredBsdf(kReal + name);
    ASSERT_TRUE(b.ok()) << b.error().toString();
    checkBsdf(**b, spec);
  }
  spec.backSide = true;  // the Klems fabric has front and back data
  const auto k = loadMeasuredBsdf(kReal + "2011-SA1.XML");
  ASSERT_TRUE(k.ok()) << k.error().toString();
  checkBsdf(**k, spec);
}

// Acceptance 5's helper: a table made from Lambert traces as Lambert (values, energy, sampling).
TEST(TabulatedBsdf, LambertianTableIsLambert) {
  const auto lambert = makeLambertReflection(Spectrum::constant(0.8));
  const auto path = tempFile("lambert.csv", tabulateBsdfAsCsv(*lambert, {0, 20, 40, 60, 80, 89}));
  const auto table = loadMeasuredBsdf(path);
  ASSERT_TRUE(table.ok()) << table.error().toString();
  Rng rng(9, 0, 0);
  for (int k = 0; k < 1000; ++k) {
    const Vec3d wo = sampleCosineHemisphere(rng.uniform(), rng.uniform());
    const Vec3d wi = sampleCosineHemisphere(rng.uniform(), rng.uniform());
    EXPECT_NEAR((*table)->eval(wo, wi, 550, TransportMode::Importance), 0.8 / std::numbers::pi, 1e-9);
  }
  for (double theta : {0.0, 45.0, 85.0}) {
    const auto f = testing::whiteFurnace(**table, testing::incidentDirection(theta));
    EXPECT_NEAR(f.albedo, 0.8, 4 * f.standardError + 1e-3) << f.toString();
  }
  BsdfCheckSpec spec;
  spec.reciprocal = true;  // a constant table is reciprocal
  checkBsdf(**table, spec);
}

// Malformed tables: one Error naming the file, the line and the problem.
struct Malformed {
  std::string name, content;
  int line;
  std::string problem;
};

std::string zemax(const std::string& aoi, const std::string& rows2) {
  return "Source Measured\nSymmetry PlaneSymmetrical\nSpectralContent Monochrome\nScatterType BRDF\nSampleRotation "
         "1\n0\n"
         "AngleOfIncidence 2\n" +
         aoi +
         "\nScatterAzimuth 3\n0 90 180\nScatterRadial 3\n0 10 30\nMonochrome\nDataBegin\n"
         "TIS 0.5\n0.3 0.2 0.1\n0.3 0.2 0.1\n0.3 0.2 0.1\nTIS 0.5\n" +
         rows2;
}
const std::string kRows = "0.3 0.2 0.1\n0.3 0.2 0.1\n0.3 0.2 0.1\n";
const std::string kCsvHeader = "theta_i_deg,phi_i_deg,theta_s_deg,phi_s_deg,value\n";

TEST(MalformedTables, ErrorNamesFileLineAndProblem) {
  const std::vector<Malformed> cases = {
      {"valid.bsdf", zemax("10 40", kRows + "DataEnd\n"), 0, ""},
      {"no_dataend.bsdf", zemax("10 40", kRows), 22, "expected DataEnd"},
      {"short_row.bsdf", zemax("10 40", "0.3 0.2\n" + kRows + "DataEnd\n"), 20, "found 2 values, expected 3"},
      {"extra_rows.bsdf", zemax("10 40", kRows + kRows + "DataEnd\n"), 23, "expected DataEnd"},
      {"nan.bsdf", zemax("10 40", "0.3 nan 0.1\n0.3 0.2 0.1\n0.3 0.2 0.1\nDataEnd\n"), 20, "expected a finite number"},
      {"negative.bsdf", zemax("10 40", "0.3 -0.2 0.1\n0.3 0.2 0.1\n0.3 0.2 0.1\nDataEnd\n"), 20,
       "found negative BSDF value -0.2"},
      {"aoi_range.bsdf", zemax("10 95", kRows + "DataEnd\n"), 8, "found AngleOfIncidence 95"},
      {"aoi_count.bsdf", zemax("10", kRows + "DataEnd\n"), 9,
       "found 1 values of AngleOfIncidence before 'ScatterAzimuth', expected 2"},
      {"csv_nan.csv", kCsvHeader + "10,0,0,0,0.2\n10,0,0,90,NaN\n", 3, "expected a finite number"},
      {"csv_negative.csv", kCsvHeader + "10,0,0,0,-1\n", 2, "found negative BSDF value -1"},
      {"csv_angle.csv", kCsvHeader + "10,0,200,0,0.1\n", 2, "found theta_s_deg 200"},
      {"csv_fields.csv", kCsvHeader + "10,0,0,0.1\n", 2, "found 4 fields, expected 5"},
      {"csv_grid.csv", kCsvHeader + "10,0,0,0,0.1\n10,0,10,0,0.1\n10,0,10,90,0.1\n", 4,
       "expected the full grid of 2 theta_s × 2 phi_s"},
      {"gonio_nan.csv", "Incident_angle,Measure_angle, 550nm\n10,-10,0.9\n10,0,nan\n", 3, "expected a finite number"},
  };
  for (const auto& c : cases) {
    const auto path = tempFile(c.name, c.content);
    const auto b = loadMeasuredBsdf(path);
    if (c.problem.empty()) {
      EXPECT_TRUE(b.ok()) << c.name << ": " << b.error().toString();
      continue;
    }
    ASSERT_FALSE(b.ok()) << c.name;
    const std::string msg = b.error().toString();
    EXPECT_EQ(msg.find(path + ":" + std::to_string(c.line) + ":"), 0u) << c.name << ": " << msg;
    EXPECT_NE(msg.find(c.problem), std::string::npos) << c.name << ": " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace lampyris
