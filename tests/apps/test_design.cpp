// `lampyris design` (DESIGN.md §8): each generated part written as STEP, and the scene with a
// `step:` item in its place traces the same far field, within noise, as the generated one
// (independent seeds, every lit bin at family-wise 1e-3); the STEP file keeps the part's name,
// colour and layer (read back by `lampyris import`); bad input exits 2 with the scene's line.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "cli.h"
#include "grid_compare.h"
#include "trace_harness.h"

namespace lampyris {

namespace {

using namespace lampyris::testing;

const std::string kHeader =
    "version: 1\nmaterials:\n  al: {type: mirror, reflectance: 0.9}\n  pmma: {type: dielectric, ior: 1.49}\n";
const std::string kLed =
    "sources:\n  - {name: led1, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [0.5, 0.5], "
    "flux_lm: 10, distribution: lambertian, spectrum: {peak_nm: 555, fwhm_nm: 20}}\n";
const std::string kGrid =
    "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-80, 80, 4], v_deg: [-80, 80, 4]}\n";

struct DesignCase {
  const char* name;
  std::string geometry;   // the `geometry:` list
  long photons = 150000;  // per pass, of each of the two traces
};

std::vector<DesignCase> cases() {
  return {
      {"reflector",
       "  - {generate: reflector, name: Cup, source: led1, focal_mm: 8, aperture_mm: [50, 40], facets: [3, 2],\n"
       "     spread_deg: [20, 8], aim_deg: [[0, 0], [5, 0], [0, 0], [0, -5], [-5, 0], [0, 0]], material: al,\n"
       "     color: \"#C8C8C8\", layer: REFLECTOR}\n"},
      {"pillow_lens",
       "  - {generate: pillow_lens, name: Lens, plane: {center: [0, 0, 10], normal: [0, 0, 1], up: [0, 1, 0]},\n"
       "     size_mm: [24, 18], thickness_mm: 2, pitch_mm: [4, 3], spread_deg: [30, 10], face: inner,\n"
       "     material: pmma, color: \"#B00000\", layer: LENS}\n"},
      {"light_guide",
       "  - {generate: light_guide, name: Guide, path_mm: [[0, 0, 0.5], [0, 0, 30], [0, 8, 50]], diameter_mm: 6,\n"
       "     prisms: {pitch_mm: 4, depth_mm: [0.1, 0.4], angle_deg: 45, side: [0, -1, 0]}, material: pmma,\n"
       "     color: \"#FFFFFF\", layer: GUIDE}\n",
       40000},
  };
}

void PrintTo(const DesignCase& c, std::ostream* os) { *os << c.name; }

class DesignRoundTrip : public ::testing::TestWithParam<DesignCase> {};

TEST_P(DesignRoundTrip, TheWrittenSceneTracesTheSameFarField) {
  const DesignCase& c = GetParam();
  const auto dir = testDir(std::string("design-") + c.name);
  const std::string scene = writeText(dir / "scene.yaml", kHeader + "geometry:\n" + c.geometry + kLed + kGrid);
  const auto out = dir / "designed";
  const CliResult r = runLampyris("design " + scene + " --out " + out.string(), dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_TRUE(std::filesystem::exists(out / "scene.yaml"));

  const long photons = c.photons, passes = 6;
  auto generated = traceScene(dir, slurp(scene), photons, passes, 1);
  auto written = traceScene(out, slurp(out / "scene.yaml"), photons, passes, 2);
  ASSERT_EQ(generated.scene.parts.size(), written.scene.parts.size());
  EXPECT_EQ(generated.scene.generated.size(), 1u);
  EXPECT_TRUE(written.scene.generated.empty());
  const int compared = expectGridsAgreeWithinNoise(generated.grid, written.grid, passes, "generated", "from STEP");
  EXPECT_GT(compared, 20);
}

TEST_P(DesignRoundTrip, TheStepFileKeepsNameColourAndLayer) {
  const DesignCase& c = GetParam();
  const auto dir = testDir(std::string("design-names-") + c.name);
  const std::string scene = writeText(dir / "scene.yaml", kHeader + "geometry:\n" + c.geometry + kLed + kGrid);
  ASSERT_EQ(runLampyris("design " + scene + " --out " + (dir / "o").string(), dir).exitCode, 0);
  const YAML::Node sceneOut = YAML::LoadFile((dir / "o" / "scene.yaml").string());
  const std::string step = sceneOut["geometry"][0]["step"].as<std::string>();
  const CliResult imported = runLampyris("import --json " + (dir / "o" / step).string(), dir);
  ASSERT_EQ(imported.exitCode, 0) << imported.err;
  const YAML::Node parts = YAML::Load(imported.out);
  ASSERT_EQ(parts.size(), 1u);
  const YAML::Node item = YAML::Load(c.geometry)[0];
  EXPECT_EQ(parts[0]["name"].as<std::string>(), item["name"].as<std::string>());
  EXPECT_EQ(parts[0]["color"].as<std::string>(), item["color"].as<std::string>());
  EXPECT_EQ(parts[0]["layer"].as<std::string>(), item["layer"].as<std::string>());
  EXPECT_EQ(parts[0]["closed"].as<bool>(), std::string(c.name) != "reflector");
}

INSTANTIATE_TEST_SUITE_P(Kinds, DesignRoundTrip, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Design, OtherFilesTheSceneNamesAreFoundFromTheOutputFolder) {
  const auto dir = testDir("design-paths");
  writeText(dir / "spectrum.csv", "nm,value\n500,0.2\n555,1\n600,0.2\n");
  std::string led = kLed;
  led.replace(led.find("{peak_nm: 555, fwhm_nm: 20}"), 27, "{file: spectrum.csv}");
  const std::string scene = writeText(dir / "scene.yaml", kHeader + "geometry:\n" + cases()[0].geometry + led + kGrid);
  const auto out = dir / "deeper" / "out";
  ASSERT_EQ(runLampyris("design " + scene + " --out " + out.string(), dir).exitCode, 0);
  auto loaded = loadScene((out / "scene.yaml").string());
  ASSERT_TRUE(loaded) << loaded.error().toString();
  auto original = loadScene(scene);
  ASSERT_TRUE(original) << original.error().toString();
  for (double nm : {500.0, 530.0, 555.0, 590.0})
    EXPECT_EQ(loaded->sources[0].spectrum(nm), original->sources[0].spectrum(nm)) << nm << " nm";
}

TEST(Design, BadInputExitsTwoWithTheLine) {
  const auto dir = testDir("design-bad");
  const std::string plain = writeText(dir / "plain.yaml", kHeader + kLed + kGrid);
  CliResult r = runLampyris("design " + plain + " --out " + (dir / "o").string(), dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("no 'generate:'"), std::string::npos) << r.err;
  const std::string bad = writeText(
      dir / "bad.yaml", kHeader + "geometry:\n  - {generate: mirror, name: X, material: al}\n" + kLed + kGrid);
  r = runLampyris("design " + bad + " --out " + (dir / "o").string(), dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("bad.yaml:6"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("expected reflector, pillow_lens or light_guide"), std::string::npos) << r.err;
  r = runLampyris("design " + bad, dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "o" / "scene.yaml"));
}

}  // namespace

}  // namespace lampyris
