// Every source kind the scene accepts (a Lambertian LED, an IES table, a real TM-25 ray file)
// runs through `run` and `evaluate` with a far field and an image of a diffuser: both finish
// (exit 0 = pass or 1 = fails the regulation; never 2 or a crash), write their files, and the
// run plan says how each source is sampled.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli.h"
#include "trace_harness.h"

namespace lampyris {

namespace {

struct Kind {
  const char* name;
  const char* distribution;
  const char* planNote;  // part of the source's run-plan note
};

std::string scene(const Kind& k) {
  return std::string(
             "version: 1\n"
             "geometry:\n"
             "  - shape: {type: rectangle, center: [0, 0, 6], normal: [0, 0, 1], up: [0, 1, 0], size: [40, 40]}\n"
             "    material: diffuser\n"
             "materials:\n  diffuser: {type: lambert, reflectance: 0.2, transmittance: 0.7}\n"
             "sources:\n  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [1, 1], "
             "flux_lm: 20,\n"
             "     distribution: ") +
         k.distribution +
         ", spectrum: {peak_nm: 625, fwhm_nm: 18}}\n"
         "detectors:\n"
         "  intensity: {axis: [0, 0, 1], up: [0, 1, 0], right: [1, 0, 0], h_deg: [-45, 45, 5], v_deg: [-15, 15, 5]}\n"
         "  images:\n    - {name: front, view: {h_deg: 0, v_deg: 0}, center: [0, 0, 6], pixels: [48, 48], pixel_mm: "
         "1}\n"
         "regulation: {standard: UN-R148, function: stop, category: S1, color: red}\n"
         "trace: {photons_per_pass: 20000, min_passes: 2, max_passes: 3, max_seconds: 60}\n";
}

}  // namespace

class SourceKind : public ::testing::TestWithParam<Kind> {};

TEST_P(SourceKind, RunsAndEvaluatesWithAnImage) {
  const Kind& k = GetParam();
  const auto dir = testing::testDir(std::string("kind_") + k.name);
  const std::string path = testing::writeText(dir / "scene.yaml", scene(k));
  for (const char* command : {"run", "evaluate"}) {
    const auto out = dir / command;
    const auto r = testing::runLampyris(std::string(command) + " " + path + " --out " + out.string(), dir);
    EXPECT_TRUE(r.exitCode == 0 || r.exitCode == 1) << command << " exit " << r.exitCode << ": " << r.err;
    for (const char* file : {"intensity.csv", "image_front.exr", "image_front.png", "run.json"})
      EXPECT_TRUE(std::filesystem::exists(out / file)) << command << " wrote no " << file;
    if (std::string(command) == "evaluate") {
      EXPECT_TRUE(std::filesystem::exists(out / "report.json"));
    }
    EXPECT_NE(testing::slurp(out / "run.json").find(k.planNote), std::string::npos)
        << "the plan names how '" << k.name << "' is sampled";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SourceKind,
    ::testing::Values(Kind{"lambertian", "lambertian", "direct light from the same die"},
                      Kind{"ies", "{ies: " LAMPYRIS_TEST_DATA_DIR "/real/photometry/comet.ies}",
                           "direct light from the same die"},
                      Kind{"rayfile",
                           "{rayfile: " LAMPYRIS_TEST_DATA_DIR
                           "/real/rayfiles/rayfile_LERTDUW_S2WP_green_100k_20161013_IES_TM25.TM25RAY}",
                           "direct light from their origins with their direction histogram"}),
    [](const ::testing::TestParamInfo<Kind>& kind) { return std::string(kind.param.name); });

}  // namespace lampyris
