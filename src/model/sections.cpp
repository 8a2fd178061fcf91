#include "airplane/model/sections.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>
#include <utility>
#include <vector>

#include "airplane/core/error.hpp"
#include "airplane/core/units.hpp"

namespace airplane {

namespace {

constexpr double pi = std::numbers::pi;

const SourceLocation& best(const SourceLocation& exact, const SourceLocation& fallback) {
  return exact.file.empty() ? fallback : exact;
}

std::string owner_of(const SurfaceSpec& s) { return fmt::format("surface '{}'", s.name); }

// The spacing of segment k: its section's own, else the surface's.
double segment_spacing(const SurfaceSpec& s, std::size_t k) {
  return s.sections[k].spacing.value_or(s.spacing);
}

}  // namespace

double spacing_at(double u, double sspace) {
  // AVL's blend: |p| in [0, 1] mixes equal (1 - |p|) and cosine (|p|); [1, 2] cosine (2 - |p|)
  // and sine (|p| - 1); [2, 3] sine (3 - |p|) and equal (|p| - 2). The sine is fine at the
  // start for p > 0 and at the end for p < 0.
  const double p = std::min(std::abs(sspace), 3.0);
  double w_equal = 0.0, w_cos = 0.0, w_sin = 0.0;
  if (p < 1.0) {
    w_equal = 1.0 - p;
    w_cos = p;
  } else if (p < 2.0) {
    w_cos = 2.0 - p;
    w_sin = p - 1.0;
  } else {
    w_equal = p - 2.0;
    w_sin = 3.0 - p;
  }
  const double sine = sspace >= 0.0 ? 1.0 - std::cos(0.5 * pi * u) : std::sin(0.5 * pi * u);
  return w_equal * u + w_cos * 0.5 * (1.0 - std::cos(pi * u)) + w_sin * sine;
}

std::vector<double> spacing_fractions(int n, double sspace) {
  std::vector<double> x(static_cast<std::size_t>(n) + 1);
  for (int j = 0; j <= n; ++j)
    x[static_cast<std::size_t>(j)] = spacing_at(static_cast<double>(j) / n, sspace);
  x.front() = 0.0;
  x.back() = 1.0;
  return x;
}

void check_sections(const SurfaceSpec& s) {
  const std::string owner = owner_of(s);
  if (s.sections.size() < 2)
    throw InputError(s.where, fmt::format("{}: expected at least two [[surface.section]] (root "
                                          "and tip), found {}",
                                          owner, s.sections.size()));
  if (!(std::abs(s.spacing) <= 3.0))
    throw InputError(s.where, fmt::format("{}: spacing: expected a value from -3 to 3, found {}",
                                          owner, s.spacing));
  for (std::size_t k = 0; k < s.sections.size(); ++k) {
    const SectionSpec& c = s.sections[k];
    const std::string what = fmt::format("{} section {}", owner, k);
    if (!c.leading_edge.allFinite() || !(c.chord >= 0.0) || !std::isfinite(c.chord) ||
        !std::isfinite(c.incidence))
      throw InputError(best(c.where, s.where),
                       fmt::format("{}: expected a finite leading edge, a chord >= 0 and a finite "
                                   "incidence, found chord {} m",
                                   what, c.chord));
    if (c.spacing && !(std::abs(*c.spacing) <= 3.0))
      throw InputError(
          best(c.where, s.where),
          fmt::format("{}: spacing: expected a value from -3 to 3, found {}", what, *c.spacing));
    if (c.strips < 0)
      throw InputError(
          best(c.where, s.where),
          fmt::format("{}: strips: expected a whole number >= 0, found {}", what, c.strips));
    if (s.spacing_over_span && (c.strips > 0 || c.spacing))
      throw InputError(best(c.where, s.where),
                       fmt::format("{}: expected no strips or spacing of its own with the "
                                   "surface's spacing_over = \"span\" (one spacing over the "
                                   "whole span)",
                                   what));
  }
  for (std::size_t k = 0; k + 1 < s.sections.size(); ++k) segment_dihedral(s, k);
}

double segment_dihedral(const SurfaceSpec& s, std::size_t k) {
  const SectionSpec& a = s.sections[k];
  const SectionSpec& b = s.sections[k + 1];
  const Vec3 d = b.leading_edge - a.leading_edge;
  const double rho = std::hypot(d.y(), d.z());
  const SourceLocation& at = best(b.where, s.where);
  if (!(rho > 0.0) || !std::isfinite(rho))
    throw InputError(at, fmt::format("{} section {}: leading_edge: expected a point apart from "
                                     "section {}'s in the y-z plane (a segment needs a span), "
                                     "found one {} m away there",
                                     owner_of(s), k + 1, k, rho));
  // See the file's comment in sections.hpp: the quarter-chord line's dihedral.
  const double psi = std::atan2(-d.z(), d.y());
  const double offset =
      (b.chord * std::sin(b.incidence) - a.chord * std::sin(a.incidence)) / (4.0 * rho);
  if (!(std::abs(offset) < 1.0))
    throw InputError(at, fmt::format("{} section {}: expected a segment longer than a quarter "
                                     "of its chords' change across it, found {} m in the y-z "
                                     "plane",
                                     owner_of(s), k + 1, rho));
  return psi - std::asin(offset);
}

SectionPoint section_point(const SurfaceSpec& s, std::size_t k, double t) {
  const SectionSpec& a = s.sections[k];
  const SectionSpec& b = s.sections[k + 1];
  SectionPoint p;
  // Leading edge, chord and incidence vary linearly between the sections.
  p.leading_edge = a.leading_edge + t * (b.leading_edge - a.leading_edge);
  p.chord = a.chord + t * (b.chord - a.chord);
  p.incidence = a.incidence + t * (b.incidence - a.incidence);
  panel_axes(p.incidence, segment_dihedral(s, k), p.e_chord, p.e_normal);
  p.quarter_chord = p.leading_edge - 0.25 * p.chord * p.e_chord;
  return p;
}

std::vector<double> segment_spans(const SurfaceSpec& s) {
  std::vector<double> out;
  for (std::size_t k = 0; k + 1 < s.sections.size(); ++k) {
    const Vec3 d = section_point(s, k, 1.0).quarter_chord - section_point(s, k, 0.0).quarter_chord;
    out.push_back(std::hypot(d.y(), d.z()));
  }
  return out;
}

namespace {

// AVL's surface-wide Nspan Sspace (SurfaceSpec::spacing_over_span; avl_doc.txt, "SURFACE"):
// the strip edges and the control points of one spacing over the whole span, as stations (m
// from the root along the span), and the edge each section lies on: the edge nearest to it
// beyond the previous section's, leaving one edge for each later segment (AVL moves the vortex
// edge nearest to a section onto it).
struct SpanLayout {
  std::vector<double> edges;      // m, n + 1 stations
  std::vector<double> controls;   // m, n stations
  std::vector<int> section_edge;  // the edge of each section, 0 ... n
};

SpanLayout span_layout(const SurfaceSpec& s, int total) {
  const std::vector<double> spans = segment_spans(s);
  const int m = static_cast<int>(spans.size());
  const int n = total > 0 ? total : s.strips;
  if (n < m)
    throw InputError(s.where, fmt::format("{}: strips: expected at least one strip for each of "
                                          "the {} segments (spacing_over = \"span\"), found {}",
                                          owner_of(s), m, n));
  double length = 0.0;
  for (double x : spans) length += x;
  SpanLayout out;
  for (int i = 0; i <= n; ++i)
    out.edges.push_back(length * spacing_at(static_cast<double>(i) / n, s.spacing));
  for (int i = 0; i < n; ++i) out.controls.push_back(length * spacing_at((i + 0.5) / n, s.spacing));
  out.edges.front() = 0.0;
  out.edges.back() = length;
  out.section_edge.assign(static_cast<std::size_t>(m) + 1, n);
  out.section_edge.front() = 0;
  double station = 0.0;
  for (int k = 1; k < m; ++k) {
    station += spans[static_cast<std::size_t>(k) - 1];
    const int lo = out.section_edge[static_cast<std::size_t>(k) - 1] + 1, hi = n - (m - k);
    int best = lo;
    for (int i = lo; i <= hi; ++i)
      if (std::abs(out.edges[static_cast<std::size_t>(i)] - station) <
          std::abs(out.edges[static_cast<std::size_t>(best)] - station))
        best = i;
    out.section_edge[static_cast<std::size_t>(k)] = best;
  }
  return out;
}

// Segment k's strip edges (n + 1) and control points (n) as parameters of the segment: its own
// spacing, or its stretch of the surface-wide layout, mapped linearly onto the segment.
std::pair<std::vector<double>, std::vector<double>> segment_layout(
    const SurfaceSpec& s, const std::optional<SpanLayout>& span, std::size_t k, int n) {
  std::vector<double> edges, controls;
  if (!span) {
    const double p = segment_spacing(s, k);
    edges = spacing_fractions(n, p);
    for (int j = 0; j < n; ++j) controls.push_back(spacing_at((j + 0.5) / n, p));
    return {edges, controls};
  }
  const std::size_t first = static_cast<std::size_t>(span->section_edge[k]);
  const double a = span->edges[first], b = span->edges[first + static_cast<std::size_t>(n)];
  for (std::size_t j = 0; j <= static_cast<std::size_t>(n); ++j)
    edges.push_back((span->edges[first + j] - a) / (b - a));
  for (std::size_t j = 0; j < static_cast<std::size_t>(n); ++j)
    controls.push_back((span->controls[first + j] - a) / (b - a));
  edges.front() = 0.0;
  edges.back() = 1.0;
  return {edges, controls};
}

}  // namespace

std::vector<int> segment_strips(const SurfaceSpec& s, int total) {
  const std::size_t m = s.sections.size() - 1;
  const std::vector<double> span = segment_spans(s);
  std::vector<int> n(m, 0);
  if (s.spacing_over_span) {
    const SpanLayout layout = span_layout(s, total);
    for (std::size_t k = 0; k < m; ++k) n[k] = layout.section_edge[k + 1] - layout.section_edge[k];
    return n;
  }
  std::vector<std::size_t> open;  // segments without a count of their own
  int budget = total > 0 ? total : s.strips;
  for (std::size_t k = 0; k < m; ++k) {
    if (total <= 0 && s.sections[k].strips > 0) {
      n[k] = s.sections[k].strips;
      budget -= n[k];
    } else {
      open.push_back(k);
    }
  }
  if (open.empty()) return n;
  if (budget < static_cast<int>(open.size()))
    throw InputError(
        s.where,
        fmt::format("{}: strips: expected at least one strip for each of the {} "
                    "segments that give no strips of their own, found {} left of "
                    "strips = {}",
                    owner_of(s), open.size(), std::max(budget, 0), total > 0 ? total : s.strips));
  // In proportion to the segments' spans, at least one each; the remainder to the largest
  // fractional parts (the largest-remainder rule).
  double open_span = 0.0;
  for (std::size_t k : open) open_span += span[k];
  std::vector<double> ideal(m, 0.0);
  int given = 0;
  for (std::size_t k : open) {
    ideal[k] = budget * span[k] / open_span;
    n[k] = std::max(1, static_cast<int>(std::floor(ideal[k])));
    given += n[k];
  }
  while (given != budget) {
    std::size_t pick = open.front();
    double most = -1e300;
    for (std::size_t k : open) {
      const double want = given < budget ? ideal[k] - n[k] : n[k] - ideal[k];
      if ((given < budget || n[k] > 1) && want > most) most = want, pick = k;
    }
    n[pick] += given < budget ? 1 : -1;
    given += given < budget ? 1 : -1;
  }
  return n;
}

std::vector<SectionStrip> section_strips(const SurfaceSpec& s, int total) {
  check_sections(s);
  const std::vector<int> counts = segment_strips(s, total);
  const std::vector<double> spans = segment_spans(s);
  std::optional<SpanLayout> span;
  if (s.spacing_over_span) span = span_layout(s, total);
  std::vector<SectionStrip> out;
  double station0 = 0.0;  // the segment's root station
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const int n = counts[k];
    const auto [edges, controls] = segment_layout(s, span, k, n);
    for (int j = 0; j < n; ++j) {
      SectionStrip st;
      st.segment = static_cast<int>(k);
      st.t_a = edges[static_cast<std::size_t>(j)];
      st.t_b = edges[static_cast<std::size_t>(j) + 1];
      const SectionPoint a = section_point(s, k, st.t_a), b = section_point(s, k, st.t_b);
      st.chord_a = a.chord;
      st.chord_b = b.chord;
      // The trapezoid's area centroid along the span: (c_a + 2 c_b) / (3 (c_a + c_b)) of the
      // strip from edge a.
      const double csum = a.chord + b.chord;
      const double f = csum > 0.0 ? (a.chord + 2.0 * b.chord) / (3.0 * csum) : 0.5;
      st.t_cp = st.t_a + f * (st.t_b - st.t_a);
      st.t_control = controls[static_cast<std::size_t>(j)];
      const SectionPoint cp = section_point(s, k, st.t_cp);
      st.qc_a = a.quarter_chord;
      st.qc_b = b.quarter_chord;
      st.qc_cp = cp.quarter_chord;
      st.qc_mid = section_point(s, k, 0.5 * (st.t_a + st.t_b)).quarter_chord;
      st.qc_control = section_point(s, k, st.t_control).quarter_chord;
      st.e_chord = cp.e_chord;
      st.e_normal = cp.e_normal;
      // The width across the chord (a swept strip is a parallelogram); area the trapezoid's.
      const Vec3 edge = st.qc_b - st.qc_a;
      st.width = (edge - edge.dot(st.e_chord) * st.e_chord).norm();
      st.area = 0.5 * csum * st.width;
      st.chord = st.width > 0.0 ? st.area / st.width : 0.0;
      st.station = station0 + st.t_cp * spans[k];
      out.push_back(st);
    }
    station0 += spans[k];
  }
  return out;
}

std::pair<std::size_t, double> segment_at_station(const SurfaceSpec& s, double station) {
  const std::vector<double> spans = segment_spans(s);
  double s0 = 0.0;
  for (std::size_t k = 0; k < spans.size(); ++k) {
    if (station <= s0 + spans[k] || k + 1 == spans.size())
      return {k, std::clamp((station - s0) / spans[k], 0.0, 1.0)};
    s0 += spans[k];
  }
  return {0, 0.0};
}

void set_segment_dihedral(SurfaceSpec& s, std::size_t k, double dihedral) {
  // A roll about x through section k's leading edge by delta turns psi, and with it phi, of
  // segment k by delta (rho and the chords stay), and every later segment with it.
  const double delta = dihedral - segment_dihedral(s, k);
  const Eigen::AngleAxisd roll(-delta, Vec3::UnitX());
  const Vec3 pivot = s.sections[k].leading_edge;
  for (std::size_t j = k + 1; j < s.sections.size(); ++j)
    s.sections[j].leading_edge = pivot + roll * (s.sections[j].leading_edge - pivot);
}

}  // namespace airplane
