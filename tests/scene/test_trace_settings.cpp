// The trace settings validate themselves: a value outside its range is refused with one line
// naming the key, the value and the bound, at the key's line; nothing is clamped.
#include <gtest/gtest.h>

#include "scene_text.h"

namespace lampyris {
namespace {

using testing::lineOf;
using testing::loadSceneText;

std::string sceneWithTrace(const std::string& trace) {
  return "version: 1\n"
         "sources:\n"
         "  - {position: [0, 0, 0], axis: [0, 0, 1], flux_lm: 10, distribution: lambertian, spectrum: {peak_nm: 620, "
         "fwhm_nm: 20}}\n"
         "trace:\n" +
         trace;
}

struct BadSetting {
  const char* trace;  // the trace mapping's lines
  const char* key;    // the key whose line the message names
  const char* message;
};

const BadSetting kBad[] = {
    {"  backward_depth: 0\n", "backward_depth", "found backward_depth = 0, expected at least 1"},
    {"  backward_depth: 1001\n", "backward_depth", "found backward_depth = 1001, expected at most 1000"},
    {"  samples_per_pixel: 0\n", "samples_per_pixel", "found samples_per_pixel = 0, expected at least 1"},
    {"  samples_per_pixel: 70000\n", "samples_per_pixel", "found samples_per_pixel = 70000, expected at most 65536"},
    {"  radius_alpha: 0\n", "radius_alpha", "found radius_alpha = 0, expected a reduction factor in (0, 1]"},
    {"  radius_alpha: 1.5\n", "radius_alpha", "found radius_alpha = 1.5, expected a reduction factor in (0, 1]"},
    {"  photons_per_pass: -5\n", "photons_per_pass", "found photons_per_pass = -5, expected at least 1"},
    {"  photons_per_pass: 0\n", "photons_per_pass", "found photons_per_pass = 0, expected at least 1"},
    {"  image_photons_per_pass: 0\n", "image_photons_per_pass",
     "found image_photons_per_pass = 0, expected at least 1"},
    {"  image_photons_per_pass: -3\n", "image_photons_per_pass",
     "found image_photons_per_pass = -3, expected at least 1"},
    {"  image_photons_per_pass: many\n", "image_photons_per_pass",
     "found 'many' for 'image_photons_per_pass', expected a whole number"},
    {"  min_passes: 5\n  max_passes: 3\n", "min_passes", "found min_passes = 5, expected at most 3 (= max_passes)"},
    {"  min_passes: 1\n", "min_passes",
     "found min_passes = 1, expected at least 2 (the noise estimate needs two passes)"},
    {"  max_passes: 0\n", "max_passes", "found max_passes = 0, expected at least 1"},
    {"  max_bounces: 0\n", "max_bounces", "found max_bounces = 0, expected at least 1"},
    {"  max_bounces: 9999999999\n", "max_bounces", "found max_bounces = 9999999999, expected at most 2147483647"},
    {"  max_visibility_points: 999\n", "max_visibility_points",
     "found max_visibility_points = 999, expected at least 1000"},
    {"  target_noise: 1\n", "target_noise", "found target_noise = 1, expected a relative error in (0, 1)"},
    {"  target_noise: 0\n", "target_noise", "found target_noise = 0, expected a relative error in (0, 1)"},
    {"  max_seconds: 0\n", "max_seconds", "found max_seconds = 0, expected a positive time"},
    {"  method: sideways\n", "method", "found method 'sideways', expected auto, forward, backward or bidirectional"},
    {"  seed: -1\n", "seed", "found a negative seed, expected a whole number ≥ 0"},
    {"  path_classes:\n    max_visits: 13\n", "max_visits", "found max_visits = 13, expected a whole number 1 … 12"},
    {"  path_classes:\n    max_visits: 0\n", "max_visits", "found max_visits = 0, expected a whole number 1 … 12"},
    {"  path_classes:\n    top: 0\n", "top", "found top = 0, expected a whole number 1 … 1000"},
    {"  path_classes: maybe\n", "path_classes", "found 'maybe' for 'path_classes', expected true or false"},
};

TEST(TraceSettings, OutOfRangeValuesAreRefusedWithTheirKeyValueAndBound) {
  int index = 0;
  for (const BadSetting& c : kBad) {
    SCOPED_TRACE(c.trace);
    const std::string text = sceneWithTrace(c.trace);
    auto s = loadSceneText("bad_trace" + std::to_string(index++), text);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().message, c.message);
    EXPECT_EQ(s.error().line, lineOf(text, std::string(c.key) + ":"));
  }
}

struct GoodSetting {
  const char* trace;
  long minPasses, maxPasses;
  int backwardDepth, samplesPerPixel;
};

TEST(TraceSettings, ValuesAtTheirBoundsAreKeptAsGiven) {
  const GoodSetting cases[] = {
      {"  backward_depth: 1000\n  samples_per_pixel: 65536\n", 4, 1'000'000, 1000, 65536},
      // Without samples_per_pixel (0) the run plan chooses.
      {"  min_passes: 3\n  max_passes: 3\n", 3, 3, 1, 0},
      // Without min_passes its default (4) stops at max_passes, which may be 1.
      {"  max_passes: 1\n", 1, 1, 1, 0},
      {"  max_passes: 2\n", 2, 2, 1, 0},
      {"  backward_depth: 1\n  samples_per_pixel: 1\n", 4, 1'000'000, 1, 1},
  };
  int index = 0;
  for (const GoodSetting& c : cases) {
    SCOPED_TRACE(c.trace);
    auto s = loadSceneText("good_trace" + std::to_string(index++), sceneWithTrace(c.trace));
    ASSERT_TRUE(s.ok()) << s.error().toString();
    EXPECT_EQ(s->trace.minPasses, c.minPasses);
    EXPECT_EQ(s->trace.maxPasses, c.maxPasses);
    EXPECT_EQ(s->trace.backwardDepth, c.backwardDepth);
    EXPECT_EQ(s->trace.samplesPerPixel, c.samplesPerPixel);
  }
}

// image_photons_per_pass: left out, the plan balances an image's photons (0); written, kept.
TEST(TraceSettings, ImagePhotonsPerPassAreThePlansUnlessGiven) {
  auto plan = loadSceneText("image_photons_plan", sceneWithTrace("  photons_per_pass: 50000\n"));
  ASSERT_TRUE(plan.ok()) << plan.error().toString();
  EXPECT_EQ(plan->trace.imagePhotonsPerPass, 0);
  auto fixed = loadSceneText("image_photons_fixed", sceneWithTrace("  image_photons_per_pass: 7000\n"));
  ASSERT_TRUE(fixed.ok()) << fixed.error().toString();
  EXPECT_EQ(fixed->trace.imagePhotonsPerPass, 7000);
}

// path_classes: off by default; true, or a mapping (on), with its defaults or as given.
TEST(TraceSettings, PathClassesAreOffUnlessAsked) {
  struct Case {
    const char* trace;
    bool on;
    int maxVisits, top;
  };
  const Case cases[] = {{"  seed: 1\n", false, 6, 10},
                        {"  path_classes: true\n", true, 6, 10},
                        {"  path_classes: false\n", false, 6, 10},
                        {"  path_classes: {max_visits: 12, top: 3}\n", true, 12, 3},
                        {"  path_classes: {}\n", true, 6, 10}};
  int index = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.trace);
    auto s = loadSceneText("path_classes" + std::to_string(index++), sceneWithTrace(c.trace));
    ASSERT_TRUE(s.ok()) << s.error().toString();
    EXPECT_EQ(s->trace.pathClasses.on, c.on);
    EXPECT_EQ(s->trace.pathClasses.maxVisits, c.maxVisits);
    EXPECT_EQ(s->trace.pathClasses.top, c.top);
  }
  auto unknown = loadSceneText("path_classes_unknown", sceneWithTrace("  path_classes: {max_visit: 3}\n"));
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("unknown key 'max_visit'"), std::string::npos) << unknown.error().message;
}

// Settings made in code (apps, bindings) are checked the same way.
TEST(TraceSettings, InvalidNamesTheFirstBadFieldOfSettingsMadeInCode) {
  TraceSettings t;
  EXPECT_FALSE(t.invalid().has_value());  // the defaults are valid
  t.backwardDepth = 0;
  auto bad = t.invalid();
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(bad->key, "backward_depth");
  t.backwardDepth = 1;
  t.minPasses = t.maxPasses + 1;
  bad = t.invalid();
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(bad->key, "min_passes");
}

}  // namespace
}  // namespace lampyris
