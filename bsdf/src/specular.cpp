// Delta-lobe models: the mirror and the smooth dielectric interface.
#include <algorithm>
#include <cmath>

#include "lampyris/bsdf/fresnel.h"
#include "lampyris/bsdf/models.h"

namespace lampyris {

namespace {

constexpr Vec3d kFrameZ{0, 0, 1};

class Mirror final : public Bsdf {
 public:
  explicit Mirror(Spectrum r) : r_(std::move(r)) {
    specular_ = SpecularInterface{SpecularInterface::Kind::Mirror, &r_};
  }
  double eval(const Vec3d&, const Vec3d&, double, TransportMode) const override { return 0; }
  std::optional<BsdfSample> sample(const Vec3d& wo, double nm, double, double, double,
                                   TransportMode mode) const override {
    return sampleSpecularInterface(*specularInterface(), wo, kFrameZ, nm, 0, mode);
  }
  double pdf(const Vec3d&, const Vec3d&, double, TransportMode) const override { return 0; }
  unsigned flags() const override { return kReflection | kSpecular; }
  std::string toString() const override { return "Mirror{" + r_.toString() + "}"; }

 private:
  Spectrum r_;
};

class SmoothDielectric final : public Bsdf {
 public:
  explicit SmoothDielectric(Spectrum ior) : ior_(std::move(ior)) {
    specular_ = SpecularInterface{SpecularInterface::Kind::Dielectric, &ior_};
  }
  double eval(const Vec3d&, const Vec3d&, double, TransportMode) const override { return 0; }
  double pdf(const Vec3d&, const Vec3d&, double, TransportMode) const override { return 0; }

  std::optional<BsdfSample> sample(const Vec3d& wo, double nm, double uLobe, double, double,
                                   TransportMode mode) const override {
    return sampleSpecularInterface(*specularInterface(), wo, kFrameZ, nm, uLobe, mode);
  }
  unsigned flags() const override { return kReflection | kTransmission | kSpecular; }
  std::string toString() const override { return "SmoothDielectric{ior " + ior_.toString() + "}"; }

 private:
  Spectrum ior_;
};

}  // namespace

std::optional<BsdfSample> sampleSpecularInterface(const SpecularInterface& si, const Vec3d& wo, const Vec3d& n,
                                                  double nm, double uLobe, TransportMode mode) {
  const double c = dot(wo, n);
  if (c == 0) return std::nullopt;
  const Vec3d mirrored = n * (2 * c) - wo;
  if (si.kind == SpecularInterface::Kind::Mirror)
    return BsdfSample{mirrored, (*si.spectrum)(nm), 0, kReflection | kSpecular, 1};
  // Reflection with probability F, so the weight of either branch is 1.
  const DielectricFresnel d = dielectricFresnel(c, (*si.spectrum)(nm));
  if (d.totalInternalReflection || uLobe < d.F) return BsdfSample{mirrored, 1.0, 0, kReflection | kSpecular, 1};
  // wi = -wo/η + (cosI/η − cosT)·n, with n on wo's side.
  const double eta = d.eta, invEta = 1 / eta;
  const Vec3d side = c > 0 ? n : -n;
  const Vec3d wi = normalize(wo * -invEta + side * (d.cosI * invEta - d.cosT));
  const double weight = mode == TransportMode::Radiance ? d.radianceScale() : 1.0;
  return BsdfSample{wi, weight, 0, kTransmission | kSpecular, eta};
}

std::unique_ptr<Bsdf> makeMirror(Spectrum r) { return std::make_unique<Mirror>(std::move(r)); }
std::unique_ptr<Bsdf> makeSmoothDielectric(Spectrum ior) { return std::make_unique<SmoothDielectric>(std::move(ior)); }

}  // namespace lampyris
