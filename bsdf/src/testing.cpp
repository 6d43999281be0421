#include "lampyris/bsdf/testing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "lampyris/core/rng.h"
#include "lampyris/core/statistics.h"

namespace lampyris::testing {

namespace {
constexpr double kPi = std::numbers::pi;

Vec3d direction(double z, double phi) {
  const double r = std::sqrt(std::max(0.0, 1 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}
}  // namespace

Vec3d incidentDirection(double thetaDeg, bool back) {
  const double t = thetaDeg * kPi / 180;
  return {std::sin(t), 0, back ? -std::cos(t) : std::cos(t)};
}

SamplerUnderTest bsdfSampler(const Bsdf& bsdf, const Vec3d& wo, double nm, TransportMode mode) {
  SamplerUnderTest s;
  s.name = bsdf.toString();
  s.domain = sphereDomain();
  s.sample = [&bsdf, wo, nm, mode](Rng& rng) -> std::optional<ChiSquareDraw> {
    const double uLobe = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
    const auto b = bsdf.sample(wo, nm, uLobe, u1, u2, mode);
    if (!b || (b->flags & kSpecular)) return std::nullopt;
    return ChiSquareDraw{b->wi, b->pdf, b->weight};
  };
  s.pdf = [&bsdf, wo, nm, mode](const Vec3d& wi) { return bsdf.pdf(wo, wi, nm, mode); };
  s.expectedWeight = [&bsdf, wo, nm, mode](const Vec3d& wi) {
    return bsdf.eval(wo, wi, nm, mode) * absCosTheta(wi) / bsdf.pdf(wo, wi, nm, mode);
  };
  return s;
}

ChiSquareResult chiSquareSamplingTest(const Bsdf& bsdf, const Vec3d& wo, const BsdfChiSquareOptions& o) {
  return chiSquareTest(bsdfSampler(bsdf, wo, o.nm, o.mode), o.grid);
}

std::string FurnaceResult::toString() const {
  return "albedo " + std::to_string(albedo) + " ± " + std::to_string(standardError);
}

FurnaceResult whiteFurnace(const Bsdf& bsdf, const Vec3d& wo, int64_t samples, uint64_t seed, double nm,
                           TransportMode mode) {
  Rng rng(seed, 1, 0);
  double sum = 0, sum2 = 0;
  for (int64_t k = 0; k < samples; ++k) {
    const double uLobe = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
    const auto s = bsdf.sample(wo, nm, uLobe, u1, u2, mode);
    const double w = s ? s->weight : 0.0;
    sum += w;
    sum2 += w * w;
  }
  const double n = double(samples), mean = sum / n;
  const double var = std::max(0.0, sum2 / n - mean * mean);
  return {mean, std::sqrt(var / n)};
}

double reciprocityError(const Bsdf& bsdf, int pairs, uint64_t seed, double nm) {
  Rng rng(seed, 2, 0);
  double worst = 0;
  for (int k = 0; k < pairs; ++k) {
    const Vec3d a = direction(rng.uniform(), 2 * kPi * rng.uniform());
    const Vec3d b = direction(rng.uniform(), 2 * kPi * rng.uniform());
    const double fab = bsdf.eval(a, b, nm, TransportMode::Radiance);
    const double fba = bsdf.eval(b, a, nm, TransportMode::Radiance);
    const double m = std::max(fab, fba);
    if (m > 0) worst = std::max(worst, std::abs(fab - fba) / m);
  }
  return worst;
}

std::string DeltaLobeResult::toString() const {
  std::ostringstream s;
  s << "reflected " << reflected << " transmitted " << transmitted << " failed " << failed << " p " << pValue;
  return s.str();
}

DeltaLobeResult deltaLobeTest(const Bsdf& bsdf, const Vec3d& wo, double expR, double expT, int64_t samples,
                              uint64_t seed, double nm) {
  Rng rng(seed, 3, 0);
  double counts[3] = {0, 0, 0};
  DeltaLobeResult r;
  for (int64_t k = 0; k < samples; ++k) {
    const double uLobe = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
    const auto s = bsdf.sample(wo, nm, uLobe, u1, u2, TransportMode::Importance);
    if (!s) {
      counts[2] += 1;
      continue;
    }
    if (s->flags & kReflection) {
      counts[0] += 1;
      r.reflectedDirection = s->wi;
    } else {
      counts[1] += 1;
      r.transmittedDirection = s->wi;
    }
  }
  const double n = double(samples);
  r.reflected = counts[0] / n;
  r.transmitted = counts[1] / n;
  r.failed = counts[2] / n;
  const double expected[3] = {expR * n, expT * n, std::max(0.0, 1 - expR - expT) * n};
  double chi2 = 0;
  int used = 0;
  for (int c = 0; c < 3; ++c) {
    if (expected[c] > 0) {
      chi2 += (counts[c] - expected[c]) * (counts[c] - expected[c]) / expected[c];
      ++used;
    } else if (counts[c] > 0)
      chi2 = std::numeric_limits<double>::infinity();
  }
  r.pValue = std::isfinite(chi2) ? (used > 1 ? chiSquareTail(chi2, used - 1) : 1.0) : 0.0;
  return r;
}

}  // namespace lampyris::testing
