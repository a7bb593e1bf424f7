// The physics engines are modules the slidelab command opens the first time an engine is made
// (engines/api/engine_module.h, issue 18): a verb that runs no physics engine loads no physics
// library, `run --engines E` loads E's own libraries and no other engine's, and a module that cannot
// be loaded stops the command with exit 3, the file named and nothing written. Read from the
// dynamic loader's own log (LD_DEBUG=files), as RenderCommand.OnlyRenderLoadsOsMesa does.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "tests/support/compiled_engines.h"
#include "tests/support/slidelab_process.h"

namespace slidelab::testing_cli {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kFree = SourcePath("scenarios/botero_romo_free.yaml");
const std::string kShort = " --set excitation.duration=2 --set excitation.tail=0 --set simulation.output_dt=0.01";

// What the loader's log shows of each engine: its module and a library only it links.
const std::map<std::string, std::vector<std::string>> kEngineFiles = {
    {"bullet", {"slidelab_engine_bullet.so", "libBulletDynamics"}},
    {"ode", {"slidelab_engine_ode.so", "libode.so"}},
    {"mujoco", {"slidelab_engine_mujoco.so", "libmujoco.so"}},
    {"dart", {"slidelab_engine_dart.so", "libdart.so"}},
    {"simbody", {"slidelab_engine_simbody.so", "libSimTK"}},
};

void ExpectNoEngineLoaded(const CommandResult& run, const std::string& except = "") {
  EXPECT_THAT(run.output, HasSubstr("libyaml-cpp")) << "the loader's log is read";
  for (const auto& [engine, files] : kEngineFiles) {
    if (engine == except) continue;
    for (const auto& file : files) EXPECT_THAT(run.output, Not(HasSubstr(file))) << engine;
  }
}

TEST(EngineModules, VerbsThatRunNoPhysicsEngineLoadNone) {
  TestFolder folder("modules_none");
  const std::string log = std::string(folder) + "/log";
  const CommandResult version = RunSlidelab("--version", log, "LD_DEBUG=files");
  ASSERT_EQ(version.exit_code, 0) << version.output;
  ExpectNoEngineLoaded(version);
  const CommandResult check = RunSlidelab("check " + Quoted(kFree), log, "LD_DEBUG=files");
  ASSERT_EQ(check.exit_code, 0) << check.output;
  ExpectNoEngineLoaded(check);
  const CommandResult engines = RunSlidelab("engines", log, "LD_DEBUG=files");
  ASSERT_EQ(engines.exit_code, 0) << engines.output;
  ExpectNoEngineLoaded(engines);
  // Listing still describes each compiled engine by its library's version, from the build's configuration.
  for (const auto& engine : CompiledPhysicsEngines()) {
    EXPECT_THAT(engines.output, Not(HasSubstr(engine + "\tnot compiled in"))) << engine;
  }
  const CommandResult coupled =
      RunSlidelab("run " + Quoted(kFree) + kShort + " --engines coupled --out " + Quoted(std::string(folder) + "/out"), log,
                  "LD_DEBUG=files");
  ASSERT_EQ(coupled.exit_code, 0) << coupled.output;
  ExpectNoEngineLoaded(coupled);
}

TEST(EngineModules, EachEngineLoadsItsOwnLibrariesOnly) {
  TestFolder folder("modules_each");
  const std::string log = std::string(folder) + "/log";
  ASSERT_FALSE(CompiledPhysicsEngines().empty()) << "this test is only built with a physics engine";
  for (const auto& engine : CompiledPhysicsEngines()) {
    const CommandResult run = RunSlidelab("run " + Quoted(kFree) + kShort + " --engines " + engine + " --out " +
                                              Quoted(std::string(folder) + "/" + engine),
                                          log, "LD_DEBUG=files");
    ASSERT_EQ(run.exit_code, 0) << engine << "\n" << run.output;
    for (const auto& file : kEngineFiles.at(engine)) EXPECT_THAT(run.output, HasSubstr(file)) << engine;
    ExpectNoEngineLoaded(run, engine);
    EXPECT_TRUE(fs::exists(fs::path(folder) / engine / ("botero_romo_free." + engine + ".csv"))) << engine;
  }
}

// The command copied alone into a folder, so the modules beside it are whatever the test puts there.
std::string LoneBinary(const fs::path& folder) {
  const fs::path copy = folder / "slidelab";
  fs::copy_file(SLIDELAB_BINARY, copy);
  return copy.string();
}

CommandResult RunAt(const std::string& binary, const std::string& args, const std::string& log) {
  const std::string command = "'" + binary + "' " + args + " >'" + log + "' 2>&1";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadText(log)};
}

TEST(EngineModules, AMissingOrBrokenModuleExitsThreeNamingTheFileAndWritesNothing) {
  TestFolder folder("modules_missing");
  const std::string engine = *CompiledPhysicsEngines().begin();
  const std::string binary = LoneBinary(std::string(folder));
  const std::string module = (fs::path(folder) / ("slidelab_engine_" + engine + ".so")).string();
  const std::string log = std::string(folder) + "/log";
  const fs::path out = fs::path(folder) / "out";

  // The engine is still listed (its entry is linked in) and check still works: neither opens a module.
  const CommandResult engines = RunAt(binary, "engines", log);
  ASSERT_EQ(engines.exit_code, 0) << engines.output;
  EXPECT_THAT(engines.output, Not(HasSubstr(engine + "\tnot compiled in")));
  ASSERT_EQ(RunAt(binary, "check " + Quoted(kFree), log).exit_code, 0);

  // Missing: a native engine asked for with it is not run either (the engines are made before any runs).
  const CommandResult missing = RunAt(binary, "run " + Quoted(kFree) + kShort + " --engines coupled," + engine +
                                                  " --out " + Quoted(out.string()), log);
  EXPECT_EQ(missing.exit_code, 3) << missing.output;
  EXPECT_THAT(missing.output, HasSubstr("cannot load the " + engine + " engine's module " + module + ": "));
  EXPECT_THAT(missing.output, HasSubstr("No such file or directory"));
  EXPECT_FALSE(fs::exists(out / "botero_romo_free.coupled.csv")) << missing.output;

  // Unloadable: not a shared object.
  std::ofstream(module) << "not an ELF file\n";
  const CommandResult broken = RunAt(binary, "run " + Quoted(kFree) + kShort + " --engines " + engine + " --out " +
                                                 Quoted(out.string()), log);
  EXPECT_EQ(broken.exit_code, 3) << broken.output;
  EXPECT_THAT(broken.output, HasSubstr("cannot load the " + engine + " engine's module " + module + ": "));
  EXPECT_THAT(broken.output, Not(HasSubstr("No such file")));
  EXPECT_FALSE(fs::exists(out / ("botero_romo_free." + engine + ".csv"))) << broken.output;
}

#ifdef SLIDELAB_TEST_WITH_DART_AND_BULLET
// DartEngine.RunsBesideBulletInOneProcess through the modules: bullet run after dart in one command
// writes, byte for byte, what bullet writes alone (DART's libraries do not resolve Bullet's symbols).
TEST(EngineModules, BulletAfterDartInOneCommandWritesWhatBulletWritesAlone) {
  TestFolder folder("modules_dart_bullet");
  const std::string log = std::string(folder) + "/log";
  const fs::path alone = fs::path(folder) / "alone";
  const fs::path after = fs::path(folder) / "after";
  const CommandResult first = RunSlidelab("run " + Quoted(kFree) + kShort + " --engines bullet --out " + Quoted(alone.string()), log);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const CommandResult both =
      RunSlidelab("run " + Quoted(kFree) + kShort + " --engines dart,bullet --out " + Quoted(after.string()), log, "LD_DEBUG=files");
  ASSERT_EQ(both.exit_code, 0) << both.output;
  EXPECT_THAT(both.output, HasSubstr("slidelab_engine_dart.so"));
  EXPECT_THAT(both.output, HasSubstr("slidelab_engine_bullet.so"));
  const std::string csv = "botero_romo_free.bullet.csv";
  const std::string expected = ReadText((alone / csv).string());
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(ReadText((after / csv).string()), expected);
}
#endif

}  // namespace
}  // namespace slidelab::testing_cli
