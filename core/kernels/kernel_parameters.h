#pragma once
// Which of the batch's summary kernels solves a formulation's problem on a scenario, and the
// kernel's parameters from the scenario: the one place a Scenario becomes kernel numbers.

#include <optional>
#include <variant>

#include "core/kernels/modal_sliding_kernel.h"
#include "core/kernels/rigid_block_kernel.h"
#include "core/model/scenario.h"

namespace slidelab {

// The three formulations of the sliding problem (docs/physics.md: formulations), which the native
// engines newmark, decoupled and coupled solve in full and the kernels solve for summaries.
enum class Formulation {
  kRigid,      // the body as one rigid block of its total mass (Newmark)
  kDecoupled,  // the fixed-base body's equivalent acceleration drives a rigid block
  kCoupled,    // base and body together
};

// The kernel that solves `formulation` on `scenario`, with its parameters, or none (monostate:
// the engine must run). Only for simulation.scheme exact: the kernels do not implement SLAMMER's
// steps. The rigid block: a free interface with Coulomb friction. The one-mode
// kernels: decoupled or coupled, body.kind modal, a free interface, Coulomb friction, scheme exact,
// an underdamped mode (coupled: also in slip).
using KernelChoice = std::variant<std::monostate, RigidBlockParameters, ModalSlidingParameters>;
KernelChoice ChooseKernel(const Scenario& scenario, Formulation formulation);

// The one-mode kernels' parameters alone (nullopt where ChooseKernel gives none), for kmax.
std::optional<ModalSlidingParameters> ModalKernelParameters(const Scenario& scenario, Formulation formulation);

}  // namespace slidelab
