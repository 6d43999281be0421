#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "lights/lights.h"

namespace lampyris::lights {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kMm2PerM2 = 1e6;
// About this many rays per direction bin on average over the whole sphere: the histogram's
// relative noise per bin is then ≤ 1/√256 ≈ 6 % where the source emits least, less in its beam.
constexpr double kRaysPerBin = 256;
}  // namespace

// The direction histogram: rows of equal width in cos θ about the source axis, columns in φ,
// so every bin spans 4π/(rows·columns) sr. density_ holds each bin's share of the flux per sr.
RayFileLight::RayFileLight(const Source& source) : source_(source), rays_(*source.rays), spectrum_(source.spectrum) {
  const size_t n = rays_.direction.size();
  const double bins = std::clamp(double(n) / kRaysPerBin, 128.0, 8192.0);
  thetaBins_ = std::max(8, int(std::lround(std::sqrt(bins / 2))));
  phiBins_ = 2 * thetaBins_;
  std::vector<double> flux(size_t(thetaBins_ * phiBins_), 0.0);
  double total = 0, zSum = 0;
  Vec3d lo{INFINITY, INFINITY, 0}, hi{-INFINITY, -INFINITY, 0};
  for (size_t i = 0; i < n; ++i) {
    const double w = rays_.pick.cellProbability(int(i));
    flux[size_t(binOf(rays_.direction[i]))] += w;
    total += w;
    const Vec3d& p = rays_.positionMm[i];
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), 0};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), 0};
    zSum += w * p.z;
  }
  const double binSolidAngle = 4 * kPi / double(flux.size());
  density_.resize(flux.size());
  for (size_t b = 0; b < flux.size(); ++b) density_[b] = flux[b] / (total * binSolidAngle);
  normalizeInterpolation();
  // The die a camera sees: `emitter_mm` when given, else the rays' footprint across the axis.
  Vec3d centerLocal{(lo.x + hi.x) / 2, (lo.y + hi.y) / 2, zSum / total};
  double w = hi.x - lo.x, h = hi.y - lo.y;
  if (source.emitterWidthMm * source.emitterHeightMm > 0) {
    centerLocal = {0, 0, 0};
    w = source.emitterWidthMm;
    h = source.emitterHeightMm;
  }
  footprint_ = {source.position + source.frame.fromLocal(centerLocal), source.frame, w, h};
}

int RayFileLight::binOf(const Vec3d& d) const {
  const int row = std::clamp(int((d.z + 1) / 2 * thetaBins_), 0, thetaBins_ - 1);
  double phi = std::atan2(d.y, d.x);
  if (phi < 0) phi += 2 * kPi;
  const int col = std::clamp(int(phi / (2 * kPi) * phiBins_), 0, phiBins_ - 1);
  return row * phiBins_ + col;
}

// Bilinear between bin centres in (cos θ, φ), φ wrapping, cos θ held at the end rows: the
// direct light then varies smoothly across a surface instead of stepping at bin edges.
double RayFileLight::interpolated(const Vec3d& d) const {
  const double u = std::clamp((d.z + 1) / 2 * thetaBins_ - 0.5, 0.0, double(thetaBins_ - 1));
  double phi = std::atan2(d.y, d.x);
  if (phi < 0) phi += 2 * kPi;
  const double v = phi / (2 * kPi) * phiBins_ - 0.5;
  const int r0 = std::min(int(u), thetaBins_ - 1), r1 = std::min(r0 + 1, thetaBins_ - 1);
  const int c0 = int(std::floor(v)), c1 = c0 + 1;
  const double fu = u - r0, fv = v - c0;
  auto at = [&](int r, int c) { return density_[size_t(r * phiBins_ + (c + phiBins_) % phiBins_)]; };
  return (1 - fu) * ((1 - fv) * at(r0, c0) + fv * at(r0, c1)) + fu * ((1 - fv) * at(r1, c0) + fv * at(r1, c1));
}

// Interpolation moves flux between neighbouring bins; rescale so the density integrates to 1
// again (midpoint rule on a grid 4× finer than the bins, equal solid angle per cell).
void RayFileLight::normalizeInterpolation() {
  const int rows = 4 * thetaBins_, cols = 4 * phiBins_;
  double sum = 0;
  for (int r = 0; r < rows; ++r) {
    const double z = -1 + 2 * (r + 0.5) / rows, s = std::sqrt(std::max(0.0, 1 - z * z));
    for (int c = 0; c < cols; ++c) {
      const double phi = 2 * kPi * (c + 0.5) / cols;
      sum += interpolated({s * std::cos(phi), s * std::sin(phi), z});
    }
  }
  scale_ = sum > 0 ? double(rows) * double(cols) / (4 * kPi * sum) : 0.0;
}

double RayFileLight::directionDensity(const Vec3d& d) const { return scale_ * interpolated(normalize(d)); }

double RayFileLight::wavelength(int ray, double u, double* weightPerLumen) const {
  if (rays_.nm.empty()) return spectrum_.sample(u, weightPerLumen);
  *weightPerLumen = 1.0 / rays_.meanYbar;
  return rays_.nm[size_t(ray)];
}

PhotonSample RayFileLight::sampleLe(const EmissionNumbers& u) const {
  int i = 0;
  rays_.pick.sample(u.point0, nullptr, &i);
  PhotonSample ph;
  ph.origin = source_.position + source_.frame.fromLocal(rays_.positionMm[size_t(i)]);
  ph.direction = normalize(source_.frame.fromLocal(rays_.direction[size_t(i)]));
  double weightPerLumen = 0;
  ph.nm = wavelength(i, u.wavelength, &weightPerLumen);
  ph.lumens = source_.fluxLm * weightPerLumen;
  return ph;
}

LightSample RayFileLight::sampleLi(const Vec3d& x, const LightNumbers& u) const {
  int i = 0;
  rays_.pick.sample(u.u0, nullptr, &i);
  const Vec3d y = source_.position + source_.frame.fromLocal(rays_.positionMm[size_t(i)]);
  LightSample out;
  double weightPerLumen = 0;
  out.nm = wavelength(i, u.u1, &weightPerLumen);
  const Vec3d d = y - x;
  out.distanceMm = length(d);
  if (!(out.distanceMm > 0)) return out;
  out.wiWorld = d / out.distanceMm;
  const double density = directionDensity(source_.frame.toLocal(-out.wiWorld));
  out.weight = source_.fluxLm * density * weightPerLumen * kMm2PerM2 / (out.distanceMm * out.distanceMm);
  return out;
}

std::optional<Emission> RayFileLight::emittedAlong(const Vec3d& o, const Vec3d& dir, double tMax, double u) const {
  if (!hasArea()) return std::nullopt;
  const auto c = footprint_.cross(o, dir, tMax);
  if (!c) return std::nullopt;
  const double density = directionDensity(source_.frame.toLocal(-dir));
  if (!(density > 0)) return std::nullopt;
  // The die's luminance from the histogram; its wavelength from a ray picked by flux (with the
  // same number: the rays' own wavelengths, or the spectrum's).
  int i = 0;
  rays_.pick.sample(u, nullptr, &i);
  Emission e;
  double weightPerLumen = 0;
  e.nm = wavelength(i, u, &weightPerLumen);
  e.weight = source_.fluxLm * density / (footprint_.area() * std::abs(c->cosE)) * kMm2PerM2 * weightPerLumen;
  return e;
}

std::string RayFileLight::describe() const {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "source '%s': photons are the rays of %s; direct light from their origins with their direction "
                "histogram (%d × %d bins of %.3g sr)",
                source_.name.c_str(), rays_.description.c_str(), thetaBins_, phiBins_,
                4 * kPi / double(thetaBins_ * phiBins_));
  return buf;
}

}  // namespace lampyris::lights
