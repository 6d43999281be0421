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

Result<Args> Args::parse(const std::vector<std::string>& args, const std::vector<std::string>& valued,
                         const std::vector<std::string>& flags) {
  Args a;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    if (s.rfind("--", 0) == 0) {
      if (std::find(valued.begin(), valued.end(), s) != valued.end()) {
        if (i + 1 >= args.size()) return Error{"", 0, 0, "option " + s + " needs a value"};
        a.values_.emplace_back(s, args[++i]);
      } else if (std::find(flags.begin(), flags.end(), s) != flags.end()) {
        a.values_.emplace_back(s, "");
      } else {
        return Error{"", 0, 0, "unknown option " + s};
      }
    } else {
      a.positional_.push_back(s);
    }
  }
  return a;
}

bool Args::has(const std::string& flag) const {
  return std::any_of(values_.begin(), values_.end(), [&](const auto& p) { return p.first == flag; });
}

std::string Args::get(const std::string& flag, const std::string& fallback) const {
  for (const auto& [k, v] : values_)
    if (k == flag) return v;
  return fallback;
}

}  // namespace lampyris::app
