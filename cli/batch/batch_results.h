#pragma once
// DIR/results.csv of a batch: one row per finished case, appended and flushed to the operating system
// as each case finishes, so a crash loses at most the rows in flight; a rerun skips the cases
// already there (resume by id and polarity). Columns: docs/batch.md.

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
};

// The header line of results.csv (without its newline).
const char* ResultsHeader();

class ResultsFile {
 public:
  // Opens (creating) DIR/results.csv. A last line without its newline (a crash mid-row) is dropped;
  // throws InputError when the file is not a batch's results file. One begun before the column
  // max_abs_sliding_m was added is resumed in its own columns.
  explicit ResultsFile(const std::string& dir);
  ~ResultsFile();
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;

  // Keys "id\tpolarity" of the rows already in the file.
  const std::set<std::string>& done() const { return done_; }
  const std::string& path() const { return path_; }
  // Appends one row with a single write(); safe to call from several threads.
  void Append(const ResultRow& row);

 private:
  std::string path_;
  int fd_ = -1;
  std::set<std::string> done_;
  bool old_columns_ = false;  // the file was begun before max_abs_sliding_m: its rows keep their columns
  std::mutex mutex_;
};

}  // namespace slidelab::cli
