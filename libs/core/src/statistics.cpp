#include "lampyris/core/statistics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace lampyris {

namespace {

// Series for P(a, x), valid for x < a + 1.
double gammaPSeries(double a, double x) {
  double term = 1 / a, sum = term;
  for (int n = 1; n < 10000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * 1e-15) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Continued fraction for Q(a, x) (modified Lentz), valid for x ≥ a + 1.
double gammaQContinuedFraction(double a, double x) {
  const double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1) < 1e-15) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

}  // namespace

double gammaQ(double a, double x) {
  if (x <= 0) return 1;
  return x < a + 1 ? 1 - gammaPSeries(a, x) : gammaQContinuedFraction(a, x);
}

double chiSquareTail(double statistic, double dof) { return gammaQ(dof / 2, statistic / 2); }

double incompleteBeta(double a, double b, double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  if (x > (a + 1) / (a + b + 2)) return 1 - incompleteBeta(b, a, 1 - x);
  const double lnFront = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double tiny = 1e-300;
  double f = 1, c = 1, d = 0;
  for (int i = 0; i <= 400; ++i) {
    const int m = i / 2;
    double num;
    if (i == 0)
      num = 1;
    else if (i % 2 == 0)
      num = (m * (b - m) * x) / ((a + 2 * m - 1) * (a + 2 * m));
    else
      num = -((a + m) * (a + b + m) * x) / ((a + 2 * m) * (a + 2 * m + 1));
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

double studentTwoSidedTail(double t, double dof) {
  if (!std::isfinite(dof)) return std::erfc(t / std::sqrt(2.0));
  return incompleteBeta(dof / 2, 0.5, dof / (dof + t * t));
}

double normalQuantile(double p) {
  double lo = -40, hi = 40;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double studentQuantile(double p, double dof) {
  if (!std::isfinite(dof)) return normalQuantile(p);
  if (p == 0.5) return 0;
  const double tail = 2 * std::min(p, 1 - p);  // P(|T| > t) for the |quantile|
  double lo = 0, hi = 1;
  while (studentTwoSidedTail(hi, dof) > tail && hi < 1e12) hi *= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-10 * std::max(1.0, hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (studentTwoSidedTail(mid, dof) > tail ? lo : hi) = mid;
  }
  const double t = 0.5 * (lo + hi);
  return p > 0.5 ? t : -t;
}

// The checker asks for the same (confidence, dof) once per bin of a grid, and the quantile is a
// bisection over the incomplete beta function: the last few answers are kept, per thread.
double intervalFactor(double confidence, double dof) {
  struct Entry {
    double confidence = NAN, dof = NAN, factor = 0;
  };
  thread_local std::array<Entry, 4> recent;
  thread_local size_t next = 0;
  for (const Entry& e : recent)
    if (e.confidence == confidence && (e.dof == dof || (std::isinf(e.dof) && std::isinf(dof)))) return e.factor;
  const double factor = studentQuantile(0.5 + 0.5 * confidence, dof);
  recent[next] = {confidence, dof, factor};
  next = (next + 1) % recent.size();
  return factor;
}

double dofOfIntervalFactor(double factor, double confidence) {
  if (!(factor > intervalFactor(confidence, INFINITY) * (1 + 1e-9))) return INFINITY;
  double lo = 1e-3, hi = 1e9;  // the factor falls as the dof rise
  if (intervalFactor(confidence, lo) < factor) return lo;
  for (int i = 0; i < 200 && hi / lo > 1 + 1e-9; ++i) {
    const double mid = std::sqrt(lo * hi);
    (intervalFactor(confidence, mid) > factor ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

Interval photonTallyInterval(double value, double sigma, double k) {
  if (!(value > 0) || !(sigma > 0)) return {value, value};
  const double w = sigma * sigma / value;  // the weight of one effective photon
  const double centre = value + 0.5 * w * k * k, half = k * std::sqrt(sigma * sigma + 0.25 * w * w * k * k);
  return {std::max(0.0, centre - half), centre + half};
}

Interval tallyInterval(double value, double sigma, double dof, double confidence) {
  if (!std::isfinite(sigma) || !(dof > 0)) return {0.0, INFINITY};
  return photonTallyInterval(value, sigma, intervalFactor(confidence, dof));
}

Interval estimateInterval(double value, double sigma, double dof, double confidence) {
  if (!std::isfinite(sigma) || !(dof > 0)) return {0.0, INFINITY};
  const double half = intervalFactor(confidence, dof) * sigma;
  return {std::max(0.0, value - half), value + half};
}

double sidakThreshold(double alpha, int tests) { return 1 - std::pow(1 - alpha, 1.0 / tests); }

double familyThreshold(double comparisons, double dof, double alpha) {
  const double target = alpha / comparisons;
  double lo = 0, hi = 1000;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (studentTwoSidedTail(mid, dof) > target ? lo : hi) = mid;
  }
  return hi;
}

double sampleVariance(const std::vector<double>& values) {
  if (values.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double mean = 0, s2 = 0;
  for (double a : values) mean += a / double(values.size());
  for (double a : values) s2 += (a - mean) * (a - mean) / double(values.size() - 1);
  return s2;
}

}  // namespace lampyris
