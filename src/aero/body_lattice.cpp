#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "airplane/aero/body.hpp"

namespace airplane {

namespace {

constexpr double pi = std::numbers::pi;

using Mat36 = Eigen::Matrix<double, 3, 6>;

// P(r) = [I, -[r]x]: the velocity v_b + omega_b x r of the point r per unit x = (v_b, omega_b).
Mat36 point_velocity(const Vec3& r) {
  Mat36 m;
  m << Mat3::Identity(), -skew(r);
  return m;
}

// One segment of a body's axis between stations i - 1 and i: its ends, unit axis (from the
// first to the second), length and the axes of its cross-flow plane.
struct Segment {
  Vec3 a, b, e, y, z;
  double length = 0.0;
};

Segment segment(const Body& body, std::size_t i) {
  Segment s;
  s.a = body.r_cg_b[i - 1];
  s.b = body.r_cg_b[i];
  s.length = (s.b - s.a).norm();
  s.e = (s.b - s.a) / s.length;
  // The section's y axis is body y made normal to the axis, its z axis y x e (body z for an
  // axis along -x).
  s.y = (Vec3::UnitY() - Vec3::UnitY().dot(s.e) * s.e).normalized();
  s.z = s.y.cross(s.e);
  return s;
}

// The solid body (docs/equations.md, "Bodies in the lattice"): a point inside a section's
// ellipse, between two stations, is inside the body, where the air moves with it.
bool inside(const Body& body, const Vec3& r_b) {
  for (std::size_t i = 1; i < body.r_cg_b.size(); ++i) {
    const Segment s = segment(body, i);
    const Vec3 d = r_b - s.a;
    const double t = d.dot(s.e) / s.length;
    if (t < 0.0 || t > 1.0) continue;
    const double a = (1.0 - t) * body.half_width[i - 1] + t * body.half_width[i];
    const double h = (1.0 - t) * body.half_height[i - 1] + t * body.half_height[i];
    if (!(a > 0.0 && h > 0.0)) continue;
    const double y = d.dot(s.y) / a, z = d.dot(s.z) / h;
    if (y * y + z * z < 1.0) return true;
  }
  return false;
}

// The velocity kernels of a constant-strength segment at the point r_b: the source line's
//   k_s = int (r / (4 pi |r|^3)) ds,
// and the doublet line's (a doublet p per unit length, potential p . r / (4 pi |r|^3))
//   K_d = int (I / |r|^3 - 3 r r^T / |r|^5) / (4 pi) ds,
// r = r_b - q(s) from the segment's point q(s) (Katz & Plotkin, Low-Speed Aerodynamics, 2nd
// ed., eqs. 3.12 and 3.36, the point source and doublet), by 4-point Gauss-Legendre on pieces
// of at most half the point's distance from the segment, so that the quadrature is as good
// near the body's surface as far from it. The distance is held above `floor` (m), which keeps a
// point on the axis beyond the body's ends finite.
struct Kernels {
  Vec3 source = Vec3::Zero();
  Mat3 doublet = Mat3::Zero();
};

Kernels segment_kernels(const Segment& s, const Vec3& r_b, double floor) {
  static constexpr std::array<double, 4> node = {-0.8611363115940526, -0.3399810435848563,
                                                 0.3399810435848563, 0.8611363115940526};
  static constexpr std::array<double, 4> weight = {0.3478548451374538, 0.6521451548625461,
                                                   0.6521451548625461, 0.3478548451374538};
  const double t = std::clamp((r_b - s.a).dot(s.e), 0.0, s.length);
  const double distance = std::max((r_b - (s.a + t * s.e)).norm(), floor);
  const int pieces = std::clamp(static_cast<int>(std::ceil(2.0 * s.length / distance)), 1, 400);
  const double h = s.length / pieces;
  Kernels k;
  for (int j = 0; j < pieces; ++j)
    for (std::size_t g = 0; g < node.size(); ++g) {
      const double sg = (j + 0.5 + 0.5 * node[g]) * h;
      const Vec3 r = r_b - (s.a + sg * s.e);
      const double r2 = r.squaredNorm() + floor * floor;
      const double w = 0.5 * h * weight[g] / (4.0 * pi * r2 * std::sqrt(r2));
      k.source += w * r;
      k.doublet += w * (Mat3::Identity() - (3.0 / r2) * r * r.transpose());
    }
  return k;
}

}  // namespace

Mat36 body_onset(const Body& body, const Vec3& r_b) {
  // Inside the body: the cross-flow of the point's own velocity through the air cancelled.
  if (inside(body, r_b)) {
    const Vec3 e = (body.r_cg_b.back() - body.r_cg_b.front()).normalized();
    return (Mat3::Identity() - e * e.transpose()) * point_velocity(r_b);
  }
  Mat36 v = Mat36::Zero();
  const double floor = 1e-4 * body.length;
  for (std::size_t i = 1; i < body.r_cg_b.size(); ++i) {
    const Segment s = segment(body, i);
    const Vec3 mid = 0.5 * (s.a + s.b);
    const double a = 0.5 * (body.half_width[i - 1] + body.half_width[i]);
    const double h = 0.5 * (body.half_height[i - 1] + body.half_height[i]);
    const double area0 = pi * body.half_width[i - 1] * body.half_height[i - 1];
    const double area1 = pi * body.half_width[i] * body.half_height[i];
    // The air's velocity at the segment's midpoint, -(v_b + omega x r) = -P x.
    const Mat36 air = -point_velocity(mid);
    // Sources (thickness): sigma = (V_air . e) dS/ds per unit length.
    const Eigen::Matrix<double, 1, 6> sigma = ((area1 - area0) / s.length) * s.e.transpose() * air;
    // Doublets (cross-flow): p = 2 pi (C_y W_y y + C_z W_z z), W the air's cross-flow and
    // C_y = h (a + h) / 2, C_z = a (a + h) / 2 the far-field doublets of the ellipse moving
    // across either semi-axis (R^2 for a circle).
    const Mat3 c =
        (pi * h * (a + h)) * s.y * s.y.transpose() + (pi * a * (a + h)) * s.z * s.z.transpose();
    const Kernels k = segment_kernels(s, r_b, floor);
    v.noalias() += k.source * sigma;
    v.noalias() += k.doublet * (c * air);
  }
  return v;
}

Mat36 bodies_onset(const std::vector<Body>& bodies, const Vec3& r_b) {
  Mat36 v = Mat36::Zero();
  for (const Body& b : bodies) v += body_onset(b, r_b);
  return v;
}

}  // namespace airplane
