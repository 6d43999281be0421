#pragma once
// What the commands and the run pipeline share: the exit codes (docs/cli.md) and a tiny
// argument parser. The subcommands' registry is the CLI's own (apps/lampyris/command.h).
#include <string>
#include <utility>
#include <vector>

#include "lampyris/core/error.h"

namespace lampyris::app {

// 0 done (and every regulation point passes), 1 a check fails or is undecided, 2 bad input.
constexpr int kExitOk = 0, kExitCheckFailed = 1, kExitBadInput = 2;
constexpr int kExitInterrupted = 130;  // the shell's convention for SIGINT; not a check verdict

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
