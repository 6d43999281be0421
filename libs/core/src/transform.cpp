#include "lampyris/core/transform.h"

#include <cmath>
#include <numbers>

namespace lampyris {

Transform Transform::translate(const Vec3d& t) {
  Transform r;
  r.t_ = t;
  return r;
}

Transform Transform::scale(double s) {
  Transform r;
  for (int i = 0; i < 3; ++i) r.m_[i][i] = s;
  return r;
}

Transform Transform::rotateXYZDeg(const Vec3d& a) {
  const double k = std::numbers::pi / 180.0;
  const double cx = std::cos(a.x * k), sx = std::sin(a.x * k);
  const double cy = std::cos(a.y * k), sy = std::sin(a.y * k);
  const double cz = std::cos(a.z * k), sz = std::sin(a.z * k);
  Transform rx, ry, rz;
  rx.m_ = {{{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}}};
  ry.m_ = {{{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}}};
  rz.m_ = {{{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}}};
  return rz * ry * rx;
}

Vec3d Transform::vector(const Vec3d& v) const {
  return {m_[0][0] * v.x + m_[0][1] * v.y + m_[0][2] * v.z, m_[1][0] * v.x + m_[1][1] * v.y + m_[1][2] * v.z,
          m_[2][0] * v.x + m_[2][1] * v.y + m_[2][2] * v.z};
}

Vec3d Transform::point(const Vec3d& p) const { return vector(p) + t_; }

Vec3d Transform::normal(const Vec3d& n) const {
  // Inverse transpose times the determinant (the cofactor matrix): no division, same direction.
  const auto& m = m_;
  const double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
  const double c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
  const double c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
  const double c10 = m[0][2] * m[2][1] - m[0][1] * m[2][2];
  const double c11 = m[0][0] * m[2][2] - m[0][2] * m[2][0];
  const double c12 = m[0][1] * m[2][0] - m[0][0] * m[2][1];
  const double c20 = m[0][1] * m[1][2] - m[0][2] * m[1][1];
  const double c21 = m[0][2] * m[1][0] - m[0][0] * m[1][2];
  const double c22 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
  return {c00 * n.x + c01 * n.y + c02 * n.z, c10 * n.x + c11 * n.y + c12 * n.z, c20 * n.x + c21 * n.y + c22 * n.z};
}

Transform Transform::operator*(const Transform& o) const {
  Transform r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m_[i][j] = m_[i][0] * o.m_[0][j] + m_[i][1] * o.m_[1][j] + m_[i][2] * o.m_[2][j];
  r.t_ = vector(o.t_) + t_;
  return r;
}

double Transform::determinant() const {
  const auto& m = m_;
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

Transform Transform::inverse() const {
  const double det = determinant();
  Transform r;
  const auto& m = m_;
  r.m_[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det;
  r.m_[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
  r.m_[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
  r.m_[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / det;
  r.m_[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
  r.m_[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
  r.m_[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det;
  r.m_[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
  r.m_[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
  r.t_ = -r.vector(t_);
  return r;
}

bool Transform::isIdentity() const {
  const Transform id;
  return m_ == id.m_ && t_ == id.t_;
}

std::string Transform::toString() const {
  std::string s = "Transform{";
  for (const auto& row : m_)
    s += "[" + std::to_string(row[0]) + " " + std::to_string(row[1]) + " " + std::to_string(row[2]) + "]";
  return s + " t=" + t_.toString() + "}";
}

}  // namespace lampyris
