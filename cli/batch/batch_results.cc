#include "cli/batch/batch_results.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "cli/batch/batch_manifest.h"
#include "core/base/atomic_file.h"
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

// The header before max_abs_sliding_m was added (slidelab 0.1.0): a results.csv it began is resumed
// in its own columns, so upgrading in the middle of a batch loses nothing.
constexpr const char* kHeaderBeforeRename =
    "id,record,engine,polarity,ky_g,permanent_sliding_m,max_sliding_m,pga_g,pgv_m_s,arias_m_s,d5_95_s,"
    "ky_kmax,wall_time_s,status,message";

}  // namespace

const char* ResultsHeader() {
  return "id,record,engine,polarity,ky_g,permanent_sliding_m,max_abs_sliding_m,max_sliding_m,pga_g,pgv_m_s,arias_m_s,d5_95_s,"
         "ky_kmax,wall_time_s,status,message";
}

ResultsFile::ResultsFile(const std::string& dir) {
  std::filesystem::create_directories(dir);
  path_ = (std::filesystem::path(dir) / "results.csv").string();
  if (std::filesystem::exists(path_)) {
    std::string text = ReadTextFile(path_, "results");
    if (!text.empty() && text.back() != '\n') {
      // The row in flight when a run stopped: drop it (its case runs again).
      text.erase(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
      WriteFileAtomically(path_, text);
    }
    std::istringstream in(text);
    std::string line;
    std::size_t line_number = 0;
    while (std::getline(in, line)) {
      ++line_number;
      if (line_number == 1) {
        old_columns_ = line == kHeaderBeforeRename;
        if (line != ResultsHeader() && !old_columns_) {
          throw InputError(path_ + ":1: not a slidelab batch results file (its header differs); use another --out");
        }
        continue;
      }
      const std::vector<std::string> cells = SplitCsvLine(line);
      if (cells.size() < 4) continue;
      done_.insert(cells[0] + "\t" + cells[3]);
    }
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd_ < 0) throw std::runtime_error(path_ + ": cannot open for appending: " + std::strerror(errno));
  if (::lseek(fd_, 0, SEEK_END) == 0) {
    const std::string header = std::string(ResultsHeader()) + "\n";
    if (::write(fd_, header.data(), header.size()) != static_cast<ssize_t>(header.size())) {
      throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
    }
  }
}

ResultsFile::~ResultsFile() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsFile::Append(const ResultRow& row) {
  std::string line = CsvCell(row.id) + "," + CsvCell(row.record) + "," + row.engine + "," + row.polarity + "," +
                     Number(row.ky_g) + ",";
  if (row.status == "ok") {
    // max_abs_sliding_m, then the same under its old name max_sliding_m (until slidelab 0.2.0).
    line += Number(row.permanent_sliding) + "," + (old_columns_ ? "" : Number(row.max_sliding) + ",") +
            Number(row.max_sliding) + ",";
  } else {
    line += old_columns_ ? ",," : ",,,";
  }
  line += Number(row.pga_g) + "," + Number(row.pgv) + "," + Number(row.arias) + "," + Number(row.d5_95) + "," +
          (row.ky_kmax >= 0.0 ? Number(row.ky_kmax) : std::string()) + "," + Number(row.wall_time_s) + "," +
          row.status + "," + CsvCell(row.message) + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  const ssize_t written = ::write(fd_, line.data(), line.size());
  if (written != static_cast<ssize_t>(line.size())) {
    throw std::runtime_error(path_ + ": cannot append a row: " + std::strerror(errno));
  }
  done_.insert(row.id + "\t" + row.polarity);
}

}  // namespace slidelab::cli
