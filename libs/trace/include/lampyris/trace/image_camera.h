#pragma once
// Cameras of the lit-appearance images (the `images` detector, docs/scene-file.md).
// Orthographic `view` from far-field direction d = frame.toDirection(H, V): rays travel along −d
// and cover the image plane through `center`; its horizontal axis is `right`, its vertical axis
// `up`, both turned by the goniometer's own rotation that takes `axis` to d (vertical_polar: H
// about `up`, then V about the turned `right`, so `right` stays horizontal; horizontal_polar: V
// about `right`, then H about the turned `up`). Pixel (0, 0) is the top-left one (toward −right,
// +up); x grows along right, y along −up. Without an intensity detector the frame is axis +z,
// up +y, right +x.
// Perspective (extension): a pinhole at `position` looking at `look_at`, horizontal field of
// view `fov_deg` across the width, `up` the frame's up (or +z/+y when parallel to the view).
// Image coordinates (x, y) are in pixels from the top-left corner of pixel (0, 0).
#include "lampyris/core/error.h"
#include "lampyris/scene/scene.h"

namespace lampyris {

struct CameraRay {
  Vec3d origin, dir;  // mm, unit
};

class ImageCamera final {
 public:
  static Result<ImageCamera> make(const Scene& scene, const ImageDetector& image, const IntensityDetector* frame);
  [[nodiscard]] CameraRay generate(double x, double y) const;
  // Width (mm) of a pixel's footprint across the ray after a path length t (mm) from the
  // camera: pixel_mm for orthographic images, t times the pixel's angle for perspective ones.
  [[nodiscard]] double footprintMm(double t) const { return orthographic_ ? pixelMm_ : t * pixelAngle_; }
  // Orthographic only: where a world point falls in image coordinates.
  void project(const Vec3d& p, double* x, double* y) const;

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] bool orthographic() const { return orthographic_; }
  [[nodiscard]] const Vec3d& toObserver() const { return toObserver_; }  // d (orthographic)
  [[nodiscard]] const Vec3d& right() const { return right_; }
  [[nodiscard]] const Vec3d& up() const { return up_; }
  [[nodiscard]] double pixelMm() const { return pixelMm_; }
  // Area of one pixel on the image plane, m² (orthographic; 0 for perspective).
  [[nodiscard]] double pixelAreaM2() const { return orthographic_ ? pixelMm_ * pixelMm_ * 1e-6 : 0.0; }

 private:
  bool orthographic_ = true;
  int width_ = 0, height_ = 0;
  double pixelMm_ = 0, pixelAngle_ = 0, backOff_ = 0;
  Vec3d center_, toObserver_, right_, up_;  // ortho: plane centre; persp: eye, forward in toObserver_ = −forward
};

}  // namespace lampyris
