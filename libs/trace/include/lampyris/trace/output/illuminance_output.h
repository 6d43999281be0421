#pragma once
// The files of an illuminance receiver, each written whole or not at all (temporary name, rename):
//   illuminance_<name>.csv  header u_mm,v_mm,illuminance_lx,rel_noise,ci95_low_lx,ci95_high_lx;
//                           one row per cell, row-major from the top-left cell; u_mm, v_mm the
//                           cell centre from the receiver's centre along right and up; rel_noise
//                           inf where no light came; the 95 % interval IlluminanceMap::interval
//   illuminance_<name>.exr  OpenEXR, FLOAT channels Y (illuminance, lx), X, Z; pixel (0, 0) the
//                           top-left cell; header attributes units "lx", cellWidthMm, cellHeightMm
// and the receiver's entry for run.json.
#include <string>

#include "lampyris/core/json_writer.h"
#include "lampyris/trace/receivers/illuminance.h"

namespace lampyris {

std::string illuminanceCsv(const IlluminanceMap& map);
Status writeIlluminanceExr(const IlluminanceMap& map, const std::string& path);
// Both files into `dir`.
Status writeIlluminanceFiles(const IlluminanceMap& map, const std::string& dir);
// name, cells, size, passes, photons, noise, mean/min/max lx, uniformity (min/mean), flux, the
// noise's method and degrees of freedom, and the path classes when kept.
void writeIlluminanceJson(JsonWriter& json, const IlluminanceMap& map);

}  // namespace lampyris
