// airplane paper: the whole reproduction of the note in one command.

#include <fmt/format.h>

#include "cli.hpp"

namespace airplane::cli {
namespace {

struct Options {
  std::string out = "paper-out";
  std::string model;
  std::vector<std::string> set;
  double altitude_ft = default_altitude_ft;
  int threads = 0;
  bool json = false;
};

int run(const Options& o) {
  PaperOptions p;
  p.out_dir = o.out;
  if (!o.model.empty()) p.model = resolve_model(o.model).string();
  p.altitude = o.altitude_ft * units::ft;
  p.threads = o.threads;
  p.overrides = set_overrides(o.set);
  PaperResult r;
  {
    Progress progress("paper");
    p.progress = [&](const std::string& what) { progress.stage(what); };
    r = write_paper(p);
  }
  if (o.json) {
    print_json({{"out", o.out},
                {"index", (std::filesystem::path(o.out) / "index.html").string()},
                {"files", r.files.size()},
                {"neutral_dihedral_deg", r.neutral_dihedral_deg},
                {"rule_gamma0_deg", r.rule_gamma0_deg}});
    return 0;
  }
  fmt::print("airplane paper: {} files in {}/, open {}/index.html\n", r.files.size(), o.out, o.out);
  fmt::print("  neutral spiral stability at {:.2f} deg of dihedral (rule of thumb: {:.2f} deg)\n",
             r.neutral_dihedral_deg, r.rule_gamma0_deg);
  return 0;
}

}  // namespace

void add_paper(CLI::App& app, Registry& r) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "paper",
      "reproduce the whole note: every figure (SVG) and table (CSV, JSON) and an "
      "index.html that compares them with the note's numbers");
  cmd->add_option("--out", o->out, "output folder (default paper-out)");
  cmd->add_option("--model", o->model, "model file or bundled name (default: cessna150)");
  add_set_option(cmd, o->set);
  add_altitude_option(cmd, o->altitude_ft);
  add_threads_option(cmd, o->threads);
  cmd->add_flag("--json", o->json, "print one JSON object on stdout");
  r.add(cmd, [o] { return run(*o); });
}

}  // namespace airplane::cli
