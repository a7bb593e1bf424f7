#include "cli/batch/batch_results.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "cli/batch/batch_manifest.h"
#include "cli/common/output_name.h"
#include "core/base/error.h"
#include "core/base/text_file.h"
#include "core/base/text_split.h"

namespace slidelab::cli {

namespace {

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  return buffer;
}

}  // namespace

const char* LegacyResultsHeader() {
  return "id,record,engine,polarity,ky_g,permanent_sliding_m,max_sliding_m,pga_g,pgv_m_s,arias_m_s,d5_95_s,"
         "ky_kmax,wall_time_s,status,message";
}

const char* ResultsHeader() {
  return "id,record,engine,polarity,ky_g,permanent_sliding_m,max_abs_sliding_m,max_sliding_m,pga_g,pgv_m_s,arias_m_s,"
         "d5_95_s,ky_kmax,wall_time_s,status,message,scheme,path";
}

namespace {

// A results file of the release before max_abs_sliding_m, `scheme` and `path`: each row gets its
// max_sliding_m again as max_abs_sliding_m (the same quantity) and two empty cells at its end.
std::string UpgradedFromLegacy(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  std::getline(in, line);
  out = std::string(ResultsHeader()) + "\n";
  while (std::getline(in, line)) {
    std::vector<std::string> cells = SplitCsvLine(line);
    if (cells.size() > 6) cells.insert(cells.begin() + 6, cells[6]);
    cells.resize(cells.size() + 2);
    std::string upgraded;
    for (std::size_t i = 0; i < cells.size(); ++i) upgraded += (i ? "," : "") + CsvCell(cells[i]);
    out += upgraded + "\n";
  }
  return out;
}

}  // namespace

ResultsFile::ResultsFile(const std::string& dir) {
  std::filesystem::create_directories(dir);
  path_ = (std::filesystem::path(dir) / "results.csv").string();
  CheckOutputTarget(path_);
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw OutputError(path_ + ": cannot be opened for appending: " + std::strerror(errno));
  // One writer at a time: two batches on one --out would interleave their rows and run every case twice.
  // The lock goes with the descriptor, so a killed batch never leaves it held.
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK) {
      throw InputError(path_ + ": another slidelab batch is writing this file (it holds its lock); wait for it to end "
                       "or use another --out");
    }
    throw OutputError(path_ + ": cannot be locked: " + std::strerror(error));
  }
  try {
    Resume();
  } catch (...) {
    ::close(fd_);  // the destructor does not run for a constructor that throws
    fd_ = -1;
    throw;
  }
}

void ResultsFile::Resume() {
  std::string text = ReadTextFile(path_, "results");
  if (text.rfind(std::string(LegacyResultsHeader()) + "\n", 0) == 0) {
    // The release before `scheme` and `path`: its whole rows get two empty cells, rewritten in place so
    // the lock stays on the file (a torn last row is dropped first; its case runs again).
    if (text.back() != '\n') text.erase(text.rfind('\n') + 1);
    text = UpgradedFromLegacy(text);
    if (::ftruncate(fd_, 0) != 0) throw OutputError(path_ + ": cannot upgrade its header: " + std::strerror(errno));
    AppendWhole(text);
  }
  // Another file's last line is never cut: its first line is checked before anything is.
  const std::string header = std::string(ResultsHeader()) + "\n";
  const std::size_t first_newline = text.find('\n');
  if (first_newline == std::string::npos ? header.compare(0, text.size(), text) != 0
                                         : text.compare(0, first_newline + 1, header) != 0) {
    throw InputError(path_ + ":1: not a slidelab batch results file (its header differs); use another --out");
  }
  if (!text.empty() && text.back() != '\n') {
    // The row in flight when a run stopped: drop it (its case runs again). Truncated in place, not
    // replaced by a rename, so the lock stays on the file every writer opens.
    const std::size_t newline = text.rfind('\n');
    text.erase(newline == std::string::npos ? 0 : newline + 1);
    if (::ftruncate(fd_, static_cast<off_t>(text.size())) != 0) {
      throw OutputError(path_ + ": cannot drop the torn last row: " + std::strerror(errno));
    }
  }
  const std::size_t columns = SplitCsvLine(ResultsHeader()).size();
  std::istringstream in(text);
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    if (++line_number == 1) continue;  // the header, checked above
    const std::vector<std::string> cells = SplitCsvLine(line);
    if (cells.size() != columns) {
      // Two rows glued by a torn write of an older slidelab: resuming past it would keep it.
      throw InputError(path_ + ":" + std::to_string(line_number) + ": the row has " + std::to_string(cells.size()) +
                       " cells, a results row has " + std::to_string(columns) +
                       " (rows torn by a failed write); delete that line and run again to redo its cases");
    }
    done_.insert(cells[0] + "\t" + cells[3]);
  }
  if (text.empty()) AppendWhole(header);
}

ResultsFile::~ResultsFile() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

void ResultsFile::AppendWhole(const std::string& line) {
  if (torn_) {
    throw OutputError(path_ + ": no more rows are appended after a row that could not be written whole (the next run "
                      "drops it and resumes)");
  }
  struct stat before;
  if (::fstat(fd_, &before) != 0) throw OutputError(path_ + ": cannot append a row: " + std::strerror(errno));
  ssize_t written = ::write(fd_, line.data(), line.size());
  if (written == static_cast<ssize_t>(line.size())) return;
  int error = errno;
  if (written >= 0) {
    // A short write sets no errno; the rest, written once more, says why the disk took no more.
    const std::size_t rest = line.size() - static_cast<std::size_t>(written);
    const ssize_t more = ::write(fd_, line.data() + written, rest);
    if (more == static_cast<ssize_t>(rest)) return;
    error = more < 0 ? errno : ENOSPC;
  }
  // Nothing of the row may stay to have the next one glued to it.
  const bool removed = ::ftruncate(fd_, before.st_size) == 0;
  torn_ = !removed;
  throw OutputError(path_ + ": cannot append a row: " + std::strerror(error) +
                    (removed ? " (nothing of it was kept)" : " (its torn part stays until the next run drops it)"));
}

void ResultsFile::Append(const ResultRow& row) {
  std::string line = CsvCell(row.id) + "," + CsvCell(row.record) + "," + row.engine + "," + row.polarity + "," +
                     Number(row.ky_g) + ",";
  if (row.status == "ok") {
    // max_abs_sliding_m, then the same under its old name max_sliding_m (until slidelab 0.2.0).
    line += Number(row.permanent_sliding) + "," + Number(row.max_sliding) + "," + Number(row.max_sliding) + ",";
  } else {
    line += ",,,";
  }
  line += Number(row.pga_g) + "," + Number(row.pgv) + "," + Number(row.arias) + "," + Number(row.d5_95) + "," +
          (row.ky_kmax >= 0.0 ? Number(row.ky_kmax) : std::string()) + "," + Number(row.wall_time_s) + "," +
          row.status + "," + CsvCell(row.message) + "," + row.scheme + "," + row.path + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  AppendWhole(line);
  done_.insert(row.id + "\t" + row.polarity);
}

}  // namespace slidelab::cli
