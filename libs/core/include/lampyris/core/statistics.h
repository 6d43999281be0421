#pragma once
// Distributions and decision thresholds for statistical tests and verdicts: the one statistics
// module of the project (the chi-square harness, the BSDF checks, the tracer's tests and the
// regulation checker's confidence interval all use it).
//
// Conventions: every tail is an upper-tail probability; `alpha` is a family-wise
// significance, spent over `comparisons` independent (or, for Bonferroni, any) tests.
#include <vector>

namespace lampyris {

// Upper regularised incomplete gamma Q(a, x); the chi-square p-value of χ² with k dof is
// Q(k/2, χ²/2).
double gammaQ(double a, double x);
double chiSquareTail(double statistic, double dof);

// Regularised incomplete beta I_x(a, b) (Lentz's continued fraction).
double incompleteBeta(double a, double b, double x);

// P(|T| > t) for Student's t with `dof` degrees of freedom.
double studentTwoSidedTail(double t, double dof);

// Φ⁻¹(p) of the standard normal distribution (bisection on erfc, to 1e-12).
double normalQuantile(double p);

// Per-test threshold keeping the family-wise significance `alpha` over `tests` independent
// tests (Šidák): 1 − (1 − alpha)^(1/tests).
double sidakThreshold(double alpha, int tests);

// A test comparing N estimates, each z = (estimate − exact)/σ̂ with σ̂ from P independent passes
// (so z follows a t distribution with P − 1 dof), fails with probability ≤ α overall when every
// |z| is within familyThreshold(N, P − 1, α): the smallest t with P(|T| > t) ≤ α/N (Bonferroni;
// conservative for correlated estimates). Infinite dof gives the normal threshold.
double familyThreshold(double comparisons, double dof, double alpha = 1e-3);

// Unbiased sample variance (n − 1 in the denominator).
double sampleVariance(const std::vector<double>& values);

}  // namespace lampyris
