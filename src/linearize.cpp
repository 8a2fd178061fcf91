#include "airplane/linearize.hpp"

#include "airplane/atmosphere.hpp"

namespace airplane {

State perturbed(const State& reference, const LinearVector& dx) {
  State x = reference;
  x.v_b += dx.segment<3>(lin_u);
  x.omega_b += dx.segment<3>(lin_p);
  // Attitude: a rotation about earth axes applied on the left, q = exp(dphi_n / 2) q0.
  const Vec3 dphi_n(dx(lin_phi_n), dx(lin_phi_e), 0.0);
  x.q_nb = (quat_from_rotation_vector(dphi_n) * reference.q_nb).normalized();
  return x;
}

LinearVector tangent_rate(const Airframe& airframe, const State& reference, const LinearVector& dx,
                          const Environment& env) {
  const State x = perturbed(reference, dx);
  const StateDerivative d = derivative(airframe, x, env);
  // With q = exp(dphi/2) q0 and q0 fixed, d(dphi)/dt = omega_n + O(|dphi| |omega|), and the
  // reference does not rotate, so omega_n = R_nb omega_b is the attitude rate to first order.
  const Vec3 omega_n = x.q_nb * x.omega_b;
  LinearVector f;
  f << d.v_dot_b, d.omega_dot_b, omega_n.x(), omega_n.y();
  return f;
}

Linearization linearize(const Airframe& airframe, const State& reference,
                        const Environment& environment) {
  Linearization lin;
  lin.reference = reference;
  lin.density = air_density(airframe, environment, altitude(reference));
  Environment env = environment;
  env.density = lin.density;
  const double speed = std::max(reference.v_b.norm(), 1.0);
  lin.residual = tangent_rate(airframe, reference, LinearVector::Zero(), env).norm();
  // Central differences: A e_j = (f(+h e_j) - f(-h e_j)) / (2 h).
  for (int j = 0; j < linear_state_count; ++j) {
    const double scale = (j <= lin_w) ? speed : 1.0;
    const double h = 1e-6 * scale;
    LinearVector dx = LinearVector::Zero();
    dx(j) = h;
    const LinearVector fp = tangent_rate(airframe, reference, dx, env);
    dx(j) = -h;
    const LinearVector fm = tangent_rate(airframe, reference, dx, env);
    lin.A.col(j) = (fp - fm) / (2.0 * h);
  }
  return lin;
}

}  // namespace airplane
