#pragma once
// Steady-state response of a classically damped fixed-base body to a_g = A sin(w t), by modal
// superposition: the oracle for the native solver's fixed-base phase.

#include <Eigen/Dense>

namespace slidelab::analytic {

struct HarmonicResponse {
  Eigen::VectorXd displacement;  // m, plates relative to the base at time t
  Eigen::VectorXd absolute_acceleration;  // m/s^2, plates, absolute
};

// `modal_damping`: each mode's ratio (Rayleigh: a0/(2 w_j) + a1 w_j / 2).
HarmonicResponse SteadyHarmonicResponse(const Eigen::VectorXd& node_mass, const Eigen::MatrixXd& stiffness,
                                        const Eigen::VectorXd& modal_damping, double amplitude, double omega,
                                        double t);

}  // namespace slidelab::analytic
