#pragma once
// Internal: the unit suffixes a model or initial-condition file may write in its key names
// (length_ft, area_m2, ...), each with its factor to SI, and the allowed ranges of values.

#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace airplane::io {

/// Physical dimension of a quantity; each has its unit suffixes.
enum class Dimension {
  length,
  area,
  mass,
  angle,
  velocity,
  angular_rate,
  inertia,
  force,
  acceleration,
  density,
  time
};

/// A closed interval of allowed SI values with a phrase for messages ("> 0", "within +-90 deg").
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  std::string phrase;
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
};
Range positive();
Range non_negative();
Range within_deg(double limit_deg);

/// "a length", "an area", ...: the dimension in messages.
const char* dimension_name(Dimension d);
/// The unit suffixes of a dimension, e.g. "ft, m, in".
std::string unit_list(Dimension d);
/// The keys of quantity `name` in every unit of `d`: "span_ft, span_m or span_in".
std::string names_of(Dimension d, std::string_view name);
/// SI factor of a unit suffix for a dimension, if known.
std::optional<double> unit_factor(Dimension d, std::string_view unit);

}  // namespace airplane::io
