#pragma once
// The rectangular wing of the body tests (tests/unit/body_test.cpp, body_lattice_test.cpp) as
// model text.

#include <fmt/format.h>

#include <string>
#include <string_view>

namespace airplane::test {

// A rectangular wing of 10 m span and 12.5 m^2 (A = 8) on a NACA 0012, its root quarter chord
// at height z (m, below the datum), with `more` lines of its [[surface]] (its strips).
inline std::string rectangular_wing(double z, std::string_view more) {
  return fmt::format(R"(
[[airfoil]]
name = "flat"
naca = "0012"
[[surface]]
name = "wing"
role = "wing"
root_m = [0, 0, {}]
span_m = 10
area_m2 = 12.5
airfoil = "flat"
{})",
                     z, more);
}

}  // namespace airplane::test
