// Delta-lobe models: the mirror and the smooth dielectric interface.
#include <cmath>

#include "lampyris/bsdf/fresnel.h"
#include "lampyris/bsdf/models.h"

namespace lampyris {

namespace {

class Mirror final : public Bsdf {
 public:
  explicit Mirror(Spectrum r) : r_(std::move(r)) {}
  double eval(const Vec3d&, const Vec3d&, double, TransportMode) const override { return 0; }
  std::optional<BsdfSample> sample(const Vec3d& wo, double nm, double, double, double,
                                   TransportMode) const override {
    if (wo.z == 0) return std::nullopt;
    return BsdfSample{{-wo.x, -wo.y, wo.z}, r_(nm), 0, kReflection | kSpecular, 1};
  }
  double pdf(const Vec3d&, const Vec3d&, double, TransportMode) const override { return 0; }
  unsigned flags() const override { return kReflection | kSpecular; }
  std::string toString() const override { return "Mirror{" + r_.toString() + "}"; }
  std::optional<SpecularInterface> specularInterface() const override { return SpecularInterface{SpecularInterface::Kind::Mirror, &r_}; }

 private:
  Spectrum r_;
};

class SmoothDielectric final : public Bsdf {
 public:
  explicit SmoothDielectric(Spectrum ior) : ior_(std::move(ior)) {}
  double eval(const Vec3d&, const Vec3d&, double, TransportMode) const override { return 0; }
  double pdf(const Vec3d&, const Vec3d&, double, TransportMode) const override { return 0; }

  // Chooses reflection with probability F, so the weight of either branch is 1 (radiance
  // paths: 1/η² on refraction).
  std::optional<BsdfSample> sample(const Vec3d& wo, double nm, double uLobe, double, double,
                                   TransportMode mode) const override {
    if (wo.z == 0) return std::nullopt;
    const bool entering = wo.z > 0;
    const double eta = entering ? ior_(nm) : 1.0 / ior_(nm);  // n_transmitted / n_incident
    const double cosI = std::abs(wo.z);
    const double F = fresnelDielectric(cosI, eta);
    if (uLobe < F) return BsdfSample{{-wo.x, -wo.y, wo.z}, 1.0, 0, kReflection | kSpecular, 1};
    const double sin2T = (1 - cosI * cosI) / (eta * eta);
    const double cosT = std::sqrt(std::max(0.0, 1 - sin2T));
    // wi = -wo/η + (cosI/η − cosT)·n, with n on wo's side.
    const Vec3d n{0, 0, entering ? 1.0 : -1.0};
    const Vec3d wi = normalize(-wo / eta + n * (cosI / eta - cosT));
    const double weight = mode == TransportMode::Radiance ? 1.0 / (eta * eta) : 1.0;
    return BsdfSample{wi, weight, 0, kTransmission | kSpecular, eta};
  }
  unsigned flags() const override { return kReflection | kTransmission | kSpecular; }
  std::string toString() const override { return "SmoothDielectric{ior " + ior_.toString() + "}"; }
  std::optional<SpecularInterface> specularInterface() const override {
    return SpecularInterface{SpecularInterface::Kind::Dielectric, &ior_};
  }

 private:
  Spectrum ior_;
};

}  // namespace

std::unique_ptr<Bsdf> makeMirror(Spectrum r) { return std::make_unique<Mirror>(std::move(r)); }
std::unique_ptr<Bsdf> makeSmoothDielectric(Spectrum ior) { return std::make_unique<SmoothDielectric>(std::move(ior)); }

}  // namespace lampyris
