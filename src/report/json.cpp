#include "airplane/report/json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "airplane/aero/vortex_lattice.hpp"
#include "airplane/core/units.hpp"

namespace airplane {
namespace {

namespace u = units;

// A number written as the command line always has: 12 significant digits, null when not
// finite (JSON has no NaN).
double or_nan(bool valid, double v) { return valid ? v : std::numeric_limits<double>::quiet_NaN(); }

void quote(std::string& out, const std::string& s) {
  out += '"';
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20)
          out += fmt::format("\\u{:04x}", c);
        else
          out += ch;
    }
  }
  out += '"';
}

bool all_numbers(const Json& a) {
  if (a.empty()) return false;
  for (const Json& v : a)
    if (!v.is_number() && !v.is_null()) return false;
  return true;
}

void write(std::string& out, const Json& j, int indent, int depth, bool inline_) {
  const auto newline = [&](int level) {
    if (indent <= 0 || inline_) return;
    out += '\n';
    out.append(static_cast<std::size_t>(level * indent), ' ');
  };
  switch (j.type()) {
    case Json::value_t::object: {
      out += '{';
      bool first = true;
      for (const auto& [k, v] : j.items()) {
        if (!first) out += inline_ ? ", " : ",";
        first = false;
        newline(depth + 1);
        quote(out, k);
        out += indent > 0 ? ": " : ":";
        write(out, v, indent, depth + 1, inline_);
      }
      if (!first) newline(depth);
      out += '}';
      break;
    }
    case Json::value_t::array: {
      const bool in_line = inline_ || all_numbers(j);
      out += '[';
      bool first = true;
      for (const Json& v : j) {
        if (!first) out += in_line ? ", " : ",";
        if (!in_line) newline(depth + 1);
        first = false;
        write(out, v, indent, depth + 1, in_line);
      }
      if (!first && !in_line) newline(depth);
      out += ']';
      break;
    }
    case Json::value_t::string:
      quote(out, j.get_ref<const std::string&>());
      break;
    case Json::value_t::boolean:
      out += j.get<bool>() ? "true" : "false";
      break;
    case Json::value_t::number_integer:
      out += fmt::format("{}", j.get<long long>());
      break;
    case Json::value_t::number_unsigned:
      out += fmt::format("{}", j.get<unsigned long long>());
      break;
    case Json::value_t::number_float: {
      const double v = j.get<double>();
      out += std::isfinite(v) ? fmt::format("{:.12g}", v) : "null";
      break;
    }
    default:
      out += "null";
      break;
  }
}

}  // namespace

Json to_json(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json to_json(const Mat3& m) {
  Json rows = Json::array();
  for (int i = 0; i < 3; ++i) rows.push_back(to_json(Vec3(m.row(i).transpose())));
  return rows;
}

Json to_json(const TrimResult& t) {
  Json j = {{"altitude_ft", t.altitude / u::ft},
            {"alpha_deg", t.alpha / u::deg},
            {"gamma_deg", t.gamma / u::deg},
            {"theta_deg", t.theta / u::deg},
            {"cas_kt", t.cas / u::kt},
            {"tas_kt", t.tas / u::kt},
            {"eas_kt", t.eas / u::kt},
            {"q_lbf_ft2", t.q / u::lbf_ft2},
            {"cl", t.cl},
            {"cd", t.cd},
            {"lift_to_drag", t.cl / t.cd},
            {"cm_alpha_per_rad", t.cm_alpha},
            {"static_margin", t.static_margin},
            {"residual", t.residual}};
  // A level trim without propulsion: the ideal thrust along the flight path that holds it.
  if (t.ideal_thrust != 0.0) {
    j["ideal_thrust_lbf"] = t.ideal_thrust / u::lbf;
    j["ideal_thrust_note"] =
        "the model has no propulsion: an ideal thrust along the flight path at the CG balances "
        "the drag";
  }
  return j;
}

Json to_json(const SteadyTrim& t) {
  Json j = to_json(t.flight);
  Json controls = Json::object(), limits = Json::object();
  for (const TrimControl& c : t.control_values) {
    controls[c.name] = c.value / u::deg;
    limits[c.name] = {{"min", c.min ? Json(*c.min / u::deg) : Json(nullptr)},
                      {"max", c.max ? Json(*c.max / u::deg) : Json(nullptr)},
                      {"within", c.within_limits}};
  }
  j["controls_deg"] = std::move(controls);
  j["control_limits_deg"] = std::move(limits);
  if (t.has_propulsion) j["throttle"] = t.throttle;
  j["load_factor"] = t.load_factor;
  j["bank_deg"] = t.bank / u::deg;
  j["roll_deg"] = t.roll / u::deg;
  j["turn_rate_deg_s"] = t.turn_rate / u::deg;
  j["sideslip_deg"] = t.sideslip / u::deg;
  j["side_force_per_weight"] = t.side_force;
  Json unknowns = Json::object(), residuals = Json::object();
  for (const auto& [name, value] : t.unknowns) unknowns[name] = value;
  for (const auto& [name, value] : t.residuals) residuals[name] = value;
  j["unknowns"] = std::move(unknowns);
  j["residuals"] = std::move(residuals);
  j["within_limits"] = t.within_limits;
  j["iterations"] = t.iterations;
  return j;
}

namespace {

// One set of derivatives: the coefficients at the point and their derivatives, by name.
Json derivative_set(const CoefficientVector& values, const DerivativeMatrix& d,
                    const std::array<const char*, coefficient_count>& names) {
  Json v = Json::object(), out = Json::object();
  for (int i = 0; i < coefficient_count; ++i) {
    v[names[static_cast<std::size_t>(i)]] = values(i);
    Json row = Json::object();
    for (int j = 0; j < variable_count; ++j)
      row[derivative_variables[static_cast<std::size_t>(j)]] = d(i, j);
    out[names[static_cast<std::size_t>(i)]] = std::move(row);
  }
  return {{"values", std::move(v)}, {"derivatives", std::move(out)}};
}

Json control_column(const ControlDerivativeMatrix& d, Eigen::Index k,
                    const std::array<const char*, coefficient_count>& names) {
  Json out = Json::object();
  for (int i = 0; i < coefficient_count; ++i) out[names[static_cast<std::size_t>(i)]] = d(i, k);
  return out;
}

}  // namespace

Json to_json(const Derivatives& d) {
  Json controls = Json::object();
  for (std::size_t k = 0; k < d.controls.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    controls[d.controls[k]] = {
        {"stability_axes", control_column(d.stability_controls, i, stability_coefficients)},
        {"body_axes", control_column(d.body_controls, i, body_coefficients)}};
  }
  return {
      {"flight_point",
       {{"alpha_deg", d.alpha / u::deg},
        {"beta_deg", d.beta / u::deg},
        {"tas_m_s", d.airspeed},
        {"density_kg_m3", d.density},
        {"q_Pa", d.q}}},
      {"reference",
       {{"area_ft2", d.S / u::ft2},
        {"chord_ft", d.c / u::ft},
        {"span_ft", d.b / u::ft},
        {"mean_aerodynamic_chord_ft", d.mac / u::ft}}},
      {"units",
       "per rad of alpha, beta and each control; per unit of p_hat = p b/2V, q_hat = q c/2V, "
       "r_hat = r b/2V; moments about the CG"},
      {"stability_axes", derivative_set(d.stability_values, d.stability, stability_coefficients)},
      {"body_axes", derivative_set(d.body_values, d.body, body_coefficients)},
      {"controls_per_rad", std::move(controls)},
      {"x_cg_ft", d.x_cg / u::ft},
      {"x_np_ft", d.x_np / u::ft},
      {"static_margin_mac", d.static_margin},
      {"spiral_criterion", d.spiral},
      {"spiral_ratio_avl", d.spiral_ratio},
      {"spiral_stable", d.spiral > 0.0}};
}

Json to_json(const Mode& m, bool eigenvector) {
  Json j = {{"name", m.name},
            {"real_per_s", m.eigenvalue.real()},
            {"imag_rad_s", m.eigenvalue.imag()},
            {"natural_frequency_rad_s", m.natural_frequency},
            {"damping_ratio", m.damping_ratio},
            {"period_s", m.period},
            {"time_to_half_s", m.time_to_half},
            {"time_to_double_s", m.time_to_double},
            {"oscillatory", m.oscillatory},
            {"stable", m.stable},
            {"lateral_share", m.lateral_share}};
  if (eigenvector) {
    Json v = Json::object();
    for (int i = 0; i < linear_state_count; ++i)
      v[linear_states[static_cast<std::size_t>(i)].name] =
          Json::array({m.eigenvector(i).real(), m.eigenvector(i).imag()});
    j["eigenvector"] = std::move(v);
  }
  return j;
}

Json to_json(const Criterion& c) {
  return {{"quantity", c.quantity},
          {"symbol", c.symbol},
          {"unit", c.unit},
          {"value", std::isfinite(c.value) ? Json(c.value) : Json(nullptr)},
          {"level", level_number(c.level)},
          {"boundary", c.boundary},
          {"bound", c.bound},
          {"margin", c.margin},
          {"reference", c.reference}};
}

Json to_json(const ModeRating& r) {
  Json criteria = Json::array();
  for (const Criterion& c : r.criteria) criteria.push_back(to_json(c));
  return {{"mode", r.mode},
          {"level", level_number(r.level)},
          {"level_text", to_string(r.level)},
          {"boundary", r.decided_by().boundary},
          {"reference", r.decided_by().reference},
          {"criteria", std::move(criteria)}};
}

Json handling_json(const std::vector<ModeRating>& ratings, const HandlingOptions& o) {
  Json modes = Json::array();
  for (const ModeRating& r : ratings) modes.push_back(to_json(r));
  return {{"specification", "MIL-F-8785C"},
          {"class", to_string(o.airplane_class)},
          {"category", to_string(o.category)},
          {"worst_level", level_number(worst_level(ratings))},
          {"modes", std::move(modes)}};
}

Json to_json(const Linearization& lin) {
  Json states = Json::array();
  for (const LinearStateInfo& s : linear_states)
    states.push_back({{"name", s.name}, {"unit", s.unit}, {"meaning", s.meaning}});
  Json matrix = Json::array();
  for (int i = 0; i < linear_state_count; ++i) {
    Json row = Json::array();
    for (int k = 0; k < linear_state_count; ++k) row.push_back(lin.A(i, k));
    matrix.push_back(std::move(row));
  }
  Json inputs = Json::array(), input_matrix = Json::array();
  for (const LinearInput& in : lin.inputs) inputs.push_back({{"name", in.name}, {"unit", in.unit}});
  for (int i = 0; i < linear_state_count; ++i) {
    Json row = Json::array();
    for (Eigen::Index k = 0; k < lin.B.cols(); ++k) row.push_back(lin.B(i, k));
    input_matrix.push_back(std::move(row));
  }
  return {{"states", std::move(states)},  {"matrix", std::move(matrix)},
          {"inputs", std::move(inputs)},  {"input_matrix", std::move(input_matrix)},
          {"density_kg_m3", lin.density}, {"equilibrium_residual", lin.residual}};
}

Json to_json(const CaseResult& c, const std::string& value_key) {
  Json j = {{value_key, c.value}, {"ok", c.ok}};
  if (!c.ok) {
    j["error"] = c.error;
    return j;
  }
  j["spiral_per_s"] = c.spiral;
  j["spiral_fit_per_s"] = or_nan(c.fit.valid, c.fit.rate);
  if (!c.fit.valid && !c.fit.note.empty()) j["fit_note"] = c.fit.note;
  j["fit_window_s"] = Json::array({c.fit.t_start, c.fit.t_end});
  j["r_50_rad_s"] = yaw_rate_at(c, 50.0);
  j["r_100_rad_s"] = yaw_rate_at(c, 100.0);
  j["flight"] = to_string(c.flight.reason);
  if (!c.flight.ok()) j["flight_message"] = c.flight.message;
  if (c.neutral.evaluations > 0) {
    j["neutral_dihedral_deg"] = c.neutral.dihedral / u::deg;
    if (!c.neutral.found) j["neutral_dihedral_note"] = c.neutral.message;
  }
  j["trim"] = to_json(c.trim);
  Json modes = Json::array();
  for (const Mode& m : c.modes) modes.push_back(to_json(m, false));
  j["modes"] = std::move(modes);
  return j;
}

Json to_json(const RuleReport& r) {
  return {{"kappa",
           {{"rectangular", r.kappa_rectangular},
            {"elliptic", r.kappa_elliptic},
            {"triangular", r.kappa_triangular},
            {"model", r.model.kappa}}},
          {"gamma0_deg",
           {{"eq17_as_printed", r.gamma0_eq17_as_printed / u::deg},
            {"eq17_note_span", r.gamma0_eq17_note_span / u::deg},
            // The old name of eq17_note_span (it never used the model's span), kept for one
            // release.
            {"eq17_model_span", r.gamma0_eq17_note_span / u::deg},
            {"eq17_with_model_span", r.gamma0_eq17_with_model_span / u::deg},
            {"model", r.model.gamma0 / u::deg}}},
          {"model_inputs",
           {{"span_ft", r.model.span / u::ft},
            {"fin_arm_ft", r.model.fin_arm / u::ft},
            {"alpha_w_deg", r.model.alpha_w / u::deg},
            {"alpha_w0_deg", r.model.alpha_w0 / u::deg}}}};
}

Json to_json(const ConvergenceStudy& s) {
  Json rows = Json::array();
  for (const ConvergenceRow& r : s.rows) {
    rows.push_back({{"integrator", to_string(r.method)},
                    {"dt_s", r.dt},
                    {"tolerance", r.tolerance},
                    {"p_rad_s", r.omega.x()},
                    {"q_rad_s", r.omega.y()},
                    {"r_rad_s", r.omega.z()},
                    {"p_error", r.error.x()},
                    {"q_error", r.error.y()},
                    {"r_error", r.error.z()},
                    {"p_percent", r.percent.x()},
                    {"q_percent", r.percent.y()},
                    {"r_percent", r.percent.z()},
                    {"steps", r.steps},
                    {"evaluations", r.evaluations},
                    {"reference", r.reference}});
    if (r.diverged) {
      rows.back()["diverged"] = true;
      rows.back()["message"] = r.message;
    }
  }
  return {{"duration_s", s.duration},
          {"rows", std::move(rows)},
          {"order", {{"euler", s.order_euler}, {"rk4", s.order_rk4}, {"rk4_pairs", s.rk4_orders}}}};
}

Json to_json(const LatticeConvergence& s) {
  Json rows = Json::array();
  for (const LatticeConvergenceRow& r : s.rows) {
    Json modes = Json::array();
    for (const Mode& m : r.modes) modes.push_back(to_json(m, false));
    Json row = {{"refinement", r.refinement},
                {"vortices", r.vortices},
                {"strips", r.strips},
                {"alpha_deg", r.trim.alpha / u::deg},
                {"cl_alpha_per_rad", r.trim.cl_alpha},
                {"cm_alpha_per_rad", r.trim.cm_alpha},
                {"neutral_dihedral_deg", r.neutral.dihedral / u::deg}};
    // Stability axes at the glide: per rad, per p b/2V and r b/2V.
    const StabilityDerivatives& d = r.derivatives;
    row["derivatives"] = {
        {"CL_alpha", d.CL_alpha}, {"Cm_alpha", d.Cm_alpha}, {"CY_beta", d.CY_beta},
        {"Cl_beta", d.Cl_beta},   {"Cn_beta", d.Cn_beta},   {"Cl_p", d.Cl_p},
        {"Cn_p", d.Cn_p},         {"Cl_r", d.Cl_r},         {"Cn_r", d.Cn_r}};
    if (!r.neutral.found) row["neutral_dihedral_note"] = r.neutral.message;
    row["trim"] = to_json(r.trim);
    row["modes"] = std::move(modes);
    rows.push_back(std::move(row));
  }
  return {{"altitude_ft", s.altitude / u::ft}, {"rows", std::move(rows)}};
}

Json to_json(const PlanformResult& p, const PlanformResult& reference) {
  return {{"model", p.model},
          {"planform", to_string(p.planform)},
          {"kappa_exact", p.kappa_exact},
          {"kappa_model", p.kappa_model},
          {"gamma0_rule_deg", p.gamma0_rule / u::deg},
          {"gamma0_rule_model_kappa_deg", p.gamma0_rule_model / u::deg},
          {"gamma0_simulated_deg", p.neutral.dihedral / u::deg},
          {"ratio_simulated", p.neutral.dihedral / reference.neutral.dihedral},
          {"ratio_kappa_exact", p.kappa_exact / reference.kappa_exact},
          {"ratio_kappa_model", p.kappa_model / reference.kappa_model}};
}

Json to_json(const EnvelopeCase& c) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const TrimResult& f = c.trim.flight;
  Json controls = Json::object();
  for (const TrimControl& k : c.trim.control_values) controls[k.name] = k.value / u::deg;
  Json modes = Json::array();
  for (const Mode& m : c.modes) modes.push_back(to_json(m, false));
  Json j = {{"cas_kt", c.cas / u::kt}, {"trimmed", c.trimmed}};
  if (!c.trimmed) j["message"] = c.message;
  j["alpha_deg"] = c.trimmed ? f.alpha / u::deg : nan;
  j["cl"] = c.trimmed ? f.cl : nan;
  j["controls_deg"] = std::move(controls);
  if (c.trim.has_propulsion) j["throttle"] = c.trimmed ? c.trim.throttle : nan;
  j["gamma_deg"] = c.trimmed ? f.gamma / u::deg : nan;
  j["neutral_dihedral_deg"] = c.trimmed && c.neutral.found ? c.neutral.dihedral / u::deg : nan;
  if (c.trimmed && !c.neutral.found) j["neutral_dihedral_note"] = c.neutral.message;
  if (c.trimmed && !c.neutral.found) j["neutral_message"] = c.neutral.message;
  const auto root = [&](const NeutralDihedral& n) {
    return c.trimmed && n.found ? n.dihedral / u::deg : nan;
  };
  j["steady_turn_dihedral_deg"] = root(c.turn.with_attitude);
  j["steady_turn_level_path_dihedral_deg"] = root(c.turn.level);
  j["theta_deg"] = c.trimmed ? f.theta / u::deg : nan;
  j["rule_gamma0_deg"] = c.trimmed ? c.rule.gamma0 / u::deg : nan;
  j["rule"] = {{"kappa", c.trimmed ? c.rule.kappa : nan},
               {"span_ft", c.trimmed ? c.rule.span / u::ft : nan},
               {"fin_arm_ft", c.trimmed ? c.rule.fin_arm / u::ft : nan},
               {"alpha_w_deg", c.trimmed ? c.rule.alpha_w / u::deg : nan},
               {"alpha_w0_deg", c.trimmed ? c.rule.alpha_w0 / u::deg : nan}};
  j["modes"] = std::move(modes);
  if (c.trimmed) j["handling_qualities"] = handling_json(c.levels, c.handling);
  if (c.trimmed) j["trim"] = to_json(c.trim);
  return j;
}

Json to_json(const TrimSpeedPoint& p) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const TrimResult& f = p.trim.flight;
  Json j = {{"elevator_deg", p.elevator / u::deg}, {"trimmed", p.trimmed}};
  if (!p.trimmed) j["message"] = p.message;
  j["cas_kt"] = p.trimmed ? f.cas / u::kt : nan;
  j["tas_kt"] = p.trimmed ? f.tas / u::kt : nan;
  j["alpha_deg"] = p.trimmed ? f.alpha / u::deg : nan;
  j["cl"] = p.trimmed ? f.cl : nan;
  j["gamma_deg"] = p.trimmed ? f.gamma / u::deg : nan;
  j["throttle"] = p.trimmed ? p.trim.throttle : nan;
  j["within_limits"] = p.trimmed && p.trim.within_limits;
  return j;
}

Json aerodynamics_json(const Airframe& af) {
  if (af.aerodynamics != AeroModel::vortex_lattice || !af.lattice)
    return {{"aerodynamics", to_string(af.aerodynamics)}, {"panels", af.panels.size()}};
  return {{"aerodynamics", to_string(af.aerodynamics)},
          {"lattice_strips", af.lattice->strips()},
          {"lattice_horseshoes", af.lattice->elements()}};
}

std::string aerodynamics_text(const Airframe& af) {
  if (af.aerodynamics != AeroModel::vortex_lattice || !af.lattice)
    return fmt::format("strip theory, {} panels", af.panels.size());
  return fmt::format("vortex lattice, {} horseshoes on {} strips", af.lattice->elements(),
                     af.lattice->strips());
}

Json info_json(const Airframe& af) {
  // Area and area-weighted arm (CG x minus c.p. x) of all surfaces of a role.
  struct RoleSum {
    double area = 0.0, arm = 0.0;
  };
  const auto role_sum = [&](SurfaceRole role) {
    RoleSum r;
    for (const SurfaceInfo& s : af.surfaces)
      if (s.role == role) {
        r.arm += -s.cp_cg_b.x() * s.area;
        r.area += s.area;
      }
    if (r.area > 0.0) r.arm /= r.area;
    return r;
  };
  const RoleSum wing = role_sum(SurfaceRole::wing), htail = role_sum(SurfaceRole::htail),
                fin = role_sum(SurfaceRole::fin);
  double dihedral = 0.0;  // the first wing surface's
  for (const SurfaceInfo& s : af.surfaces)
    if (s.role == SurfaceRole::wing) {
      dihedral = s.dihedral;
      break;
    }
  Json surfaces = Json::array();
  for (const SurfaceInfo& s : af.surfaces)
    surfaces.push_back({{"name", s.name},
                        {"role", to_string(s.role)},
                        {"area_ft2", s.area / u::ft2},
                        {"span_ft", s.span / u::ft},
                        {"dihedral_deg", s.dihedral / u::deg},
                        {"incidence_deg", s.incidence / u::deg},
                        {"planform", s.sectioned ? "sections" : to_string(s.planform)},
                        {"panels", s.panel_count},
                        {"cp_from_cg_ft", to_json(Vec3(s.cp_cg_b / u::ft))}});
  // The items that carry their own inertia tensor (about their own CG, body axes), already
  // summed into inertia_slug_ft2 by the parallel-axis theorem.
  Json own_inertia = Json::array();
  for (std::size_t k = 0; k < af.masses.size(); ++k)
    if (!af.masses[k].inertia.isZero(0.0))
      own_inertia.push_back(
          {{"name", k < af.mass_names.size() ? af.mass_names[k] : std::string()},
           {"mass_lb", af.masses[k].mass / u::lb},
           {"inertia_slug_ft2", to_json(Mat3(af.masses[k].inertia / u::slug_ft2))}});
  // The control surfaces and every panel each covers.
  Json controls = Json::array();
  for (std::size_t c = 0; c < af.controls.size(); ++c) {
    Json panels = Json::array();
    for (const ControlPanel& p : af.control_panels)
      if (p.control == static_cast<int>(c))
        panels.push_back(
            {{"panel", p.index},
             {"surface", af.surfaces[static_cast<std::size_t>(
                                         af.panels[static_cast<std::size_t>(p.index)].surface)]
                             .name},
             {"gain", p.gain},
             {"hinge_xc", p.hinge_xc},
             {"sign", p.sign},
             {"hinge_axis", to_json(p.hinge_axis_b)}});
    Json control = {{"name", af.controls[c]}};
    const ControlLimits limits =
        c < af.control_limits.size() ? af.control_limits[c] : ControlLimits{};
    control["min_deg"] = limits.min ? Json(*limits.min / u::deg) : Json(nullptr);
    control["max_deg"] = limits.max ? Json(*limits.max / u::deg) : Json(nullptr);
    control["panels"] = std::move(panels);
    controls.push_back(std::move(control));
  }
  // The thrust items: where each pushes, along what, and its thrust law (propulsion.hpp).
  Json thrust = Json::array();
  for (const Thrust& t : af.thrusts)
    thrust.push_back({{"name", t.name},
                      {"position_ft", to_json(Vec3((t.r_cg_b + af.cg_datum) / u::ft))},
                      {"from_cg_ft", to_json(Vec3(t.r_cg_b / u::ft))},
                      {"direction", to_json(t.e_b)},
                      {"static_thrust_lbf", t.static_thrust / u::lbf},
                      {"zero_thrust_speed_kt", t.zero_thrust_speed / u::kt}});
  // The parasite drag items: where each acts and its drag area (aero/profile_drag.hpp).
  Json drag = Json::array();
  for (const DragItem& d : af.drags)
    drag.push_back({{"name", d.name},
                    {"position_ft", to_json(Vec3((d.r_cg_b + af.cg_datum) / u::ft))},
                    {"from_cg_ft", to_json(Vec3(d.r_cg_b / u::ft))},
                    {"area_ft2", d.area / u::ft2}});
  // The bodies (aero/body.hpp): where each starts, its size and what its loads are made from.
  Json bodies = Json::array();
  for (const Body& b : af.bodies)
    bodies.push_back({{"name", b.name},
                      {"nose_ft", to_json(Vec3((b.r_cg_b.front() + af.cg_datum) / u::ft))},
                      {"length_ft", b.length / u::ft},
                      {"fineness", b.fineness},
                      {"volume_ft3", b.volume / (u::ft2 * u::ft)},
                      {"wetted_area_ft2", b.wetted_area / u::ft2}});
  Json info = {{"model", af.name},
               {"file", af.source},
               {"controls", controls},
               {"thrust", std::move(thrust)},
               {"drag", std::move(drag)},
               {"bodies", std::move(bodies)},
               {"profile_drag_area_ft2", af.profile_drag_area / u::ft2},
               {"weight_lb", af.mass / u::lb},
               {"mass_kg", af.mass},
               {"cg_ft", to_json(Vec3(af.cg_datum / u::ft))},
               {"inertia_slug_ft2", to_json(Mat3(af.inertia_b / u::slug_ft2))},
               {"wing_area_ft2", wing.area / u::ft2},
               {"span_ft", af.reference_span / u::ft},
               {"dihedral_deg", dihedral / u::deg},
               {"reference_area_ft2", af.reference_area / u::ft2},
               {"reference_chord_ft", af.reference_chord / u::ft},
               {"reference_span_ft", af.reference_span / u::ft},
               {"mean_aerodynamic_chord_ft", af.mean_aerodynamic_chord / u::ft},
               {"htail_area_ft2", htail.area / u::ft2},
               {"htail_arm_ft", htail.arm / u::ft},
               {"fin_area_ft2", fin.area / u::ft2},
               {"fin_arm_ft", fin.arm / u::ft},
               {"panel_count", af.panels.size()},
               {"mass_count", af.masses.size()},
               {"own_inertia", std::move(own_inertia)},
               {"surfaces", std::move(surfaces)}};
  // A model without masses (an AVL geometry without its mass file): why it cannot fly.
  if (!af.no_mass.empty()) info["no_mass"] = af.no_mass;
  info["gravity_m_s2"] = af.gravity;
  if (af.density) info["density_kg_m3"] = *af.density;
  // The air's apparent mass, at the model's density or the default trims' (5000 ft).
  const double rho = apparent_mass_display_density(af);
  const ApparentMassBlocks am = apparent_mass_blocks(af, rho);
  info["apparent_mass"] = {{"on", af.apparent_mass},
                           {"density_kg_m3", rho},
                           {"mass_kg", to_json(am.mass)},
                           {"coupling_slug_ft", to_json(Mat3(am.coupling / (u::slug * u::ft)))},
                           {"inertia_slug_ft2", to_json(Mat3(am.inertia / u::slug_ft2))}};
  return info;
}

std::string dump(const Json& j, int indent) {
  std::string out;
  write(out, j, indent, 0, false);
  return out;
}

}  // namespace airplane
