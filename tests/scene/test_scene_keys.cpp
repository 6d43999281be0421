// Unknown keys in every map of the scene file: reported first, with the file, the key's line and
// the closest valid key, never as the missing key they were meant to be; keys that do not apply
// beside the others are reported too.
#include <gtest/gtest.h>

#include "scene_text.h"

namespace lampyris {
namespace {

using testing::lineOf;
using testing::loadSceneText;
using testing::replaced;

const std::string kScene = R"(version: 1
units: mm
materials:
  white: {type: lambert, reflectance: 0.8}
  al: {type: mirror, reflectance: 0.88}
  pmma:
    type: dielectric
    ior: 1.49
    internal_transmittance: {value: 0.85, thickness_mm: 3}
    medium: {scattering_per_mm: 0.01, g: 0.5}
geometry:
  - name: back
    shape: {type: disk, center: [0, 0, -1], normal: [0, 0, 1], radius: 10}
    material: white
  - name: lens
    shape: {type: box, min: [-5, -5, 5], max: [5, 5, 7]}
    material: pmma
    transform: {translate: [0, 0, 1], rotate_deg: [0, 0, 10], scale: 1}
sources:
  - name: led
    position: [0, 0, 0]
    axis: [0, 0, 1]
    emitter_mm: [1, 1]
    flux_lm: 100
    distribution: lambertian
    spectrum: {peak_nm: 620, fwhm_nm: 20}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-10, 10, 5], v_deg: [-10, 10, 5]}
  images:
    - {name: front, view: {h_deg: 0, v_deg: 0}, pixels: [8, 8], pixel_mm: 1}
regulation: {standard: UN-R148, function: stop, category: S1, color: red}
trace: {photons_per_pass: 1000, min_passes: 2, max_passes: 4, seed: 3}
)";

TEST(SceneKeys, TheBaseSceneLoads) {
  auto s = loadSceneText("base", kScene);
  ASSERT_TRUE(s.ok()) << s.error().toString();
  EXPECT_EQ(s->materials.size(), 3u);
  EXPECT_EQ(s->parts.size(), 2u);
  ASSERT_EQ(s->sources.size(), 1u);
  EXPECT_EQ(s->sources[0].fluxLm, 100);
  EXPECT_EQ(s->images.size(), 1u);
  EXPECT_EQ(s->trace.seed, 3u);
  EXPECT_EQ(s->trace.maxPasses, 4);
  EXPECT_EQ(s->materials[2]->medium.g, 0.5);
}

struct Misspelt {
  const char* map;    // where the key is
  const char* from;   // text of the good scene
  const char* to;     // the same with the key misspelt
  const char* key;    // the misspelt key
  const char* valid;  // the key it should have been
};

// One misspelt key per map of the scene file; many are required keys, whose absence would
// otherwise be the first error.
const Misspelt kMisspelt[] = {
    {"top level", "units: mm", "unit: mm", "unit", "units"},
    {"top level", "sources:", "source:", "source", "sources"},
    {"top level", "detectors:", "detector:", "detector", "detectors"},
    {"material lambert", "reflectance: 0.8", "reflectence: 0.8", "reflectence", "reflectance"},
    {"material dielectric", "ior: 1.49", "iro: 1.49", "iro", "ior"},
    {"internal_transmittance", "thickness_mm: 3", "thickness: 3", "thickness", "thickness_mm"},
    {"medium", "scattering_per_mm", "scatering_per_mm", "scatering_per_mm", "scattering_per_mm"},
    {"medium", "g: 0.5", "gg: 0.5", "gg", "g"},
    {"geometry item", "material: white", "materal: white", "materal", "material"},
    {"geometry item (step)", "geometry:\n",
     "geometry:\n  - {step: lamp.step, tesselation: {chordal_mm: 0.1}, assign: [{default: white}]}\n", "tesselation",
     "tessellation"},
    {"shape", "radius: 10", "raduis: 10", "raduis", "radius"},
    {"shape", "center: [0, 0, -1]", "centre: [0, 0, -1]", "centre", "center"},
    {"shape", "type: box", "typ: box", "typ", "type"},
    {"transform", "rotate_deg", "rotate", "rotate", "rotate_deg"},
    {"source", "flux_lm: 100", "flux_lumen: 100", "flux_lumen", "flux_lm"},
    {"source", "distribution: lambertian", "distrbution: lambertian", "distrbution", "distribution"},
    {"source", "position: [0, 0, 0]", "postion: [0, 0, 0]", "postion", "position"},
    {"distribution", "distribution: lambertian", "distribution: {iess: led.ies}", "iess", "ies"},
    {"spectrum", "peak_nm: 620", "peak: 620", "peak", "peak_nm"},
    {"detectors", "  intensity:", "  intensty:", "intensty", "intensity"},
    {"intensity", "h_deg: [-10", "hdeg: [-10", "hdeg", "h_deg"},
    {"image", "pixel_mm: 1", "pixels_mm: 1", "pixels_mm", "pixel_mm"},
    {"view", "view: {h_deg: 0", "view: {hdeg: 0", "hdeg", "h_deg"},
    {"regulation", "standard: UN-R148", "standart: UN-R148", "standart", "standard"},
    {"regulation", "color: red", "colour: red", "colour", "color"},
    {"trace", "photons_per_pass", "photon_per_pass", "photon_per_pass", "photons_per_pass"},
    {"trace", "min_passes: 2", "min_pases: 2", "min_pases", "min_passes"},
};

TEST(SceneKeys, AMisspeltKeyInAnyMapIsReportedFirstWithItsLineAndTheValidKey) {
  int index = 0;
  for (const Misspelt& c : kMisspelt) {
    SCOPED_TRACE(std::string(c.map) + ": " + c.key);
    ASSERT_NE(kScene.find(c.from), std::string::npos);
    const std::string text = replaced(kScene, c.from, c.to);
    auto s = loadSceneText("misspelt" + std::to_string(index++), text);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().message, std::string("unknown key '") + c.key + "' (did you mean '" + c.valid + "'?)");
    EXPECT_EQ(s.error().line, lineOf(text, std::string(c.key) + ":"));
    EXPECT_NE(s.error().file.find("scene.yaml"), std::string::npos);
  }
}

TEST(SceneKeys, KeysInSeveralMapsAreReportedTogetherFromTheFirstInTheFile) {
  // An optional key misspelt in the geometry, a required one in the source: loading goes on
  // past the first, fails for want of the second, and reports both.
  std::string text = replaced(kScene, "flux_lm: 100", "flux_lumen: 100");
  text = replaced(text, "rotate_deg", "rotate");
  auto s = loadSceneText("two_misspelt", text);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().line, lineOf(text, "rotate:"));  // geometry comes before the sources
  const std::string m = s.error().message;
  EXPECT_NE(m.find("'rotate' (line " + std::to_string(lineOf(text, "rotate:")) + ", did you mean 'rotate_deg'?)"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("'flux_lumen' (line " + std::to_string(lineOf(text, "flux_lumen")) + ", did you mean 'flux_lm'?)"),
            std::string::npos)
      << m;
  EXPECT_EQ(m.find("missing"), std::string::npos) << m;
}

struct NotUsed {
  const char* from;
  const char* to;
  const char* key;
};

TEST(SceneKeys, AKeyThatDoesNotApplyBesideTheOthersIsReported) {
  const NotUsed cases[] = {
      {"fwhm_nm: 20}", "fwhm_nm: 20, blackbody_k: 5000}", "blackbody_k"},                       // two spectra
      {"type: mirror, reflectance: 0.88", "type: mirror, reflectance: 0.88, ior: 1.5", "ior"},  // not a mirror's
      {"type: disk, center", "type: disk, size: [1, 2], center", "size"},                       // a rectangle's
      {"pixels: [8, 8]", "pixels: [8, 8], position: [0, 0, 50], look_at: [0, 0, 0]", "view"},   // perspective
  };
  int index = 0;
  for (const NotUsed& c : cases) {
    SCOPED_TRACE(c.key);
    ASSERT_NE(kScene.find(c.from), std::string::npos);
    const std::string text = replaced(kScene, c.from, c.to);
    auto s = loadSceneText("not_used" + std::to_string(index++), text);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().message,
              std::string("key '") + c.key + "' not used: it does not apply beside the other keys given");
    EXPECT_EQ(s.error().line, lineOf(text, std::string(c.key) + ":"));
  }
}

TEST(SceneKeys, AKeyWithNothingCloseListsTheMapsKeys) {
  const std::string text = replaced(kScene, "flux_lm: 100", "flux_lm: 100\n    colour: red");
  auto s = loadSceneText("nothing_close", text);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message,
            "unknown key 'colour', expected one of name, type, position, axis, up, emitter_mm, flux_lm, distribution, "
            "spectrum, package_mm, package_reflectance");
  EXPECT_EQ(s.error().line, lineOf(text, "colour"));
}

}  // namespace
}  // namespace lampyris
