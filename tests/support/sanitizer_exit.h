#pragma once
// A child process (the lampyris CLI, the CAD import probe) stopped by a sanitizer. The
// sanitizer runs (.ci/sanitize-and-fuzz) give every sanitizer report the exit code
// kSanitizerExitCode (exitcode= in ASAN_OPTIONS and UBSAN_OPTIONS); their default, 1, is the
// CLI's "a check fails", so a test expecting that verdict would pass on a child that an ASan,
// LeakSanitizer or UBSan report stopped. One code for all three: in a build with both ASan and
// UBSan they share one runtime whose exitcode is one flag (UBSAN_OPTIONS', read last, wins).
// No CLI exit code is 86 (0, 1, 2, 130: libs/run/include/lampyris/run/args.h).
#include <gtest/gtest.h>

#include <string>

namespace lampyris::testing {

inline constexpr int kSanitizerExitCode = 86;

// Fails the running test with the child's stderr (the report) when the child exited with
// kSanitizerExitCode, whatever the test expects of the exit code; returns whether it did.
inline bool failIfSanitizerStopped(int exitCode, const std::string& command, const std::string& err) {
  if (exitCode != kSanitizerExitCode) return false;
  ADD_FAILURE() << "a sanitizer stopped the child (exit " << kSanitizerExitCode << "): " << command
                << "\n---- its stderr:\n"
                << err;
  return true;
}

}  // namespace lampyris::testing
