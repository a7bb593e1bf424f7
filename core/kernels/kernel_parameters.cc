#include "core/kernels/kernel_parameters.h"

#include <cmath>
#include <numbers>

#include "core/model/body_model.h"

namespace slidelab {

namespace {

// m/s^2: the friction per unit mass a Coulomb coefficient gives on the incline, mu g cos(theta).
double FrictionPerUnitMass(const Scenario& scenario, double coefficient) {
  return coefficient * kStandardGravity * std::cos(scenario.incline_rad());
}

bool FreeCoulomb(const Scenario& scenario) {
  return scenario.interface.condition == InterfaceCondition::kFree &&
         scenario.interface.friction.law == FrictionLaw::kCoulomb;
}

RigidBlockParameters RigidKernelParameters(const Scenario& scenario) {
  RigidBlockParameters block;
  block.gravity_along = scenario.gravity_along_plane();
  block.static_limit = FrictionPerUnitMass(scenario, scenario.interface.friction.static_coefficient);
  block.kinetic_limit = FrictionPerUnitMass(scenario, scenario.interface.friction.kinetic_coefficient);
  block.downslope_only = scenario.interface.sliding == SlidingDirection::kDownslopeOnly;
  return block;
}

}  // namespace

std::optional<ModalSlidingParameters> ModalKernelParameters(const Scenario& scenario, Formulation formulation) {
  if (formulation == Formulation::kRigid) return std::nullopt;
  if (scenario.body.kind != BodyKind::kModal || !FreeCoulomb(scenario) ||
      scenario.simulation.scheme != IntegrationScheme::kExact) {
    return std::nullopt;
  }
  const ModalBodyMode mode = ModalBodyProperties(scenario.body);
  ModalSlidingParameters p;
  p.formulation = formulation == Formulation::kCoupled ? ModalFormulation::kCoupled : ModalFormulation::kDecoupled;
  p.omega = 2.0 * std::numbers::pi / mode.period_s;
  p.damping_ratio = scenario.body.damping.ratio;
  p.participation = mode.participation;
  p.total_participation = mode.total_participation;
  const RigidBlockParameters block = RigidKernelParameters(scenario);
  p.gravity_along = block.gravity_along;
  p.static_limit = block.static_limit;
  p.kinetic_limit = block.kinetic_limit;
  p.downslope_only = block.downslope_only;
  p.tail = scenario.excitation.tail;
  // The closed form is the underdamped one; the slip mode's ratio is larger by 1 / sqrt(kappa).
  const double slip_ratio = p.formulation == ModalFormulation::kCoupled ? p.damping_ratio * SlipModeFactor(p) : 0.0;
  if (!(p.damping_ratio < 1.0 && slip_ratio < 1.0)) return std::nullopt;
  return p;
}

KernelChoice ChooseKernel(const Scenario& scenario, Formulation formulation) {
  // The kernels implement the exact scheme only: any other (SLAMMER's steps) runs the engine.
  if (scenario.simulation.scheme != IntegrationScheme::kExact) return std::monostate{};
  if (formulation == Formulation::kRigid) {
    if (FreeCoulomb(scenario)) return RigidKernelParameters(scenario);
    return std::monostate{};
  }
  if (auto modal = ModalKernelParameters(scenario, formulation)) return *modal;
  return std::monostate{};
}

}  // namespace slidelab
