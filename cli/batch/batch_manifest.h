#pragma once
// The batch manifest (docs/batch.md): a CSV file, one case per row, with an id column. Parsing turns
// each good row into one or two cases (polarity both, slammer-both) and each bad row into a message naming the
// manifest's file and line; a bad row never stops the others.

#include <optional>
#include <string>
#include <vector>

#include "core/model/scenario.h"
#include "core/io/scenario_loader.h"

namespace slidelab::cli {

// normal and inverse are slidelab's sign of the record (x downslope, docs/physics.md);
// slammer-normal and slammer-inverse are SLAMMER's columns of those names, whatever the engine
// (SLAMMER's rigid block and its flexible routines read the record's sign oppositely).
enum class Polarity { kNormal, kInverse, kSlammerNormal, kSlammerInverse };
const char* PolarityName(Polarity polarity);
// The factor the record is multiplied by for `polarity` on `engine` (newmark, decoupled or coupled
// for the slammer ones, which the manifest checks): +1 or -1.
double PolaritySign(Polarity polarity, const std::string& engine);

// Where a case's ground motion comes from: a record file, or the stochastic generator.
struct RecordSource {
  std::string text;        // as written in the manifest
  std::string path;        // resolved against the manifest's folder (files only)
  bool stochastic = false;  // "stochastic:seed=7,pga=0.3,duration=20"
  RecordFormat format = RecordFormat::kColumn;
  std::optional<RecordUnits> units;  // empty: g, or what the file states (knet, cosmos)
  double dt = 0.0;                   // s; 0 = from the file
  // One key per distinct parse (path, format, dt, units), so each record is read once.
  std::string cache_key() const;
};

struct BatchCase {
  std::size_t line = 0;       // in the manifest, from 1
  std::size_t row_index = 0;  // data rows from 0 (what --shard partitions)
  std::string id;
  RecordSource record;
  double scale = 1.0;          // multiplies the record (after conversion to m/s^2)
  Polarity polarity = Polarity::kNormal;
  std::optional<double> ky_g;  // yield acceleration in g, given as friction mu = (ky + sin) / cos
  std::string engine = "newmark";
  std::vector<Override> overrides;  // the set column, in order
  std::string set_text;             // as written
  double tail = 2.0;                // s of rest after the record
  // The key results.csv is resumed by: id and polarity.
  std::string result_key() const;
  // The name of its --series files, DIR/series/<name>.<engine>.csv and .json: the id, "-inverse" added
  // for the inverse polarity.
  std::string series_name() const;
};

struct BadRow {
  std::size_t line = 0;
  std::string message;  // "MANIFEST:LINE: column 'dt': must be > 0 s (got '-1')"
};

struct Manifest {
  std::vector<BatchCase> cases;
  std::vector<BadRow> bad_rows;
  std::size_t data_rows = 0;
};

// Throws InputError (file, line) when the header is unusable: no id or record column, an unknown
// column, or no header at all; any other problem is a BadRow.
Manifest ParseManifest(const std::string& text, const std::string& path);

// Throws InputError naming both lines when two cases would write the same --series files (id `a`
// with polarity both, and an id `a-inverse`, on one engine): one would silently replace the other.
void CheckSeriesNames(const Manifest& manifest, const std::string& path);

// Quotes a cell when it holds a comma, a quote or a newline (read back by SplitCsvLine,
// core/base/text_split.h).
std::string CsvCell(const std::string& text);

}  // namespace slidelab::cli
