// Rough dielectric interface (Walter et al. 2007) with GGX, in the generalized-half-vector form
// of pbrt-v4's DielectricBxDF: reflection and refraction from either side, visible-normal
// sampling, reflection chosen with probability F(wo·h).
#include <algorithm>
#include <cmath>

#include "lampyris/bsdf/analytic.h"
#include "lampyris/bsdf/microfacet.h"
#include "lampyris/bsdf/models.h"

namespace lampyris {

namespace {

// Fresnel with the cosine's sign telling the side: cos < 0 means light comes from inside.
double fresnelSigned(double cosI, double eta) {
  if (cosI < 0) {
    eta = 1 / eta;
    cosI = -cosI;
  }
  return analytic::fresnelDielectric(std::min(cosI, 1.0), eta);
}

// Refracts w about n (w·n may be negative); eta = n_inside / n_outside of n's side.
bool refractDirection(const Vec3d& w, Vec3d n, double eta, double* etap, Vec3d* wt) {
  double cosI = dot(n, w);
  if (cosI < 0) {
    eta = 1 / eta;
    cosI = -cosI;
    n = -n;
  }
  const double sin2T = std::max(0.0, 1 - cosI * cosI) / (eta * eta);
  if (sin2T >= 1) return false;
  const double cosT = std::sqrt(1 - sin2T);
  *wt = -w / eta + n * (cosI / eta - cosT);
  *etap = eta;
  return true;
}

class RoughDielectric final : public Bsdf {
 public:
  RoughDielectric(double alpha, Spectrum ior) : alpha_(std::clamp(alpha, 1e-3, 1.0)), ior_(std::move(ior)) {}

  double eval(const Vec3d& wo, const Vec3d& wi, double nm, TransportMode mode) const override {
    Vec3d wm;
    double etap;
    if (!halfVector(wo, wi, ior_(nm), &wm, &etap)) return 0;
    const double F = fresnelSigned(dot(wo, wm), ior_(nm));
    const double D = analytic::ggxD(alpha_, wm.z);
    const double G = analytic::ggxG2(alpha_, std::abs(wo.z), std::abs(wi.z));
    if (sameHemisphere(wo, wi)) return D * G * F / std::abs(4 * wo.z * wi.z);
    const double denom = sqr(dot(wi, wm) + dot(wo, wm) / etap) * wi.z * wo.z;
    double ft = D * G * (1 - F) * std::abs(dot(wi, wm) * dot(wo, wm) / denom);
    if (mode == TransportMode::Radiance) ft /= etap * etap;
    return ft;
  }

  double pdf(const Vec3d& wo, const Vec3d& wi, double nm, TransportMode) const override {
    Vec3d wm;
    double etap;
    if (!halfVector(wo, wi, ior_(nm), &wm, &etap)) return 0;
    const double R = fresnelSigned(dot(wo, wm), ior_(nm));
    const double visible = ggxVisibleNormalPdf(wo, wm, alpha_);
    if (sameHemisphere(wo, wi)) return visible / (4 * std::abs(dot(wo, wm))) * R;
    const double dwmdwi = std::abs(dot(wi, wm)) / sqr(dot(wi, wm) + dot(wo, wm) / etap);
    return visible * dwmdwi * (1 - R);
  }

  std::optional<BsdfSample> sample(const Vec3d& wo, double nm, double uLobe, double u1, double u2,
                                   TransportMode mode) const override {
    if (wo.z == 0) return std::nullopt;
    const double eta = ior_(nm);
    const Vec3d wm = sampleGgxVisibleNormal(wo, alpha_, u1, u2);
    const double R = fresnelSigned(dot(wo, wm), eta);
    Vec3d wi;
    double etap = 1;
    unsigned lobe;
    if (uLobe < R) {
      wi = reflect(wo, wm);
      if (!sameHemisphere(wo, wi)) return std::nullopt;
      lobe = kReflection | kGlossy;
    } else {
      if (!refractDirection(wo, wm, eta, &etap, &wi)) return std::nullopt;
      if (sameHemisphere(wo, wi) || wi.z == 0) return std::nullopt;
      lobe = kTransmission | kGlossy;
    }
    const double p = pdf(wo, wi, nm, mode);
    if (!(p > 0)) return std::nullopt;
    return BsdfSample{wi, eval(wo, wi, nm, mode) * std::abs(wi.z) / p, p, lobe, (lobe & kTransmission) ? etap : 1.0};
  }

  unsigned flags() const override { return kReflection | kTransmission | kGlossy; }
  std::string toString() const override {
    return "RoughDielectric{alpha " + std::to_string(alpha_) + ", ior " + ior_.toString() + "}";
  }

 private:
  static double sqr(double x) { return x * x; }

  // The generalized half vector, turned to +z; false for configurations no microfacet serves.
  static bool halfVector(const Vec3d& wo, const Vec3d& wi, double eta, Vec3d* wm, double* etap) {
    const double cosO = wo.z, cosI = wi.z;
    if (cosO == 0 || cosI == 0) return false;
    const bool reflect = cosO * cosI > 0;
    *etap = reflect ? 1.0 : (cosO > 0 ? eta : 1 / eta);
    Vec3d m = wi * *etap + wo;
    const double len = length(m);
    if (len == 0) return false;
    m = m / len;
    if (m.z < 0) m = -m;
    // Back-facing microfacets contribute nothing.
    if (dot(m, wi) * cosI < 0 || dot(m, wo) * cosO < 0) return false;
    *wm = m;
    return true;
  }

  double alpha_;
  Spectrum ior_;
};

}  // namespace

std::unique_ptr<Bsdf> makeRoughDielectric(double alpha, Spectrum ior) {
  return std::make_unique<RoughDielectric>(alpha, std::move(ior));
}

}  // namespace lampyris
