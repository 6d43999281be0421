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
// Receiver (a bidirectional illuminance receiver, receiver_camera_pass.h): the pixels are the
// receiver's cells (pixel (0, 0) the top-left one, toward −right and +up, as ReceiverSet's);
// generate gives a point of the rectangle and its normal, where the camera pass starts a path
// as on a white Lambertian surface (CameraTracer).
// Image coordinates (x, y) are in pixels from the top-left corner of pixel (0, 0).
#include <algorithm>
#include <cmath>

#include "lampyris/core/error.h"
#include "lampyris/scene/scene.h"

namespace lampyris {

struct CameraRay {
  Vec3d origin, dir;  // mm, unit
};

class ImageCamera final {
 public:
  static constexpr double kReceiverDiscArea = 16, kReceiverOverlap = 4;
  static Result<ImageCamera> make(const Scene& scene, const ImageDetector& image, const IntensityDetector* frame);
  // A receiver's camera for `pathsPerCell` paths per cell and pass (see footprintMm).
  static ImageCamera forReceiver(const IlluminanceReceiver& receiver, int pathsPerCell);
  [[nodiscard]] CameraRay generate(double x, double y) const;
  // Width (mm) of a pixel's footprint across the ray after a path length t (mm) from the
  // camera: pixel_mm for orthographic images, t times the pixel's angle for perspective ones.
  // A receiver's paths each see a whole hemisphere, so its footprint is a choice between
  // blur, noise and the gather's cost, and the larger of two: near it, a cell's n paths share
  // out kReceiverDiscArea cell areas (seen face on, their discs then cover that many cells'
  // worth of what they see, however many paths a cell has: more paths stratify its directions
  // more finely at the same cost per photon); far from it, as a perspective camera's pixels share
  // its field, its n·cells paths share the hemisphere's π sr (cosine-weighted), each disc
  // kReceiverOverlap times its share (they overlap about that many times on what they see, so
  // that a receiver of few cells gathers nearly every photon landing where it looks).
  [[nodiscard]] double footprintMm(double t) const {
    return orthographic_ ? pixelMm_ : receiver_ ? std::max(pixelMm_, t * pixelAngle_) : t * pixelAngle_;
  }
  // Orthographic only: where a world point falls in image coordinates.
  void project(const Vec3d& p, double* x, double* y) const;

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] bool orthographic() const { return orthographic_; }
  [[nodiscard]] bool receiver() const { return receiver_; }
  [[nodiscard]] const Vec3d& toObserver() const { return toObserver_; }  // d (orthographic)
  [[nodiscard]] const Vec3d& right() const { return right_; }
  [[nodiscard]] const Vec3d& up() const { return up_; }
  [[nodiscard]] double pixelMm() const { return pixelMm_; }
  [[nodiscard]] double pixelAngle() const { return pixelAngle_; }  // perspective: a pixel's width over its distance
  // A receiver's: the side of a square of its cells' area, mm.
  [[nodiscard]] double cellSideMm() const { return std::sqrt(cellMm_[0] * cellMm_[1]); }
  // Area of one pixel on the image plane, m² (orthographic; a receiver's cell; 0 for perspective).
  [[nodiscard]] double pixelAreaM2() const {
    return receiver_ ? cellMm_[0] * cellMm_[1] * 1e-6 : orthographic_ ? pixelMm_ * pixelMm_ * 1e-6 : 0.0;
  }

 private:
  bool orthographic_ = true, receiver_ = false;
  int width_ = 0, height_ = 0;
  double pixelMm_ = 0, pixelAngle_ = 0, backOff_ = 0;
  double cellMm_[2] = {0, 0};  // receiver: a cell along right and along up
  // ortho: plane centre; persp: eye, forward in toObserver_ = −forward; receiver: its centre,
  // its normal in toObserver_
  Vec3d center_, toObserver_, right_, up_;
};

}  // namespace lampyris
