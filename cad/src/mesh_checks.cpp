#include "mesh_checks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

namespace lampyris::cad::detail {

namespace {

struct EdgeUse {
  int forward = 0;   // uses as (lo -> hi)
  int backward = 0;  // uses as (hi -> lo)
};

uint64_t edgeKey(uint32_t a, uint32_t b) { return (uint64_t(std::min(a, b)) << 32) | std::max(a, b); }

bool isDegenerate(const Triangle& t, const std::vector<Vec3d>& p) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const Vec3d n = cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
  return dot(n, n) == 0.0;
}

}  // namespace

MeshChecks checkTriangles(const std::vector<Triangle>& triangles, const std::vector<Vec3d>& positions) {
  MeshChecks c;
  std::unordered_map<uint64_t, EdgeUse> edges;
  edges.reserve(triangles.size() * 2);
  std::set<std::array<uint32_t, 3>> seen;
  for (const Triangle& t : triangles) {
    if (isDegenerate(t, positions)) {
      ++c.degenerate;
      continue;
    }
    std::array<uint32_t, 3> sorted = t;
    std::sort(sorted.begin(), sorted.end());
    if (!seen.insert(sorted).second) {
      ++c.duplicate;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
      EdgeUse& use = edges[edgeKey(a, b)];
      (a < b ? use.forward : use.backward) += 1;
    }
  }
  for (const auto& [key, use] : edges) {
    const int n = use.forward + use.backward;
    if (n == 1)
      ++c.freeEdges;
    else if (n > 2)
      ++c.nonManifoldEdges;
    else if (use.forward != 1)
      ++c.inconsistentlyOriented;
  }
  return c;
}

std::vector<Triangle> weldedTriangles(const Part& part) {
  std::vector<Triangle> out = part.triangles;
  if (part.weld.size() != part.positions.size()) return out;
  for (Triangle& t : out)
    for (uint32_t& i : t) i = part.weld[i];
  return out;
}

std::vector<uint32_t> coincidentRepresentatives(const std::vector<Vec3d>& positions,
                                                const std::vector<uint32_t>& candidates, double tolerance) {
  std::vector<uint32_t> rep(positions.size());
  std::iota(rep.begin(), rep.end(), 0u);
  struct CellHash {
    size_t operator()(const std::array<int64_t, 3>& c) const {
      return size_t(c[0] * 73856093) ^ size_t(c[1] * 19349663) ^ size_t(c[2] * 83492791);
    }
  };
  std::unordered_map<std::array<int64_t, 3>, std::vector<uint32_t>, CellHash> grid;
  auto cellOf = [&](const Vec3d& p) {
    return std::array<int64_t, 3>{int64_t(std::floor(p.x / tolerance)), int64_t(std::floor(p.y / tolerance)),
                                  int64_t(std::floor(p.z / tolerance))};
  };
  std::vector<uint32_t> sorted = candidates;
  std::sort(sorted.begin(), sorted.end());
  for (uint32_t v : sorted) {
    const auto c = cellOf(positions[v]);
    uint32_t best = v;
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dz = -1; dz <= 1; ++dz) {
          auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (uint32_t w : it->second) {
            const Vec3d d = positions[w] - positions[v];
            if (dot(d, d) <= tolerance * tolerance) best = std::min(best, rep[w]);
          }
        }
    rep[v] = best;
    grid[c].push_back(v);
  }
  return rep;
}

}  // namespace lampyris::cad::detail
