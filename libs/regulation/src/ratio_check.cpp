// checkRatio(): a ratio rule between two functions of one lamp, direction by direction, on the
// difference D = numerator − k·denominator the caller computes with its σ (conventions in
// ratio.h).
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "lampyris/core/statistics.h"
#include "lampyris/regulation/ratio.h"

namespace lampyris::regulation {

namespace {

constexpr double kCentreToleranceDeg = 1e-6;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A direction the rule is checked in: the bin, where it is, its point name and the ratio there.
struct Direction {
  size_t index = 0;
  HV at;
  std::string name;
  double k = 0;
};

bool sameAxis(const GridAxis& a, const GridAxis& b) {
  return a.count() == b.count() && std::abs(a.start - b.start) <= 1e-9 && std::abs(a.step - b.step) <= 1e-9;
}

Status checkGrids(const RatioRule& rule, const IntensityGrid& num, const IntensityGrid& den) {
  for (const IntensityGrid* g : {&num, &den}) {
    const char* which = g == &num ? "numerator" : "denominator";
    if (g->convention != rule.convention)
      return Error{"", 0, 0,
                   std::string("found the ") + which + " grid in " + lampyris::toString(g->convention) + ", expected " +
                       lampyris::toString(rule.convention) + " (the convention of ratio " + rule.name + ")"};
    if (g->Y.size() != size_t(g->h.count()) * size_t(g->v.count()))
      return Error{"", 0, 0,
                   std::string("found a ") + which + " grid whose values do not match its axes, expected resize()"};
  }
  if (!sameAxis(num.h, den.h) || !sameAxis(num.v, den.v))
    return Error{"", 0, 0,
                 "found grids of different shape for ratio " + rule.name + " (numerator H " + num.h.toString() +
                     ", V " + num.v.toString() + "; denominator H " + den.h.toString() + ", V " + den.v.toString() +
                     "), expected the same bins"};
  return {};
}

Result<std::vector<Direction>> fieldDirections(const RatioField& f, const IntensityGrid& g) {
  char field[160];
  std::snprintf(field, sizeof field, "H [%g, %g], V [%g, %g] deg", f.hMinDeg, f.hMaxDeg, f.vMinDeg, f.vMaxDeg);
  if (g.h.binOf(f.hMinDeg) < 0 || g.h.binOf(f.hMaxDeg) < 0 || g.v.binOf(f.vMinDeg) < 0 || g.v.binOf(f.vMaxDeg) < 0)
    return Error{"", 0, 0,
                 "found an intensity grid (H " + g.h.toString() + ", V " + g.v.toString() +
                     ") that does not reach the ratio field " + field + ", expected bins over all of it"};
  std::vector<Direction> out;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const HV at{g.h.at(ih), g.v.at(iv)};
      if (at.hDeg >= f.hMinDeg - kCentreToleranceDeg && at.hDeg <= f.hMaxDeg + kCentreToleranceDeg &&
          at.vDeg >= f.vMinDeg - kCentreToleranceDeg && at.vDeg <= f.vMaxDeg + kCentreToleranceDeg)
        out.push_back({g.index(ih, iv), at, "", f.minRatio});
    }
  if (out.empty())
    return Error{"", 0, 0, std::string("found no bin centre in the ratio field ") + field + ", expected at least one"};
  return out;
}

Result<std::vector<Direction>> directionsOf(const RatioRule& rule, const IntensityGrid& g) {
  if (rule.field) return fieldDirections(*rule.field, g);
  std::vector<Direction> out;
  for (const auto& p : rule.points) {
    int ih = 0, iv = 0;
    if (!binCentredOn(g, p.at, ih, iv)) {
      char buf[300];
      std::snprintf(buf, sizeof buf,
                    "found no bin centred on test point %s H = %g, V = %g deg of ratio %s in the intensity grid (H %s, "
                    "V %s), expected a bin centre within %g deg",
                    p.name.c_str(), p.at.hDeg, p.at.vDeg, rule.name.c_str(), g.h.toString().c_str(),
                    g.v.toString().c_str(), kCentreToleranceDeg);
      return Error{"", 0, 0, buf};
    }
    out.push_back({g.index(ih, iv), p.at, p.name, p.minRatio});
  }
  return out;
}

Error valueError(const char* what, double value, const Direction& d, const char* expected) {
  const std::string point = d.name.empty() ? "" : " (test point " + d.name + ")";
  char buf[240];
  std::snprintf(buf, sizeof buf, "found %s %g in the bin at H = %g, V = %g deg%s, expected %s", what, value, d.at.hDeg,
                d.at.vDeg, point.c_str(), expected);
  return Error{"", 0, 0, buf};
}

Verdict directionVerdict(double num, double den, const BinEstimate& d, double z) {
  if (den == 0 && num >= 0) return Verdict::Pass;
  if (!std::isfinite(d.sigma)) return Verdict::Undecided;
  if (d.value - z * d.sigma >= 0) return Verdict::Pass;
  if (d.value + z * d.sigma < 0) return Verdict::Fail;
  return Verdict::Undecided;
}

}  // namespace

Result<RatioResult> checkRatio(const RatioRule& rule, const IntensityGrid& num, const IntensityGrid& den,
                               const DifferenceGrid& difference, const CheckOptions& o) {
  if (!(o.confidence > 0 && o.confidence < 1))
    return Error{"", 0, 0, "found confidence " + std::to_string(o.confidence) + ", expected a value in (0, 1)"};
  LAMPYRIS_TRY(checkGrids(rule, num, den));
  LAMPYRIS_ASSIGN_OR_RETURN(const auto directions, directionsOf(rule, num));
  RatioResult r;
  r.rule = rule.name;
  r.description = rule.description;
  r.cite = rule.cite;
  r.status = rule.status;
  r.numeratorName = rule.numeratorFunction;
  r.denominatorName = rule.denominatorFunctions.empty() ? "" : rule.denominatorFunctions.front();
  r.z = intervalFactor(o.confidence, std::min(num.noiseDof, den.noiseDof));
  std::map<double, std::vector<BinEstimate>> byRatio;  // D for each distinct k
  double worstRel = kInf;
  bool any = false;
  for (const auto& d : directions) {
    auto it = byRatio.find(d.k);
    if (it == byRatio.end()) {
      it = byRatio.emplace(d.k, difference ? difference(d.k) : std::vector<BinEstimate>{}).first;
      if (it->second.size() != num.Y.size())
        return Error{"", 0, 0,
                     "found a difference grid of " + std::to_string(it->second.size()) + " bins for ratio " +
                         rule.name + ", expected the grid's " + std::to_string(num.Y.size())};
    }
    const BinEstimate e = it->second[d.index];
    const double n = num.Y[d.index], m = den.Y[d.index];
    if (!std::isfinite(n) || n < 0) return valueError("numerator intensity", n, d, "a finite value >= 0 cd");
    if (!std::isfinite(m) || m < 0) return valueError("denominator intensity", m, d, "a finite value >= 0 cd");
    if (!std::isfinite(e.value)) return valueError("difference D", e.value, d, "a finite value");
    if (std::isnan(e.sigma) || e.sigma < 0) return valueError("sigma of D", e.sigma, d, "a value >= 0");
    const Verdict v = directionVerdict(n, m, e, r.z);
    ++r.directions;
    r.failed += v == Verdict::Fail;
    r.undecided += v == Verdict::Undecided;
    const double rel = m > 0 ? n / (d.k * m) : kInf;
    if (!any || rel < worstRel) {
      any = true;
      worstRel = rel;
      r.worst = d.at;
      r.worstName = d.name;
      r.numeratorCd = n;
      r.denominatorCd = m;
      r.ratio = m > 0 ? n / m : kInf;
      r.requiredRatio = d.k;
      r.margin = rel - 1;
      r.marginHalfWidth = m > 0 ? r.z * e.sigma / (d.k * m) : kInf;
    }
  }
  r.verdict = r.failed > 0 ? Verdict::Fail : r.undecided > 0 ? Verdict::Undecided : Verdict::Pass;
  return r;
}

std::string RatioResult::toString() const {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "ratio %s (%s / %s): worst at %sH %g, V %g: %g / %g cd = %g, required %g, margin %+.4f ± %.4f: %s (%d "
                "of %d failed, %d undecided)",
                rule.c_str(), numeratorName.c_str(), denominatorName.c_str(),
                worstName.empty() ? "" : (worstName + " ").c_str(), worst.hDeg, worst.vDeg, numeratorCd, denominatorCd,
                ratio, requiredRatio, margin, marginHalfWidth, regulation::toString(verdict).c_str(), failed,
                directions, undecided);
  return buf;
}

}  // namespace lampyris::regulation
