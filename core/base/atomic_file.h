#pragma once
// Every output file is written under a temporary name beside it and renamed into place, so an
// interrupted run leaves either the old file or the whole new one, never half of it. AtomicFile is
// the one place that does it: for text (Write, WriteFileAtomically), for a FILE* a library writes
// (PNG), and for a file another process writes (ffmpeg's video, gnuplot's plots). Files that must
// change together (a run's CSV and JSON) are each written and flushed (Prepare) before the first
// is renamed (Commit), so a full disk stops them before either replaces anything.

#include <cstdio>
#include <string>
#include <string_view>

namespace slidelab {

class AtomicFile {
 public:
  // Creates `path`'s parent folders and names the temporary (path + ".tmp-" + process id). The first
  // AtomicFile of a process in a folder removes the temporaries there of processes that are gone
  // (killed mid-write), see RemoveStaleTemporaries.
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // not committed: closes and removes the temporary
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temporary() const { return temporary_; }  // where the content goes before Commit

  // The temporary opened for writing ("wb"), closed by Commit. Throws OutputError (error.h)
  // "<path>: cannot be written: <OS reason> (<temporary>)".
  std::FILE* Open();
  // Writes `content` to the temporary with write(2), whole or not at all: throws as Open does,
  // with the OS reason of the call that failed (a short write is continued until it fails).
  void Write(std::string_view content);
  // Flushes the temporary to disk (what Open or Write wrote, or the file another process wrote
  // there) and closes it, without renaming. Throws "<path>: cannot be written: <OS reason> (...)";
  // the temporary is removed then. Commit calls it when it has not been called.
  void Prepare();
  // Prepare, then renames the temporary to path(). Throws as Prepare, or "<path>: cannot be renamed
  // into place: <OS reason>"; the temporary is removed either way.
  void Commit();

 private:
  [[noreturn]] void Fail(const std::string& what, int error);
  std::string path_, temporary_;
  std::FILE* file_ = nullptr;
  int fd_ = -1;
  bool prepared_ = false;
  bool committed_ = false;
};

// `content` into `path` through an AtomicFile; throws as AtomicFile does.
void WriteFileAtomically(const std::string& path, const std::string& content);

// Removes the files "<name>.tmp-<pid>" in `folder` whose process <pid> no longer exists (a write
// killed before its rename); returns how many. A live process's temporaries, and names of any other
// form, are left alone. A reused pid keeps its stale files (left, never wrongly removed).
int RemoveStaleTemporaries(const std::string& folder);

}  // namespace slidelab
