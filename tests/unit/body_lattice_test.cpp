#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "airplane/aero/aero.hpp"
#include "airplane/aero/body.hpp"
#include "support/rectangular_wing.hpp"
#include "support/test_support.hpp"

namespace airplane::test {
namespace {

constexpr double pi = std::numbers::pi;

// A [[body]] from its stations and radii (m), the nose at the datum's x = x_nose on its axis.
std::string round_body(const std::vector<double>& s, const std::vector<double>& r, double x_nose) {
  return fmt::format(
      "\n[[body]]\nname = \"hull\"\nnose_m = [{}, 0, 0]\nlength_m = {:.17g}\nstation_m = "
      "[{:.17g}]\nradius_m = [{:.17g}]\n",
      x_nose, s.back(), fmt::join(s, ", "), fmt::join(r, ", "));
}

// A cylinder of radius R and length l (m) closed by a short cone at each end (0.1 l long),
// its stations `dx` apart, its middle at the datum origin.
std::string capped_cylinder(double R, double l, double dx) {
  std::vector<double> s, r;
  const int n = static_cast<int>(std::round(l / dx));
  for (int k = 0; k <= n; ++k) {
    const double x = l * k / n;
    s.push_back(x);
    r.push_back(R * std::min({1.0, x / (0.1 * l), (l - x) / (0.1 * l)}));
  }
  return round_body(s, r, 0.5 * l);
}

// The induced velocity of a body's line at r_b for the CG velocity v_b (no rotation).
Vec3 induced(const Body& b, const Vec3& r_b, const Vec3& v_b) {
  Eigen::Matrix<double, 6, 1> x;
  x << v_b, Vec3::Zero();
  return body_onset(b, r_b) * x;
}

TEST(BodyLattice, ACylindersDoubletsGiveTheCrossflowAboutACircle) {
  // Potential flow past a circle of radius R in the cross-flow W: the perturbation velocity
  // at r is W R^2/r^2 in size, R^2 (W/r^2 - 2 (W . r) r / r^4) (Katz & Plotkin sec. 3.11).
  // Mid-way along a cylinder 60 R long the line's field is the 2-D one to within its ends'
  // share, (R/30)^2 relative. No axial speed: the end cones' sources (at 40 m/s, 0.022 m/s
  // along x here) are the other test's.
  const double R = 0.5;
  const Airframe af = three_masses_and(capped_cylinder(R, 60.0 * R, 0.25 * R));
  const Body& b = af.bodies.at(0);
  for (const double w : {3.0, -2.0})
    for (const double r : {1.01 * R, 1.5 * R, 3.0 * R})
      for (const double theta : {0.0, 0.7, pi / 2.0, 2.5}) {
        // The CG moves with (0, 0, w) through still air: the air's cross-flow is -w along z.
        const Vec3 point(0.0, r * std::sin(theta), r * std::cos(theta));
        const Vec3 W(0.0, 0.0, -w);
        const Vec3 rho_hat = point / r;
        const Vec3 exact = R * R / (r * r) * (W - 2.0 * W.dot(rho_hat) * rho_hat);
        const Vec3 got = induced(b, point, Vec3(0.0, 0.0, w));
        EXPECT_NEAR((got - exact).norm(), 0.0, 2e-3 * std::abs(w)) << r << " " << theta;
        EXPECT_NEAR(got.norm(), std::abs(w) * R * R / (r * r), 2e-3 * std::abs(w));
      }
  // Sideslip: the same about the y axis.
  const Vec3 got = induced(b, Vec3(0.0, 0.0, -2.0 * R), Vec3(0.0, 5.0, 0.0));
  EXPECT_NEAR(got.y(), -5.0 * 0.25, 5e-3);
}

TEST(BodyLattice, InsideTheBodyTheAirMovesWithIt) {
  const double R = 0.5;
  const Airframe af = three_masses_and(capped_cylinder(R, 30.0 * R, 0.5 * R));
  const Body& b = af.bodies.at(0);
  const Vec3 v(40.0, 3.0, -2.0), omega(0.2, 0.1, -0.3), point(1.0, 0.2, -0.3);
  Eigen::Matrix<double, 6, 1> x;
  x << v, omega;
  const Vec3 got = body_onset(b, point) * x;
  // The cross-flow of the point's own velocity, v + omega x r, and nothing along the axis.
  const Vec3 own = v + omega.cross(point);
  EXPECT_NEAR(got.x(), 0.0, 1e-12);
  EXPECT_NEAR(got.y(), own.y(), 1e-12);
  EXPECT_NEAR(got.z(), own.z(), 1e-12);
}

// The closed form of a constant-strength line source from a to b at p (unit strength per unit
// length): v = [(1/d_b - 1/d_a) e + rho (xi/d_a - (xi - l)/d_b) / |rho|^2] / (4 pi), xi and
// rho the axial and radial parts of p - a, d_a and d_b the distances to the ends (the
// integral of the point source's r / (4 pi |r|^3) along the line).
Vec3 line_source(const Vec3& a, const Vec3& b, const Vec3& p) {
  const double l = (b - a).norm();
  const Vec3 e = (b - a) / l;
  const double xi = (p - a).dot(e);
  const Vec3 rho = p - a - xi * e;
  const double da = (p - a).norm(), db = (p - b).norm();
  return ((1.0 / db - 1.0 / da) * e + (xi / da - (xi - l) / db) / rho.squaredNorm() * rho) /
         (4.0 * pi);
}

TEST(BodyLattice, TheSourcesOfAParaboloidNoseAgainstTheClosedForm) {
  // A body whose section area grows linearly, S = pi k s, over its first 2 m (a paraboloid,
  // r = sqrt(k s)) and then falls linearly to 0 over 1 m: at the axial speed u its sources
  // are u pi k per unit length on the first part and -2 u pi k on the second, constant
  // strengths whose field is the closed form above.
  const double k = 0.08, u = 40.0;
  std::vector<double> s, r;
  for (int i = 0; i <= 40; ++i) s.push_back(2.0 * i / 40.0), r.push_back(std::sqrt(k * s.back()));
  for (int i = 1; i <= 20; ++i) {
    s.push_back(2.0 + i / 20.0);
    r.push_back(std::sqrt(k * 2.0 * (3.0 - s.back())));
  }
  const Airframe af = three_masses_and(round_body(s, r, 1.0));
  const Body& b = af.bodies.at(0);
  const Vec3 nose(1.0, 0.0, 0.0), joint(-1.0, 0.0, 0.0), tail(-2.0, 0.0, 0.0);
  for (const Vec3& p :
       {Vec3(0.0, 0.9, 0.0), Vec3(1.5, 0.2, -0.3), Vec3(-1.0, 0.0, 0.6), Vec3(-3.0, 0.5, 0.5)}) {
    const Vec3 exact =
        u * pi * k * (line_source(nose, joint, p) - 2.0 * line_source(joint, tail, p));
    const Vec3 got = induced(b, p, Vec3(u, 0.0, 0.0));
    EXPECT_NEAR((got - exact).norm(), 0.0, 1e-6 * exact.norm()) << p.transpose();
    EXPECT_GT(exact.norm(), 0.1);
  }
}

TEST(BodyLattice, TheBodyAloneLoadsStayItsOwn) {
  // The lattice's field changes the surfaces' loads only: a body with no surface has the
  // same wrench with either aerodynamics.
  const std::string body = capped_cylinder(0.5, 8.0, 0.5);
  const Airframe strip = three_masses_and(body);
  const Airframe lattice = inline_airframe("[model]\naerodynamics = \"vortex-lattice\"\n" +
                                           std::string(three_point_masses) + body);
  const Vec3 v(40.0, 3.0, 2.0), w(0.1, 0.05, -0.1);
  const Wrench a = aero_wrench(strip, v, w, 1.2), c = aero_wrench(lattice, v, w, 1.2);
  EXPECT_TRUE(near_all(a.F_b, c.F_b, 1e-12, 1e-12));
  EXPECT_TRUE(near_all(a.M_b, c.M_b, 1e-12, 1e-12));
}

// A rectangular wing of span 10 m and area 12.5 m^2 (A = 8) with its root quarter chord at
// height z (m, below the datum), 40 equal lattice strips a side, with or without a capped
// cylinder of diameter D along the datum's x axis, in the vortex lattice.
Airframe wing_and_body(double z, double D, bool body) {
  const std::string wing =
      "[model]\naerodynamics = \"vortex-lattice\"\n" +
      rectangular_wing(z, "lattice_strips = 40\nlattice_spacing = \"equal\"\n");
  return inline_airframe(wing + std::string(three_point_masses) +
                         (body ? capped_cylinder(0.5 * D, 8.0, 0.25) : std::string()));
}

// C_l_beta (per rad) at alpha = 4 deg, by central differences of +-1 deg.
double cl_beta(const Airframe& af) {
  const double V = 40.0, rho = 1.2, alpha = 4.0 * pi / 180.0, h = pi / 180.0;
  const auto roll = [&](double beta) {
    const Vec3 v(V * std::cos(alpha) * std::cos(beta), V * std::sin(beta),
                 V * std::sin(alpha) * std::cos(beta));
    return aero_wrench(af, v, Vec3::Zero(), rho).M_b.x();
  };
  return (roll(h) - roll(-h)) / (2.0 * h) / (0.5 * rho * V * V * 12.5 * 10.0);
}

TEST(BodyLattice, TheWingBodyDihedralEffectFollowsDatcomsTrend) {
  // DATCOM 5.1.2.1: Delta C_l_beta = 1.2 sqrt(A) (z_w / b) (2 D / b), z_w the root's height
  // below the body's axis: a high wing stabilising (< 0), a low wing destabilising, a mid
  // wing none. The lattice's coupling (with the body minus without; the body's own loads act
  // on its axis through the CG, so roll nothing) against it within 30 % at z_w = +-D/4 and
  // +-D/2, and the mid wing's under 5 % of the high wing's. Measured (40 strips a side):
  // ratios 0.72 (D = 1.6, z_w = -D/2) ... 1.08, the mid wing's 0.0001 ... 0.0012.
  for (const double D : {0.8, 1.2, 1.6}) {
    const double full = 1.2 * std::sqrt(8.0) * (0.5 * D / 10.0) * (2.0 * D / 10.0);
    for (const double zw : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
      const double z = 0.5 * D * zw;
      const double got = cl_beta(wing_and_body(z, D, true)) - cl_beta(wing_and_body(z, D, false));
      const double datcom = zw * full;
      if (zw == 0.0) {
        EXPECT_LT(std::abs(got), 0.05 * full) << D;
      } else {
        EXPECT_EQ(got > 0.0, zw > 0.0) << D << " " << zw;  // low wing destabilising
        EXPECT_NEAR(got / datcom, 1.0, 0.3) << D << " " << zw;
      }
    }
  }
}

}  // namespace
}  // namespace airplane::test
