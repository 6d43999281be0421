// FMVSS-style point names: vertical first, then horizontal ("5U-20L", "H-V", "10D-5R").
#include <cmath>
#include <cstdio>

#include "lampyris/core/text.h"
#include "lampyris/regulation/regulation.h"

namespace lampyris::regulation {

namespace {
// "5U" → +5 (up sign 'U', down 'D'); "H"/"V" → 0.
std::optional<double> parseAngle(std::string_view s, char zero, char positive, char negative) {
  if (s.size() == 1 && s[0] == zero) return 0.0;
  if (s.size() < 2) return std::nullopt;
  const char side = s.back();
  if (side != positive && side != negative) return std::nullopt;
  const auto a = parseDouble(s.substr(0, s.size() - 1));
  if (!a || !(*a > 0)) return std::nullopt;
  return side == positive ? *a : -*a;
}

std::string angleText(double a, char zero, char positive, char negative) {
  if (a == 0) return std::string(1, zero);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g%c", std::abs(a), a > 0 ? positive : negative);
  return buf;
}
}  // namespace

Result<HV> parsePointName(const std::string& name) {
  const auto dash = name.find('-');
  if (dash == std::string::npos)
    return Error{"", 0, 0, "found point name '" + name + "', expected VERTICAL-HORIZONTAL such as 5U-20L or H-V"};
  const auto v = parseAngle(std::string_view(name).substr(0, dash), 'H', 'U', 'D');
  const auto h = parseAngle(std::string_view(name).substr(dash + 1), 'V', 'R', 'L');
  if (!v || !h)
    return Error{"", 0, 0, "found point name '" + name + "', expected VERTICAL-HORIZONTAL such as 5U-20L or H-V"};
  return HV{*h, *v};
}

std::string pointName(const HV& at) {
  return angleText(at.vDeg, 'H', 'U', 'D') + "-" + angleText(at.hDeg, 'V', 'R', 'L');
}

}  // namespace lampyris::regulation
