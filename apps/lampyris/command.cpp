#include "command.h"

#include <algorithm>
#include <cstdio>

namespace lampyris::app {

namespace {
std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}
}  // namespace

const std::vector<Command>& commands() { return registry(); }

CommandRegistration::CommandRegistration(Command c) { registry().push_back(std::move(c)); }

int fail(const Error& e) { return fail(e.toString()); }

int fail(const std::string& message) {
  std::string one = message;
  std::replace(one.begin(), one.end(), '\n', ' ');
  std::fprintf(stderr, "lampyris: %s\n", one.c_str());
  return kExitBadInput;
}

}  // namespace lampyris::app
