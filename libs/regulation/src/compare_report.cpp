// compare.json and compare.html (compare.h; their content: docs/cli.md, "compare").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "lampyris/core/json_writer.h"
#include "lampyris/core/text.h"
#include "lampyris/regulation/compare.h"
#include "report_text.h"
#include "svg_plots.h"

namespace lampyris::regulation {

namespace {

using Context = std::vector<std::pair<std::string, std::string>>;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

const PointResult* pointNamed(const Verdicts& v, const std::string& name) {
  for (const auto& p : v.points)
    if (p.point.name == name) return &p;
  return nullptr;
}

void axisJson(JsonWriter& j, const char* key, const GridAxis& a) {
  j.key(key).beginObject().field("start", a.start).field("stop", a.stop).field("step", a.step).endObject();
}

// The lit bins' smallest and largest ratio (NaN when none is lit).
std::pair<double, double> ratioRange(const Comparison& c, int& lit) {
  double lo = kNan, hi = kNan;
  lit = 0;
  for (double r : c.ratio)
    if (std::isfinite(r)) {
      lo = lit ? std::min(lo, r) : r;
      hi = lit ? std::max(hi, r) : r;
      ++lit;
    }
  return {lo, hi};
}

void ratioMapJson(JsonWriter& j, const Comparison& c) {
  int lit = 0;
  const auto [lo, hi] = ratioRange(c, lit);
  j.key("ratio_map").beginObject();
  axisJson(j, "h_deg", c.simulated.h);
  axisJson(j, "v_deg", c.simulated.v);
  j.field("lit_bins", lit).field("ratio_min", lo).field("ratio_max", hi);
  j.key("ratio").beginArray();  // one row per V, H increasing; null where the measurement is 0
  for (int iv = 0; iv < c.simulated.v.count(); ++iv) {
    j.beginArray();
    for (int ih = 0; ih < c.simulated.h.count(); ++ih) j.value(c.ratio[c.simulated.index(ih, iv)]);
    j.endArray();
  }
  j.endArray().endObject();
}

void pointsJson(JsonWriter& j, const Comparison& c) {
  j.key("points").beginArray();
  for (const auto& p : c.points) {
    const PointResult* m = pointNamed(c.measuredVerdicts, p.name);
    const PointResult* s = pointNamed(c.simulatedVerdicts, p.name);
    j.beginObject().field("name", p.name).field("h_deg", p.at.hDeg).field("v_deg", p.at.vDeg);
    j.field("min_cd", m ? m->point.minCd : kNan).field("max_cd", m ? m->point.maxCd : kNan);
    j.field("measured_cd", p.measuredCd).field("simulated_cd", p.simulatedCd);
    j.field("simulated_rel_noise", p.simulatedRelNoise).field("ratio", p.ratio).field("z_score", p.zScore);
    j.field("measured_verdict", m ? toString(m->verdict) : "not_checked");
    j.field("simulated_verdict", s ? toString(s->verdict) : "not_checked");
    j.endObject();
  }
  j.endArray();
}

}  // namespace

std::string compareJson(const Comparison& c, const Context& context) {
  JsonWriter j;
  const Regulation& reg = c.simulatedVerdicts.regulation;
  j.beginObject();
  j.key("verdict").beginObject();
  j.field("measured", toString(c.measuredVerdicts.verdict)).field("simulated", toString(c.simulatedVerdicts.verdict));
  j.endObject();
  j.key("regulation").beginObject().field("standard", reg.request.standard).field("function", reg.request.function);
  j.field("category", reg.request.category)
      .field("color", reg.request.color)
      .field("convention", toString(reg.convention));
  j.endObject();
  j.key("alignment").beginObject().field("rotate_h_deg", c.alignment.rotateHDeg);
  j.field("rotate_v_deg", c.alignment.rotateVDeg).field("text", c.alignmentNote).endObject();
  j.key("flux_lm").beginObject().field("measured_file", c.measuredFileLm);
  j.field("measured_in_grid", c.measuredInGridLm).field("simulated_in_grid", c.simulatedInGridLm).endObject();
  pointsJson(j, c);
  ratioMapJson(j, c);
  j.key("context").beginObject();
  for (const auto& [k, v] : context) j.field(k, v);
  j.endObject().endObject();
  return j.str() + "\n";
}

Status writeCompareFiles(const std::string& dir, const Comparison& c, const Context& context) {
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string html, compareHtml(c, context));
  LAMPYRIS_TRY(writeFileAtomically(dir + "/compare.json", compareJson(c, context)));
  return writeFileAtomically(dir + "/compare.html", html);
}

}  // namespace lampyris::regulation
