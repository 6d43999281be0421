#include "lampyris/trace/receivers/receiver_set.h"

#include <algorithm>
#include <cmath>

namespace lampyris {

namespace {
constexpr double kM2PerMm2 = 1e-6;
// How far past a flight's end its crossing may lie and still count (relative): above the float
// error of an Embree hit distance and of a float origin.
constexpr double kPlaneTolerance = 1e-5;
}  // namespace

ReceiverSet::ReceiverSet(const std::vector<IlluminanceReceiver>& receivers) : receivers_(receivers) {
  first_.push_back(0);
  for (const auto& r : receivers_) {
    first_.push_back(first_.back() + size_t(r.cellsU) * size_t(r.cellsV));
    methods_.push_back(r.method == ReceiverMethod::Bidirectional ? r.method : ReceiverMethod::Photons);
  }
}

double ReceiverSet::cellAreaM2(size_t r) const {
  const auto& q = receivers_[r];
  return q.widthMm * q.heightMm / (double(q.cellsU) * double(q.cellsV)) * kM2PerMm2;
}

bool ReceiverSet::anyBinned() const {
  return std::any_of(methods_.begin(), methods_.end(), [](ReceiverMethod m) { return m == ReceiverMethod::Photons; });
}

long ReceiverSet::crossing(size_t r, const Vec3d& o, const Vec3d& dir, double lengthMm) const {
  const IlluminanceReceiver& q = receivers_[r];
  const double cosD = dot(dir, q.frame.z);
  if (!(cosD < 0)) return -1;  // parallel, or arriving on the back
  const double t = dot(q.center - o, q.frame.z) / cosD;
  const double slack = kPlaneTolerance * (t + std::max({std::abs(o.x), std::abs(o.y), std::abs(o.z)}));
  if (!(t > 0 && t <= lengthMm + slack)) return -1;
  const Vec3d p = o + dir * t - q.center;
  const double u = dot(p, q.frame.x) / q.widthMm + 0.5, v = dot(p, q.frame.y) / q.heightMm + 0.5;
  if (!(u >= 0 && u < 1 && v >= 0 && v < 1)) return -1;
  const long col = std::min(long(u * q.cellsU), long(q.cellsU - 1));
  const long rowFromBottom = std::min(long(v * q.cellsV), long(q.cellsV - 1));
  return long(first_[r]) + (q.cellsV - 1 - rowFromBottom) * q.cellsU + col;
}

Vec2d ReceiverSet::cellCentreMm(size_t r, size_t cell) const {
  const auto& q = receivers_[r];
  const size_t row = cell / size_t(q.cellsU), col = cell % size_t(q.cellsU);
  return {(double(col) + 0.5) / q.cellsU * q.widthMm - q.widthMm / 2,
          q.heightMm / 2 - (double(row) + 0.5) / q.cellsV * q.heightMm};
}

}  // namespace lampyris
