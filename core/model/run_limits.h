#pragma once
// The limits of a run, in one place with their units and reasons: first the work a scenario may ask
// for, checked from the inputs before anything runs (bad input, exit 2; the scenario's `limits:`
// section raises them, docs/limits.md), then the limits past which a run is stopped as failed
// (RunError, exit 4) instead of reported, so the native solver and the physics driver state their
// differences side by side.

#include <cstddef>

namespace slidelab {

// Output rows of a run (end time / simulation.output_dt): every engine holds them in memory, about
// 25 channels of 8 bytes each (200 MB per million rows), and writes them as CSV (about 300 bytes a row).
inline constexpr double kDefaultMaxRows = 1e7;

// Stick/slip events a sine or pulse table may give, estimated before the run as four per excitation
// cycle (a slip starting and ending in each direction): the run's JSON holds each event in about
// 190 bytes (1e6 events: 190 MB), and the native solver locates each one. A record's events are
// bounded by its samples, which its file's size bounds.
inline constexpr double kDefaultMaxEvents = 1e6;
inline constexpr double kEventsPerExcitationCycle = 4.0;

// Steps of one engine run (end time / the engine's step): the native solver's internal step is the
// smallest of 5 ms, a tenth of the body's shortest natural period, a fiftieth of a sine's period
// and a record's sample step; a physics engine's is its `step` setting. 1e8 native steps take
// about a minute, 1e8 Bullet steps hours (docs/engines.md: cost).
inline constexpr double kDefaultMaxSteps = 1e8;

// What the scenario's `limits:` section may raise (docs/limits.md).
struct RunLimits {
  double max_rows = kDefaultMaxRows;
  double max_events = kDefaultMaxEvents;
  double max_steps = kDefaultMaxSteps;
};

// Scenario and output names: letters, digits, '_', '-' and '.', not starting with '.' or '-', at
// most this many characters, so that `<name>.<engine>.csv` and the side-by-side names of `render`
// (two names and an engine) stay within a file name's 255 bytes.
inline constexpr std::size_t kMaxNameLength = 64;

// m, |sliding_disp| of the native solver's base. Nothing bounds its plane, so only a sliding no
// scenario means is a runaway: beyond a kilometre gravity has beaten friction for minutes, or the
// state is garbage that is still finite.
inline constexpr double kNativeRunawaySliding = 1e3;

// m, the physics engines' base from its start. Their table is a body 100 m long centred on the
// base (engines/physics/physics_plan.cc), so a base farther than 40 m has left it, or the engine
// ran away.
inline constexpr double kPhysicsRunawayDistance = 40.0;

// What the physics driver checks every step (engines/physics/physics_validity.h); a result that
// breaks one is not the model's, whatever the engine reports.
//
// The energy balance's residual (J) may be at most this fraction of its scale (the largest |input|
// so far plus |friction|, |damping| and |gravity| work): under Bullet and ODE the shipped and
// agreement scenarios end with a summary residual of at most 1.2e-5 of its scale (measured
// 2026-12-17); an engine gone unstable (a step too coarse for a stiff body) or creating energy at
// its contacts is orders of magnitude past it.
inline constexpr double kPhysicsMaxRelativeResidual = 0.1;
// m: below this much work of the body's weight (M g times it) the residual is not judged, so the
// first steps, when the scale is still near zero, cannot trip it.
inline constexpr double kPhysicsResidualFloorDistance = 1e-3;
// The base is lifted when the table presses on it with less than this fraction of its weight's
// normal component for more than kPhysicsMaxLiftedSteps steps in a row (a contact may bounce for a
// step; the model keeps the base on the table, so a base that stays off is not the model).
inline constexpr double kPhysicsMinNormalFraction = 0.5;
inline constexpr long kPhysicsMaxLiftedSteps = 10;
// m: a welded (fixed) base may drift this far from the table by the weld's constraint error.
inline constexpr double kPhysicsMaxWeldDrift = 1e-3;
// A velocity within this fraction of the engine's clamp is held at it (Bullet: 100 m/s).
inline constexpr double kPhysicsClampFraction = 0.999;
// Engine steps per period of the body's highest mode below which a physics run is warned about:
// the explicit K force of semi-implicit Euler is unstable below pi steps a period and its frequency
// is off by (2 pi / N)^2 / 24 (0.4 % at 20).
inline constexpr double kPhysicsMinStepsPerPeriod = 20.0;

// Stick/slip switches of one native run: more than ten million is chattering (a switch every
// microsecond of a ten-second run), not a result.
inline constexpr long kMaxStickSlipSwitches = 10'000'000;

}  // namespace slidelab
