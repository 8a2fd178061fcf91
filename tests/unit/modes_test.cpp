#include "airplane/flight/modes.hpp"

#include <gmock/gmock.h>

#include <limits>
#include <string>

#include "support/test_support.hpp"

namespace airplane::test {
namespace {
std::vector<Mode> modes_at(double dihedral, double* airspeed = nullptr) {
  const Airframe af = bundled_airframe("cessna150", dihedral);
  const State trimmed = trim(af, test_altitude_m).state;
  if (airspeed) *airspeed = trimmed.v_b.norm();
  return find_modes(af, linearize(af, trimmed));
}

// A linear model written by hand, about the bundled model's trim: uncoupled pairs of states
// whose eigenvalues are sigma +- i omega (A = [[s, -k w], [w / k, s]] on the pair (a, b); k
// makes a's share of the eigenvector k times b's).
struct HandModel {
  Airframe af = bundled_airframe();
  Linearization lin{
      trim(af, test_altitude_m).state, 1.0, LinearMatrix::Zero(), InputMatrix(), {}, 0.0};
  void pair(int a, int b, double sigma, double omega, double k) {
    lin.A(a, a) = sigma;
    lin.A(b, b) = sigma;
    lin.A(a, b) = -k * omega;
    lin.A(b, a) = omega / k;
  }
};
}  // namespace

TEST(Modes, TheFiveClassicModesAreNamedOnce) {
  const std::vector<Mode> m = modes_at(0.0);
  ASSERT_EQ(m.size(), 5u);  // 2 + 2 oscillations, 3 real roots: 8 eigenvalues
  const char* names[] = {"short_period", "phugoid", "roll", "dutch_roll", "spiral"};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(m[i].name, names[i]);
  EXPECT_TRUE(mode_named(m, "short_period")->oscillatory);
  EXPECT_TRUE(mode_named(m, "phugoid")->oscillatory);
  EXPECT_TRUE(mode_named(m, "dutch_roll")->oscillatory);
  EXPECT_FALSE(mode_named(m, "roll")->oscillatory);
  EXPECT_FALSE(mode_named(m, "spiral")->oscillatory);
}

TEST(Modes, EigenvectorsHoldWhatTheirNamesSay) {
  double V = 0.0;
  const std::vector<Mode> m = modes_at(0.0, &V);
  const auto mag = [](const Mode& mode, int k) { return std::abs(mode.eigenvector(k)); };
  // Longitudinal modes are purely longitudinal, lateral ones purely lateral.
  for (const char* lon : {"short_period", "phugoid"})
    EXPECT_LT(mode_named(m, lon)->lateral_share, 1e-9);
  for (const char* lat : {"roll", "dutch_roll", "spiral"})
    EXPECT_GT(mode_named(m, lat)->lateral_share, 1 - 1e-9);
  // Phugoid: speed and pitch; short period: angle of attack and pitch rate.
  const Mode& ph = *mode_named(m, "phugoid");
  EXPECT_GT(mag(ph, lin_u), 10 * mag(ph, lin_w));
  const Mode& sp = *mode_named(m, "short_period");
  EXPECT_GT(mag(sp, lin_w), 10 * mag(sp, lin_u));
  // Roll: roll rate; spiral: yaw rate and bank (r = (g/V) phi in a turn, eq. 4).
  const Mode& roll = *mode_named(m, "roll");
  EXPECT_GT(mag(roll, lin_p), 10 * mag(roll, lin_r));
  const Mode& sp_ = *mode_named(m, "spiral");
  EXPECT_GT(mag(sp_, lin_r), 5 * mag(sp_, lin_p));
  EXPECT_TRUE(near(mag(sp_, lin_r) / mag(sp_, lin_phi_n), units::g0 / V, 0.05));
  // Dutch roll: sideslip and yaw.
  const Mode& dr = *mode_named(m, "dutch_roll");
  EXPECT_GT(mag(dr, lin_v) / V, mag(dr, lin_phi_n));
}

// Known eigenvalues, known answers: lambda = -0.5 +- 1.2i has |lambda| = 1.3 (5-12-13),
// damping ratio 0.5 / 1.3, period 2 pi / 1.2 and time to half ln 2 / 0.5; lambda = 0.25 +- 3i
// doubles in ln 2 / 0.25 and has period 2 pi / 3 and |lambda| = sqrt(9.0625).
TEST(Modes, QuantitiesOfKnownEigenvalues) {
  HandModel h;
  h.pair(lin_w, lin_q, -0.5, 1.2, 1.0);        // short period
  h.pair(lin_u, lin_phi_e, 0.25, 3.0, 100.0);  // phugoid: speed
  const std::vector<Mode> m = find_modes(h.af, h.lin);
  const Mode* sp = mode_named(m, "short_period");
  const Mode* ph = mode_named(m, "phugoid");
  ASSERT_TRUE(sp && ph);
  EXPECT_TRUE(near(sp->eigenvalue.real(), -0.5, 1e-12));
  EXPECT_TRUE(near(sp->eigenvalue.imag(), 1.2, 1e-12));
  EXPECT_TRUE(near(sp->natural_frequency, 1.3, 1e-12));
  EXPECT_TRUE(near(sp->damping_ratio, 0.3846153846153846, 1e-12));
  EXPECT_TRUE(near(sp->period, 5.235987755982989, 1e-12));
  EXPECT_TRUE(near(sp->time_to_half, 1.3862943611198906, 1e-12));
  EXPECT_TRUE(std::isnan(sp->time_to_double));
  EXPECT_TRUE(sp->stable && sp->oscillatory);
  EXPECT_TRUE(near(ph->natural_frequency, 3.010398644698074, 1e-12));
  EXPECT_TRUE(near(ph->damping_ratio, -0.08304547985373997, 1e-12));
  EXPECT_TRUE(near(ph->period, 2.0943951023931953, 1e-12));
  EXPECT_TRUE(near(ph->time_to_double, 2.772588722239781, 1e-12));
  EXPECT_TRUE(std::isnan(ph->time_to_half));
  EXPECT_FALSE(ph->stable);
}

// Two lateral oscillations: the one richer in sideslip is the dutch roll, the other (roll
// rate and bank) the coupled roll_spiral, which comes after the classic five kinds.
TEST(Modes, ARollSpiralOscillationIsNamedAndOrderedAsItself) {
  HandModel h;
  h.pair(lin_w, lin_q, -2.0, 3.0, 1.0);
  h.pair(lin_u, lin_phi_e, -0.01, 0.2, 100.0);
  h.pair(lin_v, lin_r, -0.3, 2.0, 100.0);     // sideslip
  h.pair(lin_p, lin_phi_n, -0.05, 0.4, 1.0);  // roll rate and bank
  const std::vector<Mode> m = find_modes(h.af, h.lin);
  std::vector<std::string> names;
  for (const Mode& mode : m) names.push_back(mode.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"short_period", "phugoid", "dutch_roll", "roll_spiral"}));
}

// The note's Fig. 2-4: without dihedral the spiral diverges, with 8 deg it does not.
TEST(Modes, SpiralIsUnstableWithoutDihedralAndStableWithEight) {
  EXPECT_GT(spiral_eigenvalue(modes_at(0.0)), 0.0);
  EXPECT_LT(spiral_eigenvalue(modes_at(8.0)), 0.0);
  // Every other mode is stable at both.
  for (double g : {0.0, 8.0})
    for (const Mode& m : modes_at(g))
      if (m.name != "spiral") {
        EXPECT_TRUE(m.stable) << m.name << " at " << g;
      }
}

// Issue 23 item 7: a linearisation whose forces overflowed is a run-time failure that says
// so, never the eigenvalue solver's internal error.
TEST(Modes, ANonFiniteLinearisationIsARuntimeFailureThatSaysWhy) {
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    HandModel h;
    h.pair(0, 1, -1.0, 2.0, 1.0);
    h.lin.A(2, 3) = bad;
    std::string message;
    try {
      (void)find_modes(h.af, h.lin);
    } catch (const RuntimeFailure& e) {
      message = e.what();
    }
    EXPECT_THAT(message, ::testing::HasSubstr("the linearisation about the trim is not finite"))
        << bad;
  }
}

}  // namespace airplane::test
