// The `measured` BSDF of a gridded table. Per block: bilinear interpolation on its grid, and a
// CDF over its cells weighted by ∫ f cos dω at the block's own incidence; within a cell the
// direction is uniform in solid angle, so pdf = P(cell) / Ω(cell) exactly. Between incidence
// angles (and wavelengths) the BSDF is the linear blend of the neighbouring blocks, and the
// sampler picks one of them with the blend's weights, so pdf() is the same blend of their pdfs.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "lampyris/bsdf/measured.h"
#include "lampyris/core/sampling.h"
#include "scatter_grid.h"

namespace lampyris {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

struct BlockSampler {
  detail::ScatterGrid grid;
  Distribution1D cells;
  std::vector<double> cellSolidAngle;
  double scale = 1;   // TIS normalisation
  double energy = 0;  // ∫ f cos dω after scaling, at the nominal incidence
};

// ∫ f cos θ dω over one cell at the block's nominal incidence: 3×3 Gauss in (cos p, a).
double cellIntegral(const detail::ScatterGrid& g, int i, int j) {
  static constexpr std::array<double, 3> kNodes{-0.7745966692414834, 0.0, 0.7745966692414834};
  static constexpr std::array<double, 3> kWeights{5.0 / 9, 8.0 / 9, 5.0 / 9};
  const double c0 = std::cos(g.polar[size_t(i)]), c1 = std::cos(g.polar[size_t(i) + 1]);
  const double a0 = g.azimuth[size_t(j)], a1 = g.azimuth[size_t(j) + 1];
  double sum = 0;
  for (int u = 0; u < 3; ++u)
    for (int v = 0; v < 3; ++v) {
      const double c = 0.5 * (c0 + c1) + 0.5 * (c1 - c0) * kNodes[size_t(u)];
      const double a = 0.5 * (a0 + a1) + 0.5 * (a1 - a0) * kNodes[size_t(v)];
      const double p = std::acos(std::clamp(c, -1.0, 1.0));
      const Vec3d w = detail::gridDirection(g, g.thetaI, p, a);
      const double cosSurface = g.transmission ? -w.z : w.z;
      if (cosSurface > 0) sum += kWeights[size_t(u)] * kWeights[size_t(v)] * detail::gridValue(g, p, a) * cosSurface;
    }
  return sum * 0.25 * std::abs(c0 - c1) * (a1 - a0);
}

BlockSampler makeSampler(const ScatterBlock& block) {
  BlockSampler s;
  s.grid = detail::expandBlock(block);
  const auto& g = s.grid;
  const int ni = g.np() - 1, nj = g.na() - 1;
  std::vector<double> weights(size_t(std::max(0, ni * nj)), 0.0);
  double energy = 0;
  for (int i = 0; i < ni; ++i)
    for (int j = 0; j < nj; ++j) {
      const double omega = (std::cos(g.polar[size_t(i)]) - std::cos(g.polar[size_t(i) + 1])) *
                           (g.azimuth[size_t(j) + 1] - g.azimuth[size_t(j)]);
      s.cellSolidAngle.push_back(omega);
      const double e = cellIntegral(g, i, j);
      energy += e;
      const double meanValue = 0.25 * (g.at(i, j) + g.at(i + 1, j) + g.at(i, j + 1) + g.at(i + 1, j + 1));
      // Keep cells with data but no cosine at the nominal incidence samplable: at a nearby
      // incidence they may rise above the horizon.
      weights[size_t(i * nj + j)] = std::max(e, 1e-3 * meanValue * omega);
    }
  s.cells = Distribution1D(weights);
  if (std::isfinite(block.tis) && energy > 0) s.scale = block.tis / energy;
  s.energy = energy * s.scale;
  return s;
}

// Blocks of one scattering side, indexed by wavelength then incidence angle.
struct Family {
  std::map<double, std::vector<std::pair<double, int>>> byNm;  // nm → sorted (θi, block)
  [[nodiscard]] bool empty() const { return byNm.empty(); }
};

struct Weighted {
  int block;
  double weight;
};

void bracket(const std::vector<std::pair<double, int>>& list, double theta, double w, std::vector<Weighted>* out) {
  if (list.size() == 1 || theta <= list.front().first) {
    out->push_back({list.front().second, w});
    return;
  }
  if (theta >= list.back().first) {
    out->push_back({list.back().second, w});
    return;
  }
  const auto it = std::upper_bound(list.begin(), list.end(), std::make_pair(theta, 1 << 30));
  const auto& hi = *it;
  const auto& lo = *(it - 1);
  const double t = (theta - lo.first) / (hi.first - lo.first);
  out->push_back({lo.second, w * (1 - t)});
  out->push_back({hi.second, w * t});
}

std::vector<Weighted> blend(const Family& f, double thetaDeg, double nm) {
  std::vector<Weighted> out;
  if (f.byNm.size() == 1 || nm <= f.byNm.begin()->first) {
    bracket(f.byNm.begin()->second, thetaDeg, 1, &out);
  } else if (nm >= f.byNm.rbegin()->first) {
    bracket(f.byNm.rbegin()->second, thetaDeg, 1, &out);
  } else {
    const auto hi = f.byNm.upper_bound(nm);
    const auto lo = std::prev(hi);
    const double t = (nm - lo->first) / (hi->first - lo->first);
    bracket(lo->second, thetaDeg, 1 - t, &out);
    bracket(hi->second, thetaDeg, t, &out);
  }
  return out;
}

class TabulatedBsdf final : public Bsdf {
 public:
  TabulatedBsdf(const MeasuredTable& table) : name_(table.file) {
    for (const auto& b : table.blocks) {
      const int index = int(samplers_.size());
      samplers_.push_back(makeSampler(b));
      auto& list = (b.transmission ? transmission_ : reflection_).byNm[b.nm];
      list.emplace_back(b.thetaIDeg, index);
    }
    for (Family* f : {&reflection_, &transmission_})
      for (auto& [nm, list] : f->byNm) std::sort(list.begin(), list.end());
  }

  double eval(const Vec3d& wo, const Vec3d& wi, double nm, TransportMode) const override {
    if (wo.z <= 0) return 0;
    const bool transmitted = wi.z < 0;
    const Family& f = transmitted ? transmission_ : reflection_;
    if (f.empty() || wi.z == 0) return 0;
    const auto [thetaO, local] = toLocal(wo, wi);
    double value = 0;
    for (const auto& w : blend(f, thetaO / kDeg, nm)) {
      const auto& s = samplers_[size_t(w.block)];
      double p, a;
      detail::gridCoordinates(s.grid, thetaO, local, &p, &a);
      value += w.weight * s.scale * detail::gridValue(s.grid, p, a);
    }
    return value;
  }

  double pdf(const Vec3d& wo, const Vec3d& wi, double nm, TransportMode) const override {
    if (wo.z <= 0 || wi.z == 0) return 0;
    const auto [thetaO, local] = toLocal(wo, wi);
    const auto [pR, pT] = sideProbabilities(thetaO, nm);
    const bool transmitted = wi.z < 0;
    const double pSide = transmitted ? pT : pR;
    if (pSide <= 0) return 0;
    return pSide * familyPdf(transmitted ? transmission_ : reflection_, thetaO, local, nm);
  }

  std::optional<BsdfSample> sample(const Vec3d& wo, double nm, double uLobe, double u1, double u2,
                                   TransportMode mode) const override {
    if (wo.z <= 0) return std::nullopt;
    const double thetaO = std::acos(std::min(1.0, wo.z));
    const auto [pR, pT] = sideProbabilities(thetaO, nm);
    if (pR + pT <= 0) return std::nullopt;
    const bool transmitted = uLobe >= pR;
    uLobe = transmitted ? (uLobe - pR) / pT : uLobe / pR;
    const auto weights = blend(transmitted ? transmission_ : reflection_, thetaO / kDeg, nm);
    size_t k = 0;
    double lo = 0;
    for (; k + 1 < weights.size() && uLobe >= lo + weights[k].weight; ++k) lo += weights[k].weight;
    const auto& s = samplers_[size_t(weights[k].block)];
    int cell;
    const int nj = s.grid.na() - 1;
    const double x = s.cells.sample(u1, nullptr, &cell);
    const double du = std::clamp(x * s.cells.cellCount() - cell, 0.0, 1.0);
    const int i = cell / nj, j = cell % nj;
    const double c0 = std::cos(s.grid.polar[size_t(i)]), c1 = std::cos(s.grid.polar[size_t(i) + 1]);
    const double polar = std::acos(std::clamp(c0 + (c1 - c0) * du, -1.0, 1.0));
    const double azimuth = s.grid.azimuth[size_t(j)] + (s.grid.azimuth[size_t(j) + 1] - s.grid.azimuth[size_t(j)]) * u2;
    const Vec3d local = detail::gridDirection(s.grid, thetaO, polar, azimuth);
    if (!detail::onScatterSide(s.grid, local)) return std::nullopt;
    const Vec3d wi = toWorldAzimuth(wo, local);
    const double p = pdf(wo, wi, nm, mode);
    if (!(p > 0)) return std::nullopt;
    const double f = eval(wo, wi, nm, mode);
    return BsdfSample{wi, f * std::abs(wi.z) / p, p, (transmitted ? kTransmission : kReflection) | kGlossy, 1};
  }

  unsigned flags() const override {
    return kGlossy | (reflection_.empty() ? 0u : unsigned(kReflection)) |
           (transmission_.empty() ? 0u : unsigned(kTransmission));
  }
  std::string toString() const override {
    return "Tabulated{" + name_ + ", " + std::to_string(samplers_.size()) + " blocks}";
  }

 private:
  // wo's polar angle and wi turned about z so that wo has φ = 0.
  static std::pair<double, Vec3d> toLocal(const Vec3d& wo, const Vec3d& wi) {
    const double r = std::hypot(wo.x, wo.y);
    const double c = r > 0 ? wo.x / r : 1, s = r > 0 ? wo.y / r : 0;
    return {std::acos(std::min(1.0, wo.z)), {c * wi.x + s * wi.y, -s * wi.x + c * wi.y, wi.z}};
  }
  static Vec3d toWorldAzimuth(const Vec3d& wo, const Vec3d& local) {
    const double r = std::hypot(wo.x, wo.y);
    const double c = r > 0 ? wo.x / r : 1, s = r > 0 ? wo.y / r : 0;
    return {c * local.x - s * local.y, s * local.x + c * local.y, local.z};
  }

  double familyEnergy(const Family& f, double thetaO, double nm) const {
    if (f.empty()) return 0;
    double e = 0;
    for (const auto& w : blend(f, thetaO / kDeg, nm)) e += w.weight * samplers_[size_t(w.block)].energy;
    return e;
  }
  std::pair<double, double> sideProbabilities(double thetaO, double nm) const {
    const double r = familyEnergy(reflection_, thetaO, nm), t = familyEnergy(transmission_, thetaO, nm);
    if (r + t <= 0) return {0, 0};
    return {r / (r + t), t / (r + t)};
  }
  double familyPdf(const Family& f, double thetaO, const Vec3d& local, double nm) const {
    if (f.empty()) return 0;
    double p = 0;
    for (const auto& w : blend(f, thetaO / kDeg, nm)) {
      const auto& s = samplers_[size_t(w.block)];
      double polar, azimuth;
      int i, j;
      detail::gridCoordinates(s.grid, thetaO, local, &polar, &azimuth);
      if (!detail::gridCell(s.grid, polar, azimuth, &i, &j)) continue;
      const int cell = i * (s.grid.na() - 1) + j;
      p += w.weight * s.cells.cellProbability(cell) / s.cellSolidAngle[size_t(cell)];
    }
    return p;
  }

  std::string name_;
  std::vector<BlockSampler> samplers_;
  Family reflection_, transmission_;
};

}  // namespace

double blockEnergy(const ScatterBlock& block) { return makeSampler(block).energy; }

std::unique_ptr<Bsdf> makeTabulatedGridBsdf(const MeasuredTable& table) {
  return std::make_unique<TabulatedBsdf>(table);
}

}  // namespace lampyris
