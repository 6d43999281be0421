#pragma once
// Where x falls in an ascending table, in O(1) on average: a guide table over equal-width
// buckets of [front, back] gives a start index, a short scan finishes (the cutpoint method of
// Chen & Asau 1974). Exactly std::upper_bound(x) − 1, so callers keep their results bit for
// bit; the tracer looks up spectra and CDFs several times per photon, and binary searches
// there cost a tenth of its time on a one-LED lamp.
#include <algorithm>
#include <cstdint>
#include <vector>

namespace lampyris {

class GuidedSearch {
 public:
  GuidedSearch() = default;
  // `xs` ascending. The table is not kept (owners are copied and moved as values): each lookup
  // is given the same table again.
  explicit GuidedSearch(const std::vector<double>& xs) {
    if (xs.size() < 2 || !(xs.back() > xs.front())) return;
    lo_ = xs.front();
    scale_ = double(xs.size()) / (xs.back() - xs.front());
    guide_.resize(xs.size());
    for (size_t k = 0; k < guide_.size(); ++k) {
      const double at = lo_ + double(k) / scale_;
      guide_[k] = uint32_t(std::max<ptrdiff_t>(0, std::upper_bound(xs.begin(), xs.end(), at) - xs.begin() - 1));
    }
  }
  // The last index i with xs[i] ≤ x; −1 when x < xs.front() or x is NaN.
  [[nodiscard]] ptrdiff_t lastNotAbove(const std::vector<double>& xs, double x) const {
    if (guide_.empty()) return std::upper_bound(xs.begin(), xs.end(), x) - xs.begin() - 1;
    if (!(x >= lo_)) return -1;
    size_t i = guide_[std::min(size_t((x - lo_) * scale_), guide_.size() - 1)];
    while (i > 0 && xs[i] > x) --i;  // rounding at a bucket's edge: step back
    while (i + 1 < xs.size() && xs[i + 1] <= x) ++i;
    return ptrdiff_t(i);
  }

 private:
  double lo_ = 0, scale_ = 0;
  std::vector<uint32_t> guide_;
};

}  // namespace lampyris
