#pragma once
// The error kinds every command maps to its exit code (docs/physics.md: exit codes).

#include <stdexcept>
#include <string>

namespace slidelab {

enum ExitCode : int {
  kExitOk = 0,
  kExitCheckFailed = 1,   // a compare or validate tolerance failed
  kExitBadInput = 2,      // scenario, record, recording, manifest, command line
  kExitUnsupported = 3,   // an engine cannot run this scenario or was not compiled in
  kExitRunFailed = 4,     // NaN or runaway state
};

// Bad input: the message names the file, line, key, rule and value.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An engine cannot run a scenario (or was not compiled in); the message says why.
class UnsupportedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run went wrong (non-finite or runaway state); the message names time and state.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output could not be written (disk full, I/O error): the message names the file and the OS
// reason. Exit 4, as a failed run; a folder that cannot be written at all is found before the run
// (InputError).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A check (compare or validate tolerance) failed.
class CheckFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace slidelab
