#include "lampyris/cad/model.h"

#include <algorithm>
#include <cstdio>

namespace lampyris::cad {

std::string toHex(const Rgb8& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02X%02X%02X", c[0], c[1], c[2]);
  return buf;
}

std::string MeshChecks::toString() const {
  return "free edges " + std::to_string(freeEdges) + ", non-manifold edges " + std::to_string(nonManifoldEdges) +
         ", inconsistently oriented edges " + std::to_string(inconsistentlyOriented) + ", degenerate triangles " +
         std::to_string(degenerate) + ", duplicate triangles " + std::to_string(duplicate);
}

bool Part::closed() const {
  return !triangles.empty() && checks.freeEdges == 0 && checks.nonManifoldEdges == 0 &&
         checks.inconsistentlyOriented == 0;
}

namespace {

template <class Attribute>
std::vector<FaceAttributeCount> countFaces(const Part& part, Attribute attributeOf) {
  std::vector<FaceAttributeCount> counts;
  for (const Face& f : part.faces) {
    const std::optional<std::string> value = attributeOf(f);
    auto it = std::find_if(counts.begin(), counts.end(), [&](const FaceAttributeCount& c) { return c.value == value; });
    if (it == counts.end()) it = counts.insert(counts.end(), FaceAttributeCount{value, 0, 0});
    ++it->faces;
    it->triangles += f.triangleCount;
  }
  return counts;
}

std::optional<std::string> sharedByAllFaces(const std::vector<FaceAttributeCount>& counts) {
  return counts.size() == 1 ? counts.front().value : std::nullopt;
}

}  // namespace

std::vector<FaceAttributeCount> faceColors(const Part& part) {
  return countFaces(part, [](const Face& f) { return f.color ? std::optional(toHex(*f.color)) : std::nullopt; });
}

std::vector<FaceAttributeCount> faceLayers(const Part& part) {
  return countFaces(part, [](const Face& f) { return f.layer; });
}

std::optional<std::string> reportedColor(const Part& part) {
  return part.color ? std::optional(toHex(*part.color)) : sharedByAllFaces(faceColors(part));
}

std::optional<std::string> reportedLayer(const Part& part) {
  return part.layer ? part.layer : sharedByAllFaces(faceLayers(part));
}

Bounds3d Part::bounds() const {
  Bounds3d b;
  for (const Vec3d& p : positions) b.extend(p);
  return b;
}

}  // namespace lampyris::cad
