#include "lampyris/scene/mesh_files.h"

#include <cstring>
#include <map>
#include <tuple>

#include "lampyris/core/text.h"

namespace lampyris {

namespace {

Result<ShapeMesh> readObj(const std::string& path, const std::string& text) {
  ShapeMesh m;
  std::vector<Vec3d> v, vn;
  std::map<std::pair<long, long>, uint32_t> corner;  // (v, vn) → vertex
  int lineNo = 0;
  for (std::string_view line : splitLines(text)) {
    ++lineNo;
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    auto f = splitAny(line, " \t", true);
    auto num = [&](size_t i) -> std::optional<double> { return i < f.size() ? parseDouble(f[i]) : std::nullopt; };
    if (f[0] == "v" || f[0] == "vn") {
      auto x = num(1), y = num(2), z = num(3);
      if (!x || !y || !z) return makeError(path, lineNo, "found '" + std::string(line) + "', expected three numbers");
      (f[0] == "v" ? v : vn).push_back({*x, *y, *z});
    } else if (f[0] == "f") {
      if (f.size() < 4) return makeError(path, lineNo, "found a face with fewer than 3 vertices, expected a polygon");
      std::vector<uint32_t> poly;
      for (size_t i = 1; i < f.size(); ++i) {
        auto parts = splitAny(f[i], "/", false);
        auto vi = parseInt(parts[0]);
        std::optional<long> ni = parts.size() >= 3 && !parts[2].empty() ? parseInt(parts[2]) : std::optional<long>(0);
        if (!vi || !ni)
          return makeError(path, lineNo,
                           "found face vertex '" + std::string(f[i]) + "', expected v, v/vt or v/vt/vn indices");
        long a = *vi < 0 ? long(v.size()) + *vi + 1 : *vi;
        long b = *ni < 0 ? long(vn.size()) + *ni + 1 : *ni;
        if (a < 1 || a > long(v.size()) || b < 0 || b > long(vn.size()))
          return makeError(
              path, lineNo,
              "found index " + std::string(f[i]) + " out of range, expected 1.." + std::to_string(v.size()));
        auto [it, inserted] = corner.try_emplace({a, b}, uint32_t(m.positions.size()));
        if (inserted) {
          m.positions.push_back(v[size_t(a - 1)]);
          m.normals.push_back(b > 0 ? normalize(vn[size_t(b - 1)]) : Vec3d{});
        }
        poly.push_back(it->second);
      }
      for (size_t i = 2; i < poly.size(); ++i) m.triangles.push_back({poly[0], poly[i - 1], poly[i]});
    }  // other statements (vt, o, g, usemtl, s) carry nothing the tracer uses
  }
  // Normals only if every vertex has one.
  for (const auto& n : m.normals)
    if (n == Vec3d{}) {
      m.normals.clear();
      break;
    }
  if (m.triangles.empty()) return makeError(path, 0, "found no faces, expected a triangle mesh");
  return m;
}

uint32_t weld(ShapeMesh& m, std::map<std::tuple<double, double, double>, uint32_t>& index, const Vec3d& p) {
  auto [it, inserted] = index.try_emplace({p.x, p.y, p.z}, uint32_t(m.positions.size()));
  if (inserted) m.positions.push_back(p);
  return it->second;
}

Result<ShapeMesh> readStlBinary(const std::string& path, const std::string& data) {
  uint32_t count = 0;
  std::memcpy(&count, data.data() + 80, 4);
  const size_t expected = 84 + size_t(count) * 50;
  if (data.size() < expected)
    return Error{path, 0, 0,
                 "binary STL states " + std::to_string(count) + " triangles (" + std::to_string(expected) +
                     " bytes) but has " + std::to_string(data.size()) + " bytes"};
  ShapeMesh m;
  std::map<std::tuple<double, double, double>, uint32_t> index;
  for (uint32_t t = 0; t < count; ++t) {
    const char* rec = data.data() + 84 + size_t(t) * 50;
    std::array<uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, rec + 12 + 12 * k, 12);
      const Vec3d p{xyz[0], xyz[1], xyz[2]};
      if (!isFinite(p))
        return Error{path, 0, 0,
                     "byte " + std::to_string(84 + t * 50 + 12 + 12 * k) +
                         ": found a non-finite vertex, expected finite coordinates"};
      tri[size_t(k)] = weld(m, index, p);
    }
    m.triangles.push_back(tri);
  }
  return m;
}

Result<ShapeMesh> readStlAscii(const std::string& path, const std::string& text) {
  ShapeMesh m;
  std::map<std::tuple<double, double, double>, uint32_t> index;
  std::vector<uint32_t> corners;
  int lineNo = 0;
  for (std::string_view line : splitLines(text)) {
    ++lineNo;
    auto f = splitAny(trim(line), " \t", true);
    if (f.empty() || f[0] != "vertex") continue;
    std::optional<double> x, y, z;
    if (f.size() == 4) {
      x = parseDouble(f[1]);
      y = parseDouble(f[2]);
      z = parseDouble(f[3]);
    }
    if (!x || !y || !z)
      return makeError(path, lineNo, "found '" + std::string(trim(line)) + "', expected 'vertex x y z'");
    corners.push_back(weld(m, index, {*x, *y, *z}));
    if (corners.size() == 3) {
      m.triangles.push_back({corners[0], corners[1], corners[2]});
      corners.clear();
    }
  }
  if (!corners.empty())
    return makeError(path, lineNo, "found a facet with " + std::to_string(corners.size()) + " vertices, expected 3");
  if (m.triangles.empty()) return makeError(path, 0, "found no facets, expected an STL mesh");
  return m;
}

}  // namespace

Result<ShapeMesh> readMeshFile(const std::string& path) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto data, readWholeFile(path));
  const std::string ext = toLower(path.substr(path.find_last_of('.') + 1));
  if (ext == "obj") return readObj(path, data);
  if (ext == "stl") {
    // Binary when the size matches its triangle count; "solid" starts some binary files too.
    if (data.size() >= 84) {
      uint32_t count = 0;
      std::memcpy(&count, data.data() + 80, 4);
      if (84 + size_t(count) * 50 == data.size()) return readStlBinary(path, data);
    }
    if (data.rfind("solid", 0) == 0) return readStlAscii(path, data);
    if (data.size() >= 84) return readStlBinary(path, data);
    return Error{path, 0, 0, "found " + std::to_string(data.size()) + " bytes, expected an ASCII or binary STL"};
  }
  return Error{path, 0, 0, "found extension '." + ext + "', expected .obj or .stl"};
}

ClosedCheck checkClosed(const std::vector<Vec3d>& positions, const std::vector<std::array<uint32_t, 3>>& triangles) {
  // Weld by position first.
  std::map<std::tuple<double, double, double>, uint32_t> id;
  std::vector<uint32_t> canon(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    const auto& p = positions[i];
    canon[i] = id.try_emplace({p.x, p.y, p.z}, uint32_t(id.size())).first->second;
  }
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = canon[t[size_t(k)]], b = canon[t[size_t((k + 1) % 3)]];
      if (a != b) ++directed[{a, b}];
    }
  ClosedCheck c;
  for (const auto& [e, n] : directed) {
    const auto rev = directed.find({e.second, e.first});
    const int back = rev == directed.end() ? 0 : rev->second;
    if (e.first > e.second && back > 0) continue;  // count each undirected edge once
    const int uses = n + back;
    if (uses == 1)
      ++c.freeEdges;
    else if (uses > 2)
      ++c.nonManifoldEdges;
    else if (n != 1 || back != 1)
      ++c.misorientedEdges;
  }
  return c;
}

double signedVolume(const std::vector<Vec3d>& p, const std::vector<std::array<uint32_t, 3>>& tris) {
  double v = 0;
  for (const auto& t : tris) v += dot(p[t[0]], cross(p[t[1]], p[t[2]]));
  return v / 6;
}

}  // namespace lampyris
