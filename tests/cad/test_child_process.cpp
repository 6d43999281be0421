// runChild fails the running test, with the child's stderr, when the child exits with the
// sanitizers' exit code (tests/support/sanitizer_exit.h); any other exit code is the test's
// to judge.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "../support/sanitizer_exit.h"
#include "cad_test_util.h"
#include "child_process.h"

namespace lampyris::cad {

TEST(ChildProcess, ASanitizerExitFailsTheTestWithTheChildsStderr) {
  const std::string dir = testing::scratchDir("child-sanitizer");
  testing::ChildResult r;
  EXPECT_NONFATAL_FAILURE(
      r = testing::runChild({"/bin/sh", "-c", "echo '==1==ERROR: AddressSanitizer: heap-buffer-overflow' >&2; exit 86"},
                            60, dir),
      "ERROR: AddressSanitizer: heap-buffer-overflow");
  EXPECT_EQ(r.exitCode, ::lampyris::testing::kSanitizerExitCode);
}

TEST(ChildProcess, OtherExitCodesAreTheTestsToJudge) {
  const std::string dir = testing::scratchDir("child-codes");
  for (const int code : {0, 1, 2, 85, 87, 130}) {
    const auto r = testing::runChild({"/bin/sh", "-c", "echo failed >&2; exit " + std::to_string(code)}, 60, dir);
    EXPECT_EQ(r.exitCode, code) << r.toString();
    EXPECT_EQ(r.err, "failed\n");
  }
}

}  // namespace lampyris::cad
