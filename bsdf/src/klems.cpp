// The `measured` BSDF of an LBNL/WINDOW Klems matrix, piecewise constant on the basis patches
// as Radiance's bsdf_m.c treats it. Incident patch (θ, φ) of the basis is the direction the
// light comes from mirrored about the normal (so a mirror's matrix is diagonal): in bsdf.h's
// convention it is the direction (θ, φ + 180°). Back-side data use the frame flipped in z.
// Sampling: the outgoing patch from a CDF weighted by f × projected solid angle, then a
// direction uniform in solid angle within it (pdf = P(patch) / Ω(patch)).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "lampyris/bsdf/measured.h"
#include "lampyris/core/sampling.h"

namespace lampyris {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

class KlemsBsdf final : public Bsdf {
 public:
  explicit KlemsBsdf(KlemsTable t) : t_(std::move(t)) {
    const int n = t_.patches;
    for (const auto& ring : t_.rings) {
      const double dphi = 2 * kPi / ring.phiCount;
      const double lo = ring.thetaLoDeg * kDeg, hi = ring.thetaHiDeg * kDeg;
      for (int j = 0; j < ring.phiCount; ++j) {
        solidAngle_.push_back((std::cos(lo) - std::cos(hi)) * dphi);
        projected_.push_back(0.5 * (std::sin(hi) * std::sin(hi) - std::sin(lo) * std::sin(lo)) * dphi);
      }
    }
    for (int m = 0; m < 4; ++m) {
      if (t_.matrices[size_t(m)].empty()) continue;
      auto& per = cdf_[size_t(m)];
      auto& energy = energy_[size_t(m)];
      for (int in = 0; in < n; ++in) {
        std::vector<double> w(static_cast<size_t>(n), 0.0);
        double e = 0;
        for (int out = 0; out < n; ++out) {
          w[size_t(out)] = t_.matrices[size_t(m)][size_t(out * n + in)] * projected_[size_t(out)];
          e += w[size_t(out)];
        }
        per.emplace_back(w);
        energy.push_back(e);
      }
    }
  }

  double eval(const Vec3d& wo, const Vec3d& wi, double, TransportMode) const override {
    if (wo.z == 0 || wi.z == 0) return 0;
    const int m = matrixOf(wo, wi);
    if (t_.matrices[size_t(m)].empty()) return 0;
    const int in = incidentPatch(wo), out = patchOf(outgoingUp(wo, wi));
    return t_.matrices[size_t(m)][size_t(out * t_.patches + in)];
  }

  double pdf(const Vec3d& wo, const Vec3d& wi, double, TransportMode) const override {
    if (wo.z == 0 || wi.z == 0) return 0;
    const int m = matrixOf(wo, wi);
    if (t_.matrices[size_t(m)].empty()) return 0;
    const int in = incidentPatch(wo), out = patchOf(outgoingUp(wo, wi));
    const double pSide = sideProbability(wo, m);
    return pSide * cdf_[size_t(m)][size_t(in)].cellProbability(out) / solidAngle_[size_t(out)];
  }

  std::optional<BsdfSample> sample(const Vec3d& wo, double nm, double uLobe, double u1, double u2,
                                   TransportMode mode) const override {
    if (wo.z == 0) return std::nullopt;
    const int front = wo.z > 0 ? 0 : 2;
    const int in = incidentPatch(wo);
    const double eR = energyOf(front, in), eT = energyOf(front + 1, in);
    if (eR + eT <= 0) return std::nullopt;
    const int m = uLobe * (eR + eT) < eR ? front : front + 1;
    int out;
    const double x = cdf_[size_t(m)][size_t(in)].sample(u1, nullptr, &out);
    const double du = std::clamp(x * t_.patches - out, 0.0, 1.0);
    const Vec3d up = patchDirection(out, du, u2);
    // Back to the real frame: transmission crosses to the other side, back data flip z.
    const bool transmitted = (m % 2) == 1;
    double z = transmitted ? -up.z : up.z;
    if (front == 2) z = -z;
    const Vec3d wi{up.x, up.y, z};
    const double p = pdf(wo, wi, nm, mode);
    if (!(p > 0)) return std::nullopt;
    const double f = eval(wo, wi, nm, mode);
    return BsdfSample{wi, f * std::abs(wi.z) / p, p, (transmitted ? kTransmission : kReflection) | kGlossy, 1};
  }

  unsigned flags() const override {
    unsigned f = kGlossy;
    if (!t_.matrices[0].empty() || !t_.matrices[2].empty()) f |= kReflection;
    if (!t_.matrices[1].empty() || !t_.matrices[3].empty()) f |= kTransmission;
    return f;
  }
  std::string toString() const override {
    return "Klems{" + t_.material + ", " + std::to_string(t_.patches) + " patches}";
  }

 private:
  static int matrixOf(const Vec3d& wo, const Vec3d& wi) {
    return (wo.z > 0 ? 0 : 2) + (sameHemisphere(wo, wi) ? 0 : 1);
  }
  // wi expressed on the upper hemisphere of its own side's data frame.
  static Vec3d outgoingUp(const Vec3d& wo, const Vec3d& wi) {
    (void)wo;
    return {wi.x, wi.y, std::abs(wi.z)};
  }
  int incidentPatch(const Vec3d& wo) const { return patchOf({-wo.x, -wo.y, std::abs(wo.z)}); }

  int patchOf(const Vec3d& up) const {
    const double theta = std::acos(std::clamp(up.z, -1.0, 1.0)) / kDeg;
    size_t k = 0;
    while (k + 1 < t_.rings.size() && theta >= t_.rings[k].thetaHiDeg) ++k;
    const auto& ring = t_.rings[k];
    const double dphi = 360.0 / ring.phiCount;
    double phi = std::atan2(up.y, up.x) / kDeg;
    if (phi < 0) phi += 360;
    const int j = int(std::floor((phi + 0.5 * dphi) / dphi)) % ring.phiCount;
    return ring.first + j;
  }

  Vec3d patchDirection(int patch, double u1, double u2) const {
    size_t k = 0;
    while (k + 1 < t_.rings.size() && patch >= t_.rings[k + 1].first) ++k;
    const auto& ring = t_.rings[k];
    const int j = patch - ring.first;
    const double dphi = 2 * kPi / ring.phiCount;
    const double c0 = std::cos(ring.thetaLoDeg * kDeg), c1 = std::cos(ring.thetaHiDeg * kDeg);
    const double z = c0 + (c1 - c0) * u1;
    const double phi = (j - 0.5 + u2) * dphi;
    const double r = std::sqrt(std::max(0.0, 1 - z * z));
    return {r * std::cos(phi), r * std::sin(phi), z};
  }

  double energyOf(int m, int in) const { return t_.matrices[size_t(m)].empty() ? 0.0 : energy_[size_t(m)][size_t(in)]; }
  double sideProbability(const Vec3d& wo, int m) const {
    const int front = wo.z > 0 ? 0 : 2;
    const int in = incidentPatch(wo);
    const double eR = energyOf(front, in), eT = energyOf(front + 1, in);
    if (eR + eT <= 0) return 0;
    return (m % 2 == 0 ? eR : eT) / (eR + eT);
  }

  KlemsTable t_;
  std::vector<double> solidAngle_, projected_;
  std::array<std::vector<Distribution1D>, 4> cdf_;
  std::array<std::vector<double>, 4> energy_;
};

}  // namespace

std::unique_ptr<Bsdf> makeKlemsBsdf(const KlemsTable& table) { return std::make_unique<KlemsBsdf>(table); }

// ∫ f cos dω per incident patch and matrix, for the energy check on read.
std::vector<double> klemsEnergies(const KlemsTable& t, int matrix) {
  std::vector<double> out;
  const auto& mtx = t.matrices[size_t(matrix)];
  if (mtx.empty()) return out;
  std::vector<double> projected;
  for (const auto& ring : t.rings) {
    const double dphi = 2 * kPi / ring.phiCount, lo = ring.thetaLoDeg * kDeg, hi = ring.thetaHiDeg * kDeg;
    for (int j = 0; j < ring.phiCount; ++j)
      projected.push_back(0.5 * (std::sin(hi) * std::sin(hi) - std::sin(lo) * std::sin(lo)) * dphi);
  }
  for (int in = 0; in < t.patches; ++in) {
    double e = 0;
    for (int o = 0; o < t.patches; ++o) e += mtx[size_t(o * t.patches + in)] * projected[size_t(o)];
    out.push_back(e);
  }
  return out;
}

}  // namespace lampyris
