#include "lampyris/regulation/governing.h"

#include <cmath>
#include <cstdio>

#include "lampyris/core/text.h"

namespace lampyris::regulation {

namespace {

std::string cd(double v) { return toShortString(v) + " cd"; }

// Keeps `candidate` when its margin is the smaller (a NaN or infinite margin never governs).
void consider(std::optional<Governing>& best, Governing candidate) {
  if (!std::isfinite(candidate.margin)) return;
  if (!best || candidate.margin < best->margin) best = std::move(candidate);
}

std::string pointLimit(const PointResult& p) {
  return p.governedByMax ? "max " + cd(p.point.maxCd) : "min " + cd(p.point.minCd);
}

}  // namespace

std::optional<Governing> governing(const Verdicts& v) {
  std::optional<Governing> best;
  for (const auto& p : v.points)
    consider(best, {"point", p.point.name, pointLimit(p), p.margin, p.marginHalfWidth, p.verdict});
  for (const auto& g : v.groups)
    consider(best, {"group", g.name, "total min " + cd(g.minTotalCd), g.margin, g.marginHalfWidth, g.verdict});
  for (const auto& r : v.rules)
    consider(best, {"rule", r.name,
                    cd(r.limitCd) + " at H " + toShortString(r.worst.hDeg) + ", V " + toShortString(r.worst.vDeg),
                    r.margin, r.marginHalfWidth, r.verdict});
  return best;
}

std::optional<Governing> governing(const LampVerdicts& lamp) {
  std::optional<Governing> best;
  for (const auto& f : lamp.functions)
    if (auto g = governing(f.verdicts)) {
      g->name = f.name + ": " + g->name;
      consider(best, *g);
    }
  for (const auto& r : lamp.ratios)
    consider(best, {"ratio", r.rule + " (" + r.numeratorName + " / " + r.denominatorName + ")",
                    "ratio " + toShortString(r.requiredRatio), r.margin, r.marginHalfWidth, r.verdict});
  return best;
}

std::string marginText(const std::optional<Governing>& g) {
  if (!g) return "no margin";
  char text[64];
  std::snprintf(text, sizeof text, "%+.1f %% ± %.1f %%", 100 * g->margin, 100 * g->marginHalfWidth);
  return "smallest margin " + std::string(text) + " at " + g->kind + " " + g->name + " (" + g->limit + ")";
}

}  // namespace lampyris::regulation
