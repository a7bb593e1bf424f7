#pragma once
// DIR/results.csv of a batch: one row per finished case, appended and flushed to the operating system
// as each case finishes, so a crash loses at most the rows in flight; a rerun skips the cases
// already there (resume by id and polarity). One batch at a time holds the file (flock); a row is
// written whole or not at all. Columns: docs/batch.md.

#include <mutex>
#include <set>
#include <string>

namespace slidelab::cli {

struct ResultRow {
  std::string id, record, engine, polarity;
  double ky_g = 0.0;                 // g, the yield acceleration of the rigid block the friction gives
  double permanent_sliding = 0.0;    // m, base relative to table at the end (signed, + downslope)
  double max_sliding = 0.0;          // m, max |sliding|
  double pga_g = 0.0;                // g
  double pgv = 0.0;                  // m/s
  double arias = 0.0;                // m/s
  double d5_95 = 0.0;                // s
  double ky_kmax = -1.0;             // ky / kmax for a flexible body (< 0: not computed, written empty)
  double wall_time_s = 0.0;          // s
  std::string status;                // ok | skipped | failed
  std::string message;
  std::string scheme;                // the scenario's simulation.scheme: exact | slammer
  std::string path;                  // what ran it: kernel | engine
};

// The header line of results.csv (without its newline). A file begun by the release before
// `max_abs_sliding_m`, `scheme` and `path` (LegacyResultsHeader) is upgraded on resume: its rows'
// max_abs_sliding_m is their max_sliding_m (the same quantity under its old name), scheme and path
// are left empty.
const char* ResultsHeader();
const char* LegacyResultsHeader();

class ResultsFile {
 public:
  // Opens (creating) DIR/results.csv and locks it. A last line without its newline (a crash mid-row)
  // is dropped. Throws InputError when another batch holds the lock, when the file is not a batch's
  // results file or holds a row of the wrong number of cells (torn); OutputError (with the OS
  // reason) when it cannot be opened or repaired.
  explicit ResultsFile(const std::string& dir);
  ~ResultsFile();
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;

  // Keys "id\tpolarity" of the rows already in the file.
  const std::set<std::string>& done() const { return done_; }
  const std::string& path() const { return path_; }
  // Appends one row with a single write(); safe to call from several threads. Throws OutputError
  // with the OS reason when the row cannot be written whole; what part of it was written is cut off
  // again (and when even that fails, no later row is appended, so the torn part stays the last line).
  void Append(const ResultRow& row);

 private:
  void Resume();  // reads the rows already there (done_), drops a torn last line, writes the header
  void AppendWhole(const std::string& line);  // under mutex_ (or before any thread)
  bool torn_ = false;
  std::string path_;
  int fd_ = -1;
  std::set<std::string> done_;
  std::mutex mutex_;
};

}  // namespace slidelab::cli
