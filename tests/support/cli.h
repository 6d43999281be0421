#pragma once
// Runs the `lampyris` binary as a user would and captures its exit code and output. A child
// that a sanitizer stopped fails the test (sanitizer_exit.h).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sanitizer_exit.h"

namespace lampyris::testing {

struct CliResult {
  int exitCode = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs `command` through the shell, its output captured in files of `scratch` named `prefix`…;
// a sanitizer's exit code fails the running test with the captured stderr.
inline CliResult runCaptured(const std::string& command, const std::filesystem::path& scratch,
                             const std::string& prefix = "") {
  const auto outFile = scratch / (prefix + "stdout.txt"), errFile = scratch / (prefix + "stderr.txt");
  const std::string cmd = command + " >" + outFile.string() + " 2>" + errFile.string();
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(outFile);
  r.err = slurp(errFile);
  failIfSanitizerStopped(r.exitCode, command, r.err);
  return r;
}

// `args` is appended to the binary path as is (quote paths with spaces yourself).
inline CliResult runLampyris(const std::string& args, const std::filesystem::path& scratch) {
  return runCaptured(std::string(LAMPYRIS_EXE) + " " + args, scratch);
}

// Built without MPI (CMake found none) LAMPYRIS_MPIEXEC is empty: MPI tests report themselves
// skipped, so a build without MPI shows what it did not test.
#ifdef LAMPYRIS_MPIEXEC
inline bool builtWithMpi() { return !std::string(LAMPYRIS_MPIEXEC).empty(); }

// `args` under mpirun on loopback: `ranks` ranks (oversubscribed on a two-core machine, as root
// in CI).
inline CliResult runLampyrisUnderMpi(int ranks, const std::string& args, const std::filesystem::path& scratch) {
  return runCaptured(std::string(LAMPYRIS_MPIEXEC) + " -n " + std::to_string(ranks) +
                         " --oversubscribe --allow-run-as-root " + LAMPYRIS_EXE + " " + args,
                     scratch, "mpi_");
}
#endif

}  // namespace lampyris::testing
