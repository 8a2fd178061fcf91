#include "airplane/flight/integrate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "airplane/aero/aero.hpp"
#include "airplane/core/error.hpp"
#include "airplane/flight/inputs.hpp"
#include "airplane/model/atmosphere.hpp"

namespace airplane {

const char* to_string(Method m) {
  switch (m) {
    case Method::euler:
      return "euler";
    case Method::rk4:
      return "rk4";
    case Method::dopri5:
      return "dopri5";
  }
  return "euler";
}

std::optional<Method> method_from_name(std::string_view name) {
  for (Method m : {Method::euler, Method::rk4, Method::dopri5})
    if (name == to_string(m)) return m;
  return std::nullopt;
}

const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::completed:
      return "completed";
    case StopReason::ground:
      return "ground";
    case StopReason::airspeed:
      return "airspeed";
    case StopReason::non_finite:
      return "non_finite";
    case StopReason::atmosphere:
      return "atmosphere";
    case StopReason::cancelled:
      return "cancelled";
    case StopReason::mach:
      return "mach";
    case StopReason::step_collapsed:
      return "step_collapsed";
  }
  return "completed";
}

namespace {

StateVector rate(const Airframe& af, const StateVector& y, const Environment& env) {
  return to_vector(derivative(af, state_from_vector(y), env));
}

State normalized(State x) {
  x.q_nb.normalize();
  return x;
}

// The stepping schemes below take `env_at(c)`, the environment at the stage time t0 + c h
// (c in [0, 1]) of the step: a constant one without pilot inputs (the public step_*()), the
// scheduled controls in fly(). Always inlined, so that the constant case compiles to the
// same code as a direct reference.
template <class EnvAt>
[[gnu::always_inline]] inline State euler_step(const Airframe& af, const State& x, double h,
                                               EnvAt&& env_at) {
  const StateDerivative d = derivative(af, x, env_at(0.0));
  State n;
  // Velocities first, with the loads at t_n.
  n.v_b = x.v_b + h * d.v_dot_b;
  n.omega_b = x.omega_b + h * d.omega_dot_b;
  // Then position and attitude with the new velocities.
  n.p_n = x.p_n + h * (x.q_nb.normalized() * n.v_b);
  n.q_nb = (x.q_nb * quat_from_rotation_vector(h * n.omega_b)).normalized();
  return n;
}

// x + h d, componentwise (the quaternion's coefficients too, not renormalised). Always inlined
// into step_rk4(), which calls it four times a step.
[[gnu::always_inline]] inline State advanced(const State& x, const StateDerivative& d, double h) {
  State y;
  y.p_n = x.p_n + h * d.p_dot_n;
  y.q_nb.coeffs() = x.q_nb.coeffs() + h * d.q_dot_nb.coeffs();
  y.v_b = x.v_b + h * d.v_dot_b;
  y.omega_b = x.omega_b + h * d.omega_dot_b;
  return y;
}

// a + 2 b + 2 c + d, componentwise: six times the mean slope of an RK4 step.
StateDerivative rk4_sum(const StateDerivative& a, const StateDerivative& b,
                        const StateDerivative& c, const StateDerivative& d) {
  StateDerivative m;
  m.p_dot_n = a.p_dot_n + 2.0 * (b.p_dot_n + c.p_dot_n) + d.p_dot_n;
  m.q_dot_nb.coeffs() =
      a.q_dot_nb.coeffs() + 2.0 * (b.q_dot_nb.coeffs() + c.q_dot_nb.coeffs()) + d.q_dot_nb.coeffs();
  m.v_dot_b = a.v_dot_b + 2.0 * (b.v_dot_b + c.v_dot_b) + d.v_dot_b;
  m.omega_dot_b = a.omega_dot_b + 2.0 * (b.omega_dot_b + c.omega_dot_b) + d.omega_dot_b;
  return m;
}

template <class EnvAt>
[[gnu::always_inline]] inline State rk4_step(const Airframe& af, const State& x, double h,
                                             EnvAt&& env_at) {
  // Classical Runge-Kutta on the state's 13 components: x+ = x + (h / 6) (k1 + 2 k2 + 2 k3 + k4),
  // the quaternion renormalised after the step. (h / 6 multiplies the sum rather than the sum
  // being divided by 6: the same step to within a rounding of the increment.)
  const StateDerivative k1 = derivative(af, x, env_at(0.0));
  const StateDerivative k2 = derivative(af, advanced(x, k1, 0.5 * h), env_at(0.5));
  const StateDerivative k3 = derivative(af, advanced(x, k2, 0.5 * h), env_at(0.5));
  const StateDerivative k4 = derivative(af, advanced(x, k3, h), env_at(1.0));
  return normalized(advanced(x, rk4_sum(k1, k2, k3, k4), h / 6.0));
}

// The environment of every stage: `env` itself.
struct ConstantEnvironment {
  const Environment& env;
  const Environment& operator()(double) const { return env; }
};

// The environment at the stages of a step from t0 to t1 with the pilot inputs of `schedule`
// added to env.controls: every stage on the pieces in force from t0 (the step ends on the next
// breakpoint or before it), the last stage at exactly t1.
class ScheduledEnvironment {
 public:
  ScheduledEnvironment(const ControlSchedule& schedule, const Environment& env)
      : schedule_(schedule), base_(env.controls), env_(env) {}
  void begin_step(double t0, double t1) {
    t0_ = t0;
    t1_ = t1;
  }
  const Environment& operator()(double c) {
    const double t = c == 1.0 ? t1_ : t0_ + c * (t1_ - t0_);
    env_.controls = base_;
    add_inputs(schedule_, t, t0_, env_.controls);
    return env_;
  }

 private:
  const ControlSchedule& schedule_;
  Controls base_;
  Environment env_;
  double t0_ = 0.0, t1_ = 0.0;
};

}  // namespace

State step_euler(const Airframe& af, const State& x, double h, const Environment& env) {
  return euler_step(af, x, h, ConstantEnvironment{env});
}

State step_rk4(const Airframe& af, const State& x, double h, const Environment& env) {
  return rk4_step(af, x, h, ConstantEnvironment{env});
}

namespace {

// Dormand & Prince (1980), RK5(4)7M: the fifth-order solution advances, the embedded
// fourth-order one estimates the error (coefficients from Hairer, Norsett & Wanner,
// Solving ODEs I, Table II.5.2).
// clang-format off
constexpr double a21 = 1.0 / 5.0;
constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0,
                 a54 = -212.0 / 729.0;
constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0,
                 a64 = 49.0 / 176.0, a65 = -5103.0 / 18656.0;
constexpr double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0,
                 b5 = -2187.0 / 6784.0, b6 = 11.0 / 84.0;
constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0,
                 e5 = -17253.0 / 339200.0, e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
// The continuous extension of order 4 (Hairer, Norsett & Wanner, Sec. II.6, as in their code
// DOPRI5's CONTD5).
constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                 d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                 d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
// clang-format on

// One attempted step from y, whose slope k1 is known (first same as last: an accepted step's
// k7 is the next step's k1), and what the dense output of the step needs.
struct Dopri5Attempt {
  AdaptiveStep step;
  StateVector k7;         // the slope at the new state (as accepted: its quaternion unit)
  StateVector r[5];       // the coefficients of the continuous extension
  double h_lambda = 0.0;  // the stiffness estimate h |k7 - k6| / |y5 - y6| of an accepted step
};

// The stage times c_i of the tableau (the first is 0, the seventh 1).
constexpr double c2 = 1.0 / 5.0, c3 = 3.0 / 10.0, c4 = 4.0 / 5.0, c5 = 8.0 / 9.0;

template <class EnvAt>
Dopri5Attempt attempt_dopri5(const Airframe& af, const StateVector& y, const StateVector& k1,
                             double h, const Tolerance& tol, EnvAt&& env_at) {
  const StateVector k2 = rate(af, y + h * (a21 * k1), env_at(c2));
  const StateVector k3 = rate(af, y + h * (a31 * k1 + a32 * k2), env_at(c3));
  const StateVector k4 = rate(af, y + h * (a41 * k1 + a42 * k2 + a43 * k3), env_at(c4));
  const StateVector k5 = rate(af, y + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4), env_at(c5));
  const StateVector y6 = y + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5);
  const StateVector k6 = rate(af, y6, env_at(1.0));
  StateVector y5 = y + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
  StateVector k7 = rate(af, y5, env_at(1.0));
  const StateVector err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
  // Scaled RMS error norm (Hairer et al., eq. II.4.11).
  const StateVector scale =
      (tol.atol + tol.rtol * y.cwiseAbs().cwiseMax(y5.cwiseAbs()).array()).matrix();
  const double e = std::sqrt((err.cwiseQuotient(scale)).squaredNorm() / 13.0);
  // Step-size control with safety factor 0.9, growth limited to [0.2, 5].
  const double factor = e > 0.0 ? std::clamp(0.9 * std::pow(e, -0.2), 0.2, 5.0) : 5.0;
  Dopri5Attempt out;
  AdaptiveStep& s = out.step;
  s.accepted = std::isfinite(e) && e <= 1.0;
  s.error = e;
  s.h_next = std::isfinite(e) ? h * factor : 0.2 * h;
  if (!s.accepted) {
    s.state = state_from_vector(y);
    return out;
  }
  // Dense output: y(t + theta h) = r0 + theta (r1 + (1 - theta) (r2 + theta (r3 + (1 - theta)
  // r4))).
  out.r[0] = y;
  out.r[1] = y5 - y;
  out.r[2] = h * k1 - out.r[1];
  out.r[3] = out.r[1] - h * k7 - out.r[2];
  out.r[4] = h * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7);
  // The quaternion renormalised; dq/dt = q (0, omega) / 2 is linear in q and the other slopes
  // see q only through R(q / |q|), so the slope at the unit quaternion is k7 with its
  // quaternion part divided by the same norm: first same as last holds exactly.
  // Two stages at the same time t + h: their slopes' difference over their states' is the
  // Jacobian's size along it (the stiffness test, StiffnessTest).
  const double den = (y5 - y6).squaredNorm();
  out.h_lambda = den > 0.0 ? h * std::sqrt((k7 - k6).squaredNorm() / den) : 0.0;
  s.state = state_from_vector(y5);
  const double n = s.state.q_nb.norm();
  s.state.q_nb.coeffs() /= n;
  k7.segment<4>(3) /= n;
  out.k7 = k7;
  return out;
}

// The state at fraction theta of an accepted step (its quaternion renormalised).
State dense_output(const Dopri5Attempt& a, double theta) {
  const StateVector y =
      a.r[0] +
      theta * (a.r[1] + (1.0 - theta) * (a.r[2] + theta * (a.r[3] + (1.0 - theta) * a.r[4])));
  return normalized(state_from_vector(y));
}

}  // namespace

AdaptiveStep step_dopri5(const Airframe& af, const State& x, double h, const Tolerance& tol,
                         const Environment& env) {
  const StateVector y = to_vector(x);
  AdaptiveStep s = attempt_dopri5(af, y, rate(af, y, env), h, tol, ConstantEnvironment{env}).step;
  if (!s.accepted) s.state = x;
  return s;
}

namespace {
bool finite(const State& x) { return to_vector(x).allFinite(); }

// The adaptive step's stiffness test (Hairer & Wanner, Solving ODEs II, Sec. IV.2, as their
// code DOPRI5 does it): h |lambda| ~ h |k7 - k6| / |y5 - y6|, from the last two stages of an
// accepted step (both at t + h). Above 3.25 the step is held by the method's stability, not
// by its error: the flight is stiff there (a stalled lattice's fast modes), and the explicit
// method crawls at a step far below what its tolerance would allow. Tested every 1000th
// accepted step, and at every step while positive; 15 positive tests in a row (without 6
// negative ones) end the flight, as DOPRI5 returns "the problem seems to become stiff".
// And the crawl: at a tolerance tol a step of mode lambda errs by ~ (h lambda)^5, so a step
// that resolves modes up to lambda_max is h ~ tol^(1/5) / lambda_max; no rigid airframe has a
// mode near lambda_max = 1000 rad/s (a small model's roll subsidence is ~ 100 rad/s). When the
// last 1000 accepted steps averaged less than that, the error control is chasing a derivative
// that is not smooth (a stalled lattice's decambering, the airfoil tables' corners), not the
// flight, and the flight ends instead of crawling on (it flew 0.2 s in 5 min at 89.9 deg of
// sideslip on the lattice, with steps of 8e-6 s).
class StepCrawl {
 public:
  std::optional<std::string> after_step(double t, const Tolerance& tol) {
    times_[static_cast<std::size_t>(count_ % window)] = t;
    ++count_;
    if (count_ <= window) return std::nullopt;
    const double before = times_[static_cast<std::size_t>(count_ % window)];  // window steps ago
    const double mean = (t - before) / static_cast<double>(window);
    const double floor = std::pow(std::min(tol.rtol, tol.atol), 0.2) / fastest_mode;
    if (mean >= floor) return std::nullopt;
    return fmt::format(
        "the adaptive step size collapsed at t = {:.10g} s: its last {} steps averaged {:.3g} s, "
        "below the {:.3g} s that resolves modes of {:g} rad/s at this tolerance, so the "
        "derivative is not smooth here (stall, the airfoil tables' corners); fly it with a "
        "fixed step (--integrator rk4) or a looser --rtol/--atol",
        t, window, mean, floor, fastest_mode);
  }

 private:
  static constexpr long long window = 1000;
  static constexpr double fastest_mode = 1000.0;  // rad/s
  std::array<double, window> times_{};
  long long count_ = 0;
};

class StiffnessTest {
 public:
  std::optional<std::string> after_step(double t, double h_lambda, double h) {
    ++accepted_;
    if (accepted_ % every != 0 && positive_ == 0) return std::nullopt;
    if (!(h_lambda > limit)) {
      if (++negative_ == 6) positive_ = 0;
      return std::nullopt;
    }
    negative_ = 0;
    if (++positive_ < in_a_row) return std::nullopt;
    return fmt::format(
        "the adaptive step size collapsed at t = {:.10g} s: the equations are stiff here (the "
        "step {:.3g} s is held by the method's stability, h |lambda| = {:.3g} with |lambda| ~ "
        "{:.3g} 1/s, not by its error), so dopri5 would crawl; fly it with a fixed step "
        "(--integrator rk4, whose stability reaches h |lambda| = 2.8) or a smaller airframe rate",
        t, h, h_lambda, h_lambda / h);
  }

 private:
  static constexpr double limit = 3.25;
  static constexpr long long every = 1000;
  static constexpr int in_a_row = 15;
  long long accepted_ = 0;
  int positive_ = 0, negative_ = 0;
};
}  // namespace

std::optional<FlightStop> check_envelope(const Airframe& af, const State& x, double t,
                                         const FlightOptions& o) {
  if (!finite(x))
    return FlightStop{
        StopReason::non_finite,
        fmt::format("the state became non-finite (NaN or infinity) at t = {:.10g} s", t)};
  const double h = altitude(x);
  if (h < o.ground_altitude)
    return FlightStop{StopReason::ground,
                      fmt::format("the airframe reached the ground (altitude {:.1f} m) at t = "
                                  "{:.6g} s",
                                  o.ground_altitude, t)};
  if (h < atmosphere_constants::min_altitude_m || h > atmosphere_constants::max_altitude_m)
    return FlightStop{StopReason::atmosphere,
                      fmt::format("the altitude {:.6g} m left the standard atmosphere model "
                                  "(-5 km ... 80 km) at t = {:.10g} s",
                                  h, t)};
  if (af.panels.empty()) return std::nullopt;
  const double V = x.v_b.norm();
  if (V < o.min_airspeed)
    return FlightStop{StopReason::airspeed,
                      fmt::format("the airspeed fell below {:.3g} m/s at t = {:.10g} s; the "
                                  "panel aerodynamics need a moving airframe",
                                  o.min_airspeed, t)};
  const double mach = V / standard_speed_of_sound(h);
  if (mach >= o.max_mach)
    return FlightStop{StopReason::mach,
                      fmt::format("the Mach number reached {:.3g} at t = {:.10g} s; the airfoil "
                                  "tables are low-speed data, valid below Mach {:.3g}",
                                  mach, t, o.max_mach)};
  return std::nullopt;
}

void validate(const FlightOptions& o) {
  if (!(o.dt > 0.0) || !std::isfinite(o.dt))
    throw InputError(fmt::format("dt: expected a finite number > 0 s, found {}", o.dt));
  if (!(o.duration >= 0.0) || !std::isfinite(o.duration))
    throw InputError(
        fmt::format("duration: expected a finite number >= 0 s, found {}", o.duration));
  if (o.every < 1)
    throw InputError(fmt::format("every: expected a whole number >= 1, found {}", o.every));
  if (!(o.duration / o.dt <= 1e12))
    throw InputError(
        fmt::format("duration: expected at most 1e12 steps of dt = {:.10g} s, found "
                    "{:.3g} steps",
                    o.dt, o.duration / o.dt));
  if (o.method == Method::dopri5 && !(o.tolerance.rtol > 0.0 && std::isfinite(o.tolerance.rtol)))
    throw InputError(fmt::format("rtol: expected a finite number > 0, found {}", o.tolerance.rtol));
  if (o.method == Method::dopri5 && !(o.tolerance.atol > 0.0 && std::isfinite(o.tolerance.atol)))
    throw InputError(fmt::format("atol: expected a finite number > 0, found {}", o.tolerance.atol));
}

namespace {
// The vortex lattice's account, when a flight's state went non-finite or its step collapsed
// after evaluations, at a step or a stage of one, whose decambering did not converge
// (vortex_lattice.hpp, LatticeFailures): the likely cause.
std::string lattice_cause() {
  const std::string text = describe(lattice_failures());
  return text.empty() ? text : ": " + text;
}
}  // namespace

FlightResult fly(const Airframe& af, const State& x0, const FlightOptions& o,
                 const Observer& observe) {
  if (!af.no_mass.empty()) throw InputError("cannot fly: " + af.no_mass);
  validate(o);
  FlightResult r;
  r.state = x0;
  lattice_failures() = {};
  if (auto bad = check_envelope(af, x0, 0.0, o)) {
    r.reason = bad->reason;
    r.message = bad->message;
    return r;
  }
  // r.t and r.state always hold the last good state; `emitted` says whether it was observed.
  bool emitted = false;
  const auto emit = [&] {
    if (observe) observe(r.t, r.state);
    emitted = true;
  };
  emit();
  // Ends the flight early: the last good state is observed, so no history is lost.
  const auto end = [&](StopReason reason, std::string message) {
    r.reason = reason;
    r.message = std::move(message);
    if (reason == StopReason::non_finite || reason == StopReason::step_collapsed)
      r.message += lattice_cause();
    if (!emitted) emit();
    return r;
  };
  // Accepts the state after a step, or ends the flight when it is bad. A state just past the
  // ground or the slowest airspeed is kept as the last one (every output of it is defined); one
  // that is non-finite, supersonic or outside the atmosphere is not (its calibrated airspeed
  // has no value), so that every kept row is finite. `step` says whether x ends a step (else
  // it is a dense output inside one).
  const auto accept = [&](const State& x, double t, bool step) {
    if (step) ++r.steps;
    if (auto bad = check_envelope(af, x, t, o)) {
      if (bad->reason == StopReason::ground || bad->reason == StopReason::airspeed) {
        r.t = t;
        r.state = x;
        emitted = false;
      }
      end(bad->reason, std::move(bad->message));
      return false;
    }
    r.t = t;
    r.state = x;
    emitted = false;
    return true;
  };
  const auto cancelled = [&] { return o.cancel && o.cancel->load(std::memory_order_relaxed); };
  const auto cancel_message = [&] { return fmt::format("cancelled at t = {:.10g} s", r.t); };
  // A step that left the atmosphere model.
  const auto atmosphere_stop = [&](const OutsideAtmosphere& e) {
    return end(StopReason::atmosphere,
               fmt::format("at t = {:.10g} s a step left the atmosphere model: {}", r.t, e.what()));
  };

  // With pilot inputs, the environment of every stage holds the scheduled controls, and every
  // step ends on the schedule's next breakpoint when it would pass it.
  std::optional<ScheduledEnvironment> scheduled;
  if (o.schedule && !o.schedule->empty()) scheduled.emplace(*o.schedule, o.environment);

  if (o.method == Method::dopri5) {
    // Output at t_k = k * dt * every, from the continuous extension of the step that spans
    // t_k, so that the steps keep the size the error control chose; only the last step is
    // cut, to end on the duration.
    const double interval = o.dt * static_cast<double>(o.every);
    // At least one output for any duration > 0: an interval longer than the flight (even an
    // infinite one, dt * every beyond the largest double) ends on the duration.
    const long long outputs =
        o.duration > 0.0
            ? std::max(1LL, static_cast<long long>(std::ceil(o.duration / interval - 1e-9)))
            : 0;
    const auto output_time = [&](long long k) {
      return (k == outputs) ? o.duration : static_cast<double>(k) * interval;
    };
    long long k = 1;  // the next output
    double h = std::min(interval, 1e-3);
    StiffnessTest stiffness;
    StepCrawl crawl;
    StateVector y = to_vector(r.state), k1;
    // The slope at the start of a step from r.t (on the inputs in force from r.t).
    const auto first_slope = [&] {
      if (!scheduled) return rate(af, y, o.environment);
      scheduled->begin_step(r.t, r.t);
      return rate(af, y, (*scheduled)(0.0));
    };
    try {
      k1 = first_slope();
    } catch (const OutsideAtmosphere& e) {
      return atmosphere_stop(e);
    }
    r.evaluations += 1;
    while (k <= outputs) {
      if (cancelled()) return end(StopReason::cancelled, cancel_message());
      // The step is cut to end on the duration, or on the inputs' next breakpoint.
      double limit = o.duration;
      bool at_breakpoint = false;
      if (scheduled) {
        const double b = next_breakpoint(*o.schedule, r.t);
        if (b < o.duration) {
          limit = b;
          at_breakpoint = true;
        }
      }
      const bool last = h >= limit - r.t;
      const double h_try = last ? limit - r.t : h;
      const double t0 = r.t, t1 = last ? limit : r.t + h_try;
      Dopri5Attempt s;
      try {
        if (scheduled) {
          scheduled->begin_step(t0, t1);
          s = attempt_dopri5(af, y, k1, h_try, o.tolerance, *scheduled);
        } else {
          s = attempt_dopri5(af, y, k1, h_try, o.tolerance, ConstantEnvironment{o.environment});
        }
      } catch (const OutsideAtmosphere& e) {
        return atmosphere_stop(e);
      }
      r.evaluations += 6;
      if (!s.step.accepted) {
        ++r.rejected;
        h = s.step.h_next;
        if (!(h > 1e-12 * std::max(1.0, r.t)))
          return end(StopReason::step_collapsed,
                     fmt::format("the adaptive step size collapsed at t = {:.10g} s", r.t));
        continue;
      }
      // The outputs inside the step, each checked as a state of its own.
      for (; k <= outputs && output_time(k) < t1; ++k) {
        const double t = output_time(k);
        if (!accept(dense_output(s, (t - t0) / h_try), t, false)) return r;
        emit();
      }
      if (!accept(s.step.state, t1, true)) return r;
      if (auto stiff = stiffness.after_step(t1, s.h_lambda, h_try))
        return end(StopReason::step_collapsed, *stiff);
      if (auto collapse = crawl.after_step(t1, o.tolerance))
        return end(StopReason::step_collapsed, *collapse);
      if (k <= outputs && output_time(k) == t1) {
        emit();
        ++k;
      }
      y = to_vector(r.state);
      k1 = s.k7;
      // On a breakpoint the inputs change: the next step's first slope is not this one's last.
      if (last && at_breakpoint) {
        try {
          k1 = first_slope();
        } catch (const OutsideAtmosphere& e) {
          return atmosphere_stop(e);
        }
        r.evaluations += 1;
      }
      // Keep the proposed step unless this one was shortened to end the flight (or on a
      // breakpoint).
      if (!last || s.step.h_next < h) h = s.step.h_next;
    }
    return r;
  }

  // At least one step for any duration > 0, however short against dt.
  const long long n =
      o.duration > 0.0 ? std::max(1LL, static_cast<long long>(std::ceil(o.duration / o.dt - 1e-9)))
                       : 0;
  // One step from r.t to t1.
  const auto fixed_step = [&](double t1) {
    const double h = t1 - r.t;
    if (scheduled) {
      scheduled->begin_step(r.t, t1);
      return (o.method == Method::rk4) ? rk4_step(af, r.state, h, *scheduled)
                                       : euler_step(af, r.state, h, *scheduled);
    }
    return (o.method == Method::rk4) ? step_rk4(af, r.state, h, o.environment)
                                     : step_euler(af, r.state, h, o.environment);
  };
  // Steps to t1 and accepts the state there; false when the flight ends.
  const auto advance = [&](double t1) {
    State next;
    try {
      next = fixed_step(t1);
    } catch (const OutsideAtmosphere& e) {
      atmosphere_stop(e);
      return false;
    }
    r.evaluations += (o.method == Method::rk4) ? 4 : 1;
    return accept(next, t1, true);
  };
  for (long long k = 1; k <= n; ++k) {
    if (cancelled()) return end(StopReason::cancelled, cancel_message());
    // Times are k dt, not a running sum; the last step is shortened to end on the duration.
    const double t = (k == n) ? o.duration : static_cast<double>(k) * o.dt;
    // A breakpoint of the inputs inside the step splits it (the part up to it is a step of its
    // own, not observed).
    if (scheduled)
      for (double b = next_breakpoint(*o.schedule, r.t); b < t;
           b = next_breakpoint(*o.schedule, r.t))
        if (!advance(b)) return r;
    if (!advance(t)) return r;
    if (k % o.every == 0 || k == n) emit();
  }
  return r;
}

}  // namespace airplane
