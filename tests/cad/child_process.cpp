#include "child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "../support/sanitizer_exit.h"

extern char** environ;

namespace lampyris::cad::testing {

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

std::string ChildResult::toString() const {
  return (timedOut ? "timed out"
          : signal ? "killed by signal " + std::to_string(signal)
                   : "exit " + std::to_string(exitCode)) +
         "; stderr: " + err;
}

ChildResult runChild(const std::vector<std::string>& argv, double timeLimitSeconds, const std::string& scratch) {
  ChildResult r;
  const std::string outPath = scratch + "/child.out", errPath = scratch + "/child.err";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    r.err = "cannot start " + argv[0];
    return r;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeLimitSeconds);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      r.timedOut = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!r.timedOut) {
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  }
  r.out = slurp(outPath);
  r.err = slurp(errPath);
  std::string command;
  for (const std::string& a : argv) command += (command.empty() ? "" : " ") + a;
  ::lampyris::testing::failIfSanitizerStopped(r.exitCode, command, r.err);
  return r;
}

}  // namespace lampyris::cad::testing
