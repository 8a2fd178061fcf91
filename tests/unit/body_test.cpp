#include "airplane/aero/body.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "airplane/aero/aero.hpp"
#include "airplane/io/model_file.hpp"
#include "support/rectangular_wing.hpp"
#include "support/test_support.hpp"

namespace airplane::test {
namespace {

constexpr double pi = std::numbers::pi;

// An ellipsoid of revolution of length l and diameter d as [[body]] with n + 1 cosine-spaced
// stations (exact radii at the stations), its nose `x_nose` ahead of the CG's datum origin.
std::string ellipsoid_body(double l, double d, int n, double x_nose, double z = 0.0) {
  std::string stations, radii;
  for (int k = 0; k <= n; ++k) {
    const double t = pi * k / n;
    const double s = 0.5 * l * (1.0 - std::cos(t));
    const double r = k == 0 || k == n ? 0.0 : 0.5 * d * std::sin(t);
    stations += fmt::format("{}{:.17g}", k ? ", " : "", s);
    radii += fmt::format("{}{:.17g}", k ? ", " : "", r);
  }
  return fmt::format(
      "\n[[body]]\nname = \"hull\"\nnose_m = [{}, 0, {}]\nlength_m = {}\nstation_m = [{}]\n"
      "radius_m = [{}]\n",
      x_nose, z, l, stations, radii);
}

// The three point masses (CG at the datum origin) and the body alone: no surfaces.
Airframe body_alone(double l, double d, int n, double x_nose) {
  return three_masses_and(ellipsoid_body(l, d, n, x_nose));
}

TEST(Body, LambFactorsOfProlateEllipsoids) {
  // Lamb sec. 373's values as Munk tabulates them (k1 axial, k2 transverse).
  EXPECT_NEAR(ellipsoid_apparent_mass(1.0).k1, 0.5, 1e-12);
  EXPECT_NEAR(ellipsoid_apparent_mass(1.0).k2, 0.5, 1e-12);
  const ApparentMassFactors f4 = ellipsoid_apparent_mass(4.0);
  EXPECT_NEAR(f4.k1, 0.082, 0.001);
  EXPECT_NEAR(f4.k2, 0.860, 0.001);
  const ApparentMassFactors f10 = ellipsoid_apparent_mass(10.0);
  EXPECT_NEAR(f10.k1, 0.021, 0.001);
  EXPECT_NEAR(f10.k2, 0.960, 0.001);
  // Towards a slender body k2 -> 1, k1 -> 0.
  EXPECT_GT(ellipsoid_apparent_mass(100.0).k2 - ellipsoid_apparent_mass(100.0).k1, 0.998);
}

TEST(Body, MunkMomentOfAnEllipsoidInPitchAndYaw) {
  const double l = 6.0, d = 1.0, rho = 1.1, V = 40.0;
  const Airframe af = body_alone(l, d, 400, 2.0);
  ASSERT_EQ(af.bodies.size(), 1u);
  const Body& b = af.bodies[0];
  const double k = ellipsoid_apparent_mass(l / d).k2 - ellipsoid_apparent_mass(l / d).k1;
  const double volume = pi / 6.0 * l * d * d;
  EXPECT_NEAR(b.munk_factor, k, 1e-12);
  EXPECT_NEAR(b.volume / volume, 1.0, 1e-3);  // piecewise-linear radii between the stations
  for (const double angle : {0.1, 0.5, 1.2}) {
    // Pitch: nose up, destabilising, M = rho V^2 Vol (k2 - k1) sin(alpha) cos(alpha) (exact
    // potential flow about an ellipsoid), and no net force.
    const Vec3 v_pitch(V * std::cos(angle), 0.0, V * std::sin(angle));
    const Wrench p = body_loads(b, v_pitch, Vec3::Zero(), rho).potential;
    const double munk = rho * V * V * volume * k * std::sin(angle) * std::cos(angle);
    EXPECT_TRUE(near(p.M_b.y(), munk, 1e-4, 0.0)) << angle;
    EXPECT_NEAR(p.F_b.norm(), 0.0, 1e-9 * munk);
    EXPECT_NEAR(p.M_b.x(), 0.0, 1e-9 * munk);
    EXPECT_NEAR(p.M_b.z(), 0.0, 1e-9 * munk);
    // Yaw: sideslip to the right turns the nose left (C_n_beta < 0), the same size; no net
    // side force from a closed body.
    const Vec3 v_yaw(V * std::cos(angle), V * std::sin(angle), 0.0);
    const Wrench y = body_loads(b, v_yaw, Vec3::Zero(), rho).potential;
    EXPECT_TRUE(near(y.M_b.z(), -munk, 1e-4, 0.0)) << angle;
    EXPECT_NEAR(y.F_b.norm(), 0.0, 1e-9 * munk);
  }
}

TEST(Body, PotentialLoadsOfAPitchingClosedBodyHaveNoNetForce) {
  const Airframe af = body_alone(6.0, 1.0, 80, 2.0);
  const Wrench w =
      body_loads(af.bodies[0], Vec3(40.0, 1.0, 2.0), Vec3(0.0, 0.3, -0.2), 1.2).potential;
  EXPECT_NEAR(w.F_b.norm(), 0.0, 1e-9);
  EXPECT_GT(std::abs(w.M_b.y()), 1.0);
}

TEST(Body, CrossflowGrowsWithTheSquareOfTheCrossflowAndOpposesIt) {
  const Airframe af = body_alone(6.0, 1.0, 200, 3.0);
  const Body& b = af.bodies[0];
  const double rho = 1.2, V = 30.0;
  const Wrench at_zero = body_loads(b, Vec3(V, 0.0, 0.0), Vec3::Zero(), rho).crossflow;
  EXPECT_EQ(at_zero.F_b.norm(), 0.0);
  // At 90 deg: the whole body in crossflow, -eta c_dc q A_plan with A_plan = pi l d / 4.
  const Wrench side = body_loads(b, Vec3(0.0, V, 0.0), Vec3::Zero(), rho).crossflow;
  const double expected = -b.eta * crossflow_cd * 0.5 * rho * V * V * pi * 6.0 * 1.0 / 4.0;
  EXPECT_TRUE(near(side.F_b.y(), expected, 1e-3, 0.0));
  EXPECT_NEAR(b.eta, crossflow_eta(6.0), 1e-12);
}

TEST(Body, FrictionDragAlongTheFlowAtItsCentroid) {
  const Airframe af = body_alone(6.0, 1.0, 200, 3.0);
  const Body& b = af.bodies[0];
  const double rho = 1.2, V = 50.0;
  const Wrench f = body_loads(b, Vec3(V, 0.0, 0.0), Vec3::Zero(), rho).friction;
  // C_f at the body's one Reynolds number: 50 m/s at sea level over its 6 m.
  const double cf = 0.455 / std::pow(std::log10(1.225 * 50.0 * 6.0 / 1.7894e-5), 2.58);
  EXPECT_NEAR(body_skin_friction(b), cf, 1e-15);
  const double ff = 1.0 + 60.0 / 216.0 + 6.0 / 400.0;
  // The wetted area of a prolate spheroid, 2 pi b^2 (1 + a / (b e) asin e).
  const double a = 3.0, c = 0.5, e = std::sqrt(1.0 - c * c / (a * a));
  const double s_wet = 2.0 * pi * c * c * (1.0 + a / (c * e) * std::asin(e));
  EXPECT_TRUE(near(b.wetted_area, s_wet, 2e-3, 0.0));
  EXPECT_TRUE(near(f.F_b.x(), -0.5 * rho * V * V * b.wetted_area * cf * ff, 1e-12, 0.0));
  EXPECT_EQ(f.F_b.y(), 0.0);
}

// A rectangular wing of 10 m span and 12.5 m^2 whose root is at height z (m, below the datum).
std::string wing_at(double z) { return rectangular_wing(z, "strips = 4\n"); }

// That wing at height z through an 8 m ellipsoid of diameter d along the datum's x axis: DATCOM's
// Delta C_l_beta = 1.2 sqrt(A) (z_w / b) (2 D / b), positive (destabilising) for a low wing.
Airframe winged_body(double z, double d) {
  return three_masses_and(wing_at(z) + ellipsoid_body(8.0, d, 60, 3.0));
}

TEST(Body, WingBodyRollDueToSideslipFollowsDatcom) {
  for (const double d : {0.8, 1.4})
    for (const double z : {-0.3, 0.0, 0.3}) {
      const Airframe af = winged_body(z, d);
      const Body& b = af.bodies[0];
      // The equivalent diameter at the wing root, 3 m aft of the nose of the 8 m ellipsoid.
      const double D = d * std::sqrt(1.0 - std::pow(1.0 - 2.0 * 3.0 / 8.0, 2.0));
      EXPECT_NEAR(b.wing_diameter, D, 0.01 * d);
      const double clb = 1.2 * std::sqrt(8.0) * (z / 10.0) * (2.0 * b.wing_diameter / 10.0);
      EXPECT_NEAR(b.wing_body_clb, clb, 1e-12);
      // Its rolling moment at 5 deg of sideslip: q S b Delta C_l_beta sin(beta).
      const double V = 40.0, beta = 5.0 * pi / 180.0, rho = 1.2;
      const Wrench w =
          body_loads(b, Vec3(V * std::cos(beta), V * std::sin(beta), 0.0), Vec3::Zero(), rho)
              .wing_body;
      EXPECT_NEAR(w.M_b.x(), 0.5 * rho * V * V * 12.5 * 10.0 * clb * std::sin(beta), 1e-9);
      if (z > 0.0) {
        EXPECT_GT(b.wing_body_clb, 0.0);  // low wing: destabilising
      } else if (z < 0.0) {
        EXPECT_LT(b.wing_body_clb, 0.0);  // high wing: stabilising
      } else {
        EXPECT_EQ(b.wing_body_clb, 0.0);
      }
    }
}

TEST(Body, TheFrontDoorAddsTheBodyToEitherAerodynamics) {
  // The airframe's loads are its surfaces' stage plus the body's own; with strip theory the
  // surfaces' stage is the bare airframe's, with the lattice it feels the body (its sources
  // and doublets, body_lattice_test.cpp) and its DATCOM term is left out.
  for (const char* aero : {"strip", "vortex-lattice"}) {
    const std::string model = fmt::format("[model]\naerodynamics = \"{}\"\n", aero);
    const std::string text = model + std::string(three_point_masses) + wing_at(0.3);
    const Airframe with = inline_airframe(text + ellipsoid_body(8.0, 1.0, 40, 3.0));
    const Airframe bare = inline_airframe(text);
    const bool lattice = std::string(aero) != "strip";
    EXPECT_EQ(with.bodies[0].in_lattice, lattice);
    const Vec3 v(40.0, 3.0, 2.0), w(0.1, 0.05, -0.1);
    const Wrench total = aero_wrench(with, v, w, 1.2);
    const Wrench surfaces = with.body_free_aero(with, v, w, 1.2, Controls{});
    const Wrench body = body_wrench(with.bodies[0], v, w, 1.2);
    EXPECT_TRUE(near_all(Vec3(total.F_b - surfaces.F_b), body.F_b, 1e-9, 1e-9)) << aero;
    EXPECT_TRUE(near_all(Vec3(total.M_b - surfaces.M_b), body.M_b, 1e-9, 1e-9)) << aero;
    const Wrench alone = aero_wrench(bare, v, w, 1.2);
    const Wrench datcom = body_loads(with.bodies[0], v, w, 1.2).wing_body;
    if (lattice) {
      EXPECT_EQ(datcom.M_b.norm(), 0.0);
      EXPECT_GT((surfaces.M_b - alone.M_b).norm(), 1e-3 * alone.M_b.norm());
    } else {
      EXPECT_GT(datcom.M_b.norm(), 0.0);
      EXPECT_TRUE(near_all(surfaces.M_b, alone.M_b, 1e-12, 1e-12));
    }
  }
}

TEST(Body, AnAvlBodyFileScaledToTheLength) {
  // An AVL BFILE: the side view of a round 2:0.5 ellipsoid from its tail over the top to the
  // nose and back underneath, centred 0.3 above the file's x axis; scaled to 4 m long.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / fmt::format("body_test_{}", ::getpid());
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "pod.dat");
    f << "pod\n";
    for (int k = 0; k <= 80; ++k) {
      const double t = 2.0 * pi * k / 80.0;  // from the tail (x = 2) over the top
      f << fmt::format("{:.17g} {:.17g}\n", 1.0 + std::cos(t), 0.3 + 0.25 * std::sin(t));
    }
  }
  const AirframeSpec spec = parse_model(std::string(three_point_masses) + R"(
[[body]]
name = "pod"
nose_m = [2, 0, 0.5]
length_m = 4
bfil = "pod.dat"
)",
                                        "inline.toml", dir);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(spec.bodies.size(), 1u);
  const BodySpec& b = spec.bodies[0];
  EXPECT_EQ(b.stations.front(), 0.0);
  EXPECT_EQ(b.stations.back(), 4.0);
  // Twice the file's size: a 4 m by 1 m ellipsoid on the nose's line (the file's centre line
  // is level).
  double largest = 0.0;
  for (std::size_t i = 0; i < b.stations.size(); ++i) {
    largest = std::max(largest, b.width[i]);
    EXPECT_NEAR(b.width[i], b.height[i], 1e-15);
    EXPECT_NEAR(b.center_z[i], 0.0, 1e-12);
  }
  EXPECT_NEAR(largest, 1.0, 1e-3);
  const Airframe af = compile(spec);
  EXPECT_NEAR(af.bodies[0].volume / (pi / 6.0 * 4.0), 1.0, 0.01);
  EXPECT_NEAR(af.bodies[0].r_cg_b.front().z(), 0.5, 1e-12);
}

TEST(Body, BadTablesAreReportedAtTheBody) {
  // The tables of a body "f" 4 m long, and what the message must say.
  const std::pair<const char*, const char*> cases[] = {
      {"station_m = [0, 2, 3]\nradius_m = [0, 0.5, 0]",
       "body 'f': stations: expected them from 0 (the nose) to the length 4 m"},
      {"station_m = [0, 2, 4]\nwidth_m = [0, 0.5, 0]",
       "expected the cross-sections as exactly one of"},
      {"station_m = [0, 2, 4]\nradius_m = [0, 0.5]",
       "expected width, height (and center_z) tables of 3 values"},
      {"station_m = [0, 3, 2, 4]\nradius_m = [0, 0.5, 0.5, 0]",
       "stations: expected increasing values, found 2 after 3 m"},
  };
  for (const auto& [tables, expected] : cases) {
    const std::string e = input_error_of([&] {
      three_masses_and(
          fmt::format("[[body]]\nname = \"f\"\nnose_m = [1, 0, 0]\nlength_m = 4\n{}\n", tables));
    });
    EXPECT_NE(e.find("inline.toml"), std::string::npos) << e;
    EXPECT_NE(e.find(expected), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace airplane::test
