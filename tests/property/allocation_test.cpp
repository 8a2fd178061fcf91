// Property: no heap allocation inside the step loop. This program replaces the global
// operator new to count allocations; a flight of 10,000 steps must allocate exactly as much
// as a flight of 10 steps (setup only), for every integrator, with and without a CSV writer.

#include <atomic>
#include <cstdlib>
#include <new>
#include <sstream>

#include "support/test_support.hpp"

namespace {
std::atomic<long long> allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
// The nothrow forms too (std::stable_sort's buffer uses them): every form that could pair
// with the deletes below must come from malloc, or a sanitizer's allocator sees a mismatch.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++allocations;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace airplane::test {
namespace {

long long allocations_of(const Airframe& af, const State& x0, Method m, long long steps,
                         std::ostream* csv_out, const Environment& env = {},
                         const ControlSchedule* schedule = nullptr) {
  FlightOptions o;
  o.environment = env;
  o.schedule = schedule;
  o.method = m;
  o.dt = 0.01;
  o.duration = 0.01 * static_cast<double>(steps);
  o.every = 1;
  std::optional<FlightCsvWriter> csv;
  if (csv_out) csv.emplace(*csv_out);
  const Observer observe = [&](double t, const State& x) {
    if (csv) csv->row(t, x);
  };
  const long long before = allocations.load();
  const FlightResult r = fly(af, x0, o, observe);
  const long long used = allocations.load() - before;
  EXPECT_TRUE(r.ok()) << r.message;
  return used;
}

}  // namespace

TEST(AllocationProperty, TheStepLoopAllocatesNothing) {
  const Airframe af = bundled_airframe();
  const State x0 = with_sideslip(trim(af, test_altitude_m), 1.0 * units::deg);
  for (Method m : {Method::euler, Method::rk4, Method::dopri5}) {
    EXPECT_EQ(allocations_of(af, x0, m, 10000, nullptr), allocations_of(af, x0, m, 10, nullptr))
        << to_string(m);
    // Writing every row as CSV: the stream grows (that is the output), the row writer not.
    std::ostringstream big, small;
    big.str(std::string(4 << 20, ' '));  // room for the output up front
    small.str(std::string(4 << 20, ' '));
    big.seekp(0);
    small.seekp(0);
    EXPECT_EQ(allocations_of(af, x0, m, 10000, &big), allocations_of(af, x0, m, 10, &small))
        << to_string(m) << " with CSV";
  }
}

// The vortex lattice's step allocates nothing either: its evaluation works on the stack and,
// past stall, in the decambering Newton step's matrices, sized once per thread. Flown from the
// glide with 1 deg of sideslip (attached flow) and from 20 deg of angle of attack with a pitch
// rate (stalled strips, every evaluation decambered).
TEST(AllocationProperty, TheLatticeStepAllocatesNothing) {
  AirframeSpec spec = bundled();
  spec.aerodynamics = AeroModel::vortex_lattice;
  const Airframe af = compile(spec);
  const TrimResult t = trim(af, test_altitude_m);
  State stalled = t.state;
  const double a = 20.0 * units::deg;
  stalled.v_b = t.tas * Vec3(std::cos(a), 0.0, std::sin(a));
  stalled.omega_b = Vec3(0.05, 0.2, -0.05);
  const LatticeSolution s =
      lattice_solution(*af.lattice, af.airfoils, stalled.v_b, stalled.omega_b, 1.0);
  ASSERT_GT(s.iterations, 0);  // the stalled start is decambered
  for (const State& x0 : {with_sideslip(t, 1.0 * units::deg), stalled})
    for (Method m : {Method::euler, Method::rk4}) {
      const long long small = allocations_of(af, x0, m, 10, nullptr);
      EXPECT_EQ(allocations_of(af, x0, m, 1000, nullptr), small) << to_string(m);
    }
}

// Deflected controls neither: the flapped panels' and strips' effects live on the stack.
TEST(AllocationProperty, DeflectedControlsAllocateNothing) {
  for (AeroModel model : {AeroModel::strip, AeroModel::vortex_lattice}) {
    AirframeSpec spec = bundled("cessna150-controls");
    spec.aerodynamics = model;
    const Airframe af = compile(spec);
    Environment env;
    env.controls =
        controls_from_degrees(af.controls, {{"elevator", -2.0}, {"aileron", 3.0}, {"rudder", 1.0}});
    const State x0 = with_sideslip(trim(af, test_altitude_m), 1.0 * units::deg);
    for (Method m : {Method::euler, Method::rk4}) {
      const long long small = allocations_of(af, x0, m, 10, nullptr, env);
      EXPECT_EQ(allocations_of(af, x0, m, 1000, nullptr, env), small) << to_string(m);
    }
  }
}

// Pilot inputs neither: the schedule is compiled before the flight, its evaluation at each
// stage and the steps split at its breakpoints work on the stack. Inputs of every shape, with
// breakpoints throughout the flight (the 10-step flight sees one of them).
TEST(AllocationProperty, PilotInputsAllocateNothing) {
  const Airframe af = bundled_airframe("cessna150-controls");
  const State x0 = with_sideslip(trim(af, test_altitude_m), 1.0 * units::deg);
  const ControlSchedule schedule = compile_schedule(af, parse_inputs(R"(
[[input]]
control = "elevator"
type = "doublet"
start_s = 0.055
duration_s = 2.0
amplitude_deg = 0.5
[[input]]
control = "aileron"
type = "table"
points_deg = [[0.0, 0.0], [3.005, 1.0], [3.005, -1.0], [6.0, 0.0], [8.0, 0.5]]
[[input]]
control = "rudder"
type = "ramp"
start_s = 1.0
rate_deg_s = 0.1
)",
                                                                     "inputs.toml"));
  for (Method m : {Method::euler, Method::rk4, Method::dopri5}) {
    const long long small = allocations_of(af, x0, m, 10, nullptr, {}, &schedule);
    EXPECT_EQ(allocations_of(af, x0, m, 1000, nullptr, {}, &schedule), small) << to_string(m);
  }
}

}  // namespace airplane::test

namespace airplane::test {

// The counter itself: a heap allocation is seen.
TEST(AllocationProperty, TheCounterSeesAnAllocation) {
  const long long before = allocations.load();
  auto* v = new std::vector<double>(1000);
  EXPECT_GE(allocations.load() - before, 2);  // the vector and its buffer
  delete v;
}

}  // namespace airplane::test
