// `lampyris SUBCOMMAND ...`: dispatches to the registered subcommands (cmd_*.cpp). Every command
// answers the same conventions before it reads its arguments: `--help`/`-h` (or `lampyris help
// CMD`) prints its usage on stdout and exits 0; `--version` prints the version and exits 0.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "command.h"
#include "lampyris/run/version.h"

namespace {

using namespace lampyris::app;

void listCommands(std::FILE* to) {
  std::fprintf(to, "usage: lampyris COMMAND ...   (lampyris help COMMAND, lampyris --version)\n");
  for (const auto& c : commands()) std::fprintf(to, "  lampyris %s\n", c.usage.c_str());
}

const Command* find(const std::string& name) {
  for (const auto& c : commands())
    if (c.name == name) return &c;
  return nullptr;
}

bool has(const std::vector<std::string>& args, const char* flag) {
  return std::find(args.begin(), args.end(), flag) != args.end();
}

int printVersion() {
  std::printf("lampyris %s\n", kLampyrisVersion);
  return kExitOk;
}

// `lampyris help [CMD]`: one command's usage, or the list.
int help(const std::vector<std::string>& args) {
  if (args.empty()) {
    listCommands(stdout);
    return kExitOk;
  }
  const Command* c = find(args[0]);
  if (!c) {
    listCommands(stderr);
    return fail("help: unknown command '" + args[0] + "'");
  }
  std::printf("usage: lampyris %s\n", c->usage.c_str());
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> all(argv + 1, argv + argc);
  if (all.empty()) {
    listCommands(stderr);
    return kExitBadInput;
  }
  const std::string& name = all[0];
  const std::vector<std::string> args(all.begin() + 1, all.end());
  if (name == "--help" || name == "-h") return help({});
  if (name == "--version") return printVersion();
  if (name == "help") return help(args);
  const Command* c = find(name);
  if (!c) {
    listCommands(stderr);
    return fail("unknown command '" + name + "'");
  }
  if (has(args, "--help") || has(args, "-h")) return help({name});
  if (has(args, "--version")) return printVersion();
  try {
    return c->run(args);
  } catch (const std::exception& e) {  // last resort: a library threw; never crash
    return fail(std::string("internal error: ") + e.what());
  }
}
