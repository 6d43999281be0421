#pragma once
// Subcommands of `lampyris`. Each lives in its own cmd_<name>.cpp and registers itself with a
// static CommandRegistration; main() dispatches on argv[1]. Exit codes (docs/cli.md):
// 0 done (and every regulation point passes), 1 a check fails or is undecided, 2 bad input.
#include <functional>
#include <string>
#include <vector>

#include "lampyris/core/error.h"

namespace lampyris::app {

constexpr int kExitOk = 0, kExitCheckFailed = 1, kExitBadInput = 2;
constexpr int kExitInterrupted = 130;  // the shell's convention for SIGINT; not a check verdict

struct Command {
  std::string name;
  std::string usage;                                             // one line: "run SCENE --out DIR [...]"
  std::function<int(const std::vector<std::string>& args)> run;  // args after the name
};

const std::vector<Command>& commands();

struct CommandRegistration {
  explicit CommandRegistration(Command c);
};

// Prints "lampyris: <error>" as one line on stderr and returns kExitBadInput.
int fail(const Error& e);
int fail(const std::string& message);

// A tiny argument parser: positional arguments and --flags with or without a value.
class Args {
 public:
  // `valued` lists flags that take a value; `flags` those that do not.
  static Result<Args> parse(const std::vector<std::string>& args, const std::vector<std::string>& valued,
                            const std::vector<std::string>& flags);
  [[nodiscard]] const std::vector<std::string>& positional() const { return positional_; }
  [[nodiscard]] bool has(const std::string& flag) const;
  [[nodiscard]] std::string get(const std::string& flag, const std::string& fallback = "") const;

 private:
  std::vector<std::string> positional_;
  std::vector<std::pair<std::string, std::string>> values_;
};

}  // namespace lampyris::app
