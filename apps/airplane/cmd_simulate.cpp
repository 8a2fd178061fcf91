// airplane simulate: fly the nonlinear model and write its history as CSV.

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "cli.hpp"
#include "interrupt.hpp"

namespace airplane::cli {
namespace {

namespace u = units;

struct Options {
  ModelOptions model;
  TrimOptions trim;
  double altitude_ft = default_altitude_ft;
  double sideslip_deg = 1.0;
  std::optional<double> bank_deg;
  bool sideslip_given = false;  // --sideslip-deg on the command line
  bool altitude_given = false;  // --altitude-ft on the command line
  std::string initial;
  std::string inputs;
  double dt = 0.01;
  double duration = 100.0;
  std::string integrator = "euler";
  long long every = 1;
  std::string output;
  double rtol = 1e-9;
  double atol = 1e-9;
};

// A stream buffer that takes every character and keeps none.
class DiscardBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return traits_type::not_eof(c); }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

// The start of the flight as the command line gave it: the trim's options (view --run flies
// the modes about this trim) or the --initial file.
std::string start_text(const Options& o) {
  if (!o.initial.empty()) return fmt::format("--initial {}", o.initial);
  std::string t = fmt::format("--altitude-ft {:.17g}", o.altitude_ft);
  const TrimOptions& g = o.trim;
  if (g.cas_kt) t += fmt::format(" --cas-kt {:.17g}", *g.cas_kt);
  if (g.alpha_deg) t += fmt::format(" --alpha-deg {:.17g}", *g.alpha_deg);
  if (g.cl) t += fmt::format(" --cl {:.17g}", *g.cl);
  if (g.level) t += " --level";
  if (g.bank_deg) t += fmt::format(" --turn-bank-deg {:.17g}", *g.bank_deg);
  if (g.rate_deg_s) t += fmt::format(" --turn-rate-deg-s {:.17g}", *g.rate_deg_s);
  if (g.ignore_limits) t += " --ignore-limits";
  for (const std::string& h : g.held) t += " --control " + h;
  return t;
}

// Where the history up to a stop went.
std::string history_text(bool file, bool history, long long rows, const Options& o) {
  if (file) return fmt::format("the history up to then ({} rows) is in {}", rows, o.output);
  if (history) return fmt::format("the history up to then ({} rows) was written", rows);
  return fmt::format("the history ({} rows) was not written (-o FILE writes it)", rows);
}

int run(const Options& o, const CLI::App* cmd) {
  // Everything that can be bad input is checked before anything is written.
  if (!o.output.empty()) {
    std::vector<std::filesystem::path> inputs = model_inputs(o.model);
    inputs.emplace_back(o.inputs);
    inputs.emplace_back(o.initial);
    refuse_overwriting_inputs(o.output, "-o", inputs);
  }
  const LoadedModel m = load(o.model);
  FlightOptions f;
  f.method = *method_from_name(o.integrator);
  f.dt = o.dt;
  f.duration = o.duration;
  f.every = o.every;
  f.tolerance = {o.rtol, o.atol};
  f.environment = trim_environment(o.trim);  // --density-kg-m3
  try {
    validate(f);
  } catch (const InputError& e) {
    throw InputError(fmt::format("--{}", e.detail()));  // the message starts with the option
  }
  // The pilot inputs, checked against the model's controls, on top of the base controls.
  ControlSchedule schedule;
  if (!o.inputs.empty()) schedule = compile_schedule(m.airframe, read_inputs_file(o.inputs));
  f.schedule = &schedule;
  // The start: the trim (the note's glide, or the general trim of --cas-kt, --alpha-deg or
  // --cl, flown with its controls and throttle) with a sideslip (the note's 1 deg; none for a
  // bank release unless --sideslip-deg is given), banked about the wind axis when asked; or
  // the --initial state.
  const std::optional<TrimTarget> target = trim_target(o.trim, o.altitude_ft);
  if (target && !o.initial.empty())
    throw InputError(
        "--initial: expected either a start state or a trim to start from (--cas-kt, "
        "--alpha-deg or --cl), found both");
  const double sideslip_deg = (o.bank_deg && !o.sideslip_given) ? 0.0 : o.sideslip_deg;
  State x0;
  std::optional<SteadyTrim> steady;
  if (o.initial.empty()) {
    TrimStart start = trim_from_options(cmd, m.airframe, o.trim, o.altitude_ft);
    f.environment = start.environment(f.environment);
    steady = std::move(start.steady);
    x0 = with_sideslip(start.flight, sideslip_deg * u::deg);
    if (o.bank_deg) x0 = with_bank(x0, *o.bank_deg * u::deg);
  } else {
    x0 = read_initial_file(o.initial);
  }
  if (const auto bad = check_envelope(m.airframe, x0, 0.0, f)) {
    // Blame what the user gave: the start file, or --altitude-ft; a trimmed start at the
    // default altitude that cannot fly is the model's failure, not an option's.
    if (o.initial.empty() && !o.altitude_given)
      throw RuntimeFailure(fmt::format(
          "simulate: the trimmed start (at the default altitude {:g} ft) lies outside the "
          "model's flight envelope: {}",
          o.altitude_ft, bad->message));
    const std::string origin =
        o.initial.empty() ? fmt::format("--altitude-ft {}", o.altitude_ft) : o.initial;
    throw InputError({origin}, fmt::format("expected a start the model can fly from, found one "
                                           "outside its envelope: {}",
                                           bad->message));
  }

  // From here on Ctrl-C ends the flight cleanly: the history so far is kept.
  InterruptGuard interrupt;
  f.cancel = &interrupt.flag();
  std::unique_ptr<AtomicFile> file;
  if (!o.output.empty()) file = std::make_unique<AtomicFile>(o.output);
  // With --json and no -o the history is not written: stdout holds the JSON alone.
  DiscardBuffer discard;
  std::ostream discarded(&discard);
  const bool history = file || !o.model.json;
  std::ostream& out = file ? file->stream() : history ? std::cout : discarded;
  // Comment lines before the header: which aerodynamics gave the numbers, and the start.
  out << fmt::format("# airplane simulate {}: {}\n# start: {}\n", m.airframe.name,
                     aerodynamics_text(m.airframe), start_text(o));
  // The control deflections beside the state, each row's as the flight applied them.
  const std::size_t n_controls = m.airframe.controls.size();
  const bool throttle = has_propulsion(m.airframe);
  const std::vector<std::string> extra = control_columns(m.airframe.controls, throttle);
  std::vector<double> extra_row(extra.size());
  const auto controls_row = [&](double t) {
    control_row(controls_at(schedule, f.environment.controls, t), n_controls, throttle, extra_row);
    return std::span<const double>(extra_row);
  };
  FlightCsvWriter csv(out, extra);
  long long rows = 0;
  const FlightResult r = fly(m.airframe, x0, f, [&](double t, const State& x) {
    csv.row(t, x, controls_row(t));
    ++rows;
    // A full disk ends the flight at once, not after it has been flown to the end.
    if (!out)
      throw RuntimeFailure(
          fmt::format("simulate: writing the history to {} failed at t = "
                      "{:.6g} s (is the disk full?)",
                      file ? o.output : std::string("stdout"), t));
  });
  // The lattice's evaluations whose decambering did not converge (this thread's, since fly()
  // began): said, never passed over (vortex_lattice.hpp, LatticeFailures).
  const LatticeFailures lattice = lattice_failures();
  if (lattice.count > 0) fmt::print(stderr, "airplane: simulate: warning: {}\n", describe(lattice));
  // A flight that stopped early, or was interrupted, keeps its complete history up to the
  // stop: every row whole, the file under its final name only once it is all written.
  out.flush();
  if (file) {
    file->commit();
  } else if (!out) {
    throw RuntimeFailure("simulate: writing the history to stdout failed");
  }
  if (o.model.json) {
    const auto last = flight_row(r.t, r.state);
    Json final_row = Json::object();
    for (std::size_t i = 0; i < flight_columns.size(); ++i) final_row[flight_columns[i]] = last[i];
    const auto last_controls = controls_row(r.t);
    for (std::size_t i = 0; i < extra.size(); ++i) final_row[extra[i]] = last_controls[i];
    const bool from_trim = o.initial.empty();
    print_json({{"model", m.airframe.name},
                {"aerodynamics", to_string(m.airframe.aerodynamics)},
                {"inputs", o.inputs},
                {"sideslip_deg", from_trim ? Json(sideslip_deg) : Json()},
                {"bank_deg", from_trim && o.bank_deg ? Json(*o.bank_deg) : Json()},
                {"trim", steady ? to_json(*steady) : Json()},
                {"integrator", to_string(f.method)},
                {"dt_s", o.dt},
                {"t_end_s", r.t},
                {"steps", r.steps},
                {"evaluations", r.evaluations},
                {"rows", rows},
                {"stop", to_string(r.reason)},
                {"message", r.message},
                {"lattice_unconverged_evaluations", lattice.count},
                {"lattice_worst_residual", lattice.residual},
                {"output", file ? Json(o.output) : Json()},
                {"final", std::move(final_row)}});
  } else if (file) {
    fmt::print("{}: {} rows, t = 0 ... {:.6g} s, {} steps of {} -> {} ({})\n", m.airframe.name,
               rows, r.t, r.steps, to_string(f.method), o.output, aerodynamics_text(m.airframe));
  }
  if (r.reason == StopReason::cancelled) {
    fmt::print(stderr, "airplane: simulate: interrupted by {} at t = {:.10g} s; {}\n",
               interrupt.signal_name(), r.t, history_text(file != nullptr, history, rows, o));
    return interrupt_exit_status(interrupt.signal_number());
  }
  if (!r.ok()) {
    fmt::print(stderr, "airplane: simulate: {}; {}\n", r.message,
               history_text(file != nullptr, history, rows, o));
    return 1;
  }
  return 0;
}

}  // namespace

void add_simulate(CLI::App& app, Registry& r) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = add_trimming_subcommand(
      app, "simulate",
      "fly the nonlinear model and write its history as CSV (the note's run by "
      "default: trim, 1 deg sideslip, 100 s, dt 0.01 s, the note's Euler scheme); with "
      "--cas-kt, --alpha-deg or --cl from the general trim, its controls held",
      o->model, o->trim, o->altitude_ft);
  CLI::Option* sideslip = cmd->add_option("--sideslip-deg", o->sideslip_deg,
                                          "initial sideslip, deg (default 1; 0 with --bank-deg)")
                              ->check(number_in(-90.0, 90.0, "deg"));
  CLI::Option* bank =
      cmd->add_option("--bank-deg", o->bank_deg,
                      "start banked: the trim rotated by this angle, deg, about the wind axis "
                      "(airspeed, alpha and sideslip unchanged) and released, the flight-test "
                      "spiral check (15 ... 20 deg typical); without a sideslip unless "
                      "--sideslip-deg is given")
          ->check(number_in(-90.0, 90.0, "deg"));
  cmd->add_option("--initial", o->initial,
                  "start from the state in this TOML file instead of trim + sideslip")
      ->check(CLI::ExistingFile)
      ->excludes(sideslip)
      ->excludes(bank);
  cmd->add_option("--inputs", o->inputs,
                  "pilot inputs: a TOML file of control time histories (steps, doublets, "
                  "pulses, ramps, tables) added to the start's controls (docs/inputs.md)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--dt", o->dt, "time step, s (adaptive: output interval) (default 0.01)")
      ->check(number_above(0.0, true, "s"));
  cmd->add_option("--duration", o->duration, "flight time, s (default 100)")
      ->check(number_above(0.0, false, "s"));
  cmd->add_option("--integrator", o->integrator,
                  "euler (the note's semi-implicit Euler), rk4, or dopri5 (adaptive)")
      ->check(one_of({"euler", "rk4", "dopri5"}));
  cmd->add_option("--every", o->every, "write one row every N steps (default 1)")
      ->check(whole_number_in(1, 1000000000000LL));
  cmd->add_option("-o,--output", o->output,
                  "write the CSV here instead of stdout (atomically: the file appears when "
                  "the flight ends)")
      ->check(output_file());
  cmd->add_option("--rtol", o->rtol, "dopri5 relative tolerance (default 1e-9)")
      ->check(number_above(0.0, true));
  cmd->add_option("--atol", o->atol, "dopri5 absolute tolerance (default 1e-9)")
      ->check(number_above(0.0, true));
  r.add(cmd, [o, sideslip, cmd] {
    o->sideslip_given = sideslip->count() > 0;
    o->altitude_given = cmd->count("--altitude-ft") > 0;
    return run(*o, cmd);
  });
}

}  // namespace airplane::cli
