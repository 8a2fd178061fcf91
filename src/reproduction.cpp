#include "airplane/reproduction.hpp"

#include <fmt/format.h>

#include <chrono>

#include "airplane/error.hpp"

namespace airplane {

NoteReproduction reproduce_note(const ModelSource& source, const std::vector<Override>& overrides,
                                const std::vector<std::string>& planform_files,
                                const ReproductionOptions& o) {
  namespace u = units;
  const auto started = std::chrono::steady_clock::now();
  const auto stage = [&](const std::string& what) {
    if (o.progress) o.progress(what);
    if (o.cancel && o.cancel->load()) throw RuntimeFailure("cancelled");
  };
  NoteReproduction r;
  r.altitude = o.altitude;
  stage("reading the model");
  r.airframe = compile(source.spec(overrides));

  // The sweep of Fig. 4: the note's run at 0 ... 8 deg in 1 deg steps.
  stage("sweeping the dihedral (Fig. 2-4)");
  std::vector<std::vector<Override>> cases;
  for (int g = 0; g <= 8; ++g) {
    r.dihedrals_deg.push_back(g);
    cases.push_back(overrides);
    for (const Override& d : dihedral_overrides(source, g)) cases.back().push_back(d);
  }
  StudyOptions so;
  so.altitude = o.altitude;
  r.sweep = run_cases(source, cases, r.dihedrals_deg, so, o.threads, o.cancel);
  if (r.sweep.size() != cases.size()) throw RuntimeFailure("cancelled");
  for (const CaseResult& c : r.sweep)
    if (!c.ok) throw RuntimeFailure(fmt::format("dihedral {} deg: {}", c.value, c.error));
  const TrimResult& t0 = r.flat().trim;
  const auto at_dihedral = [&](double deg) {
    std::vector<Override> edits = overrides;
    for (const Override& d : dihedral_overrides(source, deg)) edits.push_back(d);
    return compile(source.spec(edits));
  };
  r.airframe_flat = at_dihedral(r.dihedrals_deg.front());
  r.airframe_eight = at_dihedral(r.dihedrals_deg.back());

  stage("finding the neutral dihedral");
  r.neutral = neutral_dihedral(source, overrides, 0.0, 8.0, o.altitude);
  r.turn = steady_turn_dihedral(source, o.altitude, overrides);
  r.rule = rule_report(r.airframe, t0);
  // The derivatives behind the rule: the model's, by surface, and the note's estimates.
  r.all = lateral_derivatives(r.airframe, t0);
  r.wing = lateral_derivatives(r.airframe, t0, SurfaceRole::wing);
  r.fin = lateral_derivatives(r.airframe, t0, SurfaceRole::fin);
  r.estimates = note_derivatives(r.airframe, t0);
  std::vector<Override> one_deg = overrides;
  for (const Override& d : dihedral_overrides(source, 1.0)) one_deg.push_back(d);
  const Airframe one = compile(source.spec(one_deg));
  r.dihedral_effect =
      lateral_derivatives(one, trim(one, o.altitude), SurfaceRole::wing).L_beta / u::deg;

  stage("Section IV: planforms");
  r.planforms = planform_study(planform_files, o.altitude, o.threads, overrides);

  stage("Table A1: the step-size study");
  ConvergenceOptions co;
  co.threads = o.threads;
  co.cancel = o.cancel;
  r.convergence =
      convergence_study(r.airframe, with_sideslip(t0, so.sideslip), so.flight.duration, co);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return r;
}

}  // namespace airplane
