#pragma once
// Runs a program in a child process with a time limit, so a crash (signal) or a hang (timeout)
// of the code under test is observed, not suffered. POSIX only. A child that a sanitizer
// stopped fails the running test with its stderr (tests/support/sanitizer_exit.h).
#include <string>
#include <vector>

namespace lampyris::cad::testing {

struct ChildResult {
  bool timedOut = false;
  int signal = 0;  // non-zero when the child died of a signal
  int exitCode = -1;
  std::string out, err;
  [[nodiscard]] std::string toString() const;
};

ChildResult runChild(const std::vector<std::string>& argv, double timeLimitSeconds, const std::string& scratch);

}  // namespace lampyris::cad::testing
