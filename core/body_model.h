#pragma once
// The flexible body's matrices with the base held fixed: lumped plate masses M, lateral stiffness K
// (Euler-Bernoulli cantilever rods condensed to the plate nodes, or a shear chain), damping C
// (Rayleigh on modes 1 and 2, or modal), and its modes (DESIGN.md: stiffness of the reference body).

#include <Eigen/Dense>

#include "core/scenario.h"

namespace slidelab {

struct BodyModel {
  double base_mass = 0.0;      // kg
  Eigen::VectorXd node_mass;   // kg, plates bottom to top
  Eigen::VectorXd heights;     // m, plate centres above the rods' clamp (the base top)
  Eigen::MatrixXd stiffness;   // N/m
  Eigen::MatrixXd damping;     // N s/m
  // Pa per N m: bending stress at the clamp of one rod per unit of overturning moment of the
  // elastic forces (0 when the body has no rods).
  double rod_stress_per_moment = 0.0;
  int size() const { return static_cast<int>(node_mass.size()); }
  double total_mass() const { return base_mass + node_mass.sum(); }
};

struct Modes {
  Eigen::VectorXd omega;              // rad/s, ascending
  Eigen::VectorXd frequency_hz;       // Hz
  Eigen::VectorXd period_s;           // s
  Eigen::MatrixXd shapes;             // columns, normalised so the top plate's value is 1
  Eigen::VectorXd participation;      // phi^T M 1 / phi^T M phi, with that normalisation
  Eigen::VectorXd effective_mass_ratio;  // of the plates' total mass
};

// Lateral stiffness of `count` identical cantilever rods, clamped at height 0, at nodes `heights`.
Eigen::MatrixXd CantileverStiffness(const Eigen::VectorXd& heights, double bending_rigidity);
Eigen::MatrixXd ShearStiffness(const std::vector<double>& springs);
Modes ComputeModes(const Eigen::VectorXd& node_mass, const Eigen::MatrixXd& stiffness);

// The body of a scenario (a rigid body gives an empty model with its base mass).
BodyModel BuildBodyModel(const Body& body);

}  // namespace slidelab
