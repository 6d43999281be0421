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
#include "lampyris/core/error.h"
#include "lampyris/scene/scene.h"

namespace lampyris {

struct CameraRay {
  Vec3d origin, dir;  // mm, unit
};

class ImageCamera final {
 public:
  static Result<ImageCamera> make(const Scene& scene, const ImageDetector& image, const IntensityDetector* frame);
  static ImageCamera forReceiver(const IlluminanceReceiver& receiver);
  [[nodiscard]] CameraRay generate(double x, double y) const;
  // Width (mm) of a pixel's footprint across the ray after a path length t (mm) from the
  // camera: pixel_mm for orthographic images, t times the pixel's angle for perspective ones,
  // the side of a square of the cell's area for a receiver (whose paths see a whole hemisphere:
  // the integration discs then have the cell's area where they are seen face on).
  [[nodiscard]] double footprintMm(double t) const { return orthographic_ || receiver_ ? pixelMm_ : t * pixelAngle_; }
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
