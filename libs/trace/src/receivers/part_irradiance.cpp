#include "lampyris/trace/receivers/part_irradiance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

namespace lampyris {

namespace {

constexpr double kM2PerMm2 = 1e-6;

// A patch's key: its lattice cube and the facing of its triangle (0..5: ±x, ±y, ±z).
using PatchKey = std::tuple<long, long, long, int>;

int facingOf(const Vec3d& n) {
  const double ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
  if (ax >= ay && ax >= az) return n.x >= 0 ? 0 : 1;
  if (ay >= az) return n.y >= 0 ? 2 : 3;
  return n.z >= 0 ? 4 : 5;
}

// The barycentrics (u, v) of p in triangle (a, b, c), p = (1−u−v)a + u b + v c, clamped to it.
Vec2d barycentric(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& p) {
  const Vec3d e1 = b - a, e2 = c - a, d = p - a;
  const double d11 = dot(e1, e1), d12 = dot(e1, e2), d22 = dot(e2, e2);
  const double det = d11 * d22 - d12 * d12;
  if (!(det > 0)) return {1.0 / 3, 1.0 / 3};
  double u = (d22 * dot(d, e1) - d12 * dot(d, e2)) / det;
  double v = (d11 * dot(d, e2) - d12 * dot(d, e1)) / det;
  u = std::clamp(u, 0.0, 1.0);
  v = std::clamp(v, 0.0, 1.0 - u);
  return {u, v};
}

// Sub-triangle (i, j, upper) of an n-fold split: its slot and its centroid's barycentrics.
size_t slotOf(uint32_t n, const Vec2d& uv) {
  const double a = uv.x * n, b = uv.y * n;
  const long i = std::min(long(a), long(n) - 1), j = std::min(long(b), long(n) - 1 - i);
  const bool upper = (a - double(i)) + (b - double(j)) > 1 && i + j <= long(n) - 2;
  return (size_t(i) * n + size_t(j)) * 2 + (upper ? 1 : 0);
}

}  // namespace

PartPatches::PartPatches(const Scene& scene, const PartIrradianceDetector& d)
    : scene_(scene), chosen_(scene.parts.size(), -1), patchMm_(d.patchMm) {
  first_.push_back(0);
  for (uint32_t p : d.parts) {
    chosen_[p] = long(parts_.size());
    parts_.push_back(p);
    names_.push_back(scene.parts[p].name);
    addPart(scene.parts[p], d.patchMm);
    first_.push_back(areaM2_.size());
  }
}

void PartPatches::addPart(const Part& part, double s) {
  struct Acc {
    double areaMm2 = 0;
    Vec3d moment;  // Σ area · centroid
    long id = -1;
  };
  std::map<PatchKey, Acc> patches;
  std::vector<std::pair<size_t, PatchKey>> slotKeys;  // cells_ slot → its patch key
  std::vector<TriangleCells>& tris = tri_.emplace_back();
  for (const auto& t : part.triangles) {
    const Vec3d a = part.positions[t[0]], b = part.positions[t[1]], c = part.positions[t[2]];
    const double longest = std::max({length(b - a), length(c - b), length(a - c)});
    const uint32_t n = uint32_t(std::clamp(std::ceil(longest / s), 1.0, 256.0));
    const int facing = facingOf(cross(b - a, c - a));
    const double subArea = length(cross(b - a, c - a)) / 2 / (double(n) * n);
    tris.push_back({uint32_t(cells_.size()), n});
    cells_.resize(cells_.size() + 2 * size_t(n) * n, UINT32_MAX);
    for (uint32_t i = 0; i < n; ++i)
      for (uint32_t j = 0; i + j < n; ++j)
        for (int upper = 0; upper < (i + j + 1 < n ? 2 : 1); ++upper) {
          const double o = upper ? 2.0 / 3 : 1.0 / 3;
          const double u = (i + o) / n, v = (j + o) / n;
          const Vec3d centroid = a * (1 - u - v) + b * u + c * v;
          const PatchKey key{long(std::floor(centroid.x / s)), long(std::floor(centroid.y / s)),
                             long(std::floor(centroid.z / s)), facing};
          Acc& p = patches[key];
          p.areaMm2 += subArea;
          p.moment += centroid * subArea;
          slotKeys.emplace_back(tris.back().first + (size_t(i) * n + j) * 2 + size_t(upper), key);
        }
  }
  // Small patches (a surface grazing a cube's corner) join their largest same-facing neighbour.
  std::map<PatchKey, PatchKey> joins;
  for (const auto& [key, p] : patches) {
    if (p.areaMm2 >= 0.25 * s * s) continue;
    const auto [x, y, z, f] = key;
    const Acc* best = nullptr;
    PatchKey bestKey;
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const PatchKey k{x + dx, y + dy, z + dz, f};
          const auto it = patches.find(k);
          if (k == key || it == patches.end() || it->second.areaMm2 < 0.25 * s * s) continue;
          if (!best || it->second.areaMm2 > best->areaMm2) best = &it->second, bestKey = k;
        }
    if (best) joins[key] = bestKey;
  }
  for (const auto& [from, to] : joins) {
    patches[to].areaMm2 += patches[from].areaMm2;
    patches[to].moment += patches[from].moment;
    patches.erase(from);
  }
  for (auto& [key, p] : patches) {
    p.id = long(areaM2_.size());
    areaM2_.push_back(p.areaMm2 * kM2PerMm2);
    centre_.push_back(p.moment / p.areaMm2);
  }
  for (const auto& [slot, key] : slotKeys) {
    const auto j = joins.find(key);
    cells_[slot] = uint32_t(patches.at(j == joins.end() ? key : j->second).id);
  }
}

long PartPatches::patchOf(uint32_t part, uint32_t triangle, const Vec3d& p) const {
  const long k = part < chosen_.size() ? chosen_[part] : -1;
  if (k < 0) return -1;
  const Part& pt = scene_.parts[part];
  const auto& t = pt.triangles[triangle];
  const TriangleCells& tc = tri_[size_t(k)][triangle];
  const size_t slot =
      tc.n == 1 ? 0 : slotOf(tc.n, barycentric(pt.positions[t[0]], pt.positions[t[1]], pt.positions[t[2]], p));
  return long(cells_[tc.first + slot]);
}

double PartIrradiance::relNoise() const {
  if (!(absorbedW > 0)) return INFINITY;  // nothing absorbed yet: unknown, not exact
  return std::max(absorbedSigmaW / absorbedW, peakRelNoise);
}

PartIrradianceResult partIrradiance(const PartPatches& pp, const ImageAccumulator& acc) {
  PartIrradianceResult r;
  r.patchMm = pp.patchMm();
  r.passes = acc.passes();
  r.photons = acc.photons();
  const std::vector<double> mean = acc.meanY(), rel = acc.relNoise();
  r.noiseMethod = acc.batched() ? NoiseMethod::Batches : NoiseMethod::PassSpread;
  r.noiseDof = acc.noiseDof();
  r.noise = r.noiseDof > 0 ? 0.0 : double(INFINITY);
  for (size_t k = 0; k < pp.partCount(); ++k) {
    PartIrradiance q;
    q.part = pp.partName(k);
    const size_t total = pp.patchCount() + k;
    q.absorbedW = mean[total];
    q.absorbedSigmaW = rel[total] * mean[total];
    q.patches = pp.firstPatch(k + 1) - pp.firstPatch(k);
    size_t peak = pp.firstPatch(k);
    for (size_t i = pp.firstPatch(k); i < pp.firstPatch(k + 1); ++i)
      if (mean[i] > mean[peak]) peak = i;
    if (q.patches > 0 && mean[peak] > 0) {
      q.peakWm2 = mean[peak];
      q.peakRelNoise = rel[peak];
      q.peakAtMm = pp.patchCentreMm(peak);
      q.peakPatchAreaMm2 = pp.patchAreaM2(peak) / kM2PerMm2;
    }
    if (r.noiseDof > 0 && q.absorbedW > 0) r.noise = std::max(r.noise, q.relNoise());
    r.parts.push_back(q);
  }
  return r;
}

Interval PartIrradianceResult::absorbedInterval(size_t k, double confidence) const {
  const PartIrradiance& q = parts[k];
  if (!(q.absorbedW > 0)) return {0.0, INFINITY};  // nothing absorbed yet: unknown, not exact
  return tallyInterval(q.absorbedW, q.absorbedSigmaW, noiseDof, confidence);
}

double partIrradianceNoise(const PartPatches& pp, const ImageAccumulator& acc) { return partIrradiance(pp, acc).noise; }

namespace {

// A CSV field: quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csvText(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::string partIrradianceCsv(const PartIrradianceResult& r) {
  std::string csv = "part,absorbed_w,peak_w_m2,peak_x_mm,peak_y_mm,peak_z_mm,rel_noise,ci95_low_w,ci95_high_w\n";
  char buf[260];
  for (size_t k = 0; k < r.parts.size(); ++k) {
    const PartIrradiance& q = r.parts[k];
    const Interval in = r.absorbedInterval(k);
    std::snprintf(buf, sizeof buf, ",%.9g,%.9g,%.6g,%.6g,%.6g,%.6g,%.9g,%.9g\n", q.absorbedW, q.peakWm2, q.peakAtMm.x,
                  q.peakAtMm.y, q.peakAtMm.z, q.relNoise(), in.low, in.high);
    csv += csvText(q.part) + buf;
  }
  return csv;
}

void writePartIrradianceJson(JsonWriter& j, const PartIrradianceResult& r, const Scene& scene) {
  j.beginObject().field("patch_mm", r.patchMm).field("passes", r.passes).field("photons", r.photons);
  j.field("noise", r.noise).field("noise_measure", "largest rel. standard error of a part's absorbed W or peak W/m2");
  j.field("noise_method", toString(r.noiseMethod)).field("noise_dof", r.noiseDof);
  j.field("watts_from", "lm / the source's luminous efficacy over its whole spectrum (grey parts)");
  j.key("watts_per_lumen").beginObject();
  for (const Source& s : scene.sources) j.field(s.name, s.wattsPerLumen);
  j.endObject().key("parts").beginArray();
  for (const PartIrradiance& q : r.parts) {
    j.beginObject().field("name", q.part).field("absorbed_w", q.absorbedW).field("absorbed_sigma_w", q.absorbedSigmaW);
    j.field("peak_w_m2", q.peakWm2).field("peak_rel_noise", q.peakRelNoise);
    j.key("peak_at_mm").beginArray().value(q.peakAtMm.x).value(q.peakAtMm.y).value(q.peakAtMm.z).endArray();
    j.field("peak_patch_area_mm2", q.peakPatchAreaMm2).field("patches", long(q.patches)).endObject();
  }
  j.endArray().endObject();
}

}  // namespace lampyris
