// The mesh checks and requireClosed on small hand-made meshes whose defects are known by
// construction (a tetrahedron: 4 faces, 6 edges, each edge shared by exactly two faces).
#include <gtest/gtest.h>

#include <numeric>

#include "lampyris/cad/import.h"

namespace lampyris::cad {
namespace {

Part tetrahedron() {
  Part p;
  p.name = p.path = "tet";
  p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  p.normals.assign(4, Vec3d{0, 0, 1});
  p.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};  // outward
  p.weld = {0, 1, 2, 3};
  p.faces = {Face{"", std::nullopt, std::nullopt, 0, 4}};
  return p;
}

struct Case {
  const char* what;
  void (*damage)(Part&);
  bool repairable;
  int freeEdgesAfter;
};

TEST(RequireClosed, RepairsWhatCanBeRepairedAndNamesThePartOtherwise) {
  const Case cases[] = {
      {"intact", [](Part&) {}, true, 0},
      {"one triangle flipped", [](Part& p) { std::swap(p.triangles[3][1], p.triangles[3][2]); }, true, 0},
      {"all triangles flipped (inside out)",
       [](Part& p) {
         for (auto& t : p.triangles) std::swap(t[1], t[2]);
       },
       true, 0},
      {"a duplicate triangle",
       [](Part& p) {
         p.triangles.push_back(p.triangles[0]);
         p.faces[0].triangleCount = 5;
       },
       true, 0},
      {"a vertex split in two, 1e-9 apart",
       [](Part& p) {
         p.positions.push_back(p.positions[3] + Vec3d{1e-9, 0, 0});
         p.normals.push_back(p.normals[3]);
         p.weld.push_back(4);
         p.triangles[3][2] = 4;
       },
       true, 0},
      {"a triangle missing",
       [](Part& p) {
         p.triangles.pop_back();
         p.faces[0].triangleCount = 3;
       },
       false, 3},
  };
  for (const Case& c : cases) {
    Part p = tetrahedron();
    c.damage(p);
    Status s = requireClosed(p);
    EXPECT_EQ(s.ok(), c.repairable) << c.what;
    EXPECT_EQ(p.checks.freeEdges, c.freeEdgesAfter) << c.what;
    if (s.ok()) {
      // Outward: the signed volume is +1/6.
      double volume = 0;
      for (const auto& t : p.triangles)
        volume += dot(p.positions[p.weld[t[0]]], cross(p.positions[p.weld[t[1]]], p.positions[p.weld[t[2]]])) / 6.0;
      EXPECT_NEAR(volume, 1.0 / 6.0, 1e-12) << c.what;
    } else {
      EXPECT_NE(s.error().message.find("'tet'"), std::string::npos) << s.error().message;
      EXPECT_NE(s.error().message.find("3 free edges"), std::string::npos) << s.error().message;
    }
  }
}

}  // namespace
}  // namespace lampyris::cad
