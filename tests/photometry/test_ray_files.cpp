// Ray files: every real file in tests/data/real/rayfiles is read or refused for a listed
// reason; the small ones decode to the values in the ansys/optical-automation oracle; files
// holding the same rays in different formats agree ray by ray; the real OSRAM LED's header is
// consistent with its rays and its spectrum.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "lampyris/core/cie.h"
#include "lampyris/photometry/ray_file.h"

namespace lampyris {
namespace {

const std::string kDir = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/rayfiles/";
const std::string kOsram = kDir + "rayfile_LERTDUW_S2WP_green_100k_20161013_IES_TM25.TM25RAY";

RaySet mustRead(const std::string& path) {
  auto r = readRayFile(path);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().toString());
  return r.ok() ? std::move(r).value() : RaySet{};
}

// What each file in the folder must give: a format and ray count, or a refusal whose
// message contains `refusal`.
struct Expected {
  std::string format;
  size_t rays = 0;
  std::string refusal;
};

const std::map<std::string, Expected>& expectations() {
  static const std::map<std::string, Expected> m = {
      {"rayfile_LERTDUW_S2WP_green_100k_20161013_IES_TM25.TM25RAY", {"IES TM-25-13", 100000, ""}},
      {"Cyl10k.1.tm25ray", {"IES TM-25-13", 10000, ""}},
      {"Cyl10k.1.ray", {"LightTools ASCII 2.0", 10000, ""}},
      {"ThreeRays_Wavelength.1.ray", {"LightTools binary 2.0", 3, ""}},
      {"ThreeRays_Wavelength.1.txt", {"LightTools ASCII 2.0", 3, ""}},
      {"ThreeRays_Wavelength_ZMX.ray", {"Zemax binary (spectral)", 3, ""}},
      {"ZemaxWavelengthText.txt", {"text ray table (Zemax column order)", 9, ""}},
      {"test_08_dat.DAT", {"Zemax binary (flux only)", 11, ""}},
      {"test_08_dat_flux_type_1.dat", {"Zemax binary (flux only)", 1, ""}},
      {"test_08_sdf.sdf", {"Zemax binary (spectral)", 11, ""}},
      {"test_08_ray.ray", {"Speos binary", 11, ""}},
      // Listed exceptions. The pyspeos asset ends 7 bytes into a 114th ray, without the
      // 'LTRFEND' marker every LightTools binary file ends with: it is truncated.
      {"RaysWithoutSpectralData.RAY", {"", 0, "byte 3208: found 113 whole 28-byte rays and then 7 bytes"}},
      // The oracle of the test below, not a ray file.
      {"test_08_rayfile_reference_results.json", {"", 0, "found 20 lines without a ray"}},
  };
  return m;
}

}  // namespace

// Acceptance 1: one pass over the folder; a file not listed above fails the test.
TEST(RayFiles, EveryRealFileIsReadOrRefusedForAListedReason) {
  size_t seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    const auto it = expectations().find(name);
    ASSERT_NE(it, expectations().end()) << "new file in rayfiles/: add it to the expectations";
    ++seen;
    auto r = readRayFile(entry.path().string());
    if (it->second.refusal.empty()) {
      ASSERT_TRUE(r.ok()) << r.error().toString();
      EXPECT_EQ(r->format, it->second.format);
      EXPECT_EQ(r->rays.size(), it->second.rays);
      for (const Ray& ray : r->rays) ASSERT_NEAR(length(ray.direction), 1.0, 1e-12);
    } else {
      ASSERT_FALSE(r.ok()) << r->toString();
      EXPECT_NE(r.error().toString().find(name), std::string::npos) << r.error().toString();
      EXPECT_NE(r.error().toString().find(it->second.refusal), std::string::npos) << r.error().toString();
    }
  }
  EXPECT_EQ(seen, expectations().size());
}

// Acceptance 2: the ansys/optical-automation oracle lists, per file, the photometric and
// radiometric power, the ray count, then x y z l m n wavelength[µm] energy for every ray.
// Its reader (DpfRayfile) derives lumens for a flux-only Zemax file from its one wavelength
// as W · 683 · V(λ), and reports 0 lm where the file states none.
TEST(RayFiles, Test08FilesDecodeToTheReferenceValues) {
  const YAML::Node ref = YAML::LoadFile(kDir + "test_08_rayfile_reference_results.json");
  const std::pair<const char*, const char*> cases[] = {
      {"sdf_content", "test_08_sdf.sdf"}, {"dat_content", "test_08_dat.DAT"}, {"ray_content", "test_08_ray.ray"}};
  for (const auto& [key, file] : cases) {
    SCOPED_TRACE(file);
    const YAML::Node v = ref[key];
    ASSERT_TRUE(v.IsSequence());
    const RaySet s = mustRead(kDir + file);
    auto near = [](double got, double want) { EXPECT_NEAR(got, want, 1e-6 * std::max(1.0, std::abs(want))); };
    double lumens = s.statedLumens.value_or(0);
    if (!s.statedLumens && s.singleWavelengthNm > 0 && s.fluxIsRadiometric)
      lumens = s.totalFlux * kLumensPerWatt * photopicV(s.singleWavelengthNm);
    EXPECT_NEAR(lumens, v[0].as<double>(), 2e-3);  // DPF's V(λ) table has 3 decimals
    ASSERT_TRUE(s.statedWatts.has_value());
    near(*s.statedWatts, v[1].as<double>());
    ASSERT_EQ(s.rays.size(), v[2].as<size_t>());
    ASSERT_EQ(v.size(), 3 + 8 * s.rays.size());
    for (size_t i = 0; i < s.rays.size(); ++i) {
      SCOPED_TRACE("ray " + std::to_string(i + 1));
      const Ray& r = s.rays[i];
      const size_t b = 3 + 8 * i;
      near(r.positionMm.x, v[b].as<double>());
      near(r.positionMm.y, v[b + 1].as<double>());
      near(r.positionMm.z, v[b + 2].as<double>());
      near(r.direction.x, v[b + 3].as<double>());
      near(r.direction.y, v[b + 4].as<double>());
      near(r.direction.z, v[b + 5].as<double>());
      const double nm = s.hasWavelengths ? r.wavelengthNm : s.singleWavelengthNm;
      near(nm / 1000, v[b + 6].as<double>());
      near(r.flux, v[b + 7].as<double>());
    }
  }
}

// The oracle's sdf file stores 0.486/0.587/0.656 in the flux column and 1.0 in the
// wavelength column (the Zemax order is flux, then wavelength): read as the format says, its
// wavelengths are 1000 nm, and the reader says so.
TEST(RayFiles, SwappedColumnsInTheOracleSdfAreFlagged) {
  const RaySet s = mustRead(kDir + "test_08_sdf.sdf");
  const bool flagged = std::any_of(s.warnings.begin(), s.warnings.end(), [](const std::string& w) {
    return w.find("outside 360-830 nm") != std::string::npos;
  });
  EXPECT_TRUE(flagged);
}

namespace {
void expectSameRays(const RaySet& a, const RaySet& b, double posTol, double fluxRelTol) {
  ASSERT_EQ(a.rays.size(), b.rays.size());
  ASSERT_EQ(a.hasWavelengths, b.hasWavelengths);
  for (size_t i = 0; i < a.rays.size(); ++i) {
    SCOPED_TRACE("ray " + std::to_string(i + 1));
    const Ray &p = a.rays[i], &q = b.rays[i];
    ASSERT_NEAR(length(p.positionMm - q.positionMm), 0, posTol);
    ASSERT_NEAR(length(p.direction - q.direction), 0, 1e-6);
    ASSERT_NEAR(p.flux, q.flux, fluxRelTol * std::abs(q.flux));
    ASSERT_NEAR(p.wavelengthNm, q.wavelengthNm, 1e-3);
  }
}
}  // namespace

// A second method: the same ray sets exported by different programs in different formats.
// ASCII exports carry 7 significant digits, hence the tolerances (positions up to 20 mm).
TEST(RayFiles, SameRaysInDifferentFormatsAgree) {
  {
    SCOPED_TRACE("Cyl10k: TM-25 vs LightTools ASCII");
    expectSameRays(mustRead(kDir + "Cyl10k.1.tm25ray"), mustRead(kDir + "Cyl10k.1.ray"), 2e-5, 1e-6);
  }
  const RaySet lt = mustRead(kDir + "ThreeRays_Wavelength.1.ray");
  {
    SCOPED_TRACE("ThreeRays: LightTools binary vs ASCII");
    expectSameRays(lt, mustRead(kDir + "ThreeRays_Wavelength.1.txt"), 1e-6, 1e-6);
  }
  {
    SCOPED_TRACE("ThreeRays: LightTools binary vs Zemax binary (wavelength in µm)");
    expectSameRays(lt, mustRead(kDir + "ThreeRays_Wavelength_ZMX.ray"), 1e-6, 1e-6);
  }
  EXPECT_EQ(lt.rays[0].wavelengthNm, 550);
}

// The real OSRAM LE RTDUW S2WP green channel: the header states 337 lm and 0.6938 W, one
// spectral table (450-620 nm), luminous flux per ray. Three independent checks: the rays sum
// to the stated lumens; the stated lm/W equals 683 · ∫SV/∫S of the file's own spectrum; the
// wavelengths the header gives as the range are the table's ends.
TEST(RayFiles, OsramTm25HeaderIsConsistentWithItsRaysAndSpectrum) {
  const RaySet s = mustRead(kOsram);
  EXPECT_FALSE(s.fluxIsRadiometric);
  ASSERT_TRUE(s.statedLumens && s.statedWatts);
  EXPECT_EQ(s.totalFlux, *s.statedLumens);
  EXPECT_NEAR(s.rayFluxSum, s.totalFlux, 1e-6 * s.totalFlux);  // float rays summed in double
  ASSERT_TRUE(s.spectrum.has_value());
  EXPECT_EQ(s.spectrum->minNm(), 450);
  EXPECT_EQ(s.spectrum->maxNm(), 620);
  double sv = 0, ss = 0;
  for (double nm = kCieMinNm; nm <= kCieMaxNm; nm += 1) {
    sv += (*s.spectrum)(nm)*photopicV(nm);
    ss += (*s.spectrum)(nm);
  }
  // 1 nm sums of a 2 nm table: the efficacy agrees to better than 0.1 %.
  EXPECT_NEAR(*s.statedLumens / *s.statedWatts, kLumensPerWatt * sv / ss, 1e-3 * kLumensPerWatt * sv / ss);
  EXPECT_FALSE(s.hasWavelengths);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
}

// Files whose stated flux is not the sum of their rays say so (the rays are relative weights).
TEST(RayFiles, RelativeRayWeightsAreReported) {
  for (const char* f : {"Cyl10k.1.tm25ray", "Cyl10k.1.ray", "test_08_ray.ray", "test_08_dat_flux_type_1.dat"}) {
    SCOPED_TRACE(f);
    const RaySet s = mustRead(kDir + f);
    EXPECT_GT(std::abs(s.rayFluxSum - s.totalFlux), 1e-3 * s.totalFlux);
    const bool said = std::any_of(s.warnings.begin(), s.warnings.end(),
                                  [](const std::string& w) { return w.find("relative weights") != std::string::npos; });
    EXPECT_TRUE(said);
  }
}

// `lampyris info` tells ray files from spectra by content: every file in rayfiles/ (the
// truncated one too, so that it gets the ray reader's message) but the JSON oracle, and no
// file in spectra/.
TEST(RayFiles, RayFilesAreToldFromSpectra) {
  for (const auto& [name, e] : expectations())
    EXPECT_EQ(looksLikeRayFile(kDir + name), name.find(".json") == std::string::npos) << name;
  const std::string spectra = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/spectra/";
  for (const auto& entry : std::filesystem::directory_iterator(spectra))
    EXPECT_FALSE(looksLikeRayFile(entry.path().string())) << entry.path();
}

TEST(RayFiles, DescribeGivesTheHeaderInTextAndJson) {
  auto text = describeRayFile(kOsram, false);
  ASSERT_TRUE(text.ok()) << text.error().toString();
  EXPECT_NE(text->find("IES TM-25-13"), std::string::npos);
  EXPECT_NE(text->find("337 lm"), std::string::npos);
  auto json = describeRayFile(kOsram, true);
  ASSERT_TRUE(json.ok());
  const YAML::Node j = YAML::Load(*json);  // yaml-cpp parses JSON: the output is well formed
  EXPECT_EQ(j["rays"].as<size_t>(), 100000u);
  EXPECT_EQ(j["flux_unit"].as<std::string>(), "lm");
  EXPECT_NEAR(j["stated_W"].as<double>(), 0.6937906, 1e-6);
  EXPECT_EQ(j["spectrum"]["samples"].as<int>(), 86);
}

}  // namespace lampyris
