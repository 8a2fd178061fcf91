// Pilot inputs in flight (docs/inputs.md): applied at their times, the result independent of
// where the steps fall, and the flight-test responses they are for: an elevator doublet
// excites the short period at the linearisation's eigenvalue, a bank release shows the spiral
// mode (diverging without dihedral, converging with 8 deg).

#include <gmock/gmock.h>

#include <Eigen/Eigenvalues>
#include <complex>
#include <vector>

#include "support/test_support.hpp"

namespace airplane::test {
namespace {
constexpr double deg = units::deg;

InputSpec input(std::string control, InputShape shape, double start, double duration,
                double amplitude_deg) {
  InputSpec in;
  in.control = std::move(control);
  in.shape = shape;
  in.start = start;
  in.duration = duration;
  in.amplitude = amplitude_deg * deg;
  return in;
}

// The glide of cessna150-controls with the density held at the trim's, so that the trim is an
// exact equilibrium (no drift before an input).
struct Steady {
  Airframe af = bundled_airframe("cessna150-controls");
  Environment env;
  TrimResult trim;
  Steady() {
    env.density = standard_atmosphere(test_altitude_m).density_kg_m3;
    trim = airplane::trim(af, test_altitude_m, env);
  }
};

struct Sample {
  double t;
  State x;
};

std::vector<Sample> flown(const Airframe& af, const State& x0, FlightOptions o,
                          const ControlSchedule* s, FlightResult* result = nullptr) {
  o.schedule = s;
  std::vector<Sample> out;
  const FlightResult r = fly(af, x0, o, [&](double t, const State& x) { out.push_back({t, x}); });
  EXPECT_TRUE(r.ok()) << r.message;
  if (result) *result = r;
  return out;
}

// The eigenvalues of the linear recurrence y_k = a_1 y_(k-1) + ... + a_p y_(k-p) fitted to the
// samples y (interval dt) by least squares (Prony's method): s = ln(z) / dt for the roots z of
// z^p - a_1 z^(p-1) - ... - a_p.
std::vector<std::complex<double>> prony(const std::vector<double>& y, int p, double dt) {
  const Eigen::Index n = static_cast<Eigen::Index>(y.size()) - p;
  Eigen::MatrixXd A(n, p);
  Eigen::VectorXd b(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    for (int j = 0; j < p; ++j) A(k, j) = y[static_cast<std::size_t>(k + p - 1 - j)];
    b(k) = y[static_cast<std::size_t>(k + p)];
  }
  const Eigen::VectorXd a = A.colPivHouseholderQr().solve(b);
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(p, p);
  companion.row(0) = a.transpose();
  for (int i = 1; i < p; ++i) companion(i, i - 1) = 1.0;
  std::vector<std::complex<double>> s;
  const Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(companion).eigenvalues();
  for (const std::complex<double>& zi : z) s.push_back(std::log(zi) / dt);
  return s;
}

}  // namespace

// An elevator step at a time between two steps of the grid: the pitch rate stays zero up to
// it and is not zero right after it, for the note's scheme and RK4; the step of the grid
// around it is split there (one step more).
TEST(PilotInputs, AStepActsExactlyFromItsTime) {
  const Steady s;
  const ControlSchedule schedule =
      compile_schedule(s.af, {input("elevator", InputShape::step, 0.505, 0.0, -1.0)});
  for (Method m : {Method::euler, Method::rk4}) {
    FlightOptions o;
    o.method = m;
    o.dt = 0.01;
    o.duration = 1.0;
    o.environment = s.env;
    FlightResult r;
    const auto h = flown(s.af, s.trim.state, o, &schedule, &r);
    EXPECT_EQ(r.steps, 101) << to_string(m);
    for (const Sample& x : h) {
      if (x.t < 0.505)
        EXPECT_LT(std::abs(x.x.omega_b.y()), 1e-12) << to_string(m) << " at " << x.t;
      else
        EXPECT_GT(x.x.omega_b.y(), 1e-4) << to_string(m) << " at " << x.t;  // nose up
    }
  }
}

// Around the breakpoints of a doublet, none of them on any grid of steps: RK4's errors are
// those of the same doublet with its breakpoints on the grid (within a factor 2) and fall with
// the step as a high-order method's do; without the split (the breakpoints removed from the
// schedule, so that a step straddles each jump) the error is 10^5 times larger. The adaptive
// method lands on the breakpoints too and meets its tolerance.
TEST(PilotInputs, ResultsDoNotDependOnWhereTheStepsFall) {
  const Steady s;
  const ControlSchedule off_grid =
      compile_schedule(s.af, {input("elevator", InputShape::doublet, 0.503, 0.6, 2.0)});
  const ControlSchedule on_grid =
      compile_schedule(s.af, {input("elevator", InputShape::doublet, 0.5, 0.6, 2.0)});
  ControlSchedule unsplit = off_grid;
  unsplit.breakpoints.clear();
  const auto q_end = [&](double dt, const ControlSchedule& c, Method m = Method::rk4) {
    FlightOptions o;
    o.method = m;
    o.dt = dt;
    o.duration = 2.0;
    o.environment = s.env;
    o.tolerance = {1e-11, 1e-11};
    return flown(s.af, s.trim.state, o, &c).back().x.omega_b.y();
  };
  const double ref = q_end(0.0005, off_grid), ref_on = q_end(0.0005, on_grid);
  std::vector<double> errors;
  for (double dt : {0.02, 0.01, 0.005}) {
    const double e = std::abs(q_end(dt, off_grid) - ref);
    const double e_on = std::abs(q_end(dt, on_grid) - ref_on);
    std::printf("dt %g: q(2 s) error %.3g rad/s (breakpoints on the grid: %.3g)\n", dt, e, e_on);
    EXPECT_LT(e, 2.0 * e_on) << dt;
    if (!errors.empty()) {
      EXPECT_LT(e, errors.back() / 8.0) << dt;
    }
    errors.push_back(e);
  }
  const double u = std::abs(q_end(0.01, unsplit) - ref);
  std::printf("dt 0.01 without the split: error %.3g rad/s (q(2 s) = %.6g rad/s)\n", u, ref);
  EXPECT_LT(errors[1], 1e-4 * u);
  const double d = std::abs(q_end(0.01, off_grid, Method::dopri5) - ref);
  std::printf("dopri5, rtol = atol = 1e-11: error %.3g rad/s\n", d);
  EXPECT_LT(d, 1e-9);
}

// The short period from an elevator doublet: the free pitch-rate response after it (2 ... 3.5 s,
// before the phugoid matters), fitted by Prony's method, has the eigenvalue of the linearised
// model's short-period mode (airplane modes cessna150-controls). The response is not quite
// linear: the frequency rises with the amplitude (the airfoil table's lift curve is not straight
// over the angle of attack the doublet sweeps), 2 % for the 2 deg of
// examples/elevator-doublet.toml, 0.3 % for a quarter of a degree.
TEST(PilotInputs, AnElevatorDoubletExcitesTheShortPeriod) {
  const Steady s;
  const std::vector<Mode> modes = find_modes(s.af, linearize(s.af, s.trim.state, s.env));
  const Mode* sp = mode_named(modes, "short_period");
  ASSERT_NE(sp, nullptr);
  for (const auto& [amplitude, tolerance] : {std::pair{2.0, 0.03}, std::pair{0.25, 0.005}}) {
    const ControlSchedule schedule =
        compile_schedule(s.af, {input("elevator", InputShape::doublet, 1.0, 1.0, amplitude)});
    FlightOptions o;
    o.method = Method::rk4;
    o.dt = 0.005;
    o.duration = 3.5;
    o.environment = s.env;
    std::vector<double> q;
    for (const Sample& x : flown(s.af, s.trim.state, o, &schedule))
      if (x.t > 2.0 + 1e-9) q.push_back(x.x.omega_b.y());
    // The oscillatory root of the fit (the other is the slow rest of the response).
    std::complex<double> fitted;
    for (const auto& l : prony(q, 3, o.dt))
      if (l.imag() > fitted.imag()) fitted = l;
    std::printf(
        "short period: linear %.5g %+.5gi (%.5g rad/s, zeta %.4g); %g deg doublet %.5g "
        "%+.5gi (%.5g rad/s, zeta %.4g)\n",
        sp->eigenvalue.real(), sp->eigenvalue.imag(), sp->natural_frequency, sp->damping_ratio,
        amplitude, fitted.real(), fitted.imag(), std::abs(fitted),
        -fitted.real() / std::abs(fitted));
    EXPECT_TRUE(near(std::abs(fitted), sp->natural_frequency, tolerance)) << amplitude;
    EXPECT_TRUE(near(-fitted.real() / std::abs(fitted), sp->damping_ratio, tolerance)) << amplitude;
  }
}

// The spiral check: trimmed, banked 15 deg about the wind axis and released hands off. Without
// dihedral the bank grows (the spiral diverges), with 8 deg it decays. The bank's history after
// the roll and dutch roll have died away (5 ... 60 s), fitted by Prony's method (the spiral's
// root and the phugoid's pair, which the tilted lift excites), gives the spiral eigenvalue of
// the linearised model: within 2 % with 8 deg of dihedral, where the bank stays small; without,
// where it grows to 40 deg in a minute, the fit is made from a 2 deg bank (within 5 %: it still
// grows to 11 deg).
TEST(PilotInputs, ABankReleaseShowsTheSpiral) {
  for (double dihedral : {0.0, 8.0}) {
    const Airframe af = bundled_airframe("cessna150-controls", dihedral);
    const TrimResult t = trim(af, test_altitude_m);
    const double spiral = spiral_eigenvalue(find_modes(af, linearize(af, t.state)));
    FlightOptions o;
    o.method = Method::rk4;
    o.dt = 0.01;
    o.duration = 60.0;
    const auto bank_history = [&](double bank_deg) {
      std::vector<double> phi;
      for (const Sample& x : flown(af, with_bank(t.state, bank_deg * deg), o, nullptr))
        phi.push_back(euler_from_quat(x.x.q_nb).phi / deg);
      return phi;
    };
    const std::vector<double> phi = bank_history(15.0);
    ASSERT_EQ(phi.size(), 6001u);
    const auto at = [&](double time) { return phi[static_cast<std::size_t>(time / o.dt + 0.5)]; };
    std::printf("dihedral %g: phi(0) %.4g, phi(10) %.4g, phi(30) %.4g, phi(60) %.4g deg\n",
                dihedral, phi.front(), at(10.0), at(30.0), phi.back());
    // The Euler bank angle: the bank about the wind axis, to within the glide's path angle.
    EXPECT_TRUE(near(phi.front(), 15.0, 0.002));
    if (dihedral == 0.0) {
      EXPECT_GT(at(30.0), at(10.0));
      EXPECT_GT(phi.back(), 2.0 * 15.0);  // diverging
    } else {
      EXPECT_LT(at(30.0), at(10.0));
      EXPECT_LT(phi.back(), 0.7 * 15.0);  // converging, on the same side
      EXPECT_GT(phi.back(), 0.0);
    }
    // The spiral's rate.
    const std::vector<double> fitted_history = dihedral == 0.0 ? bank_history(2.0) : phi;
    std::vector<double> y;
    for (std::size_t k = 500; k < fitted_history.size(); k += 25) y.push_back(fitted_history[k]);
    std::complex<double> root(0.0, 1e9);
    for (const auto& l : prony(y, 3, 25 * o.dt))
      if (std::abs(l.imag()) < std::abs(root.imag())) root = l;
    std::printf("  spiral: linear %.5g 1/s, from the bank release %.5g 1/s\n", spiral, root.real());
    EXPECT_TRUE(near(root.real(), spiral, dihedral == 0.0 ? 0.05 : 0.02));
  }
}

}  // namespace airplane::test
