#include "airplane/spec.hpp"

namespace airplane {

const char* to_string(SurfaceRole role) {
  switch (role) {
    case SurfaceRole::wing:
      return "wing";
    case SurfaceRole::htail:
      return "htail";
    case SurfaceRole::fin:
      return "fin";
    case SurfaceRole::other:
      return "other";
  }
  return "other";
}

const char* to_string(Planform planform) {
  switch (planform) {
    case Planform::rectangular:
      return "rectangular";
    case Planform::elliptic:
      return "elliptic";
    case Planform::triangular:
      return "triangular";
  }
  return "rectangular";
}

void panel_axes(double incidence, double dihedral, Vec3& chord_axis, Vec3& normal_axis) {
  const Mat3 R =
      (Eigen::AngleAxisd(-dihedral, Vec3::UnitX()) * Eigen::AngleAxisd(incidence, Vec3::UnitY()))
          .toRotationMatrix();
  chord_axis = R * Vec3::UnitX();
  normal_axis = R * -Vec3::UnitZ();
}

}  // namespace airplane
