#pragma once
// GGX visible-normal sampling (Heitz 2018, "Sampling the GGX distribution of visible normals")
// and its density, shared by the reflection and the rough-dielectric models.
#include "lampyris/core/vec.h"

namespace lampyris {

// A microfacet normal (h.z > 0) visible from w; w may lie in either hemisphere (it is flipped
// to the upper one, as the distribution of visible normals is symmetric).
Vec3d sampleGgxVisibleNormal(const Vec3d& w, double alpha, double u1, double u2);
// Density per steradian of h from sampleGgxVisibleNormal: G1(w) max(0, w'·h) D(h) / |cos θw|,
// w' = w turned to the upper side (0 for the normals facing away, which are never drawn).
double ggxVisibleNormalPdf(const Vec3d& w, const Vec3d& h, double alpha);

}  // namespace lampyris
