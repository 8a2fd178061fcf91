#include "airplane/trim.hpp"

#include <gmock/gmock.h>

#include <cmath>
#include <limits>

#include "support/test_support.hpp"

namespace airplane::test {
using ::testing::HasSubstr;

namespace {
std::string trim_failure(const Airframe& af) {
  try {
    trim(af, test_altitude_m);
  } catch (const RuntimeFailure& e) {
    return e.what();
  }
  return "";
}

// The bundled model with its wing moved to another station (CG moves relative to the wing).
Airframe with_wing_at(double x_ft) {
  const AirframeSpec s = bundled();
  return compile(edited(s, resolve_overrides(s, {{"surface.wing.root_ft[0]", x_ft, "test"}})));
}
}  // namespace

TEST(Trim, BalancesForcesAndMoments) {
  for (double dihedral : {0.0, 4.0, 8.0}) {
    const Airframe af = bundled_airframe("cessna150", dihedral);
    const TrimResult t = trim(af, test_altitude_m);
    EXPECT_LT(t.residual, 1e-12) << dihedral;
    const Wrench w = total_wrench(af, t.state);
    EXPECT_LT(w.F_b.norm(), 1e-9 * af.mass * units::g0);
    EXPECT_TRUE(near(t.theta, t.alpha + t.gamma, 1e-15));
    EXPECT_LT(t.gamma, 0.0);     // power off: it descends
    EXPECT_LT(t.cm_alpha, 0.0);  // statically stable
    EXPECT_GT(t.static_margin, 0.0);
  }
}

TEST(Trim, PitchingMomentVanishesAtTheTrimAngle) {
  const Airframe af = bundled_airframe();
  const TrimResult t = trim(af, test_altitude_m);
  EXPECT_TRUE(near(pitching_moment_coefficient(af, t.alpha), 0.0, 0.0, 1e-14));
  EXPECT_GT(pitching_moment_coefficient(af, t.alpha - 0.01), 0.0);
  EXPECT_LT(pitching_moment_coefficient(af, t.alpha + 0.01), 0.0);
}

// trim() scans outwards from 0 deg and stops at the first qualifying root: its angle is, to
// the bit, the one a scan of the whole range from -89 deg finds (the same 0.25 deg grid and
// Brent brackets; the stable, positive-lift root nearest 0 deg), for both aerodynamics.
TEST(Trim, TheOutwardScanFindsTheRootOfTheWholeRange) {
  for (const char* name : {"cessna150", "cessna150-elliptic", "cessna150-triangular"})
    for (AeroModel model : {AeroModel::strip, AeroModel::vortex_lattice}) {
      AirframeSpec spec = bundled(name);
      spec.aerodynamics = model;
      const Airframe af = compile(spec);
      const auto cm = [&](double a) { return pitching_moment_coefficient(af, a); };
      const auto lift = [&](double a) {
        const Wrench w = aero_wrench(af, Vec3(std::cos(a), 0.0, std::sin(a)), Vec3::Zero(), 2.0);
        return w.F_b.x() * std::sin(a) - w.F_b.z() * std::cos(a);
      };
      const double deg = units::deg, step = 0.25 * deg, lo = -89.0 * deg;
      double best = std::numeric_limits<double>::quiet_NaN();
      double a0 = lo, c0 = cm(a0);
      for (int i = 1; i <= 712; ++i) {
        const double a1 = lo + i * step, c1 = cm(a1);
        if ((c0 > 0.0) != (c1 > 0.0)) {
          const double a = find_root(cm, a0, a1, c0, c1);
          if (c1 < c0 && lift(a) > 0.0 && !(std::abs(a) >= std::abs(best))) best = a;
        }
        a0 = a1;
        c0 = c1;
      }
      EXPECT_EQ(trim(af, test_altitude_m).alpha, best) << name << " " << to_string(model);
    }
}

TEST(Trim, CalibratedAirspeedHardlyDependsOnAltitude) {
  const Airframe af = bundled_airframe();
  const TrimResult low = trim(af, 0.0), high = trim(af, 3000.0);
  EXPECT_TRUE(near(low.alpha, high.alpha, 1e-12));
  EXPECT_TRUE(near(low.eas, high.eas, 1e-9));  // same dynamic pressure
  EXPECT_TRUE(near(low.cas, high.cas, 2e-3));  // compressibility only
  EXPECT_GT(high.tas, low.tas * 1.1);
}

// The environment sets the weight and the air: twice the gravity needs twice the dynamic
// pressure at the same angle of attack; a given density sets the true airspeed from it.
TEST(Trim, TakesGravityAndDensityFromTheEnvironment) {
  const Airframe af = bundled_airframe();
  const TrimResult standard = trim(af, test_altitude_m);
  Environment heavy;
  heavy.g = 2.0 * units::g0;
  const TrimResult h = trim(af, test_altitude_m, heavy);
  EXPECT_TRUE(near(h.alpha, standard.alpha, 1e-14));
  EXPECT_TRUE(near(h.q, 2.0 * standard.q, 1e-12));
  EXPECT_TRUE(near(h.tas, std::sqrt(2.0) * standard.tas, 1e-12));
  EXPECT_LT(h.residual, 1e-12);  // balanced in its own gravity
  // Balanced in the environment it was trimmed in, not in the standard one.
  EXPECT_GT(total_wrench(af, h.state).F_b.norm(), 0.1 * af.mass * units::g0);
  EXPECT_LT(total_wrench(af, h.state, heavy).F_b.norm(), 1e-9 * af.mass * units::g0);

  Environment sea;
  sea.density = 1.225;
  const TrimResult s = trim(af, test_altitude_m, sea);
  EXPECT_TRUE(near(s.q, standard.q, 1e-12));
  EXPECT_TRUE(near(s.tas, std::sqrt(2.0 * s.q / 1.225), 1e-14));
  EXPECT_LT(s.tas, standard.tas);  // denser than at the test altitude
  EXPECT_LT(s.residual, 1e-12);

  Environment none;
  none.g = 0.0;
  EXPECT_THROW(trim(af, test_altitude_m, none), RuntimeFailure);
}

// Outside the atmosphere model the library says so with its own error, a RuntimeFailure.
TEST(Trim, AnAltitudeOutsideTheAtmosphereIsARuntimeFailure) {
  const Airframe af = bundled_airframe();
  EXPECT_THROW(trim(af, 90000.0), OutsideAtmosphere);
  try {
    trim(af, std::nan(""));
    ADD_FAILURE() << "no error";
  } catch (const RuntimeFailure& e) {
    EXPECT_THAT(e.what(), HasSubstr("outside the US Standard Atmosphere"));
  }
}

TEST(Trim, SideslipTurnsTheVelocityAtTheSameSpeed) {
  const TrimResult t = trim(bundled_airframe(), test_altitude_m);
  const State x = with_sideslip(t, 1.0 * units::deg);
  const AirData a = air_data(x.v_b);
  EXPECT_TRUE(near(a.tas, t.tas, 1e-14));
  EXPECT_TRUE(near(a.beta, 1.0 * units::deg, 1e-12));
  EXPECT_TRUE(near(a.alpha, t.alpha, 1e-12));
  EXPECT_EQ(x.q_nb.coeffs(), t.state.q_nb.coeffs());
}

TEST(Trim, SaysWhyWhenNoGlideExists) {
  // No panels.
  EXPECT_THAT(
      trim_failure(inline_airframe("[[mass]]\nname=\"a\"\nmass_kg=1\nposition_m=[1,0,0]\n"
                                   "[[mass]]\nname=\"b\"\nmass_kg=1\nposition_m=[0,1,0]\n"
                                   "[[mass]]\nname=\"c\"\nmass_kg=1\nposition_m=[0,0,1]\n")),
      HasSubstr("no aerodynamic panels"));
  // The wing far forward of the CG: the CG is then far aft of the neutral point.
  EXPECT_THAT(trim_failure(with_wing_at(8.0)), HasSubstr("the CG lies aft of the neutral point"));
}

}  // namespace airplane::test
