#include "core/lab/synthetic_recording.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <vector>

#include "core/base/atomic_file.h"
#include "core/base/content_hash.h"
#include "core/base/error.h"
#include "core/lab/lab_recording.h"

namespace slidelab {

namespace {

// The number of model steps in `seconds`; throws unless it is a whole, non-negative number of them.
int ModelSteps(double seconds, const std::string& what, bool allow_zero) {
  const double steps = seconds / kSyntheticModelStep;
  const long rounded = std::lround(steps);
  if (!std::isfinite(seconds) || std::abs(steps - static_cast<double>(rounded)) > 1e-6 || rounded < (allow_zero ? 0 : 1)) {
    std::ostringstream message;
    message << "synthetic recording: " << what << " must be a " << (allow_zero ? "non-negative" : "positive")
            << " multiple of the model's 1 ms output step (got " << seconds << " s)";
    throw InputError(message.str());
  }
  return static_cast<int>(rounded);
}

void RequireNonNegative(double value, const std::string& what) {
  if (!std::isfinite(value) || value < 0.0) {
    std::ostringstream message;
    message << "synthetic recording: " << what << " must be finite and >= 0 (got " << value << ")";
    throw InputError(message.str());
  }
}

std::vector<std::string> ResponseChannels(const Scenario& truth) {
  const int plates = truth.body.node_count();
  std::vector<std::string> channels;
  if (truth.interface.condition == InterfaceCondition::kFree) {
    channels.push_back("base_acc");
    if (plates >= 1) channels.push_back("plate1_acc");
    if (plates >= 2) channels.push_back("plate" + std::to_string(plates) + "_acc");
  } else {
    for (int i = 1; i <= plates; ++i) channels.push_back("plate" + std::to_string(i) + "_acc");
  }
  if (channels.empty()) {
    throw InputError("synthetic recording: " + truth.name +
                     " is a fixed rigid block: it has no response channel to record (give it plates, or let it slide)");
  }
  return channels;
}

std::string Describe(const Scenario& truth, const std::string& engine, const SyntheticLabOptions& o) {
  std::ostringstream text;
  text << "SYNTHETIC recording of " << truth.name << " (" << engine << " model, ";
  if (truth.interface.friction.law == FrictionLaw::kCoulomb) {
    text << "mu_s " << truth.interface.friction.static_coefficient << ", mu_k "
         << truth.interface.friction.kinetic_coefficient;
  } else {
    text << "velocity-dependent friction";
  }
  text << ", damping " << truth.body.damping.ratio << "), " << std::lround(1.0 / o.sample_dt)
       << " Hz, seeded noise (seed " << o.seed << "), responses " << std::lround(o.response_delay * 1e3) << " ms late";
  return text.str();
}

}  // namespace

Scenario SyntheticLabTruth(const Scenario& truth, const SyntheticLabOptions& options) {
  ModelSteps(options.sample_dt, "the sample step", false);
  ModelSteps(options.response_delay, "the response delay", true);
  RequireNonNegative(options.acc_noise, "the accelerometers' noise");
  RequireNonNegative(options.lvdt_noise, "the LVDT's noise");
  for (double offset : {options.table_offset, options.response_offset, options.lvdt_offset}) {
    if (!std::isfinite(offset)) throw InputError("synthetic recording: a sensor offset must be finite");
  }
  Scenario sampled = truth;
  sampled.simulation.output_dt = kSyntheticModelStep;
  return sampled;
}

SyntheticRecording MakeSyntheticRecording(const Scenario& truth, const Result& run, const std::string& engine,
                                          const SyntheticLabOptions& o) {
  const int every = ModelSteps(o.sample_dt, "the sample step", false);
  const std::size_t delay = ModelSteps(o.response_delay, "the response delay", true);
  const bool free = truth.interface.condition == InterfaceCondition::kFree;
  const std::vector<std::string> responses = ResponseChannels(truth);
  const std::vector<double>& time = run.column("time");
  const std::vector<double>& table = run.column("table_acc");
  std::vector<const std::vector<double>*> response_columns;
  for (const auto& r : responses) response_columns.push_back(&run.column(r));
  const std::vector<double>* sliding = free ? &run.column("sliding_disp") : nullptr;

  // One draw per value, in row order and column order, so a seed always gives the same recording.
  std::mt19937 random(o.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::ostringstream csv;
  csv << "# SYNTHETIC: made by slidelab from the " << engine << " model, not measured\n";
  csv << "time,table_acc";
  for (const auto& r : responses) csv << "," << r;
  if (free) csv << ",LVDT";
  csv << "\n";
  csv.precision(9);
  for (std::size_t row = 0; row < run.rows(); row += every) {
    const std::size_t late = row >= delay ? row - delay : 0;  // at rest before t = 0
    csv << time[row] << "," << table[row] + o.table_offset + o.acc_noise * unit(random);
    for (const auto* column : response_columns) csv << "," << (*column)[late] + o.response_offset + o.acc_noise * unit(random);
    if (free) csv << "," << 1e3 * ((*sliding)[late] + o.lvdt_offset + o.lvdt_noise * unit(random));
    csv << "\n";
  }
  std::ostringstream sidecar;
  sidecar << "description: " << Describe(truth, engine, o) << "\n";
  sidecar << "synthetic: true\n";
  if (free) sidecar << "rename: {LVDT: sliding_disp}\nunits: {sliding_disp: mm}\n";
  const std::string csv_text = csv.str();
  sidecar << "csv_hash: " << HashHex(Fnv1a(kFnvOffset, csv_text)) << "   # ties this sidecar to its CSV\n";
  return {csv_text, sidecar.str()};
}

std::string WriteSyntheticRecording(const SyntheticRecording& recording, const std::string& csv_path) {
  const std::string sidecar_path = SidecarPath(csv_path);
  // Both are written out before either is renamed (a full disk replaces neither), and the sidecar is
  // renamed first: a stop between the renames leaves the new sidecar beside the old CSV, which its
  // csv_hash refuses, never a new CSV read without its sidecar (as SI, its LVDT in mm unnamed).
  AtomicFile csv(csv_path), sidecar(sidecar_path);
  csv.Write(recording.csv);
  sidecar.Write(recording.sidecar);
  csv.Prepare();
  sidecar.Prepare();
  sidecar.Commit();
  try {
    csv.Commit();
  } catch (const std::exception&) {
    // The new sidecar must not stay beside the old CSV: neither is left, and the command says why.
    std::remove(sidecar_path.c_str());
    std::remove(csv_path.c_str());
    throw;
  }
  return sidecar_path;
}

}  // namespace slidelab
