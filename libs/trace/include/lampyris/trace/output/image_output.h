#pragma once
// The files of a rendered image, each written whole or not at all (temporary name, rename):
//   image_<name>.exr  OpenEXR, FLOAT channels Y (luminance, cd/m²), X, Z; header attributes
//                     pixelMm (orthographic pixel size), units "cd/m2"
//   image_<name>.png            true colour: sRGB from XYZ at the exposure ImagePreview states
//   image_<name>_luminance.png  false-colour luminance on a linear cd/m² scale
// both enlarged and with their labelled scale bar (image_preview.h); and the image's entry for
// run.json.
#include <string>

#include "lampyris/core/json_writer.h"
#include "lampyris/trace/images/image_render.h"

namespace lampyris {

Status writeImageExr(const ImageResult& image, const std::string& path);
Status writeImagePng(const ImageResult& image, const std::string& path);
Status writeLuminancePng(const ImageResult& image, const std::string& path);
// The paths of an image's files in `dir`.
struct ImageFiles {
  std::string exr, png, luminancePng;
};
ImageFiles imageFiles(const std::string& dir, const std::string& name);
// The three files into `dir`.
Status writeImageFiles(const ImageResult& image, const std::string& dir);
// name, method, passes, photons, noise, seconds, stop reason, mean/max/uniformity, the
// preview's exposure and scales ("preview": white_cd_m2, true_colour_bar_max_cd_m2,
// true_colour_bar_tick_cd_m2, luminance_bar_max_cd_m2, luminance_bar_tick_cd_m2, pixel_scale),
// plan notes.
void writeImageJson(JsonWriter& json, const ImageResult& image);

}  // namespace lampyris
