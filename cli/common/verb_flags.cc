// The flags spelt alike on every verb, and the old spellings kept readable for one release.
#include <iostream>

#include "cli/common/commands.h"

namespace slidelab::cli {

namespace {

// A hidden flag of an old spelling: sets `*plots` to `value` and says what to write instead.
void AddRenamedPlotFlag(CLI::App* command, const std::string& old_name, const std::string& new_name, bool* plots,
                        bool value) {
  command
      ->add_flag_callback(old_name,
                          [=] {
                            *plots = value;
                            std::cerr << "slidelab: note: " << old_name << " is now " << new_name
                                      << "; the old spelling is accepted until slidelab 0.2.0\n";
                          })
      ->group("");  // hidden from --help
}

}  // namespace

void AddPlotsFlags(CLI::App* command, bool* plots, const std::string& what) {
  command->add_flag("--plots,!--no-plots", *plots,
                    what + " (needs gnuplot); --no-plots skips them (default: " + (*plots ? "--plots" : "--no-plots") + ")");
  AddRenamedPlotFlag(command, "--plot", "--plots", plots, true);
  AddRenamedPlotFlag(command, "--no-plot", "--no-plots", plots, false);
}

void AddProgressFlag(CLI::App* command, bool* progress) {
  command->add_flag("!--no-progress", *progress,
                    "no progress lines (drawn on stderr only when it is a terminal: a line per engine run, a bar "
                    "of cases or frames)");
}

}  // namespace slidelab::cli
