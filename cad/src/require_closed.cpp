// requireClosed: mesh-level repair of a part that must bound a volume (a dielectric), then an
// independent confirmation with OpenMesh's half-edge structure. BRep sewing already ran during
// import (tessellate.cpp); what is left here is welding within a looser tolerance, dropping
// degenerate and duplicate triangles, and orienting every triangle consistently and outward.
#include <algorithm>
#include <numeric>
#include <queue>
#include <set>
#include <unordered_map>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include "lampyris/cad/import.h"
#include "mesh_checks.h"

namespace lampyris::cad {

namespace {

using detail::Triangle;

// Gaps this small relative to the part's size are numerical, not design.
constexpr double kRepairWeldRelative = 1e-6;

uint64_t edgeKey(uint32_t a, uint32_t b) { return (uint64_t(std::min(a, b)) << 32) | std::max(a, b); }

void weldLoosely(Part& part) {
  const Bounds3d b = part.bounds();
  const double tolerance = std::max(kRepairWeldRelative * length(b.diagonal()), 1e-12);
  std::vector<uint32_t> all(part.positions.size());
  std::iota(all.begin(), all.end(), 0u);
  const std::vector<uint32_t> rep = detail::coincidentRepresentatives(part.positions, all, tolerance);
  for (uint32_t v = 0; v < part.positions.size(); ++v) {
    part.weld[v] = part.weld[rep[part.weld[v]]];
    part.positions[v] = part.positions[part.weld[v]];
  }
}

// Drops degenerate and duplicate triangles (in welded indices), keeping the face ranges right.
void dropBadTriangles(Part& part) {
  std::vector<std::array<uint32_t, 3>> kept;
  std::set<std::array<uint32_t, 3>> seen;
  for (Face& f : part.faces) {
    const uint32_t first = static_cast<uint32_t>(kept.size());
    for (uint32_t k = f.firstTriangle; k < f.firstTriangle + f.triangleCount; ++k) {
      const auto& t = part.triangles[k];
      Triangle w{part.weld[t[0]], part.weld[t[1]], part.weld[t[2]]};
      const Vec3d n = cross(part.positions[w[1]] - part.positions[w[0]], part.positions[w[2]] - part.positions[w[0]]);
      std::sort(w.begin(), w.end());
      if (w[0] == w[1] || w[1] == w[2] || dot(n, n) == 0.0 || !seen.insert(w).second) continue;
      kept.push_back(t);
    }
    f.firstTriangle = first;
    f.triangleCount = static_cast<uint32_t>(kept.size()) - first;
  }
  part.triangles = std::move(kept);
}

// Flood fill over manifold edges: a neighbour that runs a shared edge the same way is flipped.
// Each connected piece is then turned outward (positive signed volume).
std::vector<bool> orientConsistently(Part& part) {
  const std::vector<Triangle> w = detail::weldedTriangles(part);
  std::unordered_map<uint64_t, std::vector<uint32_t>> byEdge;
  for (uint32_t k = 0; k < w.size(); ++k)
    for (int e = 0; e < 3; ++e) byEdge[edgeKey(w[k][size_t(e)], w[k][size_t((e + 1) % 3)])].push_back(k);
  std::vector<int> piece(w.size(), -1);
  std::vector<bool> flip(w.size(), false);
  auto runsForward = [&](uint32_t k, uint32_t a, uint32_t b) {
    for (int e = 0; e < 3; ++e) {
      if (w[k][size_t(e)] == a && w[k][size_t((e + 1) % 3)] == b) return !flip[k];
      if (w[k][size_t(e)] == b && w[k][size_t((e + 1) % 3)] == a) return bool(flip[k]);
    }
    return false;
  };
  int pieces = 0;
  std::vector<double> volume;
  for (uint32_t seed = 0; seed < w.size(); ++seed) {
    if (piece[seed] >= 0) continue;
    volume.push_back(0);
    std::queue<uint32_t> todo;
    todo.push(seed);
    piece[seed] = pieces;
    while (!todo.empty()) {
      const uint32_t k = todo.front();
      todo.pop();
      Triangle t = w[k];
      if (flip[k]) std::swap(t[1], t[2]);
      volume.back() += dot(part.positions[t[0]], cross(part.positions[t[1]], part.positions[t[2]])) / 6.0;
      for (int e = 0; e < 3; ++e) {
        const uint32_t a = t[size_t(e)], b = t[size_t((e + 1) % 3)];
        const auto& users = byEdge[edgeKey(a, b)];
        if (users.size() != 2) continue;
        const uint32_t other = users[0] == k ? users[1] : users[0];
        if (piece[other] >= 0) continue;
        piece[other] = pieces;
        flip[other] = runsForward(other, a, b);  // must run b -> a
        todo.push(other);
      }
    }
    ++pieces;
  }
  for (uint32_t k = 0; k < w.size(); ++k) {
    if (volume[size_t(piece[k])] < 0) flip[k] = !flip[k];
    if (flip[k]) std::swap(part.triangles[k][1], part.triangles[k][2]);
  }
  return flip;
}

// A face whose triangles were mostly flipped was oriented wrongly in the CAD: its normals too.
void flipNormalsOfFlippedFaces(Part& part, const std::vector<bool>& flip) {
  for (const Face& f : part.faces) {
    uint32_t flipped = 0;
    for (uint32_t k = f.firstTriangle; k < f.firstTriangle + f.triangleCount; ++k) flipped += flip[k];
    if (2 * flipped <= f.triangleCount) continue;
    std::set<uint32_t> vertices;
    for (uint32_t k = f.firstTriangle; k < f.firstTriangle + f.triangleCount; ++k)
      vertices.insert(part.triangles[k].begin(), part.triangles[k].end());
    for (uint32_t v : vertices) part.normals[v] = -part.normals[v];
  }
}

// OpenMesh as a second opinion: every triangle must enter a half-edge mesh, with no boundary.
bool openMeshAgreesClosed(const Part& part) {
  using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;
  omerr().disable();  // add_face reports complex edges on std::cerr; we count them instead
  Mesh mesh;
  std::vector<Mesh::VertexHandle> handles(part.positions.size());
  for (uint32_t v = 0; v < part.positions.size(); ++v)
    if (part.weld[v] == v)
      handles[v] = mesh.add_vertex(
          Mesh::Point(float(part.positions[v].x), float(part.positions[v].y), float(part.positions[v].z)));
  for (const Triangle& t : detail::weldedTriangles(part)) {
    if (!mesh.add_face(handles[t[0]], handles[t[1]], handles[t[2]]).is_valid()) return false;
  }
  for (auto he : mesh.halfedges())
    if (mesh.is_boundary(he)) return false;
  return mesh.n_faces() > 0;
}

}  // namespace

Status requireClosed(Part& part) {
  if (part.weld.size() != part.positions.size()) {
    part.weld.resize(part.positions.size());
    std::iota(part.weld.begin(), part.weld.end(), 0u);
  }
  // Always run: a consistently oriented part may still be inside out.
  weldLoosely(part);
  dropBadTriangles(part);
  flipNormalsOfFlippedFaces(part, orientConsistently(part));
  part.checks = detail::checkTriangles(detail::weldedTriangles(part), part.positions);
  if (part.closed() && openMeshAgreesClosed(part)) return {};
  return Error{"", 0, 0,
               "part '" + part.path + "' is not a closed solid: " + std::to_string(part.checks.freeEdges) +
                   " free edges after sewing and repair (" + part.checks.toString() +
                   "); a dielectric must bound a volume"};
}

}  // namespace lampyris::cad
