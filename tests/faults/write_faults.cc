// An LD_PRELOAD shim that makes one of slidelab's output calls fail, for tests/faults/writer_faults_test.
// It counts the calls to write(), pwrite() and writev() on regular files, fsync(), fdatasync(),
// ftruncate(), rename() and renameat(), in the order the process makes them (slidelab's writers use
// write, fsync, ftruncate and rename today; the others are counted so a writer moved to them stays
// under test), and at call number SLIDELAB_FAULT_AT (from 1) does what SLIDELAB_FAULT_MODE says:
//   fail   that one call fails with ENOSPC (the calls after it work: a transient fault);
//   full   the disk fills there: a write is short (half its bytes), and every write and fsync after
//          it fails with ENOSPC (renames still work, as on a real full disk);
//   crash  the process is killed (SIGKILL) instead of making the call, as kill -9 would.
// Without SLIDELAB_FAULT_AT nothing fails; SLIDELAB_FAULT_COUNT_FILE, if set, then receives the number
// of calls counted when the process exits, so a test knows every N to try. Built only for the tests.
#include <dlfcn.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

enum class Mode { kNone, kFail, kFull, kCrash };

struct Plan {
  Mode mode = Mode::kNone;
  long at = 0;
};

Plan ReadPlan() {
  Plan plan;
  const char* at = std::getenv("SLIDELAB_FAULT_AT");
  const char* mode = std::getenv("SLIDELAB_FAULT_MODE");
  if (!at || !mode) return plan;
  plan.at = std::atol(at);
  if (std::strcmp(mode, "fail") == 0) plan.mode = Mode::kFail;
  if (std::strcmp(mode, "full") == 0) plan.mode = Mode::kFull;
  if (std::strcmp(mode, "crash") == 0) plan.mode = Mode::kCrash;
  return plan;
}

const Plan& GetPlan() {
  static const Plan plan = ReadPlan();
  return plan;
}

std::atomic<long> calls{0};

enum class Verdict { kPass, kFail, kShort };
enum class Call { kWrite, kSync, kRename };

// The verdict for the call being made now; kills the process in crash mode.
Verdict Next(Call call) {
  const long n = ++calls;
  const Plan& plan = GetPlan();
  if (plan.mode == Mode::kNone || n < plan.at) return Verdict::kPass;
  switch (plan.mode) {
    case Mode::kFail:
      return n == plan.at ? Verdict::kFail : Verdict::kPass;
    case Mode::kFull:
      // A full disk still renames; a write at the point it fills is short.
      if (call == Call::kRename) return n == plan.at ? Verdict::kFail : Verdict::kPass;
      return n == plan.at && call == Call::kWrite ? Verdict::kShort : Verdict::kFail;
    case Mode::kCrash:
      if (n == plan.at) ::kill(::getpid(), SIGKILL);
      return Verdict::kPass;
    case Mode::kNone:
      break;
  }
  return Verdict::kPass;
}

template <typename Function>
Function Real(const char* name) {
  return reinterpret_cast<Function>(::dlsym(RTLD_NEXT, name));
}

bool IsRegularFile(int fd) {
  struct stat info;
  return ::fstat(fd, &info) == 0 && S_ISREG(info.st_mode);
}

// Writes the count at exit (count mode only).
struct CountAtExit {
  ~CountAtExit() {
    const char* path = std::getenv("SLIDELAB_FAULT_COUNT_FILE");
    if (!path || GetPlan().mode != Mode::kNone) return;
    if (std::FILE* out = std::fopen(path, "w")) {
      std::fprintf(out, "%ld\n", calls.load());
      std::fclose(out);
    }
  }
} count_at_exit;

}  // namespace

extern "C" {

ssize_t write(int fd, const void* data, size_t size) {
  static const auto real = Real<ssize_t (*)(int, const void*, size_t)>("write");
  if (!IsRegularFile(fd)) return real(fd, data, size);
  // A write of one byte cannot be short: it fails.
  switch (Next(Call::kWrite)) {
    case Verdict::kPass:
      return real(fd, data, size);
    case Verdict::kShort:
      if (size >= 2) return real(fd, data, size / 2);
      [[fallthrough]];
    case Verdict::kFail:
      errno = ENOSPC;
      return -1;
  }
  return -1;
}

ssize_t pwrite(int fd, const void* data, size_t size, off_t offset) {
  static const auto real = Real<ssize_t (*)(int, const void*, size_t, off_t)>("pwrite");
  if (!IsRegularFile(fd)) return real(fd, data, size, offset);
  switch (Next(Call::kWrite)) {
    case Verdict::kPass:
      return real(fd, data, size, offset);
    case Verdict::kShort:
      if (size >= 2) return real(fd, data, size / 2, offset);
      [[fallthrough]];
    case Verdict::kFail:
      errno = ENOSPC;
      return -1;
  }
  return -1;
}

// A short writev writes the first buffer only (or fails when there is one).
ssize_t writev(int fd, const struct iovec* buffers, int count) {
  static const auto real = Real<ssize_t (*)(int, const struct iovec*, int)>("writev");
  if (!IsRegularFile(fd)) return real(fd, buffers, count);
  switch (Next(Call::kWrite)) {
    case Verdict::kPass:
      return real(fd, buffers, count);
    case Verdict::kShort:
      if (count >= 2) return real(fd, buffers, 1);
      [[fallthrough]];
    case Verdict::kFail:
      errno = ENOSPC;
      return -1;
  }
  return -1;
}

int fdatasync(int fd) {
  static const auto real = Real<int (*)(int)>("fdatasync");
  if (Next(Call::kSync) != Verdict::kPass) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd);
}

int renameat(int from_dir, const char* from, int to_dir, const char* to) {
  static const auto real = Real<int (*)(int, const char*, int, const char*)>("renameat");
  if (Next(Call::kRename) != Verdict::kPass) {
    errno = EIO;
    return -1;
  }
  return real(from_dir, from, to_dir, to);
}

int fsync(int fd) {
  static const auto real = Real<int (*)(int)>("fsync");
  if (Next(Call::kSync) != Verdict::kPass) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd);
}

int ftruncate(int fd, off_t length) {
  static const auto real = Real<int (*)(int, off_t)>("ftruncate");
  if (Next(Call::kSync) != Verdict::kPass) {
    errno = EIO;
    return -1;
  }
  return real(fd, length);
}

int rename(const char* from, const char* to) {
  static const auto real = Real<int (*)(const char*, const char*)>("rename");
  if (Next(Call::kRename) != Verdict::kPass) {
    errno = EIO;
    return -1;
  }
  return real(from, to);
}

}  // extern "C"
