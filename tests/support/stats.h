#pragma once
// Statistics for tests: Student-t tails and a family-wise threshold for many comparisons.
// A test comparing N bins, each z = (estimate − exact)/σ̂ with σ̂ from P passes (so z follows a
// t distribution with P − 1 degrees of freedom), fails with probability α overall when every
// |z| is within familyThreshold(N, P − 1, α) (Bonferroni; conservative for correlated bins).
#include <cmath>
#include <vector>

namespace lampyris::testing {

// Regularised incomplete beta I_x(a, b) by Lentz's continued fraction.
inline double incompleteBeta(double a, double b, double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  if (x > (a + 1) / (a + b + 2)) return 1 - incompleteBeta(b, a, 1 - x);
  const double lnFront = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double tiny = 1e-300;
  double f = 1, c = 1, d = 0;
  for (int i = 0; i <= 400; ++i) {
    const int m = i / 2;
    double num;
    if (i == 0) num = 1;
    else if (i % 2 == 0) num = (m * (b - m) * x) / ((a + 2 * m - 1) * (a + 2 * m));
    else num = -((a + m) * (a + b + m) * x) / ((a + 2 * m) * (a + 2 * m + 1));
    d = 1 + num * d;
    d = std::abs(d) < tiny ? tiny : d;
    d = 1 / d;
    c = 1 + num / c;
    c = std::abs(c) < tiny ? tiny : c;
    const double cd = c * d;
    f *= cd;
    if (std::abs(1 - cd) < 1e-14) break;
  }
  return std::exp(lnFront) * (f - 1) / a;
}

// P(|T| > t) for Student's t with `dof` degrees of freedom.
inline double studentTwoSidedTail(double t, double dof) {
  return incompleteBeta(dof / 2, 0.5, dof / (dof + t * t));
}

// Unbiased sample variance (n − 1 in the denominator) of values from independent runs.
inline double sampleVariance(const std::vector<double>& v) {
  double mean = 0, s2 = 0;
  for (double a : v) mean += a / double(v.size());
  for (double a : v) s2 += (a - mean) * (a - mean) / double(v.size() - 1);
  return s2;
}

// Smallest t with P(|T| > t) ≤ α / comparisons.
inline double familyThreshold(double comparisons, double dof, double alpha = 1e-3) {
  const double target = alpha / comparisons;
  double lo = 0, hi = 1000;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (studentTwoSidedTail(mid, dof) > target ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace lampyris::testing
