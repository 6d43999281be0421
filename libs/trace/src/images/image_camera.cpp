#include "lampyris/trace/images/image_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lampyris {

namespace {
constexpr double kDeg = std::numbers::pi / 180;

// Rotates v about unit axis k by angle a (Rodrigues).
Vec3d rotate(const Vec3d& v, const Vec3d& k, double a) {
  return v * std::cos(a) + cross(k, v) * std::sin(a) + k * (dot(k, v) * (1 - std::cos(a)));
}
}  // namespace

Result<ImageCamera> ImageCamera::make(const Scene& scene, const ImageDetector& img, const IntensityDetector* detector) {
  ImageCamera c;
  c.width_ = img.width;
  c.height_ = img.height;
  if (c.width_ < 1 || c.height_ < 1)
    return Error{"", 0, 0, "image '" + img.name + "': found no pixels, expected width and height ≥ 1"};
  const GoniometricFrame frame = detector ? detector->frame : GoniometricFrame{};
  const Bounds3d b = scene.bounds();
  if (img.perspective) {
    const PerspectiveView& pv = *img.perspective;
    c.orthographic_ = false;
    c.center_ = pv.position;
    const Vec3d forward = normalize(pv.lookAt - pv.position);
    Vec3d up = frame.up();
    if (std::abs(dot(up, forward)) > 0.999) up = std::abs(forward.z) < 0.9 ? Vec3d{0, 0, 1} : Vec3d{0, 1, 0};
    c.right_ = normalize(cross(forward, up));
    c.up_ = cross(c.right_, forward);
    c.toObserver_ = -forward;
    c.pixelAngle_ = 2 * std::tan(pv.fovDeg * kDeg / 2) / c.width_;
    return c;
  }
  if (!(img.pixelMm > 0))
    return Error{"", 0, 0, "image '" + img.name + "': found pixel_mm ≤ 0, expected a positive pixel size"};
  c.pixelMm_ = img.pixelMm;
  const double h = img.view.hDeg * kDeg, v = img.view.vDeg * kDeg;
  Vec3d axis = frame.axis(), right = frame.right(), up = frame.up();
  if (frame.convention() == AngleConvention::VerticalPolar) {
    // H about up (axis turns toward right), then V about the turned right (toward up).
    const Vec3d k1 = normalize(cross(axis, right));  // rotating axis about k1 by +H gives right at H = 90°
    axis = rotate(axis, k1, h);
    right = rotate(right, k1, h);
    const Vec3d k2 = normalize(cross(axis, up));
    axis = rotate(axis, k2, v);
    up = rotate(up, k2, v);
  } else {
    const Vec3d k1 = normalize(cross(axis, up));
    axis = rotate(axis, k1, v);
    up = rotate(up, k1, v);
    const Vec3d k2 = normalize(cross(axis, right));
    axis = rotate(axis, k2, h);
    right = rotate(right, k2, h);
  }
  c.toObserver_ = normalize(axis);
  c.right_ = normalize(right);
  c.up_ = normalize(up);
  c.center_ = img.center.value_or(b.empty() ? Vec3d{} : b.center());
  const double diag = b.empty() ? 1.0 : length(b.diagonal());
  c.backOff_ =
      (b.empty() ? 0.0 : length(c.center_ - b.center())) + diag + 1.0 + std::max(c.width_, c.height_) * c.pixelMm_;
  return c;
}

ImageCamera ImageCamera::forReceiver(const IlluminanceReceiver& r, int pathsPerCell) {
  ImageCamera c;
  c.orthographic_ = false;
  c.receiver_ = true;
  c.width_ = r.cellsU;
  c.height_ = r.cellsV;
  c.cellMm_[0] = r.widthMm / r.cellsU;
  c.cellMm_[1] = r.heightMm / r.cellsV;
  const double n = std::max(1, pathsPerCell), paths = n * double(r.cellsU) * double(r.cellsV);
  c.pixelMm_ = std::sqrt(c.cellMm_[0] * c.cellMm_[1] * kReceiverDiscArea / n);
  c.pixelAngle_ = std::sqrt(kReceiverOverlap * std::numbers::pi / paths);
  c.center_ = r.center;
  c.right_ = r.frame.x;
  c.up_ = r.frame.y;
  c.toObserver_ = r.frame.z;
  return c;
}

CameraRay ImageCamera::generate(double x, double y) const {
  if (receiver_)
    return {center_ + right_ * ((x - width_ * 0.5) * cellMm_[0]) + up_ * ((height_ * 0.5 - y) * cellMm_[1]),
            toObserver_};
  if (orthographic_) {
    const Vec3d onPlane = center_ + right_ * ((x - width_ * 0.5) * pixelMm_) + up_ * ((height_ * 0.5 - y) * pixelMm_);
    return {onPlane + toObserver_ * backOff_, -toObserver_};
  }
  const Vec3d d =
      -toObserver_ + right_ * ((x - width_ * 0.5) * pixelAngle_) + up_ * ((height_ * 0.5 - y) * pixelAngle_);
  return {center_, normalize(d)};
}

void ImageCamera::project(const Vec3d& p, double* x, double* y) const {
  const Vec3d q = p - center_;
  *x = dot(q, right_) / pixelMm_ + width_ * 0.5;
  *y = height_ * 0.5 - dot(q, up_) / pixelMm_;
}

}  // namespace lampyris
