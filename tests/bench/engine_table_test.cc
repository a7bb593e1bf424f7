// bench/engine_table (docs/engines.md's engine table) takes its engines from the registry: its table
// has one column per registered engine, in the registry's order, whatever was compiled in, so an
// engine added to the registry (simbody, dart) appears with no edit of the program. Each compiled
// engine's cell is measured against the reference and judged as `slidelab compare` judges it.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "engines/api/engine_registry.h"
#include "engines/builtin_engines.h"
#include "tests/support/run_command.h"

namespace slidelab {
namespace {

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  std::getline(in, cell, '|');  // before the first bar
  while (std::getline(in, cell, '|')) {
    const auto first = cell.find_first_not_of(' ');
    const auto last = cell.find_last_not_of(' ');
    cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  return cells;
}

TEST(EngineTable, HasOneColumnPerRegisteredEngineAndJudgesEachCompiledOne) {
  const auto run = testing::RunShell(std::string(ENGINE_TABLE_BINARY) + " --cases " + SLIDELAB_SOURCE_DIR +
                                     "/tests/bench/engine_table_cases 2>/dev/null");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::stringstream lines(run.output);
  std::string header, rule, steps, row;
  std::getline(lines, header);
  std::getline(lines, rule);
  std::getline(lines, steps);
  std::getline(lines, row);

  const EngineRegistry& registry = EngineRegistry::Global();
  std::vector<std::string> expected = {"case"};
  for (const auto& name : registry.names()) expected.push_back(name);
  EXPECT_EQ(Cells(header), expected) << run.output;

  const std::vector<std::string> step_cells = Cells(steps);
  const std::vector<std::string> cells = Cells(row);
  ASSERT_EQ(cells.size(), expected.size()) << run.output;
  EXPECT_EQ(cells[0], "rigid_stick_slip_short");  // the case file's stem, as the docs' table names cases
  for (std::size_t i = 1; i < expected.size(); ++i) {
    const std::string& name = expected[i];
    if (name == "coupled") {
      EXPECT_EQ(cells[i].rfind("reference", 0), 0u) << cells[i];
    } else if (!registry.compiled(name)) {
      EXPECT_EQ(cells[i], "not compiled");
    } else if (registry.Entry(name).kind == EngineKind::kPhysics) {
      // A physics engine is judged on its default tolerances and passes (the shared suite holds each to
      // far tighter bounds on this block), at its default step.
      EXPECT_NE(cells[i].find("pass"), std::string::npos) << name << ": " << cells[i];
      // Each at its default step: dart 2e-4 s (its cost, docs/engines.md), the others 1e-4 s.
      EXPECT_EQ(step_cells[i], name == "dart" ? "0.0002 s" : "0.0001 s") << name;
    }
    // And every compiled engine matched the reference's slip events: "N/N" with N > 0.
    if (name != "coupled" && registry.compiled(name)) {
      const auto slash = cells[i].find('/');
      ASSERT_NE(slash, std::string::npos) << name << ": " << cells[i];
      const auto start = cells[i].rfind(' ', slash) + 1;
      const auto end = cells[i].find(',', slash);
      const std::string matched = cells[i].substr(start, slash - start);
      const std::string of = cells[i].substr(slash + 1, end - slash - 1);
      EXPECT_EQ(matched, of) << name << ": " << cells[i];
      EXPECT_GT(std::stoi(of), 0) << name;
    }
  }
}

}  // namespace
}  // namespace slidelab
