// slidelab: a flexible body sliding on a shaking table, through native formulations and physics engines.
#include <iostream>

#include "cli/common/commands.h"
#include "core/base/error.h"
#include "core/base/memory_reuse.h"
#include "core/io/result_writer.h"

int main(int argc, char** argv) {
  using namespace slidelab;
  KeepFreedMemoryForReuse();
  CLI::App app{"slidelab: a flexible body sliding on a shaking table or a slope, compared across formulations "
               "and physics engines.\nExit codes: 0 done, 1 a check failed, 2 bad input, 3 engine cannot run the "
               "scenario or was not compiled in, 4 a run failed (NaN or runaway state)."};
  app.set_version_flag("--version", std::string("slidelab ") + SlidelabVersion());
  app.require_subcommand(1);
  cli::Action action;
  cli::AddAllCommands(app, &action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    return action();
  } catch (const InputError& error) {
    std::cerr << "slidelab: error: " << error.what() << "\n";
    return kExitBadInput;
  } catch (const UnsupportedError& error) {
    std::cerr << "slidelab: error: " << error.what() << "\n";
    return kExitUnsupported;
  } catch (const RunError& error) {
    std::cerr << "slidelab: error: " << error.what() << "\n";
    return kExitRunFailed;
  } catch (const CheckFailed& error) {
    std::cerr << "slidelab: check failed: " << error.what() << "\n";
    return kExitCheckFailed;
  } catch (const std::exception& error) {
    std::cerr << "slidelab: error: " << error.what() << "\n";
    return kExitRunFailed;
  }
}
