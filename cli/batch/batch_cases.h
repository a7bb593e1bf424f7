#pragma once
// One batch case, from its manifest row to its results row: the record (read once per distinct
// path, format, dt and units, or generated), the scenario (the base with the row's overrides,
// loaded once per distinct set), then the newmark kernel, the one-mode kernels (decoupled and
// coupled on a modal body) or the row's engine.

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "cli/batch/batch_manifest.h"
#include "cli/batch/batch_results.h"
#include "core/motion/intensity_measures.h"
#include "core/model/scenario.h"

namespace slidelab::cli {

// A value made once per key by whichever thread asks first; the others wait for it. A failure is
// kept as its message, so every case of a bad record reports the same error.
template <typename Value>
class OnceCache {
 public:
  struct Entry {
    std::once_flag once;
    std::shared_ptr<const Value> value;
    std::string error;  // InputError's message when making it failed
  };
  template <typename Make>
  const Entry& Get(const std::string& key, Make make) {
    std::shared_ptr<Entry> entry;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto& slot = entries_[key];
      if (!slot) slot = std::make_shared<Entry>();
      entry = slot;
    }
    std::call_once(entry->once, [&] {
      try {
        entry->value = std::make_shared<const Value>(make());
      } catch (const std::exception& error) {
        entry->error = error.what();
      }
    });
    return *entry;
  }
  // Lets go of what was made for `key`, once nothing will ask for it again (a batch of thousands of
  // records then holds only those in use, and their memory serves the next ones).
  void Forget(const std::string& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.erase(key);
  }

 private:
  std::mutex mutex_;
  std::unordered_map<std::string, std::shared_ptr<Entry>> entries_;
};

// A record in m/s^2 (before the row's scale and polarity) with its intensity measures.
struct LoadedRecord {
  std::vector<double> acceleration;  // m/s^2
  double dt = 0.0;                   // s
  RecordUnits units = RecordUnits::kG;  // what the file's values were read as (the row's, or the file's)
  RecordIntensity intensity;         // of `acceleration`: the kResultsIntensity measures
};

// The measures results.csv has columns for (pga_g, pgv_m_s, arias_m_s, d5_95_s): pgd is not one.
inline constexpr IntensitySelection kResultsIntensity{.pgv = true, .pgd = false, .arias = true, .d5_95 = true};

struct BatchContext {
  std::string base_text;    // the base scenario's YAML
  std::string base_name;    // its path (or "built-in base") for messages
  std::string base_dir;
  std::string out_dir;
  std::string manifest_path;  // names bad rows in messages
  bool series = false;
  OnceCache<LoadedRecord> records;
  OnceCache<Scenario> scenarios;
  OnceCache<double> unit_kmax;  // m/s^2 per unit |scale|, per record, body and tail
};

// What running one case gave: a results row, or a bad-row message (bad input met while running:
// an unreadable record, an override the scenario rejects), which is reported and not written.
struct CaseOutcome {
  std::optional<ResultRow> row;
  std::string bad_row;
};

CaseOutcome RunCase(const BatchCase& batch_case, BatchContext* context);

// The built-in base scenario: a rigid block on a horizontal plane, two-way sliding, mu 0.1.
const char* BuiltInBaseScenario();

}  // namespace slidelab::cli
