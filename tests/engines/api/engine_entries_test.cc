// What the registry's entries carry for the rest of the program (engines/api/engine_registry.h): the
// physics engines' scenario sections load in every build (a stub registers the adapter's own spec),
// compare's default tolerances are the physics engines' only, and every engine has its own plot style.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/base/error.h"
#include "core/compare/compare_section.h"
#include "core/io/scenario_loader.h"
#include "engines/api/plot_style.h"
#include "tests/support/registry_engines.h"

namespace slidelab {
namespace {

const char* const kBlock = R"(name: block
body:
  kind: rigid
  base: {mass: 1.0, size: [0.1, 0.1, 0.05]}
interface:
  condition: free
  friction: {static: 0.3}
excitation: {kind: sine, frequency: 1.4, amplitude: 1.0, duration: 1.0, ramp: 0.0}
)";

std::string LoadError(const std::string& text) {
  try {
    LoadScenarioFromText(text, "block.yaml", ".", BuiltinScenarioSections());
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

// Compiled in or a stub, each physics engine's section is the program's and keeps its rules: a step
// given is read back, one out of range is refused naming the key. In a build without the engine this
// is the stub's section (no_factory.cc), made by the same spec function as the adapter's.
TEST(EngineEntries, EveryPhysicsEngineSectionLoadsCompiledOrNot) {
  const auto physics = testing::KnownEngines(EngineKind::kPhysics);
  ASSERT_FALSE(physics.empty());
  for (const auto& name : physics) {
    const SectionSpec* spec = BuiltinScenarioSections().Find("engines." + name);
    ASSERT_NE(spec, nullptr) << name;
    const Scenario scenario =
        LoadScenarioFromText(std::string(kBlock) + "engines:\n  " + name + ": {step: 0.0002}\n", "block.yaml", ".",
                             BuiltinScenarioSections());
    EXPECT_EQ(SectionNumber(scenario, *spec, "step"), 0.0002) << name;  // s, as written (exact in binary64)
    EXPECT_NE(LoadError(std::string(kBlock) + "engines:\n  " + name + ": {step: 1}\n")
                  .find("engines." + name + ".step: must be in"),
              std::string::npos)
        << name;
  }
  // compare's section is the program's too, and nothing else is.
  EXPECT_NE(BuiltinScenarioSections().Find("compare"), nullptr);
  EXPECT_NE(LoadError(std::string(kBlock) + "engines:\n  warp: {step: 0.0002}\n").find("engines.warp: is not a known key"),
            std::string::npos);
}

TEST(EngineEntries, DefaultTolerancesAreThePhysicsEnginesOnly) {
  std::set<std::string> metric_keys;
  for (const auto& metric : CompareMetricKeys()) metric_keys.insert(metric.key);
  for (const auto& name : testing::KnownEngines(EngineKind::kNative)) {
    EXPECT_TRUE(EngineRegistry::Global().Entry(name).agreement_tolerances.empty()) << name;
  }
  for (const auto& name : testing::KnownEngines(EngineKind::kPhysics)) {
    const auto& tolerances = EngineRegistry::Global().Entry(name).agreement_tolerances;
    EXPECT_FALSE(tolerances.empty()) << name;
    for (const auto& tolerance : tolerances) {
      EXPECT_TRUE(metric_keys.contains(tolerance.key)) << name << ": " << tolerance.key;
      EXPECT_TRUE(tolerance.from_default) << name << ": " << tolerance.key;
      EXPECT_GT(tolerance.limit, 0.0) << name << ": " << tolerance.key;
    }
  }
}

TEST(EngineEntries, EveryEngineHasItsOwnPlotColour) {
  std::set<std::string> colours;
  for (const auto& name : EngineRegistry::Global().names()) {
    const std::string& colour = EngineRegistry::Global().Entry(name).plot_colour;
    EXPECT_EQ(colour.size(), 7u) << name << ": " << colour;  // #rrggbb
    EXPECT_TRUE(colours.insert(colour).second) << name << " shares the colour " << colour;
  }
}

// A gnuplot dash pattern "(d1,g1,d2,g2,...)" of positive lengths with every gap at least `min_gap`
// line widths. gnuplot's numbered dash types are solid from dt 6 on (as mujoco's "6" was drawn,
// hiding the reference where they agreed), so a number is not accepted.
bool IsDashPattern(const std::string& dash, double min_gap) {
  if (dash.size() < 5 || dash.front() != '(' || dash.back() != ')') return false;
  std::vector<double> lengths;
  std::size_t at = 1;
  while (at < dash.size() - 1) {
    std::size_t used = 0;
    lengths.push_back(std::stod(dash.substr(at), &used));
    at += used;
    if (dash[at] == ',') ++at;
  }
  if (lengths.size() < 2 || lengths.size() % 2) return false;
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    if (!(lengths[i] > 0) || (i % 2 == 1 && lengths[i] < min_gap)) return false;
  }
  return true;
}

// Every engine is drawn dashed when it is not the reference (which is solid, drawn first and
// thicker), each in its own rhythm and colour: where engines agree, every one shows along the line.
TEST(EngineEntries, EveryEngineHasItsOwnDashedPlotStyle) {
  std::set<std::string> dashes;
  for (const auto& name : EngineRegistry::Global().names()) {
    const std::string& dash = EngineRegistry::Global().Entry(name).plot_dash;
    EXPECT_TRUE(IsDashPattern(dash, 4.0)) << name << ": " << dash;
    EXPECT_TRUE(dashes.insert(dash).second) << name << " shares the dash " << dash;
  }
}

// An engine added without a style gets one from its index: new engines need not pick one, and the
// first 90 differ from each other in colour or dash. A style given by the entry is kept.
TEST(EngineEntries, StylesComeFromTheRegistryIndex) {
  std::set<std::pair<std::string, std::string>> styles;
  for (int i = 0; i < 90; ++i) {
    const PlotStyle style = PlotStyleForIndex(i);
    EXPECT_TRUE(IsDashPattern(style.dash, 4.0)) << i << ": " << style.dash;
    EXPECT_TRUE(styles.insert({style.colour, style.dash}).second) << i;
  }
  EngineRegistry registry;
  EngineEntry first, second, chosen;
  first.name = "first";
  second.name = "second";
  chosen.name = "chosen";
  chosen.plot_colour = "#000000";
  chosen.plot_dash = "(1,9)";
  registry.Add(first);
  registry.Add(second);
  registry.Add(chosen);
  EXPECT_EQ(registry.Entry("first").plot_colour, PlotStyleForIndex(0).colour);
  EXPECT_EQ(registry.Entry("second").plot_dash, PlotStyleForIndex(1).dash);
  EXPECT_NE(registry.Entry("first").plot_colour, registry.Entry("second").plot_colour);
  EXPECT_EQ(registry.Entry("chosen").plot_colour, "#000000");
  EXPECT_EQ(registry.Entry("chosen").plot_dash, "(1,9)");
}

}  // namespace
}  // namespace slidelab
