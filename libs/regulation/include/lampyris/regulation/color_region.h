#pragma once
// Colour boundaries in CIE 1931 (x, y) as half-planes: a colour is inside when it satisfies
// every condition; a condition is one line  coefX·x + coefY·y (≤ or ≥) rhs,  or several lines
// sharing an `either` name, satisfied when any of them is (R48 white has a reflex corner, W5,
// where W45 and W56 meet: the literal intersection of its six lines would cut off W1 and W6).
// The spectral-locus and purple-line edges are not tested: no real light lies outside them
// (data/regulations/SOURCES.md section 4.1).
#include <string>
#include <vector>

namespace lampyris::regulation {

struct HalfPlane {
  std::string name;  // "W12 green"
  std::string line;  // as printed: "y = 0.150 + 0.640x"
  double coefX = 0, coefY = 0, rhs = 0;
  bool lessEqual = true;  // inside when coefX·x + coefY·y ≤ rhs (else ≥)
  std::string either;     // lines with the same non-empty name form one "any of" condition
  // Signed distance in (x, y) units from the line, positive inside.
  [[nodiscard]] double insideDistance(double x, double y) const;
};

struct ColorRegion {
  std::string name;  // "red"
  std::string cite, status;
  std::vector<HalfPlane> lines;
  std::vector<std::pair<double, double>> corners;  // as printed, for plots and data checks
  [[nodiscard]] bool empty() const { return lines.empty(); }

  // One condition: its name ("W45 reddish purple / W56 purple"), its line(s) as printed, and the
  // signed distance of (x, y) from it, positive inside (the largest over an `either` group).
  struct Condition {
    std::string name, line;
    double distance = 0;
  };
  [[nodiscard]] std::vector<Condition> evaluate(double x, double y) const;
  [[nodiscard]] bool contains(double x, double y) const;  // every distance ≥ 0
  [[nodiscard]] bool hasEitherGroups() const;
};

}  // namespace lampyris::regulation
