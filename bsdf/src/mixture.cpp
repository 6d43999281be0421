// Weighted sum of BSDFs. One-sample MIS (balance heuristic) over the non-specular components:
// a glossy or diffuse sample from component k gets weight f_total·|cos| / Σ_j p_j pdf_j, a
// specular one w_k·weight_k / p_k, so the estimator is unbiased for any selection probabilities.
#include <algorithm>
#include <cmath>

#include "lampyris/bsdf/models.h"

namespace lampyris {

namespace {

class Mixture final : public Bsdf {
 public:
  Mixture(std::vector<std::pair<double, std::unique_ptr<Bsdf>>> parts, std::vector<double> selection)
      : parts_(std::move(parts)) {
    if (selection.size() != parts_.size()) {
      selection.clear();
      for (const auto& p : parts_) selection.push_back(p.first);
    }
    double total = 0;
    for (double s : selection) total += std::max(0.0, s);
    for (double s : selection)
      probability_.push_back(total > 0 ? std::max(0.0, s) / total : 1.0 / double(selection.size()));
  }

  double eval(const Vec3d& wo, const Vec3d& wi, double nm, TransportMode mode) const override {
    double f = 0;
    for (const auto& [w, b] : parts_) f += w * b->eval(wo, wi, nm, mode);
    return f;
  }

  double pdf(const Vec3d& wo, const Vec3d& wi, double nm, TransportMode mode) const override {
    double p = 0;
    for (size_t k = 0; k < parts_.size(); ++k)
      if (probability_[k] > 0) p += probability_[k] * parts_[k].second->pdf(wo, wi, nm, mode);
    return p;
  }

  std::optional<BsdfSample> sample(const Vec3d& wo, double nm, double uLobe, double u1, double u2,
                                   TransportMode mode) const override {
    // Choose a component with uLobe, then reuse its remainder as the component's own uLobe.
    size_t k = 0;
    double lo = 0;
    for (; k + 1 < parts_.size() && uLobe >= lo + probability_[k]; ++k) lo += probability_[k];
    if (parts_.empty() || probability_[k] <= 0) return std::nullopt;
    const double uRest = std::clamp((uLobe - lo) / probability_[k], 0.0, std::nextafter(1.0, 0.0));
    auto s = parts_[k].second->sample(wo, nm, uRest, u1, u2, mode);
    if (!s) return std::nullopt;
    if (s->flags & kSpecular) {
      s->weight *= parts_[k].first / probability_[k];
      return s;
    }
    s->pdf = pdf(wo, s->wi, nm, mode);
    if (!(s->pdf > 0)) return std::nullopt;
    s->weight = eval(wo, s->wi, nm, mode) * absCosTheta(s->wi) / s->pdf;
    return s;
  }

  unsigned flags() const override {
    unsigned f = 0;
    for (const auto& p : parts_) f |= p.second->flags();
    return f;
  }
  std::string toString() const override {
    std::string s = "Mixture{";
    for (size_t k = 0; k < parts_.size(); ++k)
      s += (k ? ", " : "") + std::to_string(parts_[k].first) + " × " + parts_[k].second->toString();
    return s + "}";
  }

 private:
  std::vector<std::pair<double, std::unique_ptr<Bsdf>>> parts_;
  std::vector<double> probability_;
};

}  // namespace

std::unique_ptr<Bsdf> makeMixture(std::vector<std::pair<double, std::unique_ptr<Bsdf>>> components,
                                  std::vector<double> selection) {
  return std::make_unique<Mixture>(std::move(components), std::move(selection));
}

}  // namespace lampyris
