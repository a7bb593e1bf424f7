#include "core/model/scenario.h"

#include <cmath>
#include <numbers>
#include <type_traits>

namespace slidelab {

// Excitation::kind() reads the variant's index as an ExcitationKind.
static_assert(std::is_same_v<std::variant_alternative_t<static_cast<int>(ExcitationKind::kSine), TableExcitation>,
                             SineExcitation>);
static_assert(std::is_same_v<std::variant_alternative_t<static_cast<int>(ExcitationKind::kPulse), TableExcitation>,
                             PulseExcitation>);
static_assert(std::is_same_v<std::variant_alternative_t<static_cast<int>(ExcitationKind::kRecord), TableExcitation>,
                             RecordExcitation>);

double Scenario::incline_rad() const { return interface.incline_deg * std::numbers::pi / 180.0; }

double Scenario::total_mass() const {
  if (body.kind == BodyKind::kModal) return body.mass;
  double mass = body.base.mass;
  for (const auto& plate : body.plates) mass += plate.mass;
  return mass;
}

double Scenario::gravity_along_plane() const { return kStandardGravity * std::sin(incline_rad()); }

double Scenario::normal_force() const { return total_mass() * kStandardGravity * std::cos(incline_rad()); }

double Scenario::static_friction() const {
  const Friction& f = interface.friction;
  return f.law == FrictionLaw::kCoulomb ? f.static_coefficient : f.slow;
}

double Scenario::rigid_yield_acceleration() const {
  return kStandardGravity * (static_friction() * std::cos(incline_rad()) - std::sin(incline_rad()));
}

std::string NameRuleBroken(const std::string& name) {
  const std::string rule = "must be 1 to " + std::to_string(kMaxNameLength) +
                           " letters, digits, '_', '-' or '.', not starting with '.' or '-' (it names the output files)";
  if (name.empty() || name.size() > kMaxNameLength || name[0] == '.' || name[0] == '-') return rule;
  for (unsigned char c : name) {
    const bool ascii_word = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!ascii_word && c != '_' && c != '-' && c != '.') return rule;
  }
  return "";
}

}  // namespace slidelab
