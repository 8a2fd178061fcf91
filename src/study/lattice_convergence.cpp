#include "airplane/study/lattice_convergence.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>

#include "airplane/error.hpp"
#include "airplane/linearize.hpp"
#include "airplane/units.hpp"
#include "parallel.hpp"

namespace airplane {

AirframeSpec with_lattice_refinement(AirframeSpec spec, double refinement) {
  if (!(std::isfinite(refinement) && refinement > 0.0))
    throw InputError({"lattice refinement"},
                     fmt::format("expected a finite factor > 0, found {}", refinement));
  // n = max(1, round(r n_0)), n_0 the surface's own count or its default.
  const auto scaled = [&](int n0) {
    return static_cast<int>(std::max(1L, std::lround(refinement * static_cast<double>(n0))));
  };
  spec.aerodynamics = AeroModel::vortex_lattice;
  for (SurfaceSpec& s : spec.surfaces) {
    const int strips = s.lattice_strips > 0 ? s.lattice_strips : default_lattice_strips(s);
    const int chordwise = s.lattice_chordwise > 0 ? s.lattice_chordwise : default_lattice_chordwise;
    s.lattice_strips = scaled(strips);
    s.lattice_chordwise = scaled(chordwise);
  }
  return spec;
}

LatticeConvergence lattice_convergence(const AirframeSpec& spec,
                                       const LatticeConvergenceOptions& o) {
  LatticeConvergence study;
  study.altitude = o.altitude;
  // All bad refinements are found before any row runs.
  std::vector<AirframeSpec> specs;
  for (double r : o.refinements) specs.push_back(with_lattice_refinement(spec, r));
  study.rows.resize(specs.size());

  // The finest lattices first: they take longest (the influence matrix's factors grow as N^3).
  std::vector<std::size_t> order(specs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return o.refinements[a] > o.refinements[b];
  });
  std::atomic<std::size_t> finished{0};
  study_detail::parallel_for(order.size(), o.threads, [&](std::size_t k) {
    const std::size_t i = order[k];
    LatticeConvergenceRow& row = study.rows[i];
    const Airframe af = compile(specs[i]);
    row.refinement = o.refinements[i];
    row.vortices = static_cast<int>(af.lattice->elements());
    row.strips = static_cast<int>(af.lattice->strips());
    row.trim = trim(af, o.altitude);
    row.modes = find_modes(af, linearize(af, row.trim.state));
    row.neutral = neutral_dihedral(specs[i], 0.0, 8.0 * units::deg, o.altitude);
    const std::size_t n = ++finished;
    if (o.done) o.done(n);
  });
  return study;
}

}  // namespace airplane
