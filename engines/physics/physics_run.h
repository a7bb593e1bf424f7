#pragma once
// The engine-neutral driver of a physics engine: steps a PhysicsWorld over the scenario's table motion,
// applies the body's K and C as explicit slider forces each step, runs the static/kinetic emulation and
// records the standard channels and energies (channel_recorder.h).

#include <nlohmann/json.hpp>

#include "core/base/run_progress.h"
#include "core/model/result.h"
#include "core/model/table_motion.h"
#include "engines/physics/physics_plan.h"
#include "engines/physics/physics_world.h"

namespace slidelab {

struct PhysicsRunStats {
  long steps = 0;
  long slip_starts = 0;
};

// Runs `world` (built from `plan`) and appends rows and events to `result` (laid out for the plan's
// plates). Throws RunError naming the time and the state when the engine's state is not finite or runs
// away, and naming the time and the check when the result stops being the model's (physics_validity.h).
// `progress`, when given, is told the time of every step.
PhysicsRunStats RunPhysics(const PhysicsPlan& plan, const TableMotion& table, PhysicsWorld* world, Result* result,
                           RunProgress* progress = nullptr);

// What every physics engine's result records of how the channels were obtained.
nlohmann::ordered_json PhysicsChannelNotes(const PhysicsPlan& plan);

}  // namespace slidelab
