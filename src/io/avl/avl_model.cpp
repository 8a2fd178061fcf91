#include "airplane/io/avl/avl_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "airplane/aero/airframe.hpp"
#include "airplane/core/units.hpp"
#include "airplane/io/text_file.hpp"
#include "airplane/model/atmosphere.hpp"
#include "airplane/model/mass.hpp"
#include "airplane/model/sections.hpp"
#include "io/model_keys.hpp"
#include "io/text_lines.hpp"

namespace airplane {
namespace {

// A value the import produces, held to the model format's limit for the key it becomes
// (model_keys.hpp), so that the import builds nothing the model reader would refuse: an
// error at the AVL line that gave it. `shown` is the value as the AVL file writes it.
void check_limit(const SourceLocation& where, const std::string& what, double value,
                 SpecSection section, std::string_view key, double shown) {
  const io::NumberKey& k = io::number_key(section, key);
  if (k.range.contains(value)) return;
  const bool whole = k.shape == io::KeyShape::whole;
  throw InputError(
      where, fmt::format("{}: expected {}{} (the model format's limit for {}), "
                         "found {:g}",
                         what, whole ? "a whole number " : "a value ", k.range.phrase, key, shown));
}

// A number the import computes (a length times Lunit, ...) must stay finite.
double finite_si(const SourceLocation& where, const std::string& what, double value) {
  if (!std::isfinite(value))
    throw InputError(where, fmt::format("{}: expected a value that stays finite in SI units "
                                        "(times Lunit, Munit), found {:g}",
                                        what, value));
  return value;
}

// AVL's axes to ours (avl_doc.txt, "Coordinate system": X downstream, Y right, Z up).
// (0.0 - x: a zero stays +0, so that written files show no "-0".)
Vec3 body_of(const Vec3& avl) { return {0.0 - avl.x(), avl.y(), 0.0 - avl.z()}; }

// A name our keys can address (letters, digits, '_', '-'), unique among `used`.
std::string item_name(const std::string& raw, std::set<std::string>& used,
                      const std::string& fallback) {
  std::string s;
  for (char c : raw) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    if (ok)
      s += c;
    else if (!s.empty() && s.back() != '-')
      s += '-';
  }
  while (!s.empty() && s.back() == '-') s.pop_back();
  if (s.empty()) s = fallback;
  std::string name = s;
  for (int k = 2; used.count(name); ++k) name = fmt::format("{}-{}", s, k);
  used.insert(name);
  return name;
}

// XFOIL's coordinate file (AVL's AFILE): the airfoil's name on the first line, then x/c y/c
// pairs from the trailing edge round the leading edge back to it.
std::vector<std::array<double, 2>> read_coordinates(const std::filesystem::path& path,
                                                    const SourceLocation& named_at) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(named_at, fmt::format("AFILE: expected an airfoil coordinate file, found "
                                           "no file at '{}'",
                                           path.string()));
  const std::string text = read_text_file(path);
  std::vector<std::array<double, 2>> out;
  for (TextLines lines(text); lines.next();) {
    const std::string_view l = trim_blanks(lines.line());
    if (lines.number() == 1 || l.empty()) continue;  // the name
    double x = 0.0, y = 0.0;
    char extra = 0;
    if (std::sscanf(std::string(l).c_str(), "%lf %lf %c", &x, &y, &extra) != 2)
      throw InputError({path.string(), lines.number(), 0},
                       fmt::format("expected two numbers x/c y/c, found '{}'", l));
    out.push_back({x, y});
  }
  return out;
}

// The outline's y at x along one side (points in increasing x), linear, held at its ends.
double side_at(const std::vector<std::array<double, 2>>& side, double x) {
  if (x <= side.front()[0]) return side.front()[1];
  for (std::size_t i = 1; i < side.size(); ++i)
    if (x <= side[i][0]) {
      const double dx = side[i][0] - side[i - 1][0];
      const double t = dx > 0.0 ? (x - side[i - 1][0]) / dx : 1.0;
      return (1.0 - t) * side[i - 1][1] + t * side[i][1];
    }
  return side.back()[1];
}

// The thin-airfoil section of an AVL section: its camber line's integrals, CLAF's slope and
// CDCL's drag (avl_doc.txt, "NACA", "AIRFOIL", "AFILE", "CLAF", "CDCL").
NacaSection section_of(const AvlSection& c, const std::filesystem::path& base_dir,
                       double slope_share) {
  std::array<double, 3> integrals{0.0, 0.0, 0.0};
  std::string designation = "flat plate";
  try {
    switch (c.camber.kind) {
      case AvlCamber::Kind::flat:
        break;
      case AvlCamber::Kind::naca: {
        const NacaSection n = naca_four_digit(c.camber.naca);
        for (int k = 0; k < 3; ++k)
          integrals[static_cast<std::size_t>(k)] =
              naca_camber_integral(n.camber, n.camber_position, k);
        designation = "NACA " + c.camber.naca;
        break;
      }
      // AVL takes a coordinate airfoil's camber relative to the file's x axis (airutil.f,
      // GETCAM and NORMIT scale x and y by the x extent, rotate nothing): a tilted chord line
      // is incidence (docs/avl.md, "Camber from coordinates").
      case AvlCamber::Kind::coordinates:
        integrals = camber_line_integrals(c.camber.points, CamberDatum::x_axis);
        designation = "AIRFOIL coordinates";
        break;
      case AvlCamber::Kind::file: {
        std::filesystem::path p = c.camber.file;
        if (p.is_relative()) p = base_dir / p;
        integrals = camber_line_integrals(read_coordinates(p, c.camber.where), CamberDatum::x_axis);
        designation = "AFILE " + c.camber.file;
        break;
      }
    }
  } catch (const InputError& e) {
    if (!e.where().file.empty()) throw;
    throw InputError(c.camber.where, e.detail());
  }
  // AVL's default slope is thin-airfoil theory's, 2 pi per rad (CLaf = 1).
  NacaSection s = thin_airfoil_section(designation, integrals, slope_share * c.claf.value_or(1.0));
  if (c.cdcl) {
    try {
      check_cdcl(*c.cdcl);
    } catch (const InputError& e) {
      throw InputError(c.cdcl_where, "CDCL: " + e.detail());
    }
    s.cdcl = c.cdcl;
  }
  return s;
}

// A key of everything that makes an AVL section's airfoil, so that equal ones share a table.
std::string section_key(const AvlSection& c, double slope_share) {
  std::string k = fmt::format("{}|{}|{}|{}|{}", static_cast<int>(c.camber.kind), c.camber.naca,
                              c.camber.file, c.claf.value_or(1.0), slope_share);
  for (const auto& p : c.camber.points) k += fmt::format("|{:.17g},{:.17g}", p[0], p[1]);
  if (c.cdcl)
    for (double v : *c.cdcl) k += fmt::format("|{:.17g}", v);
  return k;
}

// Which role a surface plays: the largest horizontal surface is the wing, a vertical one
// (more extent in Z than in Y) a fin, another horizontal one behind the wing a tail.
struct RoleGuess {
  bool noted = false;  // the role is the annotation's
  SurfaceRole role = SurfaceRole::other;
  bool vertical = false;
  double area = 0.0;
  double x = 0.0;  // mean leading-edge x, body axes
};

// The KEY=VALUE words of annotations (AvlSurface::annotations, AvlGeometry::annotations).
std::map<std::string, std::pair<std::string, SourceLocation>> annotations_of(
    const std::vector<std::pair<std::string, SourceLocation>>& annotations) {
  std::map<std::string, std::pair<std::string, SourceLocation>> out;
  for (const auto& [text, where] : annotations) {
    std::size_t i = 0;
    while (i < text.size()) {
      while (i < text.size() && text[i] == ' ') ++i;
      const std::size_t b = i;
      while (i < text.size() && text[i] != ' ') ++i;
      const std::string word = text.substr(b, i - b);
      if (word.empty()) continue;
      const std::size_t eq = word.find('=');
      if (eq == std::string::npos || eq == 0)
        throw InputError(where, fmt::format("{}: expected KEY=VALUE words, found '{}'",
                                            avl_annotation_tag, word));
      out[word.substr(0, eq)] = {word.substr(eq + 1), where};
    }
  }
  return out;
}

double annotation_number(const std::pair<std::string, SourceLocation>& v, const char* key) {
  char* end = nullptr;
  const double x = std::strtod(v.first.c_str(), &end);
  if (v.first.empty() || *end != '\0' || !std::isfinite(x))
    throw InputError(v.second, fmt::format("{}: {}: expected a number, found '{}'",
                                           avl_annotation_tag, key, v.first));
  return x;
}

// Surfaces of one AVL component (avl_doc.txt, "COMPONENT": "grouped together into a composite
// virtual surface", no finite core between them) are one lattice component of ours: the
// component number on each surface that shares its number with another, none on the others.
void join_components(AirframeSpec& spec, const std::vector<int>& components,
                     std::vector<std::string>& notes) {
  std::map<int, std::vector<std::size_t>> members;
  for (std::size_t k = 0; k < components.size(); ++k) members[components[k]].push_back(k);
  for (const auto& [number, surfaces] : members) {
    if (surfaces.size() < 2) continue;
    std::string names;
    for (std::size_t k : surfaces) {
      spec.surfaces[k].component = number;
      names += (names.empty() ? "'" : ", '") + spec.surfaces[k].name + "'";
    }
    notes.push_back(
        fmt::format("component {}: the surfaces {} are one lattice component, as "
                    "AVL joins them (component = {})",
                    number, names, number));
  }
}

}  // namespace

BodyProfile read_body_file(const std::filesystem::path& path, const SourceLocation& named_at) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(named_at, fmt::format("BFILE: expected a body shape file, found no file at "
                                           "'{}'",
                                           path.string()));
  std::vector<std::array<double, 2>> points;
  for (const auto& p : read_coordinates(path, named_at)) points.push_back(p);
  if (points.size() < 3)
    throw InputError({path.string()}, fmt::format("expected at least 3 points x y round the "
                                                  "body's outline, found {}",
                                                  points.size()));
  // Split at the nose (the least x) into the two sides, each in increasing x.
  const auto nose = std::min_element(points.begin(), points.end(),
                                     [](const auto& a, const auto& b) { return a[0] < b[0]; });
  std::vector<std::array<double, 2>> first(points.begin(), nose + 1), second(nose, points.end());
  std::reverse(first.begin(), first.end());
  const double x0 = (*nose)[0];
  const double x1 = std::max(first.back()[0], second.back()[0]);
  if (!(x1 > x0))
    throw InputError({path.string()}, "expected a body of some length, found every point at one x");
  // 41 stations, cosine-spaced (finer at the nose and the tail, where the area changes most).
  BodyProfile out;
  out.nose_x = x0;
  constexpr int n = 40;
  for (int k = 0; k <= n; ++k) {
    const double x = x0 + 0.5 * (1.0 - std::cos(3.141592653589793 * k / n)) * (x1 - x0);
    const double a = side_at(first, x), b = side_at(second, x);
    out.x.push_back(x - x0);
    out.diameter.push_back(std::abs(a - b));
    out.center.push_back(0.5 * (a + b));
  }
  return out;
}

bool is_avl_file(const std::filesystem::path& path) {
  std::string e = path.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ".avl";
}

std::filesystem::path default_mass_file(const std::filesystem::path& avl_path) {
  std::filesystem::path p = avl_path;
  return p.replace_extension(".mass");
}

namespace {

// AVL's Sref, Cref, Bref: the reference quantities of every coefficient (and of C_L); the
// header's other keys, noted (symmetry, CDp, Mach) or refused.
void import_header(const AvlGeometry& g, bool has_mass, double L, AvlImport& out) {
  AirframeSpec& spec = out.spec;
  spec.reference.where = g.where;
  if (g.sref > 0.0) spec.reference.area = g.sref * L * L;
  if (g.cref > 0.0) spec.reference.chord = g.cref * L;
  if (g.bref > 0.0) spec.reference.span = g.bref * L;
  if (!has_mass)
    out.warnings.push_back(fmt::format(
        "{}: no mass file (expected {} beside it, or --mass FILE.mass): lengths are taken as "
        "metres and the model is geometry only: info, draw and view show it, flights refuse it",
        g.where.file, default_mass_file(g.where.file).filename().string()));
  if (g.iysym != 0)
    out.notes.push_back(
        fmt::format("iYsym = {}: the file's surfaces are mirrored about Y = 0 to "
                    "make the whole airplane (its flight need not be symmetric)",
                    g.iysym));
  if (g.izsym != 0)
    out.notes.push_back(
        fmt::format("iZsym = {} (ground effect at Z = {:.6g}): not modelled, "
                    "the airplane flies in free air",
                    g.izsym, g.zsym));
  // CDp: a drag coefficient on Sref along the free stream at XYZref, which AVL's trim takes
  // as the CG (avl_doc.txt, "CDp = default profile drag coefficient added to geometry, applied
  // at XYZref"): a profile drag area CDp Sref at the CG.
  if (g.cdp && *g.cdp != 0.0) {
    if (!(*g.cdp > 0.0))
      throw InputError(g.cdp_where, fmt::format("the header: CDp: expected a number >= 0, "
                                                "found {:g}",
                                                *g.cdp));
    spec.profile_drag_area = finite_si(g.cdp_where, "CDp Sref", *g.cdp * g.sref * L * L);
    out.notes.push_back(
        fmt::format("CDp = {:.6g} of the header: a profile drag area CDp Sref = {:.6g} m^2 along "
                    "the flight path at the CG ([model] profile_drag_area_m2)",
                    *g.cdp, spec.profile_drag_area));
  }
  if (g.mach != 0.0)
    out.notes.push_back(
        fmt::format("Mach {:.6g} of the header: not used (the flight's own Mach "
                    "number sets the atmosphere's state)",
                    g.mach));
}

// The bodies: each BODY with its BFILE as a [[body]].
void import_bodies(const AvlGeometry& g, double L, const std::filesystem::path& base_dir,
                   AvlImport& out) {
  AirframeSpec& spec = out.spec;
  // Each BODY with its BFILE as a [[body]] (aero/body.hpp): AVL's node placement (amake.f,
  // MAKEBODY) x = Xtran + Xscale x, Z = Ztran + Zscale y of the outline's centre line and the
  // radius sqrt(Yscale Zscale) t / 2 of its thickness t; its mass stays the mass file's.
  std::set<std::string> body_names;
  for (const AvlBody& b : g.bodies) {
    if (b.bfile.empty()) {
      out.notes.push_back(
          fmt::format("BODY '{}' ({}): no BFILE, so no shape: left out", b.name, b.where.str()));
      continue;
    }
    std::filesystem::path file(b.bfile);
    if (file.is_relative()) file = base_dir / file;
    const BodyProfile p = read_body_file(file, b.where);
    BodySpec body;
    body.name = item_name(b.name, body_names, "body");
    body.where = b.where;
    const double sx = b.scale.x(), sr = std::sqrt(std::abs(b.scale.y() * b.scale.z()));
    body.nose = L * body_of(Vec3(b.translate.x() + sx * p.nose_x, b.translate.y(),
                                 b.translate.z() + b.scale.z() * p.center.front()));
    body.length = L * sx * p.x.back();
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      body.stations.push_back(L * sx * p.x[i]);
      body.width.push_back(L * sr * p.diameter[i]);
      body.height.push_back(L * sr * p.diameter[i]);
      body.center_z.push_back(-L * b.scale.z() * (p.center[i] - p.center.front()));
    }
    body.stations.back() = body.length;
    if (b.y_duplicate)
      out.notes.push_back(
          fmt::format("BODY '{}' ({}): YDUPLICATE not read: one body on its own "
                      "line only",
                      b.name, b.where.str()));
    out.notes.push_back(
        fmt::format("BODY '{}' ({}): a [[body]] from {} ({:.4g} m long); its "
                    "mass is the mass file's",
                    b.name, b.where.str(), b.bfile, body.length));
    spec.bodies.push_back(std::move(body));
  }
}

// Roles: the largest horizontal surface is the wing; vertical ones are fins; horizontal ones
// behind the wing tails; the rest (a canard) other.
void assign_roles(AirframeSpec& spec, const std::vector<RoleGuess>& roles) {
  std::size_t wing = roles.size();
  for (std::size_t k = 0; k < roles.size(); ++k)
    if (!roles[k].vertical && (wing == roles.size() || roles[k].area > roles[wing].area)) wing = k;
  for (std::size_t k = 0; k < roles.size(); ++k) {
    SurfaceSpec& s = spec.surfaces[k];
    if (roles[k].noted)
      s.role = roles[k].role;
    else if (k == wing || (wing < roles.size() && !roles[k].vertical &&
                           spec.surfaces[wing].name + "-image" == s.name))
      s.role = SurfaceRole::wing;
    else if (roles[k].vertical)
      s.role = SurfaceRole::fin;
    else if (wing < roles.size() && roles[k].x < roles[wing].x)
      s.role = SurfaceRole::htail;
    else
      s.role = SurfaceRole::other;
  }
}

// The masses (avl_doc.txt, "Mass Input File"): each item at its own CG with its own inertia;
// the mass file's g and rho. Without a mass file the model is geometry only.
void import_masses(const AvlGeometry& g, const std::optional<AvlMass>& mass, double L, double M,
                   AvlImport& out) {
  AirframeSpec& spec = out.spec;
  if (mass) {
    out.has_mass = true;
    std::set<std::string> names;
    int k = 0;
    for (const AvlMassItem& it : mass->items) {
      ++k;
      PointMassSpec m;
      m.name = item_name(it.comment, names, fmt::format("item-{}", k));
      m.mass = finite_si(it.where, "mass", M * it.mass);
      m.position = L * body_of(it.position);
      if (!m.position.allFinite()) finite_si(it.where, "x y z", m.position.norm());
      // Products of inertia in our axes: Ixy = int x y dm changes sign with x -> -x, Iyz with
      // z -> -z; Ixz keeps it.
      const double s = M * L * L;
      const InertiaComponents c = {s * it.inertia[0], s * it.inertia[1],
                                   s * it.inertia[2], 0.0 - s * it.inertia[3],
                                   s * it.inertia[4], 0.0 - s * it.inertia[5]};
      m.inertia = inertia_tensor(c);
      if (!m.inertia.allFinite()) finite_si(it.where, "Ixx Iyy Izz Ixy Ixz Iyz", INFINITY);
      if (const std::string fault = inertia_fault(m.inertia, false); !fault.empty())
        throw InputError(it.where,
                         fmt::format("item '{}': Ixx Iyy Izz Ixy Ixz Iyz: {}", m.name, fault));
      // AVL takes an item's tensor as given; so do we, saying so, when no body could have it.
      if (const std::string fault = inertia_fault(m.inertia); !fault.empty()) {
        m.inertia_as_given = true;
        out.notes.push_back(
            fmt::format("item '{}' ({}): its own inertia is taken as given, as "
                        "AVL takes it, though {}",
                        m.name, it.where.str(), fault));
      }
      m.where = it.where;
      m.inertia_where = it.where;
      if (m.mass > 0.0) spec.masses.push_back(std::move(m));
    }
    // The mass properties' faults (no mass, a singular inertia) are the mass file's.
    spec.masses_where = mass->where;
    // g and rho: the model's defaults for its flights, as AVL's, in the named units
    // (avl_doc.txt: "Must be in the unit names given above"), unless export_avl() noted that
    // the model flies in the standard atmosphere (it must give AVL a rho all the same).
    spec.environment.where = mass->where;
    const double ln = mass->lname_si;
    if (mass->g) spec.environment.gravity = *mass->g * ln / (mass->tname_si * mass->tname_si);
    const auto header = annotations_of(g.annotations);
    const auto standard = header.find("density");
    if (standard != header.end() && standard->second.first != "standard")
      throw InputError(standard->second.second,
                       fmt::format("{} density: expected 'standard', found '{}'",
                                   avl_annotation_tag, standard->second.first));
    if (mass->rho && standard == header.end()) {
      spec.environment.density = *mass->rho * mass->mname_si / (ln * ln * ln);
      out.notes.push_back(fmt::format(
          "rho of the mass file: the model flies in air of constant density {:.6g} kg/m^3, as "
          "AVL does, whatever its altitude (an imported model file's [environment] can change "
          "it)",
          *spec.environment.density));
    }
  } else {
    spec.no_mass = fmt::format(
        "{} has no mass file: expected {} beside it or --mass FILE.mass "
        "(info and draw work without one)",
        g.where.file, default_mass_file(g.where.file).filename().string());
  }
}

// What the import of the surfaces shares: the names given so far, one airfoil per distinct
// camber line, the roles' clues and AVL's component of each surface made.
struct SurfaceImport {
  const AvlGeometry& g;
  double L;  // m per length of the files
  const std::filesystem::path& base_dir;
  AvlImport& out;
  std::set<std::string> surface_names, airfoil_names;
  std::map<std::string, std::string> airfoil_of_key;
  bool design_noted = false, cdcl_missing = false;
  std::vector<RoleGuess> roles;
  // AVL's component of each surface made (ainput.f, amake.f): COMPONENT's Lcomp, else the
  // surface's own number, counting YDUPLICATE images (which share their original's).
  std::vector<int> components;
  int avl_surfaces = 0;
};

using Annotations = std::map<std::string, std::pair<std::string, SourceLocation>>;

const std::pair<std::string, SourceLocation>* noted(const Annotations& notes, const char* key) {
  const auto it = notes.find(key);
  return it == notes.end() ? nullptr : &it->second;
}

// NOALBE and NOLOAD surfaces are not part of the airplane: left out, saying so; NOWAKE is
// noted; YDUPLICATE needs iYsym = 0.
bool left_out(const AvlSurface& f, SurfaceImport& in) {
  if (f.noalbe || f.noload) {
    in.out.notes.push_back(
        fmt::format("SURFACE '{}' ({}): {} - not part of the airplane (a ground "
                    "plane, a wall, another aircraft): left out",
                    f.name, f.where.str(), f.noload ? "NOLOAD" : "NOALBE"));
    return true;
  }
  if (f.nowake)
    in.out.notes.push_back(
        fmt::format("SURFACE '{}' ({}): NOWAKE - flown as a lifting surface "
                    "with its wake",
                    f.name, f.where.str()));
  if (in.g.iysym != 0 && f.y_duplicate)
    throw InputError(f.y_duplicate_where,
                     fmt::format("SURFACE '{}': YDUPLICATE: expected it only with "
                                 "iYsym = 0 (AVL's rule), found iYsym = {}",
                                 f.name, in.g.iysym));
  return false;
}

// The section's airfoil: one per distinct camber line, CLAF and CDCL.
std::string section_airfoil(const AvlSection& c, const AvlSurface& f, double slope_share,
                            SurfaceImport& in) {
  const std::string key = section_key(c, slope_share);
  auto it = in.airfoil_of_key.find(key);
  if (it != in.airfoil_of_key.end()) return it->second;
  const NacaSection sec = section_of(c, in.base_dir, slope_share);
  std::string base = c.camber.kind == AvlCamber::Kind::naca   ? "naca" + c.camber.naca
                     : c.camber.kind == AvlCamber::Kind::flat ? "flat"
                                                              : f.name + "-section";
  AirfoilSpec a;
  a.name = item_name(base, in.airfoil_names, "section");
  a.where = c.camber.kind == AvlCamber::Kind::flat ? c.where : c.camber.where;
  try {
    a.table = std::make_shared<const AirfoilTable>(naca_table(a.name, sec));
  } catch (const InputError& e) {
    throw InputError(a.where, fmt::format("SURFACE '{}': {}", f.name, e.detail()));
  }
  in.out.spec.airfoils.push_back(std::move(a));
  in.out.sections.push_back(sec);
  if (!c.cdcl) in.cdcl_missing = true;
  return in.airfoil_of_key.emplace(key, in.out.spec.airfoils.back().name).first->second;
}

// A section's CONTROLs, each held to the model format's hinge limit.
std::vector<ControlSpec> import_controls(const AvlSection& c) {
  std::vector<ControlSpec> controls;
  for (const AvlControl& k : c.controls) {
    check_limit(k.where, fmt::format("CONTROL '{}': Xhinge", k.name), k.xhinge,
                SpecSection::control, "hinge_xc", k.xhinge);
    ControlSpec cs;
    cs.name = k.name;
    cs.gain = k.gain;
    cs.hinge_xc = k.xhinge;
    cs.hinge_axis = body_of(k.hinge_vector);
    cs.mirror_sign = k.sign_duplicate;
    cs.where = k.where;
    controls.push_back(std::move(cs));
  }
  return controls;
}

// One SECTION in body axes and SI: SCALE, then TRANSLATE, then ANGLE (avl_doc.txt, "SCALE",
// "TRANSLATE", "ANGLE"), with its airfoil and controls. `last`: the surface's last section.
SectionSpec import_section(const AvlSection& c, const AvlSurface& f, bool last, double slope_share,
                           SurfaceImport& in) {
  if (!c.design.empty() && !in.design_noted) {
    in.out.notes.push_back(
        fmt::format("DESIGN ({}): design variables are not modelled, "
                    "ignored",
                    c.where.str()));
    in.design_noted = true;
  }
  if (c.camber.range)
    in.out.notes.push_back(
        fmt::format("{} ({}): the x/c range {:.6g} {:.6g} is not modelled: "
                    "the whole camber line is used",
                    c.camber.kind == AvlCamber::Kind::file ? "AFILE" : "AIRFOIL",
                    c.camber.where.str(), (*c.camber.range)[0], (*c.camber.range)[1]));
  SectionSpec s;
  const Vec3 p = c.leading_edge.cwiseProduct(f.scale) + f.translate;
  const std::string what = fmt::format("SECTION of SURFACE '{}'", f.name);
  s.leading_edge = in.L * body_of(p);
  if (!s.leading_edge.allFinite())
    finite_si(c.data_where, what + ": Xle Yle Zle", s.leading_edge.norm());
  s.chord = finite_si(c.data_where, what + ": Chord", in.L * f.scale.x() * c.chord);
  check_limit(c.data_where, what + ": Chord (times SCALE's Xscale)", s.chord, SpecSection::section,
              "chord", f.scale.x() * c.chord);
  s.incidence = (c.incidence_deg + f.angle_deg) * units::deg;
  check_limit(c.data_where, what + ": Ainc (plus ANGLE), deg", s.incidence, SpecSection::section,
              "incidence", c.incidence_deg + f.angle_deg);
  // A segment's strips: the surface's Nspan when it gives one (AVL then ignores the
  // sections'), else the section's; the last section's belong to no segment.
  if (!f.nspan && !last && c.nspan) {
    s.strips = *c.nspan;
    check_limit(c.data_where, what + ": Nspan", s.strips, SpecSection::section, "strips", s.strips);
  }
  if (!f.nspan && !last && c.sspace) {
    s.spacing = *c.sspace;
    check_limit(c.data_where, what + ": Sspace", *s.spacing, SpecSection::section, "spacing",
                *s.spacing);
  }
  s.where = c.where;
  s.airfoil = section_airfoil(c, f, slope_share, in);
  s.airfoil_where = c.where;
  s.controls = import_controls(c);
  return s;
}

// A generator of ours (export_avl()'s annotation planform=...): the surface rebuilt as it was.
void rebuild_planform(const Annotations& notes, SurfaceSpec& s) {
  const auto* planform = noted(notes, "planform");
  if (!planform) return;
  s.planform = planform->first == "elliptic"     ? Planform::elliptic
               : planform->first == "triangular" ? Planform::triangular
                                                 : Planform::rectangular;
  const auto* root = noted(notes, "root_m");
  const char* keys[] = {"span_m", "area_m2", "strips", "incidence_deg", "dihedral_deg", "mirror"};
  for (const char* k : keys)
    if (!noted(notes, k))
      throw InputError(planform->second, fmt::format("{}: planform: expected {} with it, "
                                                     "found none",
                                                     avl_annotation_tag, k));
  if (!root)
    throw InputError(planform->second, fmt::format("{}: planform: expected root_m=X,Y,Z "
                                                   "with it, found none",
                                                   avl_annotation_tag));
  double xyz[3];
  std::string r = root->first;
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = r.find(',');
    xyz[k] = annotation_number({r.substr(0, comma), root->second}, "root_m");
    r = comma == std::string::npos ? std::string() : r.substr(comma + 1);
  }
  s.root = Vec3(xyz[0], xyz[1], xyz[2]);
  s.span = annotation_number(*noted(notes, "span_m"), "span_m");
  s.area = annotation_number(*noted(notes, "area_m2"), "area_m2");
  s.strips = static_cast<int>(annotation_number(*noted(notes, "strips"), "strips"));
  s.incidence = annotation_number(*noted(notes, "incidence_deg"), "incidence_deg") * units::deg;
  s.dihedral = annotation_number(*noted(notes, "dihedral_deg"), "dihedral_deg") * units::deg;
  s.mirror = noted(notes, "mirror")->first == "true";
  s.sections.clear();
  s.lattice_chordwise = 0;
}

// The clues to a surface's role: its area, whether it stands more than it lies, where it is,
// and the annotation role=... of our own export.
RoleGuess role_guess(const std::vector<SectionSpec>& sections, const Annotations& notes) {
  RoleGuess r;
  double dy = 0.0, dz = 0.0;
  for (std::size_t k = 0; k + 1 < sections.size(); ++k) {
    const Vec3 d = sections[k + 1].leading_edge - sections[k].leading_edge;
    dy += std::abs(d.y());
    dz += std::abs(d.z());
    r.area += 0.5 * (sections[k].chord + sections[k + 1].chord) * std::hypot(d.y(), d.z());
  }
  r.vertical = dz > dy;
  for (const SectionSpec& c : sections)
    r.x += c.leading_edge.x() / static_cast<double>(sections.size());
  if (const auto* role = noted(notes, "role")) {
    r.role = role->first == "wing"    ? SurfaceRole::wing
             : role->first == "htail" ? SurfaceRole::htail
             : role->first == "fin"   ? SurfaceRole::fin
                                      : SurfaceRole::other;
    r.noted = true;
  }
  return r;
}

// YDUPLICATE about another plane than Y = 0: the image as a surface of its own, its sections
// mirrored about Y = y0 and listed the other way, so that it still runs in +y; its controls
// deflect by SgnDup times the original's.
SurfaceSpec y_duplicate_image(const SurfaceSpec& original, const std::string& avl_name, double y0,
                              std::set<std::string>& names) {
  SurfaceSpec d = original;
  d.name = item_name(avl_name + "-image", names, "surface");
  d.mirror = false;
  std::reverse(d.sections.begin(), d.sections.end());
  // One spacing over the span, run the other way: sine and -sine swap (x -> 1 - x(1 - u)).
  if (d.spacing_over_span) d.spacing = -d.spacing;
  // A segment's strips and spacing belong to its first section: move them one down.
  for (std::size_t k = 0; k + 1 < d.sections.size(); ++k) {
    d.sections[k].strips = d.sections[k + 1].strips;
    d.sections[k].spacing = d.sections[k + 1].spacing;
  }
  for (SectionSpec& c : d.sections) {
    c.leading_edge.y() = 2.0 * y0 - c.leading_edge.y();
    for (ControlSpec& k : c.controls) {
      k.gain *= k.mirror_sign;
      k.hinge_axis.y() = -k.hinge_axis.y();
      k.hinge_axis = -k.hinge_axis;  // a mirror turns a rotation's sense
    }
  }
  return d;
}

// One SURFACE (and its YDUPLICATE image) as our surfaces, with their roles' clues and
// components.
void import_surface(const AvlSurface& f, SurfaceImport& in) {
  const int component = f.component.value_or(in.avl_surfaces + 1);
  in.avl_surfaces += f.y_duplicate ? 2 : 1;
  if (left_out(f, in)) return;
  const Annotations notes = annotations_of(f.annotations);
  // Our own export writes an opposed pair as one sheet of the pair's summed section: each
  // copy gets half its slope back.
  const bool opposed =
      noted(notes, "opposed_pair") && noted(notes, "opposed_pair")->first == "true";
  const double slope_share = opposed ? 0.5 : 1.0;
  std::vector<SectionSpec> sections;
  for (const AvlSection& c : f.sections)
    sections.push_back(import_section(c, f, &c == &f.sections.back(), slope_share, in));
  SurfaceSpec s;
  s.name = item_name(f.name, in.surface_names, "surface");
  s.where = f.where;
  s.airfoil = sections.front().airfoil;
  s.airfoil_where = sections.front().airfoil_where;
  s.mirror = in.g.iysym != 0 || (f.y_duplicate && *f.y_duplicate == 0.0);
  s.strips = f.nspan ? *f.nspan : 0;
  s.spacing = f.sspace.value_or(1.0);
  // AVL lays a SURFACE's own Nspan Sspace as one spacing over the whole span.
  s.spacing_over_span = f.nspan.has_value();
  s.lattice_chordwise = f.nchord;
  const std::string what = fmt::format("SURFACE '{}'", f.name);
  check_limit(f.data_where, what + ": Nchord", f.nchord, SpecSection::surface, "lattice_chordwise",
              f.nchord);
  if (f.nspan) {
    check_limit(f.data_where, what + ": Nspan", s.strips, SpecSection::surface, "strips", s.strips);
    check_limit(f.data_where, what + ": Sspace", s.spacing, SpecSection::surface, "spacing",
                s.spacing);
  }
  s.sections = sections;
  s.opposed_pair = opposed;
  rebuild_planform(notes, s);
  in.roles.push_back(role_guess(sections, notes));
  in.out.spec.surfaces.push_back(std::move(s));
  in.components.push_back(component);
  if (f.y_duplicate && *f.y_duplicate != 0.0) {
    in.out.spec.surfaces.push_back(y_duplicate_image(in.out.spec.surfaces.back(), f.name,
                                                     in.L * *f.y_duplicate, in.surface_names));
    in.roles.push_back(in.roles.back());
    in.components.push_back(component);
  }
}

}  // namespace

AvlImport import_avl(const AvlGeometry& g, const std::optional<AvlMass>& mass,
                     const std::filesystem::path& base_dir) {
  AvlImport out;
  AirframeSpec& spec = out.spec;
  spec.where = g.where;
  spec.name = std::filesystem::path(g.where.file).stem().string();
  // m per length of the files, kg per mass: Lunit times its named unit in SI.
  const double L = mass ? finite_si(mass->where, "Lunit", mass->lunit * mass->lname_si) : 1.0;
  const double M = mass ? finite_si(mass->where, "Munit", mass->munit * mass->mname_si) : 1.0;
  out.warnings = g.warnings;
  spec.description = fmt::format(
      "imported from AVL: {} (Sref {:.6g}, Cref {:.6g}, Bref {:.6g} "
      "Lunit; Lunit = {:.6g} m)",
      g.title, g.sref, g.cref, g.bref, L);
  import_header(g, mass.has_value(), L, out);
  import_bodies(g, L, base_dir, out);
  SurfaceImport in{g, L, base_dir, out, {}, {}, {}, false, false, {}, {}, 0};
  for (const AvlSurface& f : g.surfaces) import_surface(f, in);
  join_components(spec, in.components, out.notes);
  if (in.cdcl_missing)
    out.notes.push_back(
        fmt::format("sections without CDCL take the NACA drag bucket cd = {} + {} "
                    "(cl - cl_i)^2 (AVL would give them no profile drag)",
                    naca_cd0, naca_drag_k));
  assign_roles(spec, in.roles);
  import_masses(g, mass, L, M, out);
  return out;
}

AvlImport read_avl_model(const std::filesystem::path& avl_path,
                         const std::optional<std::filesystem::path>& mass_path) {
  const AvlGeometry g = read_avl(avl_path);
  std::optional<AvlMass> m;
  if (mass_path) {
    m = read_avl_mass(*mass_path);
  } else {
    std::error_code ec;
    const std::filesystem::path beside = default_mass_file(avl_path);
    if (std::filesystem::is_regular_file(beside, ec)) m = read_avl_mass(beside);
  }
  return import_avl(g, m, avl_path.parent_path());
}

}  // namespace airplane

namespace airplane {
namespace {

constexpr double two_pi = 2.0 * 3.141592653589793238462643383279502884;

Vec3 avl_of(const Vec3& body) { return {0.0 - body.x(), body.y(), 0.0 - body.z()}; }

// What AVL is told of one of our airfoil tables (docs/avl.md, "Export"): its zero-lift angle
// as a parabolic camber line of height h = -alpha_L0 / 2 (thin-airfoil theory: a parabolic
// arc of camber h has alpha_L0 = -2h), its slope at zero lift as CLAF = a / 2 pi, and its drag
// as CDCL through the minimum of the attached range and the points 8 deg below and 10 deg
// above it.
struct AvlSectionData {
  AvlCamber camber;
  double claf = 1.0;
  std::array<double, 6> cdcl{};
};

// The COMPONENT numbers of the export: AVL numbers every surface (a YDUPLICATE image too)
// and takes that number as the component of a surface without COMPONENT, so our components
// get numbers above all of them, in order.
std::map<int, int> avl_components(const AirframeSpec& spec) {
  int numbered = static_cast<int>(spec.panels.size());
  for (const SurfaceSpec& s : spec.surfaces) numbered += s.mirror ? 2 : 1;
  std::map<int, int> out;
  for (const SurfaceSpec& s : spec.surfaces)
    if (s.component > 0 && !out.count(s.component))
      out[s.component] = numbered + static_cast<int>(out.size()) + 1;
  return out;
}

AvlSectionData avl_section_data(const AirfoilTable& table, bool opposed_pair) {
  AvlSectionData d;
  const double deg = units::deg;
  const double alpha0 = opposed_pair ? 0.0 : table.zero_lift_alpha(0.0);
  const auto cl_at = [&](double a) {
    return opposed_pair ? table.at(a).cl - table.at(-a).cl : table.at(a).cl;
  };
  const auto cd_at = [&](double a) {
    return opposed_pair ? table.at(a).cd + table.at(-a).cd : table.at(a).cd;
  };
  const double h = 1e-4;
  const double slope = (cl_at(alpha0 + h) - cl_at(alpha0 - h)) / (2.0 * h);
  d.claf = slope / two_pi;
  // The drag polar: the least drag on a 0.25 deg grid over alpha_L0 -5 ... +12 deg.
  double a_min = alpha0, cd_min = cd_at(alpha0);
  for (double a = alpha0 - 5.0 * deg; a <= alpha0 + 12.0 * deg; a += 0.25 * deg)
    if (cd_at(a) < cd_min) {
      cd_min = cd_at(a);
      a_min = a;
    }
  d.cdcl = {cl_at(a_min - 8.0 * deg),  cd_at(a_min - 8.0 * deg), cl_at(a_min), cd_min,
            cl_at(a_min + 10.0 * deg), cd_at(a_min + 10.0 * deg)};
  // No camber: a flat plate, AVL's default section.
  const double camber = std::isfinite(alpha0) ? -0.5 * alpha0 : 0.0;
  if (camber == 0.0) return d;
  // Upper surface from the trailing edge to the leading edge, then the lower one back: the
  // camber line y = 4 h x (1 - x) with a thickness of 1 % of the chord about it (AVL takes the
  // mid-line; the thickness only keeps the two surfaces apart).
  d.camber.kind = AvlCamber::Kind::coordinates;
  constexpr int n = 40;
  for (int side = 0; side < 2; ++side)
    for (int k = 0; k <= n; ++k) {
      if (side == 1 && k == 0) continue;
      const double t = side == 0 ? 1.0 - static_cast<double>(k) / n : static_cast<double>(k) / n;
      const double x = 0.5 * (1.0 - std::cos(3.141592653589793 * t));
      const double thick = 0.005 * 4.0 * std::sqrt(x) * (1.0 - x);
      const double y = 4.0 * camber * x * (1.0 - x) + (side == 0 ? thick : -thick);
      d.camber.points.push_back({x, y});
    }
  return d;
}

}  // namespace

AvlExport export_avl(const AirframeSpec& spec, const std::string& file_stem) {
  AvlExport out;
  const Airframe af = compile(spec);
  AvlGeometry& g = out.geometry;
  g.title = spec.name.empty() ? std::string("airplane") : spec.name;
  g.mach = 0.0;
  g.sref = af.reference_area;
  g.bref = af.reference_span;
  g.cref = af.reference_chord;
  g.ref_point = avl_of(af.cg_datum);
  g.where = spec.where;
  // The profile drag area as AVL's CDp on Sref (avl_doc.txt, "CDp"), the drag items' areas
  // with it: AVL has no drag at a point, so their drag moves to the CG and their moments are
  // lost, which the notes say.
  double drag_area = spec.profile_drag_area;
  for (const DragSpec& d : spec.drags) {
    drag_area += d.area;
    out.notes.push_back(fmt::format(
        "drag '{}' ({:.4g} m^2) written into CDp: AVL has no drag at a point, so its drag acts "
        "at the CG and its moment about the CG is left out",
        d.name, d.area));
  }
  if (drag_area > 0.0) g.cdp = drag_area / g.sref;
  const std::map<int, int> components = avl_components(spec);
  // Each airfoil's camber line as an AFILE coordinate file beside the .avl (AVL 3.32 misreads
  // inline AIRFOIL coordinates), one file per airfoil; a flat one (no camber) as no file.
  const auto section_data_of = [&](const std::string& airfoil, bool opposed) {
    std::size_t k = 0;
    while (k < spec.airfoils.size() && spec.airfoils[k].name != airfoil &&
           !(airfoil.empty() && spec.airfoils.size() == 1))
      ++k;
    if (k == spec.airfoils.size()) k = 0;
    AvlSectionData d = avl_section_data(*spec.airfoils[k].table, opposed);
    if (d.camber.kind != AvlCamber::Kind::coordinates) return d;
    d.camber.kind = AvlCamber::Kind::file;
    d.camber.file = fmt::format("{}-{}.dat", file_stem, spec.airfoils[k].name);
    const auto written = std::find_if(out.airfoil_files.begin(), out.airfoil_files.end(),
                                      [&](const auto& f) { return f.first == d.camber.file; });
    if (written == out.airfoil_files.end())
      out.airfoil_files.emplace_back(d.camber.file,
                                     avl_coordinate_text(spec.airfoils[k].name, d.camber.points));
    return d;
  };
  const auto apply_data = [](AvlSection& c, const AvlSectionData& d) {
    c.camber = d.camber;
    c.claf = d.claf;
    c.cdcl = d.cdcl;
  };
  for (const SurfaceSpec& s : spec.surfaces) {
    AvlSurface f;
    f.name = s.name;
    f.nchord = s.lattice_chordwise > 0 ? s.lattice_chordwise : default_lattice_chordwise;
    f.cspace = 1.0;
    if (s.mirror) f.y_duplicate = 0.0;
    if (s.component > 0) f.component = components.at(s.component);
    std::string note = fmt::format("role={}", to_string(s.role));
    if (s.opposed_pair) note += " opposed_pair=true";
    if (s.sectioned()) {
      const std::vector<int> strips = segment_strips(s);
      if (s.spacing_over_span) {
        f.nspan = s.strips;
        f.sspace = s.spacing;
      }
      for (std::size_t k = 0; k < s.sections.size(); ++k) {
        const SectionSpec& x = s.sections[k];
        AvlSection c;
        c.leading_edge = avl_of(x.leading_edge);
        c.chord = x.chord;
        c.incidence_deg = x.incidence / units::deg;
        // Per section only without the SURFACE line's Nspan Sspace.
        const bool last = k + 1 == s.sections.size();
        if (!s.spacing_over_span) {
          c.nspan = last ? 1 : strips[k];
          c.sspace = last ? 1.0 : x.spacing.value_or(s.spacing);
        }
        apply_data(c, section_data_of(x.airfoil.empty() ? s.airfoil : x.airfoil, s.opposed_pair));
        for (const ControlSpec& k2 : x.controls)
          c.controls.push_back(
              {k2.name, k2.gain, k2.hinge_xc, avl_of(k2.hinge_axis), k2.mirror_sign, {}});
        f.sections.push_back(std::move(c));
      }
    } else {
      // A generator: its straight quarter-chord line from the root along the span axis, the
      // chord at its edges from the planform (the elliptic one on 16 segments, finer towards
      // the tip); the annotation keeps the generator itself for our own import.
      const double half_span = s.mirror ? 0.5 * s.span : s.span;
      const double half_area = s.mirror ? 0.5 * s.area : s.area;
      const Vec3 e_s(0.0, std::cos(s.dihedral), -std::sin(s.dihedral));
      std::vector<double> eta{0.0, 1.0};
      double c0 = half_area / half_span;
      if (s.planform == Planform::triangular) c0 = 2.0 * half_area / half_span;
      if (s.planform == Planform::elliptic) {
        c0 = 4.0 * half_area / (3.141592653589793238462643383279502884 * half_span);
        eta.clear();
        for (int k = 0; k <= 16; ++k) eta.push_back(std::sin(0.5 * 3.141592653589793 * k / 16.0));
      }
      const auto chord_at = [&](double e) {
        switch (s.planform) {
          case Planform::rectangular:
            return c0;
          case Planform::triangular:
            return c0 * (1.0 - e);
          case Planform::elliptic:
            return c0 * std::sqrt(std::max(0.0, 1.0 - e * e));
        }
        return c0;
      };
      for (std::size_t k = 0; k < eta.size(); ++k) {
        AvlSection c;
        const double chord = chord_at(eta[k]);
        const Vec3 qc = s.root + eta[k] * half_span * e_s;
        Vec3 e_c, e_n;
        panel_axes(s.incidence, s.dihedral, e_c, e_n);
        c.leading_edge = avl_of(qc + 0.25 * chord * e_c);
        c.chord = chord;
        c.incidence_deg = s.incidence / units::deg;
        c.nspan = eta.size() == 2 ? s.strips : 1;
        c.sspace = 0.0;
        apply_data(c, section_data_of(s.airfoil, s.opposed_pair));
        f.sections.push_back(std::move(c));
      }
      note += fmt::format(
          " planform={} root_m={},{},{} span_m={} area_m2={} strips={} incidence_deg={} "
          "dihedral_deg={} mirror={}",
          to_string(s.planform), avl_number(s.root.x()), avl_number(s.root.y()),
          avl_number(s.root.z()), avl_number(s.span), avl_number(s.area), s.strips,
          avl_number(s.incidence / units::deg), avl_number(s.dihedral / units::deg),
          s.mirror ? "true" : "false");
      if (s.planform == Planform::elliptic)
        out.notes.push_back(
            fmt::format("surface '{}': the elliptic planform written as 16 straight "
                        "segments",
                        s.name));
    }
    if (s.opposed_pair)
      out.notes.push_back(
          fmt::format("surface '{}': the opposed pair written as one surface of "
                      "their summed section (flat, CLAF {:.4g})",
                      s.name, f.sections.front().claf.value_or(1.0)));
    f.annotations.emplace_back(note, SourceLocation{});
    g.surfaces.push_back(std::move(f));
  }
  for (const PanelSpec& p : spec.panels) {
    // An explicit panel: a rectangular surface of its area and chord, centred on its c.p.,
    // along its span axis.
    AvlSurface f;
    f.name = p.name;
    f.nchord = default_lattice_chordwise;
    const Vec3 e_span = p.chord_axis.cross(p.normal_axis);
    const double span = p.area / p.chord;
    const double incidence = std::atan2(-p.chord_axis.z(), p.chord_axis.x());
    for (int k = 0; k < 2; ++k) {
      AvlSection c;
      const Vec3 qc = p.position + (k == 0 ? -0.5 : 0.5) * span * e_span;
      c.leading_edge = avl_of(qc + 0.25 * p.chord * p.chord_axis);
      c.chord = p.chord;
      c.incidence_deg = incidence / units::deg;
      c.nspan = 1;
      c.sspace = 0.0;
      apply_data(c, section_data_of(p.airfoil, false));
      f.sections.push_back(std::move(c));
    }
    f.annotations.emplace_back(fmt::format("role={} panel=true", to_string(p.role)),
                               SourceLocation{});
    g.surfaces.push_back(std::move(f));
  }
  // Each body as a BODY with its outline in a BFILE beside the .avl: AVL's bodies are round,
  // so each section as the circle of its area (diameter sqrt(width height)), its centre line
  // the section centres'; the nose at TRANSLATE.
  for (const BodySpec& b : spec.bodies) {
    AvlBody a;
    a.name = b.name;
    a.nbody = std::max(8, static_cast<int>(b.stations.size()) - 1);
    a.bspace = 1.0;
    a.translate = avl_of(b.nose);
    a.bfile = fmt::format("{}-{}-body.dat", file_stem, b.name);
    std::vector<std::array<double, 2>> points;
    const auto at = [&](std::size_t i, double side) {
      const double cz = b.center_z.empty() ? 0.0 : b.center_z[i];
      return std::array<double, 2>{b.stations[i],
                                   -cz + side * 0.5 * std::sqrt(b.width[i] * b.height[i])};
    };
    for (std::size_t i = b.stations.size(); i-- > 0;) points.push_back(at(i, 1.0));
    for (std::size_t i = 1; i < b.stations.size(); ++i) points.push_back(at(i, -1.0));
    out.airfoil_files.emplace_back(a.bfile, avl_coordinate_text(b.name, points));
    g.bodies.push_back(std::move(a));
  }
  // AVL has no propulsion: the thrust items are left out, and said so.
  for (const ThrustSpec& t : spec.thrusts)
    out.notes.push_back(
        fmt::format("thrust '{}' not written: AVL has no propulsion (its geometry "
                    "and masses fly power-off as the model does at throttle 0)",
                    t.name));
  // Every mass of the compiled airframe (items, strip and station masses) at its own CG, datum
  // axes, with its own inertia.
  AvlMass& m = out.mass;
  m.lunit_name = "m";
  m.munit_name = "kg";
  m.tunit_name = "s";
  // AVL needs g and rho for its dimensional results: the model's, else standard gravity and the
  // sea-level density of the standard atmosphere, noted in the geometry so that an import
  // flies in the standard atmosphere again.
  m.g = af.gravity;
  m.rho = af.density ? *af.density : standard_density(0.0);
  if (!af.density) g.annotations.emplace_back("density=standard", SourceLocation{});
  for (std::size_t k = 0; k < af.masses.size(); ++k) {
    const PointMass& pm = af.masses[k];
    AvlMassItem it;
    it.mass = pm.mass;
    it.position = avl_of(pm.r + af.cg_datum);
    const InertiaComponents c = inertia_components(pm.inertia);
    it.inertia = {c[0], c[1], c[2], 0.0 - c[3], c[4] + 0.0, 0.0 - c[5]};
    it.comment = af.mass_names[k];
    m.items.push_back(std::move(it));
  }
  return out;
}

}  // namespace airplane

namespace airplane {
namespace {

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<unsigned char>(c));
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string num(double v) {
  std::string s = fmt::format("{:.17g}", v + 0.0);
  // TOML wants a float to look like one only where an integer would change meaning: none of
  // our keys do, but keep a '.0' for readability of whole numbers.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string vec_toml(const Vec3& v) {
  return fmt::format("[{}, {}, {}]", num(v.x()), num(v.y()), num(v.z()));
}

std::string polar_text(const std::string& name, const NacaSection& s) {
  const SectionPolar p = naca_polar(s);
  std::string out = fmt::format(
      " Thin-airfoil section '{}' ({}): alpha_L0 {:.6g} deg, lift slope {:.6g} per rad, cm_c/4 "
      "{:.6g}\n"
      " written by airplane import in XFOIL's polar format (docs/avl.md)\n\n"
      " Calculated polar for: {}\n\n"
      " Mach =   0.000     Re =     0.000 e 6     Ncrit =   9.000\n\n"
      "  alpha    CL        CD       CDp       CM\n"
      " ------ -------- --------- --------- --------\n",
      name, s.designation, s.alpha_zero_lift / units::deg, s.lift_slope, s.cm_quarter_chord, name);
  for (std::size_t k = 0; k < p.alpha.size(); ++k)
    out += fmt::format("  {:.17g}  {:.17g}  {:.17g}  {:.17g}  {:.17g}\n", p.alpha[k] / units::deg,
                       p.cl[k], p.cd[k], 0.0, p.cm[k]);
  return out;
}

}  // namespace

ImportedFiles imported_model_files(const AvlImport& imported, const std::string& source,
                                   const std::string& polar_folder) {
  const AirframeSpec& spec = imported.spec;
  ImportedFiles out;
  std::string& t = out.model;
  t += fmt::format("# Imported from {} by `airplane import` (docs/avl.md).\n", source);
  for (const std::string& w : imported.warnings) t += fmt::format("# warning: {}\n", w);
  for (const std::string& n : imported.notes) t += fmt::format("# note: {}\n", n);
  t += fmt::format("\n[model]\nname = {}\ndescription = {}\n", toml_string(spec.name),
                   toml_string(spec.description));
  if (spec.profile_drag_area > 0.0)
    t += fmt::format("profile_drag_area_m2 = {}  # CDp Sref: AVL's CDp on its Sref\n",
                     num(spec.profile_drag_area));
  if (!spec.no_mass.empty())
    t += "# No mass file was given: add [[mass]] items (and remove this key) to fly it.\n"
         "geometry_only = true\n";
  // AVL's Sref, Cref, Bref in metres.
  const ReferenceSpec& r = spec.reference;
  if (r.area) t += fmt::format("reference_area_m2 = {}  # Sref\n", num(*r.area));
  if (r.chord) t += fmt::format("reference_chord_m = {}  # Cref\n", num(*r.chord));
  if (r.span) t += fmt::format("reference_span_m = {}  # Bref\n", num(*r.span));
  const EnvironmentSpec& e = spec.environment;
  if (e.gravity || e.density) {
    t += fmt::format("\n[environment]  # {}: the mass file's g and rho\n", e.where.str());
    if (e.gravity) t += fmt::format("gravity_m_s2 = {}\n", num(*e.gravity));
    if (e.density) t += fmt::format("density_kg_m3 = {}\n", num(*e.density));
  }
  for (std::size_t k = 0; k < spec.airfoils.size(); ++k) {
    const AirfoilSpec& a = spec.airfoils[k];
    const NacaSection& s = imported.sections[k];
    const std::string file = polar_folder + "/" + a.name + ".txt";
    t += fmt::format("\n[[airfoil]]  # {} ({}): {}, CLAF {:.6g}{}\nname = {}\npolar = {}\n",
                     s.designation, a.where.str(), "thin-airfoil section",
                     s.lift_slope / (2.0 * 3.141592653589793238462643383279502884),
                     s.cdcl ? ", CDCL" : ", NACA drag bucket", toml_string(a.name),
                     toml_string(file));
    out.polars.emplace_back(file, polar_text(a.name, s));
  }
  for (const PointMassSpec& m : spec.masses) {
    t += fmt::format("\n[[mass]]  # {}\nname = {}\nmass_kg = {}\nposition_m = {}\n", m.where.str(),
                     toml_string(m.name), num(m.mass), vec_toml(m.position));
    if (!m.inertia.isZero(0.0)) {
      const InertiaComponents c = inertia_components(m.inertia);
      t += fmt::format("inertia_kg_m2 = [{}, {}, {}, {}, {}, {}]  # Ixx Iyy Izz Ixy Ixz Iyz\n",
                       num(c[0]), num(c[1]), num(c[2]), num(c[3]), num(c[4]), num(c[5]));
      if (m.inertia_as_given)
        t += "inertia_as_given = true  # as AVL takes it: no body has this tensor\n";
    }
  }
  for (const SurfaceSpec& s : spec.surfaces) {
    t += fmt::format("\n[[surface]]  # {}\nname = {}\nrole = {}\nairfoil = {}\nmirror = {}\n",
                     s.where.str(), toml_string(s.name), toml_string(to_string(s.role)),
                     toml_string(s.airfoil), s.mirror ? "true" : "false");
    if (s.opposed_pair) t += "opposed_pair = true\n";
    if (s.component > 0)
      t += fmt::format("component = {}  # AVL's COMPONENT: one lattice component\n", s.component);
    if (s.lattice_chordwise > 0) t += fmt::format("lattice_chordwise = {}\n", s.lattice_chordwise);
    if (!s.sectioned()) {
      t += fmt::format(
          "root_m = {}\nspan_m = {}\narea_m2 = {}\nstrips = {}\nplanform = {}\nincidence_deg = "
          "{}\ndihedral_deg = {}\n",
          vec_toml(s.root), num(s.span), num(s.area), s.strips, toml_string(to_string(s.planform)),
          num(s.incidence / units::deg), num(s.dihedral / units::deg));
      continue;
    }
    if (s.strips > 0) t += fmt::format("strips = {}\n", s.strips);
    t += fmt::format("spacing = {}\n", num(s.spacing));
    if (s.spacing_over_span)
      t += "spacing_over = \"span\"  # AVL's SURFACE Nspan Sspace: one spacing over the span\n";
    for (std::size_t k = 0; k < s.sections.size(); ++k) {
      const SectionSpec& c = s.sections[k];
      t += fmt::format(
          "\n  [[surface.section]]  # {}\n  leading_edge_m = {}\n  chord_m = {}\n  incidence_deg = "
          "{}\n",
          c.where.str(), vec_toml(c.leading_edge), num(c.chord), num(c.incidence / units::deg));
      if (!c.airfoil.empty() && c.airfoil != s.airfoil)
        t += fmt::format("  airfoil = {}\n", toml_string(c.airfoil));
      if (k + 1 < s.sections.size()) {
        if (c.strips > 0) t += fmt::format("  strips = {}\n", c.strips);
        if (c.spacing) t += fmt::format("  spacing = {}\n", num(*c.spacing));
      }
      for (const ControlSpec& k2 : c.controls)
        t += fmt::format(
            "\n    [[surface.section.control]]  # {}\n    name = {}\n    gain = {}\n    hinge_xc "
            "= {}\n    mirror_sign = {}\n    hinge_axis = {}\n",
            k2.where.str(), toml_string(k2.name), num(k2.gain), num(k2.hinge_xc),
            num(k2.mirror_sign), vec_toml(k2.hinge_axis));
    }
  }
  const auto list = [](const std::vector<double>& v) {
    std::string l;
    for (double x : v) l += (l.empty() ? "" : ", ") + num(x);
    return "[" + l + "]";
  };
  for (const BodySpec& b : spec.bodies)
    t += fmt::format(
        "\n[[body]]  # {}\nname = {}\nnose_m = {}\nlength_m = {}\nstation_m = {}\nwidth_m = "
        "{}\nheight_m = {}\ncenter_z_m = {}\n",
        b.where.str(), toml_string(b.name), vec_toml(b.nose), num(b.length), list(b.stations),
        list(b.width), list(b.height), list(b.center_z));
  return out;
}

}  // namespace airplane
