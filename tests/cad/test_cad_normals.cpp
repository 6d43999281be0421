// Acceptance 2, second half: the CAD normals of STEP spheres are the analytic normals to 1e-6.
// One sphere is made here (BRepPrimAPI_MakeSphere, written by STEPControl_Writer), the others
// come from OCCT's own test file bug24283_spheres.stp; for those the centre is recovered by a
// least-squares sphere fit of the mesh vertices (which lie on the exact surface).
#include <BRepPrimAPI_MakeSphere.hxx>
#include <STEPControl_Writer.hxx>

#include <Eigen/Dense>

#include "cad_test_util.h"

namespace lampyris::cad {
namespace {

using testing::uncached;

// |p|^2 = 2 p.c + (R^2 - |c|^2): linear least squares in (c, k).
Vec3d fitSphereCentre(const std::vector<Vec3d>& points) {
  Eigen::MatrixXd a(points.size(), 4);
  Eigen::VectorXd b(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    a.row(Eigen::Index(i)) << 2 * points[i].x, 2 * points[i].y, 2 * points[i].z, 1;
    b(Eigen::Index(i)) = dot(points[i], points[i]);
  }
  const Eigen::VectorXd x = a.colPivHouseholderQr().solve(b);
  return {x(0), x(1), x(2)};
}

// Largest angle-like error 1 - n.(p-c)/|p-c| over the vertices; outward normals give ~0.
double worstNormalError(const Part& part, const Vec3d& centre) {
  double worst = 0;
  for (size_t v = 0; v < part.positions.size(); ++v) {
    const Vec3d analytic = normalize(part.positions[v] - centre);
    worst = std::max(worst, length(part.normals[v] - analytic));
  }
  return worst;
}

TEST(CadNormals, SphereWrittenThroughStepMatchesTheAnalyticNormals) {
  const std::string path = testing::scratchDir("sphere") + "/sphere.step";
  const Vec3d centre{12.5, -3.0, 7.25};
  const double radius = 8.0;
  STEPControl_Writer writer;
  writer.Transfer(BRepPrimAPI_MakeSphere(gp_Pnt(centre.x, centre.y, centre.z), radius).Shape(), STEPControl_AsIs);
  ASSERT_EQ(writer.Write(path.c_str()), IFSelect_RetDone);
  auto model = importStep(path, uncached(0.01, 5));
  ASSERT_TRUE(model.ok()) << model.error().toString();
  ASSERT_EQ(model->parts.size(), 1u);
  const Part& sphere = model->parts[0];
  EXPECT_TRUE(sphere.isSolid);
  EXPECT_TRUE(sphere.closed()) << sphere.checks.toString();
  EXPECT_LT(worstNormalError(sphere, centre), 1e-6);
  for (const Vec3d& p : sphere.positions) EXPECT_NEAR(length(p - centre), radius, 1e-9);
}

TEST(CadNormals, SpheresOfOcctBug24283MatchTheAnalyticNormals) {
  auto model = importStep(testing::realStepDir() + "/bug24283_spheres.stp", uncached(0.01, 5));
  ASSERT_TRUE(model.ok()) << model.error().toString();
  ASSERT_EQ(model->parts.size(), 2u);
  for (const Part& sphere : model->parts) {
    const Vec3d centre = fitSphereCentre(sphere.positions);
    double radiusSpread = 0, meanRadius = 0;
    for (const Vec3d& p : sphere.positions) meanRadius += length(p - centre) / double(sphere.positions.size());
    for (const Vec3d& p : sphere.positions)
      radiusSpread = std::max(radiusSpread, std::abs(length(p - centre) - meanRadius));
    ASSERT_LT(radiusSpread, 1e-9) << sphere.path << ": vertices are not on one sphere";
    EXPECT_LT(worstNormalError(sphere, centre), 1e-6) << sphere.path;
    EXPECT_TRUE(sphere.closed()) << sphere.path << ": " << sphere.checks.toString();
  }
}

}  // namespace
}  // namespace lampyris::cad
