#pragma once
// Subcommands of `lampyris`. Each lives in its own cmd_<name>.cpp and registers itself with a
// static CommandRegistration; main() dispatches on argv[1];
// the exit codes and Args are lampyris/run/args.h (the run pipeline uses them too).
#include <functional>
#include <string>
#include <vector>

#include "lampyris/core/error.h"
#include "lampyris/run/args.h"

namespace lampyris::app {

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

}  // namespace lampyris::app
