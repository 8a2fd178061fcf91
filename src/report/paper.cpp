#include "airplane/report/paper.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>
#include <utility>
#include <variant>

#include <fmt/format.h>

#include "airplane/error.hpp"
#include "airplane/io/atomic_file.hpp"
#include "airplane/io/csv.hpp"
#include "airplane/io/model_file.hpp"
#include "airplane/bundled_models.hpp"
#include "airplane/report/json.hpp"
#include "airplane/report/plot.hpp"
#include "airplane/report/three_view.hpp"
#include "airplane/report/view.hpp"
#include "airplane/rule.hpp"
#include "airplane/study.hpp"
#include "airplane/version.hpp"

namespace airplane {
namespace {

namespace fs = std::filesystem;
namespace u = units;

double neutral_deg(const NeutralDihedral& n) { return n.dihedral / u::deg; }

// The note's own numbers, as printed (with NOTES.md's readings of the misprints).
namespace note {
constexpr double alpha_trim_deg = -1.9;
constexpr double cas_kt = 83.0;
constexpr double gamma0_eq17_deg = 6.9;      // printed "approx 6.9 deg"
constexpr double neutral_lo_deg = 6.0, neutral_hi_deg = 8.0;  // "crossed between 6-8 deg"
// Table A1, read in full (NOTES.md): dt, omega_x, omega_y, omega_z at t = 100 s.
constexpr double table_a1[3][4] = {{0.01, 0.00254935, 0.00456295, 0.01518767},
                                   {0.001, 0.00254426, 0.00446752, 0.01511564},
                                   {0.0001, 0.00254475, 0.00445811, 0.01511840}};
constexpr double table_a1_percent[3] = {0.18, 2.35, 0.45};
}  // namespace note

// A table written as CSV, JSON and HTML alike.
using Cell = std::variant<double, std::string>;
struct Table {
  std::string name;   // file stem
  std::string title;
  std::vector<std::string> columns;
  std::vector<std::vector<Cell>> rows;
};

std::string cell_text(const Cell& c, int precision = 6) {
  if (const auto* s = std::get_if<std::string>(&c)) return *s;
  const double v = std::get<double>(c);
  if (!std::isfinite(v)) return "";
  return fmt::format("{:.{}g}", v, precision);
}


std::string html_escape(const std::string& s) { return xml_escape(s); }

class Writer {
 public:
  explicit Writer(fs::path dir) : dir_(std::move(dir)) {}

  void text(const std::string& name, const std::string& content) {
    AtomicFile f(dir_ / name);
    f.stream() << content;
    f.commit();
    files_.push_back(dir_ / name);
  }

  void table(const Table& t) {
    std::string csv;
    for (std::size_t i = 0; i < t.columns.size(); ++i)
      csv += (i ? "," : "") + csv_quote(t.columns[i]);
    csv += "\n";
    for (const auto& row : t.rows) {
      for (std::size_t i = 0; i < row.size(); ++i) csv += (i ? "," : "") + csv_quote(cell_text(row[i], 10));
      csv += "\n";
    }
    text(t.name + ".csv", csv);
    Json rows = Json::array();
    for (const auto& row : t.rows) {
      Json r = Json::object();
      for (std::size_t i = 0; i < row.size(); ++i)
        std::visit([&](const auto& v) { r[t.columns[i]] = v; }, row[i]);
      rows.push_back(std::move(r));
    }
    text(t.name + ".json", dump({{"title", t.title}, {"rows", std::move(rows)}}) + "\n");
  }

  const std::vector<fs::path>& files() const { return files_; }

 private:
  fs::path dir_;
  std::vector<fs::path> files_;
};

std::string html_table(const Table& t, int precision = 6) {
  std::string h = "<table>\n<caption>" + html_escape(t.title) + "</caption>\n<tr>";
  for (const auto& c : t.columns) h += "<th>" + html_escape(c) + "</th>";
  h += "</tr>\n";
  for (const auto& row : t.rows) {
    h += "<tr>";
    for (const Cell& c : row) {
      const bool number = std::holds_alternative<double>(c);
      h += number ? "<td class=\"n\">" : "<td>";
      h += html_escape(cell_text(c, precision)) + "</td>";
    }
    h += "</tr>\n";
  }
  h += "</table>\n<p class=\"files\">" + t.name + ".csv, " + t.name + ".json</p>\n";
  return h;
}

std::string html_figure(const std::string& file, const std::string& caption) {
  return fmt::format("<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>\n",
                     file, html_escape(caption), html_escape(caption));
}

// A history's time and one component per sample.
PlotSeries history_series(const CaseResult& c, int component, const std::string& label, int color) {
  PlotSeries s;
  s.label = label;
  s.color = color;
  for (const HistorySample& h : c.history) {
    s.x.push_back(h.t);
    s.y.push_back(h.omega_b(component));
  }
  return s;
}

std::string rates_figure(const CaseResult& c, const std::string& title,
                         std::optional<std::pair<double, double>> y_range = std::nullopt) {
  PlotSpec p;
  p.title = title;
  p.y_range = y_range;
  p.x_label = "time, s";
  p.y_label = "body angular velocity, rad/s";
  p.include_zero_y = true;
  p.series = {history_series(c, 0, "ω_x (roll, p)", 0), history_series(c, 1, "ω_y (pitch, q)", 1),
              history_series(c, 2, "ω_z (yaw, r)", 2)};
  return plot_svg(p);
}

const CaseResult* case_at(const std::vector<CaseResult>& cases, double value) {
  for (const CaseResult& c : cases)
    if (std::abs(c.value - value) < 1e-9) return &c;
  return nullptr;
}

std::string num(double v, int decimals) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals) : std::string("–");
}

}  // namespace

PaperResult write_paper(const PaperOptions& o) {
  const auto started = std::chrono::steady_clock::now();
  const auto stage = [&](const std::string& what) {
    if (o.progress) o.progress(what);
    if (o.cancel && o.cancel->load()) throw RuntimeFailure("cancelled");
  };
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (!fs::is_directory(o.out_dir))
    throw InputError({o.out_dir.string()}, "cannot create the output folder");
  Writer out(o.out_dir);

  // The model.
  stage("reading the model");
  const std::string model_file = o.model.empty() ? resolve_model(default_model).string() : o.model;
  const AirframeSpec file_spec = read_model(model_file);
  const AirframeSpec spec = edited(file_spec, resolve_overrides(file_spec, o.overrides));
  const Airframe base = compile(spec);
  std::vector<std::string> planform_files = o.planform_models;
  if (planform_files.empty())
    for (const char* m : {"cessna150", "cessna150-elliptic", "cessna150-triangular"})
      planform_files.push_back(resolve_model(m).string());

  // The sweep of Fig. 4: the note's run at 0 ... 8 deg in 1 deg steps.
  stage("sweeping the dihedral (Fig. 2-4)");
  std::vector<double> dihedrals;
  std::vector<std::vector<SpecEdit>> cases;
  for (int g = 0; g <= 8; ++g) {
    dihedrals.push_back(g);
    cases.push_back(resolve_overrides(spec, dihedral_overrides(spec, g)));
  }
  StudyOptions so;
  so.altitude = o.altitude;
  const std::vector<CaseResult> sweep = run_cases(spec, cases, dihedrals, so, o.threads, o.cancel);
  if (sweep.size() != cases.size()) throw RuntimeFailure("cancelled");
  for (const CaseResult& c : sweep)
    if (!c.ok) throw RuntimeFailure(fmt::format("dihedral {} deg: {}", c.value, c.error));
  const CaseResult& flat = *case_at(sweep, 0.0);
  const CaseResult& eight = *case_at(sweep, 8.0);

  stage("finding the neutral dihedral");
  const NeutralDihedral neutral = neutral_dihedral(spec, 0.0, 8.0 * u::deg, o.altitude);
  const SteadyTurnDihedral turn = steady_turn_dihedral(spec, o.altitude);
  const RuleReport rule = rule_report(base, flat.trim);
  // The derivatives behind the rule: the model's, by surface, and the note's estimates.
  const LateralDerivatives all0 = lateral_derivatives(base, flat.trim);
  const LateralDerivatives wing0 = lateral_derivatives(base, flat.trim, SurfaceRole::wing);
  const LateralDerivatives fin0 = lateral_derivatives(base, flat.trim, SurfaceRole::fin);
  const NoteDerivatives est = note_derivatives(base, flat.trim);
  const Airframe one_deg =
      compile(edited(spec, resolve_overrides(spec, dihedral_overrides(spec, 1.0))));
  const double dihedral_effect =
      lateral_derivatives(one_deg, trim(one_deg, o.altitude), SurfaceRole::wing).L_beta / u::deg;

  stage("Section IV: planforms");
  std::vector<AirframeSpec> planform_specs;
  for (const std::string& f : planform_files) {
    const AirframeSpec s = read_model(f);
    planform_specs.push_back(edited(s, resolve_overrides(s, o.overrides)));
  }
  const std::vector<PlanformResult> planforms = planform_study(planform_specs, o.altitude, o.threads);

  stage("Table A1: the step-size study");
  ConvergenceOptions co;
  co.threads = o.threads;
  co.cancel = o.cancel;
  const ConvergenceStudy conv =
      convergence_study(base, with_sideslip(flat.trim, so.sideslip), so.flight.duration, co);

  // Tables.
  stage("writing tables and figures");
  const Mat3 I = base.inertia_b / u::slug_ft2;
  double htail_arm = 0, fin_arm = 0, htail_area = 0, fin_area = 0;
  for (const SurfaceInfo& s : base.surfaces) {
    if (s.role == SurfaceRole::htail) { htail_arm = -s.cp_cg_b.x() / u::ft; htail_area = s.area / u::ft2; }
    if (s.role == SurfaceRole::fin) { fin_arm = -s.cp_cg_b.x() / u::ft; fin_area = s.area / u::ft2; }
  }
  Table airframe{"airframe", "The airframe: the note's figures and the model's", {"quantity", "note", "model"}, {}};
  const auto arow = [&](const std::string& q, const Cell& n, const Cell& m) { airframe.rows.push_back({q, n, m}); };
  arow("gross weight W, lb", 1600.0, base.mass / u::lb);
  arow("wing area S, ft²", 157.0, base.reference_area / u::ft2);
  arow("wingspan b, ft", 33.3, base.reference_span / u::ft);
  arow("horizontal tail area S_t, ft²", 30.0, htail_area);
  arow("horizontal tail arm, ft", 11.97, htail_arm);
  arow("fin area S_v per panel, ft²", 20.0, fin_area);
  arow("fin arm l_f, ft", 13.07, fin_arm);
  arow("wing incidence, deg", 3.5, base.surfaces.empty() ? NAN : base.surfaces[0].incidence / u::deg);
  arow("wing zero-lift angle α_w0, deg", -2.9, rule.model.alpha_w0 / u::deg);
  arow("point masses", 19.0, static_cast<double>(base.masses.size()));
  arow("panels", 12.0, static_cast<double>(base.panels.size()));
  arow("I_xx, slug ft²", std::string("–"), I(0, 0));
  arow("I_yy, slug ft²", std::string("–"), I(1, 1));
  arow("I_zz, slug ft²", std::string("–"), I(2, 2));
  arow("I_xz (tensor element), slug ft²", std::string("–"), I(0, 2));
  out.table(airframe);

  const TrimResult& t0 = flat.trim;
  Table trim_t{"trim", "Trim: the power-off glide", {"quantity", "note", "model"}, {}};
  trim_t.rows = {{"angle of attack α (body), deg", note::alpha_trim_deg, t0.alpha / u::deg},
                 {"calibrated airspeed, kt", note::cas_kt, t0.cas / u::kt},
                 {"true airspeed, kt", std::string("–"), t0.tas / u::kt},
                 {"flight-path angle γ, deg", std::string("–"), t0.gamma / u::deg},
                 {"pitch attitude θ, deg", std::string("–"), t0.theta / u::deg},
                 {"lift coefficient C_L (S = 157 ft²)", 0.437, t0.cl},
                 {"lift-to-drag ratio", std::string("–"), t0.cl / t0.cd},
                 {"static margin, chords", std::string("–"), t0.static_margin},
                 {"altitude, ft", std::string("not given"), o.altitude / u::ft},
                 {"residual", std::string("–"), t0.residual}};
  out.table(trim_t);

  Table modes_t{"modes", "Modes about the trimmed glide, Γ = 0",
                {"mode", "real, 1/s", "imag, rad/s", "ω_n, rad/s", "ζ", "period, s", "t½ or t2, s"}, {}};
  for (const Mode& m : flat.modes)
    modes_t.rows.push_back({m.name, m.eigenvalue.real(), m.eigenvalue.imag(), m.natural_frequency,
                            m.damping_ratio, m.period, m.stable ? m.time_to_half : m.time_to_double});
  out.table(modes_t);
  {
    Json j = {{"modes", Json::array()}};
    for (const Mode& m : flat.modes) j["modes"].push_back(to_json(m));
    j.update(to_json(flat.linearization));
    out.text("linearization.json", dump(j) + "\n");
  }

  Table sweep_t{"sweep", "Dihedral sweep: the note's run (1° sideslip, 100 s) and the linear spiral mode",
                {"dihedral, deg", "spiral eigenvalue, 1/s", "fitted growth, 1/s", "difference, %",
                 "r(50 s), rad/s", "r(100 s), rad/s"}, {}};
  for (const CaseResult& c : sweep)
    sweep_t.rows.push_back({c.value, c.spiral, c.fit.valid ? c.fit.rate : NAN,
                            c.fit.valid ? 100 * (c.fit.rate - c.spiral) / std::abs(c.spiral) : NAN,
                            yaw_rate_at(c, 50.0), yaw_rate_at(c, 100.0)});
  out.table(sweep_t);
  {
    Json cases = Json::array();
    for (const CaseResult& c : sweep) cases.push_back(to_json(c, "dihedral_deg"));
    out.text("sweep-full.json",
             dump({{"cases", std::move(cases)}, {"neutral_dihedral_deg", neutral_deg(neutral)}}) +
                 "\n");
  }

  Table rule_t{"rule", "Rule of thumb, eq. (1): κ (eq. 24) and Γ0", {"quantity", "note", "ours"}, {}};
  rule_t.rows = {{"κ rectangular", std::string("3/4 ≈ 0.67 printed (2/3)"), rule.kappa_rectangular},
                 {"κ elliptic", std::string("3π/16 ≈ 0.59"), rule.kappa_elliptic},
                 {"κ triangular", std::string("1/2 = 0.50"), rule.kappa_triangular},
                 {"κ of the model's 4 + 4 wing strips", std::string("–"), rule.model.kappa},
                 {"Γ0, eq. (17) as printed (b = 30 ft), deg", note::gamma0_eq17_deg, rule.gamma0_eq17_as_printed / u::deg},
                 {"Γ0, eq. (17) with b = 33.3 ft, deg", std::string("–"), rule.gamma0_eq17_note_span / u::deg},
                 {"Γ0, rule with the model's κ, b, l_f, α_w, deg", std::string("–"), rule.model.gamma0 / u::deg},
                 {"Γ0 simulated (spiral eigenvalue = 0), deg", std::string("between 6 and 8"), neutral_deg(neutral)}};
  out.table(rule_t);
  {
    out.text("rule-full.json", dump(to_json(rule)) + "\n");
  }

  Table planform_t{"planforms", "Section IV in simulation: neutral dihedral by planform",
                   {"model", "planform", "κ", "κ model", "Γ0 rule, deg", "Γ0 rule (κ model), deg",
                    "Γ0 simulated, deg", "simulated ratio", "κ ratio"}, {}};
  for (const PlanformResult& p : planforms)
    planform_t.rows.push_back({p.model, std::string(to_string(p.planform)), p.kappa_exact, p.kappa_model,
                               p.gamma0_rule / u::deg, p.gamma0_rule_model / u::deg,
                               neutral_deg(p.neutral),
                               neutral_deg(p.neutral) / neutral_deg(planforms.front().neutral),
                               p.kappa_exact / planforms.front().kappa_exact});
  out.table(planform_t);

  Table conv_t{"table-a1", "Table A1: precision at t = 100 s",
               {"integrator", "Δt, s", "tolerance", "ω_x, rad/s", "ω_y, rad/s", "ω_z, rad/s",
                "ω_x error %", "ω_y error %", "ω_z error %", "steps"}, {}};
  for (const ConvergenceRow& r : conv.rows)
    conv_t.rows.push_back({std::string(to_string(r.method)) + (r.reference ? " (reference)" : ""), r.dt,
                           r.tolerance, r.omega.x(), r.omega.y(), r.omega.z(), r.percent.x(),
                           r.percent.y(), r.percent.z(), static_cast<double>(r.steps)});
  out.table(conv_t);
  {
    out.text("table-a1-full.json", dump(to_json(conv)) + "\n");
  }
  Table note_a1{"table-a1-note", "Table A1 as the note prints it (read in full)",
                {"Δt, s", "ω_x, rad/s", "ω_y, rad/s", "ω_z, rad/s"}, {}};
  for (const auto& r : note::table_a1) note_a1.rows.push_back({r[0], r[1], r[2], r[3]});
  note_a1.rows.push_back({std::string("error (Δt = 0.01 s)"), 0.00000460, 0.00010484, 0.00006927});
  note_a1.rows.push_back({std::string("percentage"), note::table_a1_percent[0], note::table_a1_percent[1],
                          note::table_a1_percent[2]});
  out.table(note_a1);

  Table chain{"gamma0-chain", "From the rule to the simulation: Γ0 step by step",
              {"step", "Γ0, deg"}, {}};
  chain.rows = {{"eq. (17) as printed: κ = 2/3, b = 30 ft", rule.gamma0_eq17_as_printed / u::deg},
                {"with the note's span b = 33.3 ft", rule.gamma0_eq17_note_span / u::deg},
                {"with the κ of 4 strips a side and the model's trim", rule.model.gamma0 / u::deg},
                {"the model's own derivatives, turn flown body-level (θ = 0)", neutral_deg(turn.level)},
                {"… in the glide's attitude θ (steady-turn criterion)", neutral_deg(turn.with_attitude)},
                {"simulation: spiral eigenvalue = 0", neutral_deg(neutral)}};
  out.table(chain);

  Table deriv{"derivatives", "Lateral derivatives at trim (Γ = 0): the note's estimates and the model's",
               {"derivative", "note's estimate", "model: wing", "model: fin", "model: all"}, {}};
  deriv.rows = {{"L_r, N m s (eq. 7)", est.L_r, wing0.L_r, fin0.L_r, all0.L_r},
                {"dL_β/dΓ, N m per rad² (eq. 12)", est.dL_beta_dGamma, dihedral_effect, 0.0, dihedral_effect},
                {"L_β at Γ = 0, N m", 0.0, wing0.L_beta, fin0.L_beta, all0.L_beta},
                {"N_β, N m", std::string("–"), wing0.N_beta, fin0.N_beta, all0.N_beta},
                {"N_r, N m s", std::string("–"), wing0.N_r, fin0.N_r, all0.N_r},
                {"N_r / N_β, s (eq. 10: −l_f/V)", est.N_r_over_N_beta, std::string("–"), fin0.N_r / fin0.N_beta, all0.N_r / all0.N_beta},
                {"L_p, N m s", std::string("–"), wing0.L_p, fin0.L_p, all0.L_p},
                {"N_p, N m s", std::string("–"), wing0.N_p, fin0.N_p, all0.N_p}};
  out.table(deriv);

  // Figures.
  out.text("fig1-airframe.svg", three_view_svg(base, "Fig. 1  Airframe model (reconstructed): 19 point masses, 12 flat panels"));
  // Fig. 2 and 3 at a scale that shows the slow modes; the first seconds' dutch roll (up to
  // 0.07 rad/s) is in the full-scale versions.
  out.text("fig2-rates-dihedral-0.svg",
           rates_figure(flat, "Fig. 2  History of angular velocity (Γ = 0)", std::pair{-0.004, 0.010}));
  out.text("fig3-rates-dihedral-8.svg",
           rates_figure(eight, "Fig. 3  History of angular velocity (Γ = 8°)", std::pair{-0.002, 0.002}));
  out.text("fig2-rates-dihedral-0-full.svg", rates_figure(flat, "Fig. 2, full scale (Γ = 0)"));
  out.text("fig3-rates-dihedral-8-full.svg", rates_figure(eight, "Fig. 3, full scale (Γ = 8°)"));
  {
    PlotSpec p;
    p.title = "Fig. 4  Effect of dihedral on spiral stability: yaw rate";
    p.x_label = "time, s";
    p.y_label = "yaw rate ω_z, rad/s";
    p.include_zero_y = true;
    p.y_range = std::pair{-0.0005, 0.0025};
    for (const CaseResult& c : sweep) {
      PlotSeries s = history_series(c, 2, fmt::format("Γ = {:g}°", c.value), static_cast<int>(c.value));
      s.dashed = static_cast<int>(c.value) % 2 == 1;
      p.series.push_back(std::move(s));
    }
    p.legend = PlotSpec::Legend::outside_right;
    out.text("fig4-yaw-rate-family.svg", plot_svg(p));
  }
  {
    PlotSpec p;
    p.title = "Spiral eigenvalue against dihedral";
    p.x_label = "dihedral Γ, deg";
    p.y_label = "spiral eigenvalue, 1/s";
    PlotSeries eig{"linear model (eigenvalue)", {}, {}, 0, true, false, Marker::circle, 1.5};
    PlotSeries fit{"nonlinear run (fit of ln|r|)", {}, {}, 1, false, false, Marker::diamond, 1.5};
    for (const CaseResult& c : sweep) {
      eig.x.push_back(c.value);
      eig.y.push_back(c.spiral);
      if (c.fit.valid) {
        fit.x.push_back(c.value);
        fit.y.push_back(c.fit.rate);
      }
    }
    // The three Gamma0 as dashed verticals named in the legend.
    double lo = 0, hi = 0;
    for (double y : eig.y) {
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
    const auto vertical = [&](double x, const std::string& label, int color) {
      return PlotSeries{label, {x, x}, {lo, hi}, color, true, true, Marker::none, 1.5};
    };
    p.series = {eig, fit,
                vertical(neutral_deg(neutral), fmt::format("simulated Γ0 = {:.2f}°", neutral_deg(neutral)), 3),
                vertical(rule.gamma0_eq17_as_printed / u::deg,
                         fmt::format("eq. (17) as printed: {:.2f}°", rule.gamma0_eq17_as_printed / u::deg), 4),
                vertical(rule.model.gamma0 / u::deg,
                         fmt::format("rule with the model's κ: {:.2f}°", rule.model.gamma0 / u::deg), 5)};
    p.references = {{false, 0.0, ""}};
    p.legend = PlotSpec::Legend::top_right;
    out.text("fig-spiral-eigenvalue.svg", plot_svg(p));
  }
  {
    // Root locus: each mode across the sweep, and a close-up of the slow modes.
    std::vector<std::string> names;
    for (const Mode& m : flat.modes) names.push_back(m.name);
    const Marker markers[] = {Marker::circle, Marker::square, Marker::diamond, Marker::triangle, Marker::cross};
    const auto locus = [&](bool zoom) {
      PlotSpec p;
      p.title = zoom ? "Root locus, Γ = 0 … 8°: slow modes" : "Root locus, Γ = 0 … 8°: all modes";
      p.x_label = "real part, 1/s";
      p.y_label = "imaginary part, rad/s";
      for (std::size_t k = 0; k < names.size(); ++k) {
        PlotSeries s{names[k], {}, {}, static_cast<int>(k), true, false, markers[k % 5], 1.0};
        for (const CaseResult& c : sweep)
          if (const Mode* m = mode_named(c.modes, names[k])) {
            s.x.push_back(m->eigenvalue.real());
            s.y.push_back(m->eigenvalue.imag());
          }
        if (!zoom || names[k] == "phugoid" || names[k] == "spiral") p.series.push_back(s);
      }
      p.references = {{true, 0.0, ""}};
      if (zoom) p.x_range = std::pair{-0.015, 0.035};
      return plot_svg(p);
    };
    out.text("fig-root-locus.svg", locus(false));
    out.text("fig-root-locus-slow.svg", locus(true));
  }
  {
    PlotSpec p;
    p.title = "Section IV: neutral dihedral against κ";
    p.x_label = "κ of the model's wing strips";
    p.y_label = "neutral dihedral Γ0, deg";
    PlotSeries sim{"simulated", {}, {}, 0, false, false, Marker::circle, 1.5};
    PlotSeries rl{"rule of thumb, eq. (1)", {}, {}, 1, true, true, Marker::square, 1.5};
    for (const PlanformResult& pl : planforms) {
      sim.x.push_back(pl.kappa_model);
      sim.y.push_back(neutral_deg(pl.neutral));
      rl.x.push_back(pl.kappa_model);
      rl.y.push_back(pl.gamma0_rule_model / u::deg);
    }
    p.series = {sim, rl};
    out.text("fig-planforms.svg", plot_svg(p));
  }
  {
    PlotSpec p;
    p.title = "Step-size study: error of ω at t = 100 s";
    p.x_label = "log10 of the step Δt, s";
    p.y_label = "log10 of |ω − ω_ref|, rad/s";
    PlotSeries e{"note's scheme (Euler), slope 1", {}, {}, 0, true, false, Marker::circle, 1.5};
    PlotSeries r{"RK4, slope 4", {}, {}, 1, true, false, Marker::square, 1.5};
    for (const ConvergenceRow& row : conv.rows) {
      if (row.reference || row.method == Method::dopri5) continue;
      PlotSeries& s = row.method == Method::euler ? e : r;
      s.x.push_back(std::log10(row.dt));
      s.y.push_back(std::log10(row.error.norm()));
    }
    p.series = {e, r};
    out.text("fig-step-size.svg", plot_svg(p));
  }

  // The page.
  const double r50 = yaw_rate_at(flat, 50), r100 = yaw_rate_at(flat, 100);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
       "<title>Dihedral for Spiral Stability: the reproduction</title>\n<style>\n"
       "body{font-family:system-ui,-apple-system,'Segoe UI',Helvetica,Arial,sans-serif;max-width:1180px;"
       "margin:2em auto;padding:0 1em;color:#222;line-height:1.45}\n"
       "h1{font-size:1.7em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}\n"
       ".pair{display:grid;grid-template-columns:minmax(0,3fr) minmax(0,2fr);gap:1.5em;align-items:start}\n"
       ".pair>*,.two>*{min-width:0}.scroll{overflow-x:auto}\n"
       ".two{display:grid;grid-template-columns:minmax(0,1fr) minmax(0,1fr);gap:1em;align-items:start}\n"
       "figure{margin:0}figure img{width:100%;border:1px solid #eee}figcaption{font-size:.9em;color:#555}\n"
       "table{border-collapse:collapse;font-size:.92em;margin:.5em 0}caption{text-align:left;font-weight:600;padding:.3em 0}\n"
       "th,td{border:1px solid #ddd;padding:.25em .5em}th{background:#f4f4f4}td.n{text-align:right;font-variant-numeric:tabular-nums}\n"
       ".files{font-size:.8em;color:#777;margin:.1em 0 1em}.why{background:#f8f8f2;border-left:4px solid #c9b458;padding:.5em 1em}\n"
       "code{background:#f2f2f2;padding:0 .2em}\n</style></head><body>\n";
  h += "<h1>Dihedral for Spiral Stability — the reproduction</h1>\n";
  h += fmt::format("<p>Everything on this page was computed by <code>airplane paper</code> (airplane {}) "
                   "from <code>{}</code> in {:.2f} s. Beside each result stands the note's own number; "
                   "where ours differ, the boxes say why. Tables are also in CSV and JSON beside this page.</p>\n",
                   AIRPLANE_VERSION, html_escape(fs::path(model_file).filename().string()), seconds);
  if (!o.overrides.empty()) {
    std::string set;
    for (const Override& v : o.overrides)
      set += fmt::format("{}<code>{}={}</code>", set.empty() ? "" : ", ", html_escape(v.key), v.value);
    h += "<p class=\"why\">The models were changed from their files (<code>--set</code>): " + set +
         ". The note's numbers beside ours are for the note's airframe.</p>\n";
  }
  h += "<h2>The airframe (Fig. 1)</h2>\n<div class=\"pair\">" +
       html_figure("fig1-airframe.svg", "Fig. 1 is lost; this is the model rebuilt from the note's figures.") +
       "<div>" + html_table(airframe, 5) + "</div></div>\n";
  h += "<div class=\"why\">Every figure the note gives is kept. Fig. 1 placed the masses; it is lost, so the "
       "masses sit where a Cessna 150 carries them, and the wing's station was set so that the airframe trims "
       "at the note's α = −1.9° (docs/model.md).</div>\n";
  h += "<p class=\"files\">In 3-D, in the browser: <a href=\"view.html\">view.html</a>, the airframe, the "
       "note's run at Γ = 0 (the spiral) and the modes at Γ = 0 and 8°, animated (it works offline; "
       "docs/view.md).</p>\n";
  h += "<h2>Trim</h2>\n" + html_table(trim_t, 5);
  h += fmt::format("<div class=\"why\">α and the calibrated airspeed match the note ({} and {} kt). The lift "
                   "slope of the table (0.093/deg) is the one the note's own trim figures imply. The glide "
                   "is flat (L/D = {:.1f}) because, like the note's, the model has no fuselage, gear or strut "
                   "drag. The note gives no altitude; ours starts at {:.0f} ft.</div>\n",
                   num(t0.alpha / u::deg, 3), num(t0.cas / u::kt, 2), t0.cl / t0.cd, o.altitude / u::ft);
  h += "<h2>Fig. 2 and Fig. 3: angular velocity at Γ = 0 and 8°</h2>\n<div class=\"two\">" +
       html_figure("fig2-rates-dihedral-0.svg", "Γ = 0: after the fast, well damped lateral oscillation the spiral to the right grows.") +
       html_figure("fig3-rates-dihedral-8.svg", "Γ = 8°: no spiral develops; the yaw rate decays.") + "</div>\n" +
       "<p class=\"files\">The first seconds' dutch roll reaches 0.07 rad/s, off these scales: see "
       "<a href=\"fig2-rates-dihedral-0-full.svg\">Fig. 2</a> and <a href=\"fig3-rates-dihedral-8-full.svg\">Fig. 3</a> "
       "at full scale.</p>\n";
  h += fmt::format("<div class=\"why\">As in the note: with no dihedral ω_x and ω_z grow slowly — a spiral to "
                   "the right (r(50 s) = {:.3e}, r(100 s) = {:.3e} rad/s); with 8° no spiral develops. "
                   "Ours grows more slowly than the note's (its Table A1 has ω_z(100 s) = 0.0151 rad/s, ours "
                   "{:.4f}): its spiral was more unstable, for reasons its lost Fig. 1 and tables hold "
                   "(mass layout, table data). ω_y shows the lightly damped phugoid (ζ = {:.3f}).</div>\n",
                   r50, r100, r100, mode_named(flat.modes, "phugoid") ? mode_named(flat.modes, "phugoid")->damping_ratio : NAN);
  h += "<h2>Fig. 4: the effect of dihedral</h2>\n<div class=\"pair\">" +
       html_figure("fig4-yaw-rate-family.svg", "Yaw rate for Γ = 0 … 8° in 1° steps (the first seconds are off the scale).") +
       "<div>";
  std::string crossing = "does not change sign";
  double worst_fit = 0.0;
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    if (i + 1 < sweep.size() && (yaw_rate_at(sweep[i], 100) > 0) != (yaw_rate_at(sweep[i + 1], 100) > 0))
      crossing = fmt::format("changes sign between {:g} and {:g}°", sweep[i].value, sweep[i + 1].value);
    if (std::abs(sweep[i].spiral) > 0.005 && sweep[i].fit.valid)
      worst_fit = std::max(worst_fit, std::abs(sweep[i].fit.rate / sweep[i].spiral - 1));
  }
  h += fmt::format("<div class=\"why\">The note: neutral spiral stability is crossed between 6 and 8°. "
                   "Ours: the spiral eigenvalue crosses zero at <b>{:.2f}°</b>; in the nonlinear runs "
                   "r(100 s) {}. Where |eigenvalue| &gt; 0.005/s the growth rate fitted to ln|r| of the "
                   "nonlinear run agrees with the linear eigenvalue within {:.1f}%.</div>\n",
                   neutral_deg(neutral), crossing, 100 * worst_fit);
  h += "</div></div>\n<div class=\"scroll\">" + html_table(sweep_t, 4) + "</div>\n";
  h += "<h2>The spiral eigenvalue and the rule of thumb</h2>\n<div class=\"pair\">" +
       html_figure("fig-spiral-eigenvalue.svg", "Spiral eigenvalue against dihedral, with the rule's Γ0.") +
       "<div>" + html_table(rule_t, 4) + "</div></div>\n";
  h += "<h2>Why the simulated Γ0 is below the rule's</h2>\n<div class=\"pair\"><div class=\"scroll\">" +
       html_table(chain, 4) + html_table(deriv, 4) + "</div>";
  h += fmt::format(
      "<div class=\"why\"><p>The rule is the classical spiral criterion L<sub>β</sub>N<sub>r</sub> − "
      "L<sub>r</sub>N<sub>β</sub> = 0 with the note's estimate of each derivative. With the model's own: "
      "the weathervane N<sub>r</sub>/N<sub>β</sub> is {:+.1f}% off −l<sub>f</sub>/V (the wing's drag adds "
      "a little yaw damping); the fin's height above the CG cancels, since its rolling moments are its "
      "yawing moments times one ratio (L<sub>β</sub>/N<sub>β</sub> = L<sub>r</sub>/N<sub>r</sub> = {:.4f} m); "
      "the dihedral effect is {:+.1f}% off eq. (12). But L<sub>r</sub> of the strip-theory wing is "
      "{:+.1f}% off eq. (7): at the body's negative angle of attack a yaw rate raises the angle of attack "
      "of the faster wing as well as its speed (eq. 5 keeps c<sub>l</sub> fixed). With the model's "
      "derivatives and the turn flown body-level the neutral dihedral would be {:.2f}°.</p><p>The glide "
      "lowers it: the airframe glides nose-down (θ = {:.2f}°), so the rotation of a steady turn, which is "
      "about the vertical, has a body roll component p = −Ω sin θ into the turn, which the roll damping "
      "L<sub>p</sub> resists. The steady-turn criterion in the glide's attitude gives {:.2f}°, the "
      "eigenvalue's root {:.2f}° (docs/comparison.md).</p></div></div>\n",
      100 * (all0.N_r / all0.N_beta / est.N_r_over_N_beta - 1), fin0.L_beta / fin0.N_beta,
      100 * (dihedral_effect / est.dL_beta_dGamma - 1), 100 * (wing0.L_r / est.L_r - 1),
      neutral_deg(turn.level), t0.theta / u::deg, neutral_deg(turn.with_attitude), neutral_deg(neutral));
  h += "<h2>Section IV in simulation: planforms</h2>\n<div class=\"pair\">" +
       html_figure("fig-planforms.svg", "Simulated neutral dihedral and the rule, against the model's κ.") + "<div>";
  double worst_ratio = 0.0;
  for (const PlanformResult& p : planforms)
    worst_ratio = std::max(worst_ratio, std::abs((neutral_deg(p.neutral) / neutral_deg(planforms.front().neutral)) /
                                                 (p.kappa_exact / planforms.front().kappa_exact) - 1));
  h += fmt::format("<div class=\"why\">The note derived κ for other planforms but simulated only the "
                   "rectangular wing. In simulation the ratio Γ0(planform)/Γ0(rectangular) follows "
                   "κ(planform)/κ(rectangular) within {:.1f}%: the rule's dependence on the lift "
                   "distribution holds; its absolute level is set by the effects above.</div>\n",
                   100 * worst_ratio);
  h += "</div></div>\n<div class=\"scroll\">" + html_table(planform_t, 4) + "</div>\n";
  h += "<h2>Modes at Γ = 0</h2>\n<div class=\"scroll\">" + html_table(modes_t, 5) + "</div><div class=\"two\">" +
       html_figure("fig-root-locus.svg", "All modes, Γ = 0 … 8°.") +
       html_figure("fig-root-locus-slow.svg", "The phugoid and the spiral.") + "</div>\n";
  h += "<div class=\"why\">The note describes a stable short period and phugoid, a fast and highly damped lateral "
       "oscillation, and the spiral divergence; it gives no numbers. The modes are named by what their "
       "eigenvectors hold (linearization.json has the matrix and the eigenvectors).</div>\n";
  h += "<h2>Table A1: the step size</h2>\n<div class=\"two\"><div>" + html_table(note_a1, 8) + "</div>" +
       html_figure("fig-step-size.svg", "Error against step.") + "</div>\n<div class=\"scroll\">" +
       html_table(conv_t, 7) + "</div>\n";
  h += fmt::format("<div class=\"why\">Like the note's scheme, ours is first order: the observed order is "
                   "{:.3f} (the note's errors shrink elevenfold per tenfold step). RK4's is {:.2f}. Our "
                   "errors at Δt = 0.01 s ({:.2f}%, {:.2f}%, {:.2f}% for ω_x, ω_y, ω_z) are below the note's "
                   "(0.18%, 2.35%, 0.45%): our ω_y at 100 s is small (our spiral is slower and shallower), "
                   "and the note's scheme is our reading of \"advanced/reduced Euler\" (semi-implicit Euler, "
                   "NOTES.md).</div>\n",
                   conv.order_euler, conv.order_rk4, conv.rows[0].percent.x(), conv.rows[0].percent.y(),
                   conv.rows[0].percent.z());
  h += "<h2>The note's misprints</h2>\n<ul>\n"
       "<li>Eq. (7): the factor is 1/12, not ½.</li>\n"
       "<li>Eq. (2): rectangular κ = 2/3 (printed 3/4); end of Sec. II: κ = 2/3 (printed 1/3); Sec. IV "
       "\"square distribution κ = 3/8\": also 2/3.</li>\n"
       "<li>(B4): the prefactor is ¼, giving π/16.</li>\n"
       "<li>Eq. (17) uses b = 30 ft although b = 33.3 ft: 6.89° against 7.64°.</li>\n"
       "<li>The property list calls the horizontal-tail arm l_f; eq. (1)'s l_f is the fin arm, 13.07 ft. "
       "\"Appendix A, by Cauchy\" means Appendix B. \"51 bit mantissa\": IEEE doubles store 52 bits.</li>\n</ul>\n";
  h += "<p>Reproduce with <code>airplane paper --out DIR</code>. Conventions, equations and the model are in "
       "docs/.</p>\n</body></html>\n";
  // The 3-D view (docs/view.md): the note's run at Γ = 0, the spiral, and the modes at 0 and
  // 8 deg, each airframe compiled with the dihedral as the sweep's cases are.
  stage("the 3-D view");
  const auto at_dihedral = [&](double deg) {
    return compile(edited(spec, resolve_overrides(spec, dihedral_overrides(spec, deg))));
  };
  out.text("view.html", view_page(note_view_scene(at_dihedral(0.0), at_dihedral(8.0), o.altitude)));
  out.text("index.html", h);

  PaperResult r;
  r.files = out.files();
  r.neutral_dihedral_deg = neutral_deg(neutral);
  r.rule_gamma0_deg = rule.model.gamma0 / u::deg;
  return r;
}

}  // namespace airplane
