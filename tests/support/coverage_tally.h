#pragma once
// Counts how often reported intervals hold an exact answer, for the coverage tests: each
// comparison is an estimate, its reported standard error, its interval and the exact value.
#include <cmath>
#include <cstdio>
#include <string>

namespace lampyris::testing {

struct CoverageTally {
  long compared = 0, covered = 0;
  long unknown = 0;  // no error known yet (nothing tallied): the interval [0, ∞] holds it
  double sumZ2 = 0;
  double dof = 0;  // as the last result reported it

  void add(double exact, double value, double sigma, double low, double high) {
    if (!std::isfinite(sigma)) {
      ++unknown;
      return;
    }
    ++compared;
    covered += low <= exact && exact <= high;
    if (sigma > 0) sumZ2 += (value - exact) * (value - exact) / (sigma * sigma);
  }
  [[nodiscard]] double coveredFraction() const { return compared > 0 ? double(covered) / double(compared) : 0.0; }
  [[nodiscard]] double meanZ2() const { return compared > 0 ? sumZ2 / double(compared) : double(INFINITY); }
  // The least covered fraction an honest interval of `level` shows with 99.7 % probability
  // (3 binomial standard errors below the level).
  [[nodiscard]] double lowestHonestFraction(double level) const {
    return level - 3 * std::sqrt(level * (1 - level) / double(compared));
  }
  void print(const std::string& what) const {
    std::printf("%s: %ld comparisons (%ld without an error yet), covered %.4f, mean z^2 %.3f, dof %.0f\n", what.c_str(),
                compared, unknown, coveredFraction(), meanZ2(), dof);
  }
};

}  // namespace lampyris::testing
