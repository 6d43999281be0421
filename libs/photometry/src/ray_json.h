#pragma once
// Private: the few JSON and table helpers the ray and spectrum `describe` functions share
// (strings through core's jsonEscape).
#include <cmath>
#include <cstdio>
#include <string>

#include <string_view>
#include <utility>
#include <vector>
#include "lampyris/core/json_writer.h"

namespace lampyris::rayfile {

// Numbers with 9 significant digits; NaN and infinities (not JSON) become null.
inline std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// Rows of (label, value) printed as an aligned two-column table.
inline std::string alignedTable(const std::vector<std::pair<std::string, std::string>>& rows) {
  size_t width = 0;
  for (const auto& r : rows) width = std::max(width, r.first.size());
  std::string out;
  for (const auto& [k, v] : rows) out += k + std::string(width - k.size() + 2, ' ') + v + "\n";
  return out;
}

}  // namespace lampyris::rayfile
