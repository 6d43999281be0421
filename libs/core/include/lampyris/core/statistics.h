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

// The p-quantile of Student's t with `dof` degrees of freedom (p in (0, 1); infinite dof gives
// normalQuantile). Bisection on studentTwoSidedTail, to 1e-10.
double studentQuantile(double p, double dof);

// The factor k of a two-sided interval estimate ± k·σ̂ at `confidence` when σ̂ is estimated with
// `dof` degrees of freedom: the Student t quantile at (1 + confidence) / 2 (the normal quantile
// for infinite dof). Every interval the program reports uses it.
double intervalFactor(double confidence, double dof);

// The interval value ± … of a tally of photon weights at interval factor k (intervalFactor):
// the score interval of a Poisson count with the tally's effective number of photons
// n = (value/σ)² (Kish), λ ∈ n + k²/2 ± k·√(n + k²/4), scaled back by the weight σ²/value per
// effective photon. With many photons it is value ± k·σ; with few it lies higher (a sum of a few
// photons falls below its mean more often than above), and keeps its coverage where the
// symmetric one loses it (measured in tests/trace/test_interval_coverage.cpp). The low end is
// at least 0; a value of 0 or σ of 0 gives [value, value].
struct Interval {
  double low = 0, high = 0;
};
Interval photonTallyInterval(double value, double sigma, double k);

// The interval a result reports at `confidence` from its value, its standard error σ and the
// degrees of freedom σ was estimated with; [0, ∞] while σ is not known (not finite, or no
// degrees of freedom yet). For a tally of photon weights, photonTallyInterval at the Student
// factor; for an estimate of another kind (a camera pass's), value ± t·σ, the low end at least 0.
Interval tallyInterval(double value, double sigma, double dof, double confidence);
Interval estimateInterval(double value, double sigma, double dof, double confidence);

// The degrees of freedom whose 95 % factor is `factor` (the inverse of intervalFactor(0.95, ·)),
// for results read back from a file that states intervals rather than their degrees of freedom;
// infinite when `factor` is at or below the normal quantile.
double dofOfIntervalFactor(double factor, double confidence = 0.95);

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
