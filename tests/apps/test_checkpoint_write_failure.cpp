// A checkpoint that cannot be written does not stop the run, but it is reported: one warning
// line on stderr naming the file and the error, once however many rounds fail, and run.json
// says "resume_possible": false (true when every checkpoint was written). The failure is made
// deterministic by a directory where the checkpoint file goes (the atomic write's rename onto
// it fails), which also holds when the tests run as root, for whom a read-only --out is no
// obstacle.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "cli.h"
#include "cup_scene.h"
#include "test_dir.h"

namespace lampyris {

namespace {

namespace fs = std::filesystem;

// The cup lamp with a white back plate and a front image (12 × 12 pixels), `passes` passes.
std::string cupWithImage(long passes) {
  std::string yaml = testing::cupScene("mm", 1, 20000, passes);
  yaml.replace(yaml.find("material: black"), 15, "material: white");
  yaml.replace(yaml.find("  black: {type: absorber}"), 25, "  white: {type: lambert, reflectance: 0.7}");
  yaml.replace(yaml.find("trace:"), 6,
               "  images:\n    - {name: front, view: {h_deg: 0, v_deg: 0}, center: [0, 0, 10], pixels: [12, 12], "
               "pixel_mm: 4}\ntrace:");
  return yaml;
}

long occurrences(const std::string& text, const std::string& what) {
  long n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// Runs the scene into dir/name with `blocked` (a checkpoint file's name, or "") made a directory
// first; returns the CLI result.
testing::CliResult runBlocked(const std::string& scene, const fs::path& dir, const std::string& name,
                              const std::string& blocked) {
  const fs::path out = dir / name;
  fs::create_directories(out);
  if (!blocked.empty()) fs::create_directories(out / blocked);
  return testing::runLampyris("run " + scene + " --seed 3 --threads 1 --out " + out.string(), dir);
}

}  // namespace

TEST(CheckpointWrite, AFailedFarFieldCheckpointIsReportedOnceAndRunJsonSaysNoResume) {
  const auto dir = testing::testDir("checkpoint_write_failure_far_field");
  const std::string scene = testing::writeText(dir / "scene.yaml", testing::cupScene("mm", 1, 20000, 3));
  const auto ok = runBlocked(scene, dir, "ok", "");
  ASSERT_EQ(ok.exitCode, 0) << ok.err;
  EXPECT_EQ(occurrences(ok.err, "warning"), 0) << ok.err;
  EXPECT_EQ(occurrences(testing::slurp(dir / "ok" / "run.json"), "\"resume_possible\":true"), 1);

  const auto blocked = runBlocked(scene, dir, "blocked", "checkpoint.lampyris");
  ASSERT_EQ(blocked.exitCode, 0) << blocked.err;  // the run itself is unharmed
  EXPECT_EQ(occurrences(blocked.err, "lampyris: warning: "), 1) << "three rounds failed, one warning expected:\n"
                                                                << blocked.err;
  EXPECT_EQ(occurrences(blocked.err, "\n"), 1) << blocked.err;
  EXPECT_NE(blocked.err.find((dir / "blocked" / "checkpoint.lampyris").string()), std::string::npos) << blocked.err;
  EXPECT_NE(blocked.err.find("Is a directory"), std::string::npos) << blocked.err;  // the OS error
  EXPECT_NE(blocked.err.find("--resume"), std::string::npos) << blocked.err;
  const std::string json = testing::slurp(dir / "blocked" / "run.json");
  EXPECT_EQ(occurrences(json, "\"resume_possible\":false"), 1) << json.substr(0, 400);
  // The results are those of the run whose checkpoints were written.
  EXPECT_EQ(testing::slurp(dir / "blocked" / "intensity.csv"), testing::slurp(dir / "ok" / "intensity.csv"));
  // No temporary file left behind by the failed writes.
  for (const auto& e : fs::directory_iterator(dir / "blocked"))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(CheckpointWrite, AFailedImageCheckpointIsReportedToo) {
  const auto dir = testing::testDir("checkpoint_write_failure_image");
  const std::string scene = testing::writeText(dir / "scene.yaml", cupWithImage(2));
  const auto r = runBlocked(scene, dir, "blocked", "checkpoint_image_front.lampyris");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(occurrences(r.err, "lampyris: warning: "), 1) << r.err;
  EXPECT_NE(r.err.find("checkpoint_image_front.lampyris"), std::string::npos) << r.err;
  EXPECT_EQ(occurrences(testing::slurp(dir / "blocked" / "run.json"), "\"resume_possible\":false"), 1);
  EXPECT_TRUE(fs::exists(dir / "blocked" / "image_front.exr"));
}

}  // namespace lampyris
