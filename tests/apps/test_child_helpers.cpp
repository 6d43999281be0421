// The CLI tests' child helper (cli.h) fails the running test, with the child's stderr, when the
// child exits with the sanitizers' exit code (sanitizer_exit.h), whatever the test then checks:
// a shell standing in for a lampyris that LeakSanitizer stopped; any other exit code, 1 (a
// check fails) included, is the test's to judge.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "cli.h"
#include "test_dir.h"

namespace lampyris {

TEST(ChildHelpers, ASanitizerExitFailsTheTestWithTheChildsStderr) {
  const auto dir = testing::testDir("child_helpers_sanitizer");
  testing::CliResult r;
  EXPECT_NONFATAL_FAILURE(
      r = testing::runCaptured("sh -c 'echo \"==1==ERROR: LeakSanitizer: detected memory leaks\" >&2; exit 86'", dir),
      "ERROR: LeakSanitizer: detected memory leaks");
  EXPECT_EQ(r.exitCode, testing::kSanitizerExitCode);
}

TEST(ChildHelpers, OtherExitCodesAreTheTestsToJudge) {
  const auto dir = testing::testDir("child_helpers_other");
  for (const int code : {0, 1, 2, 85, 87, 130}) {
    const auto r = testing::runCaptured("sh -c 'echo failed >&2; exit " + std::to_string(code) + "'", dir);
    EXPECT_EQ(r.exitCode, code);
    EXPECT_EQ(r.err, "failed\n");
  }
}

}  // namespace lampyris
