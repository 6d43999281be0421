// An LED's package as geometry (`package_mm: [w, l, h]`, `package_reflectance`): a box behind
// the die, w along the die's right, l along its up, h behind it, of a diffuse white body
// (reflectance 0.9 unless given), so light sent back to the LED is reflected or absorbed there
// as in a real lamp instead of passing through it. The box's front face is 1 µm behind the die,
// so photons leaving the die do not start on it.
#include "lampyris/scene/shapes.h"
#include "loader_detail.h"

namespace lampyris::detail {

namespace {

constexpr double kDieGapMm = 1e-3;
constexpr double kWhiteBody = 0.9;  // a white EMC / silicone package body, diffuse

Result<uint32_t> packageMaterial(LoadState& s, YamlMap& m, const std::string& led) {
  LAMPYRIS_ASSIGN_OR_RETURN(const double r, m.nonNegative("package_reflectance", kWhiteBody));
  if (r > 1)
    return s.ctx.error(m.node("package_reflectance"),
                       "source '" + led + "': found package_reflectance " + std::to_string(r) + ", expected [0, 1]");
  auto mat = std::make_unique<Material>();
  mat->name = "package of " + led;
  mat->type = "lambert";
  mat->parameters.reflectance = Spectrum::constant(r);
  LAMPYRIS_TRY(rebuildMaterialBsdf(*mat));
  s.scene.materials.push_back(std::move(mat));
  return uint32_t(s.scene.materials.size() - 1);
}

}  // namespace

Status loadLedPackage(LoadState& s, YamlMap& m, const Source& src) {
  if (!m.has("package_mm")) {
    if (m.has("package_reflectance"))
      return s.ctx.error(m.node("package_reflectance"),
                         "source '" + src.name + "': found package_reflectance without package_mm, expected both");
    return {};
  }
  LAMPYRIS_ASSIGN_OR_RETURN(const auto size, m.numbers("package_mm", 3));
  if (!(size[0] > 0 && size[1] > 0 && size[2] > 0))
    return s.ctx.error(m.node("package_mm"), "source '" + src.name +
                                                 "': found a package size that is not positive, "
                                                 "expected [w, l, h] > 0 mm");
  const double w = size[0] * s.unitMm, l = size[1] * s.unitMm, h = size[2] * s.unitMm;
  if (w < src.emitterWidthMm || l < src.emitterHeightMm)
    return s.ctx.error(m.node("package_mm"), "source '" + src.name + "': found a package smaller than its die (" +
                                                 std::to_string(src.emitterWidthMm) + " x " +
                                                 std::to_string(src.emitterHeightMm) +
                                                 " mm), expected it to hold the die");
  LAMPYRIS_ASSIGN_OR_RETURN(const uint32_t material, packageMaterial(s, m, src.name));
  ShapeMesh box = tessellateBox({-w / 2, -l / 2, -h - kDieGapMm}, {w / 2, l / 2, -kDieGapMm});
  Part p;
  p.name = src.name + " package";
  for (const Vec3d& x : box.positions) p.positions.push_back(src.position + src.frame.fromLocal(x));
  for (const Vec3d& n : box.normals) p.normals.push_back(src.frame.fromLocal(n));
  p.triangles = std::move(box.triangles);
  p.triangleMaterial.assign(p.triangles.size(), material);
  p.closed = true;
  s.scene.parts.push_back(std::move(p));
  return {};
}

}  // namespace lampyris::detail
