#include "lampyris/trace/path/path_class_report.h"

#include <algorithm>
#include <cmath>

namespace lampyris {

PathClassReport pathClassReport(const PathClassAccumulator& acc, const Scene& scene, bool onReceiver) {
  const TraceSettings::PathClasses& settings = scene.trace.pathClasses;
  const std::vector<std::string> names = partNames(scene);
  const std::vector<bool> dielectric = dielectricParts(scene);
  PathClassReport out;
  out.maxVisits = settings.maxVisits;
  out.passes = acc.passes();
  out.totalLm = acc.totalLm();
  out.onReceiver = onReceiver;
  const std::vector<PathClassResult> all = acc.results();
  out.classes = all.size();
  const size_t shown = std::min(all.size(), size_t(settings.top));
  for (size_t i = 0; i < all.size(); ++i) {
    if (i >= shown) {
      out.otherLm += all[i].lm;
      continue;
    }
    PathClassReport::Row row;
    row.result = all[i];
    row.name = pathClassName(all[i].key, names, dielectric);
    for (size_t v = 0; v < all[i].key.visits; ++v) {
      const uint32_t p = all[i].key.part[v];
      row.parts.push_back(p < names.size() ? names[p] : "part " + std::to_string(p));
      row.events.push_back(visitEvents(all[i].key, v));
    }
    out.top.push_back(std::move(row));
  }
  out.otherShare = out.totalLm > 0 ? out.otherLm / out.totalLm : 0;
  return out;
}

namespace {

// A class's figure and where it lands, in the report's measure.
void writeClassFigures(JsonWriter& j, const PathClassReport& r, const PathClassResult& c) {
  if (r.measure == PathClassReport::Measure::ImageLuminance) {
    j.field("mean_luminance_cd_m2", c.lm).field("mean_luminance_sigma_cd_m2", c.sigmaLm);
    if (r.cdPerImageLuminance > 0)
      j.field("intensity_cd", c.lm * r.cdPerImageLuminance)
          .field("intensity_sigma_cd", c.sigmaLm * r.cdPerImageLuminance);
  } else {
    j.field("flux_lm", c.lm).field("flux_sigma_lm", c.sigmaLm);
  }
  j.field("rel_noise", c.lm > 0 ? c.sigmaLm / c.lm : double(INFINITY)).field("share", c.share);
  if (r.measure == PathClassReport::Measure::ImageLuminance)
    j.field("centroid_x_px", c.uMm).field("centroid_y_px", c.vMm).field("rms_radius_px", c.rmsMm);
  else if (r.onReceiver)
    j.field("centroid_u_mm", c.uMm).field("centroid_v_mm", c.vMm).field("rms_radius_mm", c.rmsMm);
}

}  // namespace

void writePathClassesJson(JsonWriter& j, const PathClassReport& r) {
  const bool image = r.measure == PathClassReport::Measure::ImageLuminance;
  j.key("path_classes").beginObject();
  j.field("max_visits", r.maxVisits).field("classes_seen", long(r.classes)).field("passes", r.passes);
  // A class's σ comes from the spread of the passes: Student t with passes − 1 for its intervals.
  j.field("noise_method", "pass_spread").field("noise_dof", double(std::max(0L, r.passes - 1)));
  j.field(image ? "total_mean_luminance_cd_m2" : "total_lm", r.totalLm);
  j.key("top").beginArray();
  for (const auto& row : r.top) {
    j.beginObject().field("path", row.name);
    j.key("parts").beginArray();
    for (const auto& p : row.parts) j.value(p);
    j.endArray().key("events").beginArray();
    for (const auto& e : row.events) j.value(e);
    j.endArray().field("more_visits", row.result.key.more);
    writeClassFigures(j, r, row.result);
    j.endObject();
  }
  j.endArray();
  j.field(image ? "other_mean_luminance_cd_m2" : "other_lm", r.otherLm).field("other_share", r.otherShare);
  j.endObject();
}

}  // namespace lampyris
