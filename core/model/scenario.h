#pragma once
// The engine-agnostic scenario: a plain, validated, const description of one run.
// Every field is SI unless its name says otherwise (ky_g, incline_deg). docs/scenario.md lists
// the file keys that fill these fields, with their defaults and rules.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/model/run_limits.h"

namespace slidelab {

// Standard gravity, m/s^2 (docs/physics.md).
inline constexpr double kStandardGravity = 9.80665;

enum class BodyKind { kRigid, kLumped, kModal };
enum class StiffnessModel { kCantilever, kShear };
enum class DampingKind { kRayleigh, kModal };
enum class InterfaceCondition { kFree, kFixed };
enum class SlidingDirection { kTwoWay, kDownslopeOnly };
enum class FrictionLaw { kCoulomb, kVelocityDependent };
enum class ExcitationKind { kSine, kPulse, kRecord };
enum class PulseShape { kRectangular, kSine };
enum class RecordFormat { kColumn, kAt2, kCsv, kKnet, kCosmos, kTimeSeries };
enum class RecordUnits { kG, kMetersPerSecondSquared, kGal };  // kGal: cm/s^2
enum class IntegrationScheme { kExact, kSlammer };

struct BaseBlock {
  double mass = 0.0;                      // kg
  std::array<double, 3> size{0, 0, 0};    // m, along x (motion), y (across), z (up)
};

struct Plate {
  double mass = 0.0;       // kg
  double radius = 0.0;     // m
  double thickness = 0.0;  // m
  double height = 0.0;     // m, plate centre above the top of the base
};

struct Rods {
  int count = 0;                // rods clamped in the base, side by side across the motion
  double diameter = 0.0;        // m
  double youngs_modulus = 0.0;  // Pa
  double spacing = 0.0;         // m, centre to centre along y
};

struct Damping {
  DampingKind kind = DampingKind::kRayleigh;
  double ratio = 0.0;  // fraction of critical (Rayleigh: on modes 1 and 2; modal: every mode)
};

struct Body {
  BodyKind kind = BodyKind::kRigid;
  BaseBlock base;                                  // rigid and lumped
  // Modal: the sliding mass of a slope as a one-mode uniform shear beam (Rathje and Bray 2000).
  double mass = 0.0;                 // kg, total sliding mass (results but energies do not depend on it)
  double height = 0.0;               // m, H
  double shear_wave_velocity = 0.0;  // m/s, Vs; period T = 4 H / Vs
  std::vector<Plate> plates;                       // bottom to top; empty for a rigid body
  Rods rods;                                       // required by the cantilever model
  StiffnessModel stiffness = StiffnessModel::kCantilever;
  std::vector<double> springs;                     // N/m, shear model: base-plate1, plate1-plate2, ...
  Damping damping;
  // The flexible nodes that get channels: the plates, or the modal body's top (reported as plate1).
  int node_count() const {
    return kind == BodyKind::kLumped ? static_cast<int>(plates.size()) : kind == BodyKind::kModal ? 1 : 0;
  }
};

struct Friction {
  FrictionLaw law = FrictionLaw::kCoulomb;
  double static_coefficient = 0.0;   // Coulomb mu_s
  double kinetic_coefficient = 0.0;  // Coulomb mu_k <= mu_s
  double fast = 0.0;                 // velocity-dependent: mu at high sliding speed
  double slow = 0.0;                 // velocity-dependent: mu at zero sliding speed
  double rate = 0.0;                 // velocity-dependent: s/m, mu = fast - (fast - slow) exp(-rate |v|)
};

struct Interface {
  InterfaceCondition condition = InterfaceCondition::kFree;
  double incline_deg = 0.0;  // degrees; x runs downslope
  SlidingDirection sliding = SlidingDirection::kTwoWay;
  Friction friction;
  // ky in g when the file gives interface.yield_acceleration_g instead of friction (then `friction`
  // is the Coulomb mu_s = mu_k = (ky + sin(theta)) / cos(theta) derived from it, docs/physics.md).
  std::optional<double> yield_acceleration_g;
};

struct SineExcitation {
  double frequency = 0.0;  // Hz
  double amplitude = 0.0;  // m/s^2, peak table acceleration once the ramp is over
  double duration = 0.0;   // s, of the motion, ramps included
  double ramp = 0.0;       // s, half-cosine taper at the start and at the end
};

struct PulseExcitation {
  PulseShape shape = PulseShape::kRectangular;
  double amplitude = 0.0;  // m/s^2
  double length = 0.0;     // s, of the pulse
};

struct RecordExcitation {
  std::string file;  // as written in the scenario
  std::string path;  // resolved against the scenario's folder
  RecordFormat format = RecordFormat::kColumn;
  RecordUnits units = RecordUnits::kG;
  double dt = 0.0;      // s; 0 = taken from the file (AT2 header, csv time column)
  double scale = 1.0;   // multiplies the record (-1 flips its polarity)
  double duration = 0.0;  // s; 0 = the whole record, else the record is cut there
  std::vector<double> acceleration;  // m/s^2, scaled, as loaded (filled by the loader)
  double sample_dt = 0.0;            // s, the time step of `acceleration`
};

// The table's motion: exactly one of the three, in the order of ExcitationKind.
using TableExcitation = std::variant<SineExcitation, PulseExcitation, RecordExcitation>;

struct Excitation {
  TableExcitation motion;
  double duration = 0.0;  // s, of the motion (sine: sine.duration; pulse: total; record: as cut)
  double tail = 0.0;      // s of rest (zero table acceleration) after the motion
  double end_time() const { return duration + tail; }
  ExcitationKind kind() const { return static_cast<ExcitationKind>(motion.index()); }
  // The record when the motion is one, else nullptr.
  const RecordExcitation* record() const { return std::get_if<RecordExcitation>(&motion); }
};

struct Simulation {
  double output_dt = 0.001;  // s, time step of the output rows
  double tolerance = 1e-9;   // relative error control of the integrator, where it has one
  // exact: phases in closed form, events located; slammer: SLAMMER's own steps at the record's dt,
  // for users who must match its numbers (docs/formulations.md).
  IntegrationScheme scheme = IntegrationScheme::kExact;
  // Not a scenario key: set in code by a caller that reads only the channels on the rows (the
  // calibration's model runs). The native exact engines then skip what only the peaks between rows
  // and the energy columns need (those columns are 0, between_rows holds only sliding_disp's slip
  // ends); the channels are the same numbers. Other engines ignore it.
  bool channels_only = false;
};

// A value of an extension section key (engines.<name>.*, compare.*): see scenario_sections.h.
using OptionValue = std::variant<double, std::string, bool>;
using OptionMap = std::map<std::string, OptionValue>;  // key path within the section -> value

struct Scenario {
  std::string name;
  std::string description;
  std::string source_file;  // the file it was loaded from (empty when built in code)
  Body body;
  Interface interface;
  Excitation excitation;
  Simulation simulation;
  std::map<std::string, OptionMap> sections;  // registered extension sections, by section path
  RunLimits limits;                           // the work it may ask for (run_limits.h)

  // Derived quantities every engine needs, in one place.
  double incline_rad() const;
  double total_mass() const;           // kg, base plus plates
  double gravity_along_plane() const;  // m/s^2, g sin(theta)
  double normal_force() const;         // N, M_t g cos(theta)
  // m/s^2, the rigid block's yield acceleration downslope: g (mu_s cos(theta) - sin(theta)).
  double rigid_yield_acceleration() const;
  // mu at zero sliding speed (Coulomb: mu_s; velocity-dependent: slow).
  double static_friction() const;
};

// The rule a scenario or output name breaks (it names files: run_limits.h kMaxNameLength), or ""
// when it keeps it.
std::string NameRuleBroken(const std::string& name);

}  // namespace slidelab
