#include <numbers>

#include "lampyris/bsdf/models.h"
#include "lampyris/core/sampling.h"

namespace lampyris {

namespace {
constexpr double kInvPi = std::numbers::inv_pi;

class LambertReflection final : public Bsdf {
 public:
  explicit LambertReflection(Spectrum r) : r_(std::move(r)) {}
  double eval(const Vec3d& wo, const Vec3d& wi, double nm, TransportMode) const override {
    return (wo.z > 0 && wi.z > 0) ? r_(nm) * kInvPi : 0.0;
  }
  std::optional<BsdfSample> sample(const Vec3d& wo, double nm, double, double u1, double u2,
                                   TransportMode) const override {
    if (wo.z <= 0) return std::nullopt;
    const Vec3d wi = sampleCosineHemisphere(u1, u2);
    if (wi.z <= 0) return std::nullopt;
    return BsdfSample{wi, r_(nm), cosineHemispherePdf(wi.z), kReflection | kDiffuse, 1};
  }
  double pdf(const Vec3d& wo, const Vec3d& wi, double, TransportMode) const override {
    return (wo.z > 0 && wi.z > 0) ? cosineHemispherePdf(wi.z) : 0.0;
  }
  unsigned flags() const override { return kReflection | kDiffuse; }
  std::string toString() const override { return "LambertReflection{" + r_.toString() + "}"; }

 private:
  Spectrum r_;
};

class LambertTransmission final : public Bsdf {
 public:
  explicit LambertTransmission(Spectrum t) : t_(std::move(t)) {}
  double eval(const Vec3d& wo, const Vec3d& wi, double nm, TransportMode) const override {
    return (wo.z * wi.z < 0) ? t_(nm) * kInvPi : 0.0;
  }
  std::optional<BsdfSample> sample(const Vec3d& wo, double nm, double, double u1, double u2,
                                   TransportMode) const override {
    if (wo.z == 0) return std::nullopt;
    Vec3d wi = sampleCosineHemisphere(u1, u2);
    if (wi.z <= 0) return std::nullopt;
    if (wo.z > 0) wi.z = -wi.z;
    return BsdfSample{wi, t_(nm), cosineHemispherePdf(absCosTheta(wi)), kTransmission | kDiffuse, 1};
  }
  double pdf(const Vec3d& wo, const Vec3d& wi, double, TransportMode) const override {
    return (wo.z * wi.z < 0) ? cosineHemispherePdf(absCosTheta(wi)) : 0.0;
  }
  unsigned flags() const override { return kTransmission | kDiffuse; }
  std::string toString() const override { return "LambertTransmission{" + t_.toString() + "}"; }

 private:
  Spectrum t_;
};

}  // namespace

std::unique_ptr<Bsdf> makeLambertReflection(Spectrum r) { return std::make_unique<LambertReflection>(std::move(r)); }
std::unique_ptr<Bsdf> makeLambertTransmission(Spectrum t) {
  return std::make_unique<LambertTransmission>(std::move(t));
}

}  // namespace lampyris
