#include "lampyris/run/args.h"

#include <algorithm>

namespace lampyris::app {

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
