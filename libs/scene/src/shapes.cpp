#include "lampyris/scene/shapes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lampyris {

namespace {
constexpr double kPi = std::numbers::pi;
uint32_t addVertex(ShapeMesh& m, const Vec3d& p, const Vec3d& n) {
  m.positions.push_back(p);
  m.normals.push_back(n);
  return uint32_t(m.positions.size() - 1);
}
}  // namespace

int segmentsForChord(double relChord) {
  // Sagitta of a chord subtending angle a on a unit circle: 1 − cos(a/2).
  const double a = 2 * std::acos(std::clamp(1 - relChord, -1.0, 1.0));
  return std::clamp(int(std::ceil(2 * kPi / a)), 32, 4096);
}

ShapeMesh tessellateDisk(const Vec3d& c, const Vec3d& normal, double r, double relChord) {
  ShapeMesh m;
  const Frame f = Frame::fromZ(normalize(normal));
  const int n = segmentsForChord(relChord);
  const uint32_t centre = addVertex(m, c, f.z);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    addVertex(m, c + f.x * (r * std::cos(a)) + f.y * (r * std::sin(a)), f.z);
  }
  for (int i = 0; i < n; ++i) m.triangles.push_back({centre, uint32_t(1 + i), uint32_t(1 + (i + 1) % n)});
  return m;
}

ShapeMesh tessellateRectangle(const Vec3d& c, const Vec3d& normal, const Vec3d& up, double w, double h) {
  ShapeMesh m;
  const Frame f = Frame::fromZY(normal, up);
  const Vec3d dx = f.x * (w / 2), dy = f.y * (h / 2);
  const uint32_t a = addVertex(m, c - dx - dy, f.z), b = addVertex(m, c + dx - dy, f.z);
  const uint32_t d = addVertex(m, c + dx + dy, f.z), e = addVertex(m, c - dx + dy, f.z);
  m.triangles = {{a, b, d}, {a, d, e}};
  return m;
}

ShapeMesh tessellateBox(const Vec3d& lo, const Vec3d& hi) {
  ShapeMesh m;
  m.closed = true;
  // Six faces, each with its own four vertices (flat normals), wound outward.
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      Vec3d n{};
      n[axis] = side ? 1 : -1;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      uint32_t idx[4];
      for (int k = 0; k < 4; ++k) {
        Vec3d p;
        p[axis] = side ? hi[axis] : lo[axis];
        p[u] = (k == 1 || k == 2) ? hi[u] : lo[u];
        p[v] = (k >= 2) ? hi[v] : lo[v];
        idx[k] = addVertex(m, p, n);
      }
      // (u, v) order is right-handed about +axis; flip for the −axis face.
      if (side) {
        m.triangles.push_back({idx[0], idx[1], idx[2]});
        m.triangles.push_back({idx[0], idx[2], idx[3]});
      } else {
        m.triangles.push_back({idx[0], idx[2], idx[1]});
        m.triangles.push_back({idx[0], idx[3], idx[2]});
      }
    }
  return m;
}

ShapeMesh tessellateSphere(const Vec3d& c, double r, double relChord) {
  ShapeMesh m;
  m.closed = true;
  const int nPhi = segmentsForChord(relChord), nTheta = std::max(16, nPhi / 2);
  const uint32_t north = addVertex(m, c + Vec3d{0, 0, r}, {0, 0, 1});
  for (int i = 1; i < nTheta; ++i) {
    const double t = kPi * i / nTheta;
    for (int j = 0; j < nPhi; ++j) {
      const double p = 2 * kPi * j / nPhi;
      const Vec3d n{std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
      addVertex(m, c + n * r, n);
    }
  }
  const uint32_t south = addVertex(m, c - Vec3d{0, 0, r}, {0, 0, -1});
  auto ring = [&](int i, int j) { return uint32_t(1 + (i - 1) * nPhi + (j % nPhi)); };
  for (int j = 0; j < nPhi; ++j) m.triangles.push_back({north, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i < nTheta - 1; ++i)
    for (int j = 0; j < nPhi; ++j) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < nPhi; ++j) m.triangles.push_back({ring(nTheta - 1, j), south, ring(nTheta - 1, j + 1)});
  return m;
}

ShapeMesh tessellateCylinder(const Vec3d& base, const Vec3d& axis, double r, double relChord) {
  ShapeMesh m;
  m.closed = true;
  const double h = length(axis);
  const Frame f = Frame::fromZ(axis / h);
  const int n = segmentsForChord(relChord);
  // Side: two rings with radial normals. Caps: their own rings (flat normals) sharing positions
  // exactly with the side rings, so the mesh is watertight by position.
  std::vector<Vec3d> rim(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    rim[size_t(i)] = f.x * std::cos(a) + f.y * std::sin(a);
  }
  const uint32_t s0 = uint32_t(m.positions.size());
  for (int i = 0; i < n; ++i) addVertex(m, base + rim[size_t(i)] * r, rim[size_t(i)]);
  for (int i = 0; i < n; ++i) addVertex(m, base + axis + rim[size_t(i)] * r, rim[size_t(i)]);
  for (int i = 0; i < n; ++i) {
    const uint32_t a = s0 + uint32_t(i), b = s0 + uint32_t((i + 1) % n);
    m.triangles.push_back({a, b, b + uint32_t(n)});
    m.triangles.push_back({a, b + uint32_t(n), a + uint32_t(n)});
  }
  for (int cap = 0; cap < 2; ++cap) {
    const Vec3d nrm = cap ? f.z : -f.z;
    const Vec3d origin = cap ? base + axis : base;
    const uint32_t centre = addVertex(m, origin, nrm);
    const uint32_t first = uint32_t(m.positions.size());
    for (int i = 0; i < n; ++i) addVertex(m, origin + rim[size_t(i)] * r, nrm);
    for (int i = 0; i < n; ++i) {
      const uint32_t a = first + uint32_t(i), b = first + uint32_t((i + 1) % n);
      if (cap)
        m.triangles.push_back({centre, a, b});
      else
        m.triangles.push_back({centre, b, a});
    }
  }
  return m;
}

ShapeMesh tessellateParaboloid(const Vec3d& vertex, const Vec3d& axis, double focal, double aperture, double relChord) {
  ShapeMesh m;
  const Frame f = Frame::fromZ(normalize(axis));
  const int nPhi = segmentsForChord(relChord);
  // Radial rings: the curvature radius at the vertex is 2f; step so the sagitta stays within
  // relChord of that radius everywhere (curvature only decreases outward).
  const double dr = 2 * focal * std::sqrt(8 * relChord);
  const int nR = std::clamp(int(std::ceil(aperture / dr)), 8, 2048);
  auto point = [&](double r, double a) {
    const Vec3d radial = f.x * std::cos(a) + f.y * std::sin(a);
    const Vec3d p = vertex + radial * r + f.z * (r * r / (4 * focal));
    const Vec3d n = normalize(f.z - radial * (r / (2 * focal)));  // toward the focus side
    return std::pair{p, n};
  };
  const uint32_t apex = addVertex(m, vertex, f.z);
  for (int i = 1; i <= nR; ++i) {
    const double r = aperture * double(i) / nR;
    for (int j = 0; j < nPhi; ++j) {
      auto [p, n] = point(r, 2 * kPi * j / nPhi);
      addVertex(m, p, n);
    }
  }
  auto ring = [&](int i, int j) { return uint32_t(1 + (i - 1) * nPhi + (j % nPhi)); };
  for (int j = 0; j < nPhi; ++j) m.triangles.push_back({apex, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i < nR; ++i)
    for (int j = 0; j < nPhi; ++j) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  return m;
}

}  // namespace lampyris
