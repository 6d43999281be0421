#pragma once
// Shared pieces of the table readers (private to bsdf/): numbers with their checks, each with
// its own message naming the file, the line and what was found.
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "lampyris/bsdf/measured.h"
#include "lampyris/core/error.h"
#include "lampyris/core/text.h"

namespace lampyris::detail {

inline std::string quoted(std::string_view s) {
  std::string out = "'";
  out += s.substr(0, 40);
  if (s.size() > 40) out += "...";
  return out + "'";
}

// A number that must be finite: the token, its file and line, and what it is.
inline Result<double> finiteNumber(std::string_view token, const std::string& file, int line, const std::string& what) {
  const auto v = parseDouble(trim(token));
  if (!v) return makeError(file, line, "found " + quoted(trim(token)) + ", expected a number (" + what + ")");
  if (!std::isfinite(*v))
    return makeError(file, line, "found " + quoted(trim(token)) + ", expected a finite number (" + what + ")");
  return *v;
}

// A BSDF value: finite and not negative.
inline Result<double> bsdfValue(std::string_view token, const std::string& file, int line) {
  auto v = finiteNumber(token, file, line, "BSDF value");
  if (!v) return v;
  if (*v < 0)
    return makeError(file, line, "found negative BSDF value " + std::string(trim(token)) + ", expected a value ≥ 0");
  // Even a mirror-like peak sampled at 0.01° stays below 1e9 1/sr; 1e12 leaves room and keeps
  // the tabulated sums far from overflow.
  if (*v > 1e12)
    return makeError(file, line, "found BSDF value " + std::string(trim(token)) + ", expected at most 1e12 1/sr");
  return v;
}

// An angle within [lo, hi] degrees.
inline Status angleInRange(double v, double lo, double hi, const std::string& file, int line, const std::string& what) {
  if (v < lo || v > hi)
    return makeError(file, line,
                     "found " + what + " " + std::to_string(v) + "°, expected " + std::to_string(lo) + "° ≤ " + what +
                         " ≤ " + std::to_string(hi) + "°");
  return {};
}

inline Status strictlyIncreasing(const std::vector<double>& v, const std::string& file, int line,
                                 const std::string& what) {
  for (size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1]))
      return makeError(file, line,
                       "found " + what + " " + std::to_string(v[i]) + " after " + std::to_string(v[i - 1]) +
                           ", expected strictly increasing angles");
  return {};
}

// Measured points of a block's grid nodes (the pole of a Specular grid once).
void appendBlockPoints(const ScatterBlock& block, std::vector<MeasuredPoint>* points);

}  // namespace lampyris::detail
