// The field of geometric visibility of a category, sampled on a lattice of directions, with its
// low- and high-mounted variants.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tables.h"

namespace lampyris::regulation::detail {

namespace {

// Lattice values from lo to hi: every multiple of step inside, plus both ends.
std::vector<double> lattice(double lo, double hi, double step) {
  std::vector<double> out{lo};
  for (double a = std::ceil(lo / step - 1e-9) * step; a < hi - 1e-9; a += step)
    if (a > lo + 1e-9) out.push_back(a);
  if (hi > lo + 1e-9) out.push_back(hi);
  return out;
}

// The extent of a field in degrees: outboard range, and up/down (below H the inboard limit may
// be smaller for a low-mounted lamp).
struct Extent {
  double outLo = 0, outHi = 0, outLoBelowH = 0, up = 0, down = 0;
};

Status readVariant(YamlMap& n, const Request& r, Extent& e) {
  YamlContext& ctx = n.context();
  if (r.mounting == Mounting::Low) {
    if (!n.has("low_mount"))
      return ctx.error(n.self(), "found no low_mount variant of this field, expected one for a low-mounted lamp");
    LAMPYRIS_ASSIGN_OR_RETURN(auto lm, n.map("low_mount", {"inboard_below_h_deg", "down_deg"}));
    LAMPYRIS_ASSIGN_OR_RETURN(e.down, lm.number("down_deg", e.down));
    if (lm.has("inboard_below_h_deg")) {
      LAMPYRIS_ASSIGN_OR_RETURN(const double d, lm.number("inboard_below_h_deg"));
      e.outLoBelowH = std::max(e.outLo, -d);
    }
  } else if (r.mounting == Mounting::High) {
    if (!n.has("high_mount"))
      return ctx.error(n.self(), "found no high_mount variant of this field, expected one for a high-mounted lamp");
    LAMPYRIS_ASSIGN_OR_RETURN(auto hm, n.map("high_mount", {"up_deg", "down_deg"}));
    LAMPYRIS_ASSIGN_OR_RETURN(e.up, hm.number("up_deg", e.up));
    LAMPYRIS_ASSIGN_OR_RETURN(e.down, hm.number("down_deg", e.down));
  }
  return {};
}

Result<Extent> readExtent(YamlMap& n, const Request& r) {
  Extent e;
  LAMPYRIS_ASSIGN_OR_RETURN(e.up, n.number("up_deg"));
  LAMPYRIS_ASSIGN_OR_RETURN(e.down, n.number("down_deg"));
  if (n.has("h_outboard_range_deg")) {
    LAMPYRIS_ASSIGN_OR_RETURN(const auto range, n.numbers("h_outboard_range_deg", 2));
    e.outLo = range[0];
    e.outHi = range[1];
  } else {
    LAMPYRIS_ASSIGN_OR_RETURN(const double in, n.number("inboard_deg"));
    LAMPYRIS_ASSIGN_OR_RETURN(e.outHi, n.number("outboard_deg"));
    e.outLo = -in;
  }
  e.outLoBelowH = e.outLo;
  LAMPYRIS_TRY(readVariant(n, r, e));
  return e;
}

}  // namespace

Result<Field> fieldOf(YamlMap& cat, const Request& r, std::optional<double> minCd) {
  LAMPYRIS_ASSIGN_OR_RETURN(
      auto n,
      cat.map("field_of_visibility", {"cite", "status", "min_cd", "inboard_deg", "outboard_deg", "h_outboard_range_deg",
                                      "up_deg", "down_deg", "step_deg", "low_mount", "high_mount"}));
  Field field;
  LAMPYRIS_ASSIGN_OR_RETURN(field.cite, n.string("cite", ""));
  LAMPYRIS_ASSIGN_OR_RETURN(field.status, n.string("status", ""));
  LAMPYRIS_ASSIGN_OR_RETURN(field.minCd, n.number("min_cd"));
  if (minCd) field.minCd = *minCd;
  LAMPYRIS_ASSIGN_OR_RETURN(const Extent e, readExtent(n, r));
  LAMPYRIS_ASSIGN_OR_RETURN(const double step, n.number("step_deg"));
  if (!(step > 0)) return n.context().error(n.self(), "found step_deg <= 0, expected a positive step");
  for (double v : lattice(-e.down, e.up, step))
    for (double o : lattice(v < 0 ? e.outLoBelowH : e.outLo, e.outHi, step))
      field.points.push_back({r.outboardSign * o, v});
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "at least %g cd from %g to %g deg outboard (%g below H), %g D to %g U, every %g deg; outboard is %sH",
                field.minCd, e.outLo, e.outHi, e.outLoBelowH, e.down, e.up, step, r.outboardSign > 0 ? "+" : "-");
  field.description = buf;
  return field;
}

}  // namespace lampyris::regulation::detail
