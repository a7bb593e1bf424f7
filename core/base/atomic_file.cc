#include "core/base/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>

#include "core/base/error.h"

namespace slidelab {

namespace {

// fsync of a file this process did not write (ffmpeg's, gnuplot's): its data reaches the disk
// before the rename makes it visible under the real name. Returns 0 or the errno of the failing call.
int SyncClosedFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return errno;
  const int synced = ::fsync(fd) == 0 ? 0 : errno;
  const int closed = ::close(fd) == 0 ? 0 : errno;
  return synced ? synced : closed;
}

// Once per folder and process: the folders whose stale temporaries were already removed.
void RemoveStaleTemporariesOnce(const std::string& folder) {
  static std::mutex mutex;
  static std::set<std::string> cleaned;
  std::lock_guard<std::mutex> lock(mutex);
  if (!cleaned.insert(folder).second) return;
  RemoveStaleTemporaries(folder);
}

}  // namespace

int RemoveStaleTemporaries(const std::string& folder) {
  std::error_code error;
  int removed = 0;
  for (std::filesystem::directory_iterator entry(folder.empty() ? "." : folder, error), end; !error && entry != end;
       entry.increment(error)) {
    const std::string name = entry->path().filename().string();
    const std::size_t mark = name.rfind(".tmp-");
    if (mark == std::string::npos || mark == 0) continue;
    const std::string digits = name.substr(mark + 5);
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid <= 0 || pid == ::getpid()) continue;
    // ESRCH: no such process. EPERM means it exists (another user's): left alone.
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;
    std::error_code ignored;
    if (std::filesystem::remove(entry->path(), ignored)) ++removed;
  }
  return removed;
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  const std::filesystem::path target(path_);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  RemoveStaleTemporariesOnce(target.has_parent_path() ? target.parent_path().string() : ".");
  temporary_ = path_ + ".tmp-" + std::to_string(::getpid());
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  if (file_) std::fclose(file_);
  if (fd_ >= 0) ::close(fd_);
  std::remove(temporary_.c_str());
}

void AtomicFile::Fail(const std::string& what, int error) {
  if (file_) std::fclose(file_);
  if (fd_ >= 0) ::close(fd_);
  file_ = nullptr;
  fd_ = -1;
  std::remove(temporary_.c_str());
  throw OutputError(path_ + ": " + what + ": " + std::strerror(error) + " (" + temporary_ + ")");
}

std::FILE* AtomicFile::Open() {
  file_ = std::fopen(temporary_.c_str(), "wb");
  if (!file_) Fail("cannot be written", errno);
  return file_;
}

void AtomicFile::Write(std::string_view content) {
  if (fd_ < 0) fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) Fail("cannot be written", errno);
  while (!content.empty()) {
    const ssize_t written = ::write(fd_, content.data(), content.size());
    if (written < 0 && errno == EINTR) continue;
    // A short write is continued: the next call says why the disk took no more (ENOSPC).
    if (written <= 0) Fail("cannot be written", written < 0 ? errno : EIO);
    content.remove_prefix(static_cast<std::size_t>(written));
  }
}

void AtomicFile::Prepare() {
  if (prepared_) return;
  int error = 0;
  if (file_) {
    if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) error = errno;
    const int closed = std::fclose(file_) == 0 ? 0 : errno;
    file_ = nullptr;
    if (!error) error = closed;
  } else if (fd_ >= 0) {
    if (::fsync(fd_) != 0) error = errno;
    const int closed = ::close(fd_) == 0 ? 0 : errno;
    fd_ = -1;
    if (!error) error = closed;
  } else {
    error = SyncClosedFile(temporary_);
  }
  if (error) Fail("cannot be written", error);
  prepared_ = true;
}

void AtomicFile::Commit() {
  Prepare();
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) Fail("cannot be renamed into place", errno);
  committed_ = true;
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  AtomicFile file(path);
  file.Write(content);
  file.Commit();
}

}  // namespace slidelab
