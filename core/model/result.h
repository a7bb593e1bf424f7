#pragma once
// A run's result: named channels on one time base, the stick/slip events, and what the engine says
// about how it ran. Channel names, order and units are the users' interface (docs/outputs.md).

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

#include "core/model/scenario.h"

namespace slidelab {

struct ChannelSpec {
  std::string name;
  std::string unit;
  std::string doc;
};

// The output channels in CSV order for a body of `plate_count` plates.
std::vector<ChannelSpec> StandardChannels(int plate_count);

// Column indices of the standard channels, from the same table as StandardChannels (result.cc):
// the channels before the plates, each plate's acceleration, each plate's displacement, the rest.
struct ChannelLayout {
  explicit ChannelLayout(int plate_count);
  int plates;
  int time, table_acc, table_vel, table_disp, sliding_disp, sliding_vel, base_acc;
  int plate_acc(int i) const { return first_plate_acc + i; }  // i from 0
  int plate_disp(int i) const { return first_plate_acc + plates + i; }
  int friction_force, normal_force, base_shear, rod_stress, sticking;
  int energy_input, energy_transmitted, energy_kinetic, energy_strain, energy_damping, energy_friction,
      energy_gravity, energy_residual;
  int count;

 private:
  int first_plate_acc;
};

// The energy terms of one row (J), from which the derived columns follow.
struct EnergyTerms {
  double input = 0.0, kinetic = 0.0, kinetic_initial = 0.0, strain = 0.0, strain_initial = 0.0, damping = 0.0,
         friction = 0.0, gravity = 0.0;
};

// Writes the eight energy columns of `row`: transmitted = input - friction and the residual
// input + gravity - (kinetic - initial) - (strain - initial) - damping - friction (docs/physics.md), the
// one place every engine takes them from.
void WriteEnergyColumns(const ChannelLayout& layout, const EnergyTerms& energy, double* row);

enum class EventKind { kSlipStart, kSlipEnd };

struct Event {
  double time = 0.0;  // s
  EventKind kind = EventKind::kSlipStart;
  int direction = 0;  // sign of the sliding velocity of the slip that starts or ends
};

std::string EventKindName(EventKind kind);

// Values a channel takes between the rows that its peaks need (docs/outputs.md: peaks), where the
// engine located them: the channel's stationary points inside the engine's internal steps and both
// sides of each jump or kink. Peaks are then the largest |value| over the rows and these.
struct BetweenRows {
  std::vector<double> time;   // s
  std::vector<double> value;  // the channel's unit
  void Add(double t, double v) {
    time.push_back(t);
    value.push_back(v);
  }
};

// How a Result's peaks are taken, for its summary's `peaks_method` (each engine sets its own).
inline constexpr const char* kPeaksOverRows = "output rows";

struct Result {
  std::string engine;
  // The resolved scenario that was run, shared by every Result of it (a record's samples are not
  // copied per Result). Engine::Run attaches it, ReadResult reads it; null only inside an engine.
  std::shared_ptr<const Scenario> scenario;
  std::vector<ChannelSpec> channels;  // names and units, CSV order
  std::vector<std::vector<double>> columns;  // columns[channel][row]
  std::vector<Event> events;
  nlohmann::ordered_json engine_info = nlohmann::ordered_json::object();  // settings and notes
  // By channel index (empty, or one per channel): what the engine located between rows.
  std::vector<BetweenRows> between_rows;
  std::string peaks_method = kPeaksOverRows;
  double wall_time_s = 0.0;

  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  int channel_index(const std::string& name) const;  // -1 when absent
  // Throws std::out_of_range naming the channel when absent.
  const std::vector<double>& column(const std::string& name) const;
  void AppendRow(const double* values);  // one value per channel, in channel order
  void Reserve(std::size_t rows);
};

// Appends rows to a Result a block at a time, as AppendRow does one by one: each row goes into a
// small column-major buffer, which moves into the columns every kBlockRows rows (one copy per
// column). The native solver makes 34,000 rows of 26 channels for the reference study, and a
// push_back per value cost as much as computing it. Flush() (or the destructor) moves the last
// rows; read the Result only after it.
class RowAppender {
 public:
  explicit RowAppender(Result* result);  // `result` has its columns laid out
  ~RowAppender() { Flush(); }
  RowAppender(const RowAppender&) = delete;
  RowAppender& operator=(const RowAppender&) = delete;

  void Append(const double* values);  // one value per channel, in channel order
  void Flush();
  std::size_t rows() const { return result_->rows() + buffered_; }  // rows appended so far

 private:
  static constexpr std::size_t kBlockRows = 64;
  Result* result_;
  std::size_t width_;
  std::vector<double> block_;  // channel c's buffered values at c * kBlockRows
  std::size_t buffered_ = 0;   // rows in block_ not yet in the columns
};

// An empty result with the standard channels for the scenario's body (its `scenario` is left for
// Engine::Run to attach).
Result MakeResult(const std::string& engine, const Scenario& scenario);

}  // namespace slidelab
