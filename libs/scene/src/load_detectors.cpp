// detectors: intensity (far field), images (lit appearance), illuminance receivers and part
// irradiance.
#include <fnmatch.h>

#include <cmath>

#include "loader_detail.h"

namespace lampyris::detail {

namespace {

Result<GridAxis> loadAxis(LoadState& s, YamlMap& m, const char* key, double limit) {
  LAMPYRIS_ASSIGN_OR_RETURN(const auto v, m.numbers(key, 3));
  GridAxis a{v[0], v[1], v[2]};
  if (!(a.step > 0) || a.stop < a.start)
    return s.ctx.error(m.node(key),
                       std::string("found '") + key +
                           "' [start, stop, step] with stop < start or step ≤ 0, expected an increasing range");
  if (a.start - a.step / 2 < -limit - 1e-9 || a.stop + a.step / 2 > limit + 1e-9)
    return s.ctx.error(m.node(key), std::string("found '") + key + "' bins beyond ±" + std::to_string(int(limit)) +
                                        "°, expected bins inside the sphere's range for this axis");
  if (a.count() > 100000)
    return s.ctx.error(m.node(key), std::string("found '") + key + "' with more than 100000 bins");
  return a;
}

Status loadIntensity(LoadState& s, const YAML::Node& n) {
  LAMPYRIS_ASSIGN_OR_RETURN(
      auto m, YamlMap::from(n, s.ctx, "'intensity'", {"axis", "up", "right", "h_deg", "v_deg", "convention"}));
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d axis, m.vec3("axis"));
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d up, m.vec3("up"));
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d right, m.vec3("right", {0, 0, 0}));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string conv, m.string("convention", "vertical_polar"));
  AngleConvention c;
  if (conv == "vertical_polar")
    c = AngleConvention::VerticalPolar;
  else if (conv == "horizontal_polar")
    c = AngleConvention::HorizontalPolar;
  else
    return s.ctx.error(m.node("convention"),
                       "found convention '" + conv + "', expected vertical_polar or horizontal_polar");
  auto frame = GoniometricFrame::make(axis, up, right, c);
  if (!frame) return s.ctx.error(m.node("axis"), frame.error().message);
  // vertical_polar: H is an azimuth (±180°), V an elevation (±90°); horizontal_polar: swapped.
  const bool vp = c == AngleConvention::VerticalPolar;
  IntensityDetector d;
  LAMPYRIS_ASSIGN_OR_RETURN(d.grid.h, loadAxis(s, m, "h_deg", vp ? 180 : 90));
  LAMPYRIS_ASSIGN_OR_RETURN(d.grid.v, loadAxis(s, m, "v_deg", vp ? 90 : 180));
  d.frame = *frame;
  d.grid.convention = c;
  m.finish();
  s.scene.intensity = d;
  return {};
}

// Extension: a perspective observer (position, look_at, fov_deg) instead of `view`.
Result<PerspectiveView> loadPerspective(LoadState& s, YamlMap& m, const std::string& image) {
  PerspectiveView pv;
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d pos, m.vec3("position"));
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d at, m.vec3("look_at"));
  LAMPYRIS_ASSIGN_OR_RETURN(const double fov, m.number("fov_deg", pv.fovDeg));
  if (!(fov > 0 && fov < 170))
    return s.ctx.error(m.node("fov_deg"), "image '" + image + "': found fov_deg " + std::to_string(fov) +
                                              ", expected an angle in (0, 170)");
  if (!(length(at - pos) > 0))
    return s.ctx.error(m.node("look_at"),
                       "image '" + image + "': found look_at equal to position, expected a point to look at");
  pv.position = pos * s.unitMm;
  pv.lookAt = at * s.unitMm;
  pv.fovDeg = fov;
  return pv;
}

Status loadImage(LoadState& s, const YAML::Node& n, size_t index) {
  LAMPYRIS_ASSIGN_OR_RETURN(
      auto m, YamlMap::from(n, s.ctx, "an image",
                            {"name", "view", "center", "pixels", "pixel_mm", "position", "look_at", "fov_deg"}));
  ImageDetector img;
  LAMPYRIS_ASSIGN_OR_RETURN(img.name, m.string("name", "image" + std::to_string(index + 1)));
  if (m.has("position")) {
    LAMPYRIS_ASSIGN_OR_RETURN(img.perspective, loadPerspective(s, m, img.name));
  } else {
    LAMPYRIS_ASSIGN_OR_RETURN(auto view, m.map("view", {"h_deg", "v_deg"}));
    LAMPYRIS_ASSIGN_OR_RETURN(img.view.hDeg, view.number("h_deg", 0.0));
    LAMPYRIS_ASSIGN_OR_RETURN(img.view.vDeg, view.number("v_deg", 0.0));
    view.finish();
  }
  if (m.has("center")) {
    LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d c, m.vec3("center"));
    img.center = c * s.unitMm;
  }
  LAMPYRIS_ASSIGN_OR_RETURN(const auto px, m.numbers("pixels", 2));
  if (!(px[0] >= 1 && px[1] >= 1 && px[0] <= 16384 && px[1] <= 16384))
    return s.ctx.error(m.node("pixels"), "found pixels outside 1–16384, expected [width, height]");
  img.width = int(px[0]);
  img.height = int(px[1]);
  if (!img.perspective || m.has("pixel_mm")) {
    LAMPYRIS_ASSIGN_OR_RETURN(img.pixelMm, m.positive("pixel_mm"));
  }
  m.finish();
  s.scene.images.push_back(img);
  return {};
}

// A receiver's rectangle {center, normal, up, size}, in the file's units.
Status loadReceiverRectangle(LoadState& s, const YAML::Node& n, IlluminanceReceiver& r) {
  const std::string who = "receiver '" + r.name + "': ";
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "'rectangle'", {"center", "normal", "up", "size"}));
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d center, m.vec3("center"));
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d normal, m.vec3("normal"));
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d up, m.vec3("up"));
  LAMPYRIS_ASSIGN_OR_RETURN(const auto size, m.numbers("size", 2));
  if (!(length(normal) > 0)) return s.ctx.error(m.node("normal"), who + "found a zero normal, expected a direction");
  if (!(length(cross(normalize(normal), up)) > 1e-6 * length(up)))
    return s.ctx.error(m.node("up"), who + "found up zero or along the normal, expected a direction across it");
  if (!(size[0] > 0 && size[1] > 0))
    return s.ctx.error(m.node("size"), who + "found a size that is not positive, expected [width, height] > 0");
  r.center = center * s.unitMm;
  r.frame = Frame::fromZY(normal, up);
  r.widthMm = size[0] * s.unitMm;
  r.heightMm = size[1] * s.unitMm;
  if (!isFinite(r.center) || !std::isfinite(r.widthMm * r.heightMm))
    return s.ctx.error(n, who + "found a rectangle that is not finite in millimetres, expected one within range");
  m.finish();
  return {};
}

// One illuminance receiver {name, rectangle, pixels}; names are unique (they name the files).
Status loadReceiver(LoadState& s, const YAML::Node& n, size_t index) {
  LAMPYRIS_ASSIGN_OR_RETURN(
      auto m, YamlMap::from(n, s.ctx, "an illuminance receiver", {"name", "rectangle", "pixels", "method"}));
  IlluminanceReceiver r;
  LAMPYRIS_ASSIGN_OR_RETURN(r.name, m.string("name", "receiver" + std::to_string(index + 1)));
  if (r.name.empty() || r.name.find_first_of("/\\:*?\"<>|") != std::string::npos)
    return s.ctx.error(m.node("name"), "found receiver name '" + r.name +
                                           "', expected a name usable in a file name (no / \\ : * ? \" < > |)");
  for (const auto& other : s.scene.illuminance)
    if (other.name == r.name)
      return s.ctx.error(m.node("name"), "found a second receiver named '" + r.name + "', expected unique names");
  if (!m.has("rectangle")) return s.ctx.error(n, "receiver '" + r.name + "': missing key 'rectangle'");
  LAMPYRIS_TRY(loadReceiverRectangle(s, m.node("rectangle"), r));
  LAMPYRIS_ASSIGN_OR_RETURN(const auto px, m.numbers("pixels", 2));
  if (!(px[0] >= 1 && px[1] >= 1 && px[0] <= 4096 && px[1] <= 4096 && px[0] == std::floor(px[0]) &&
        px[1] == std::floor(px[1])))
    return s.ctx.error(m.node("pixels"), "receiver '" + r.name +
                                             "': found pixels that are not whole numbers in 1–4096, expected [cells "
                                             "along right, cells along up]");
  r.cellsU = int(px[0]);
  r.cellsV = int(px[1]);
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string method, m.string("method", "auto"));
  for (ReceiverMethod k : {ReceiverMethod::Auto, ReceiverMethod::Photons, ReceiverMethod::Bidirectional})
    if (method == toString(k)) r.method = k;
  if (method != toString(r.method))
    return s.ctx.error(m.node("method"), "receiver '" + r.name + "': found method '" + method +
                                             "', expected auto, photons or bidirectional");
  m.finish();
  s.scene.illuminance.push_back(r);
  return {};
}

// part_irradiance {parts: [glob, ...], patch_mm}: every pattern must match a part's name.
Status loadPartIrradiance(LoadState& s, const YAML::Node& n) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "'part_irradiance'", {"parts", "patch_mm"}));
  PartIrradianceDetector d;
  LAMPYRIS_ASSIGN_OR_RETURN(d.patterns, m.strings("parts"));
  if (d.patterns.empty())
    return s.ctx.error(m.node("parts"), "part_irradiance: found an empty 'parts' list, expected part name patterns");
  LAMPYRIS_ASSIGN_OR_RETURN(d.patchMm, m.number("patch_mm", d.patchMm));
  if (!(d.patchMm > 0 && d.patchMm <= 1e4))
    return s.ctx.error(m.node("patch_mm"), "part_irradiance: found patch_mm " + m.node("patch_mm").Scalar() +
                                               ", expected a patch size in (0, 10000] mm");
  std::vector<bool> chosen(s.scene.parts.size(), false);
  for (size_t k = 0; k < d.patterns.size(); ++k) {
    bool any = false;
    for (size_t i = 0; i < s.scene.parts.size(); ++i)
      if (fnmatch(d.patterns[k].c_str(), s.scene.parts[i].name.c_str(), 0) == 0) chosen[i] = any = true;
    if (!any) {
      std::string names;
      for (size_t i = 0; i < s.scene.parts.size() && i < 6; ++i)
        names += (i ? ", " : "") + (i < 5 ? "'" + s.scene.parts[i].name + "'" : std::string("…"));
      return s.ctx.error(m.node("parts")[k], "part_irradiance: found pattern '" + d.patterns[k] +
                                                 "' matching no part, expected a pattern for one of the parts' "
                                                 "names (" +
                                                 (names.empty() ? "none" : names) + ")");
    }
  }
  for (size_t i = 0; i < chosen.size(); ++i)
    if (chosen[i]) d.parts.push_back(uint32_t(i));
  m.finish();
  s.scene.partIrradiance = std::move(d);
  return {};
}

}  // namespace

Status loadDetectors(LoadState& s, const YAML::Node& node) {
  LAMPYRIS_ASSIGN_OR_RETURN(
      auto m, YamlMap::from(node, s.ctx, "'detectors'", {"intensity", "images", "illuminance", "part_irradiance"}));
  if (m.has("intensity")) LAMPYRIS_TRY(loadIntensity(s, m.node("intensity")));
  if (m.has("images")) {
    YAML::Node list = m.node("images");
    if (!list.IsSequence()) return s.ctx.error(list, "found 'images' that is not a list, expected a list of images");
    for (size_t i = 0; i < list.size(); ++i) LAMPYRIS_TRY(loadImage(s, list[i], i));
  }
  if (m.has("illuminance")) {
    YAML::Node list = m.node("illuminance");
    if (!list.IsSequence() || list.size() == 0)
      return s.ctx.error(list, "found 'illuminance' that is not a non-empty list, expected a list of receivers");
    for (size_t i = 0; i < list.size(); ++i) LAMPYRIS_TRY(loadReceiver(s, list[i], i));
  }
  if (m.has("part_irradiance")) LAMPYRIS_TRY(loadPartIrradiance(s, m.node("part_irradiance")));
  m.finish();
  return {};
}

}  // namespace lampyris::detail
