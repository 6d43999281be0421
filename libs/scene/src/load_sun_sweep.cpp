// sun_sweep: {source, elevation_deg: [...], azimuth_deg: [...], axis, up, right}, read by
// `lampyris sun-sweep`. The frame defaults to detectors.intensity's.
#include <cmath>

#include "loader_detail.h"

namespace lampyris::detail {

namespace {

// A non-empty list of angles in [lo, hi] degrees.
Result<std::vector<double>> loadAngles(LoadState& s, YamlMap& m, const char* key, double lo, double hi) {
  if (!m.has(key)) return s.ctx.error(m.self(), std::string("sun_sweep: missing key '") + key + "'");
  const YAML::Node list = m.node(key);
  if (!list.IsSequence() || list.size() == 0 || list.size() > 1000)
    return s.ctx.error(list, std::string("sun_sweep: found '") + key +
                                 "' that is not a list of 1–1000 angles, expected a list of degrees");
  std::vector<double> out;
  for (size_t i = 0; i < list.size(); ++i) {
    LAMPYRIS_ASSIGN_OR_RETURN(const double a, yamlNumber(list[i], s.ctx, std::string("an angle of '") + key + "'"));
    if (!(a >= lo && a <= hi))
      return s.ctx.error(list[i], std::string("sun_sweep: found ") + key + " " + list[i].Scalar() + ", expected " +
                                      std::to_string(int(lo)) + "° … " + std::to_string(int(hi)) + "°");
    out.push_back(a);
  }
  m.ignore(key);
  return out;
}

// The sun source the sweep moves: `source` by name, else the scene's only sun.
Result<uint32_t> loadSweptSun(LoadState& s, YamlMap& m) {
  std::vector<uint32_t> suns;
  for (size_t i = 0; i < s.scene.sources.size(); ++i)
    if (s.scene.sources[i].sun) suns.push_back(uint32_t(i));
  if (m.has("source")) {
    LAMPYRIS_ASSIGN_OR_RETURN(const std::string name, m.string("source"));
    for (uint32_t i : suns)
      if (s.scene.sources[i].name == name) return i;
    return s.ctx.error(m.node("source"),
                       "sun_sweep: found source '" + name + "', expected the name of a type: sun source");
  }
  if (suns.size() != 1)
    return s.ctx.error(m.self(), "sun_sweep: found " + std::to_string(suns.size()) +
                                     " type: sun sources and no 'source', expected one sun or a 'source' naming it");
  return suns[0];
}

}  // namespace

Status loadSunSweep(LoadState& s, const YAML::Node& node) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(node, s.ctx, "'sun_sweep'",
                                                  {"source", "elevation_deg", "azimuth_deg", "axis", "up", "right"}));
  SunSweep sweep;
  LAMPYRIS_ASSIGN_OR_RETURN(sweep.source, loadSweptSun(s, m));
  LAMPYRIS_ASSIGN_OR_RETURN(sweep.elevationDeg, loadAngles(s, m, "elevation_deg", 0, 90));
  LAMPYRIS_ASSIGN_OR_RETURN(sweep.azimuthDeg, loadAngles(s, m, "azimuth_deg", -180, 180));
  if (m.has("axis") || m.has("up") || !s.scene.intensity) {
    if (!m.has("axis") || !m.has("up"))
      return s.ctx.error(m.self(),
                         "sun_sweep: missing 'axis' and 'up' (no detectors.intensity to take them from), "
                         "expected the lamp's reference axis and its up");
    LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d axis, m.vec3("axis"));
    LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d up, m.vec3("up"));
    LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d right, m.vec3("right", {0, 0, 0}));
    auto frame = GoniometricFrame::make(axis, up, right, AngleConvention::VerticalPolar);
    if (!frame) return s.ctx.error(m.node("axis"), "sun_sweep: " + frame.error().message);
    sweep.frame = *frame;
  } else {
    const GoniometricFrame& f = s.scene.intensity->frame;
    auto frame = GoniometricFrame::make(f.axis(), f.up(), f.right(), AngleConvention::VerticalPolar);
    if (!frame) return s.ctx.error(m.self(), "sun_sweep: " + frame.error().message);
    sweep.frame = *frame;
  }
  m.finish();
  s.scene.sunSweep = std::move(sweep);
  return {};
}

}  // namespace lampyris::detail
