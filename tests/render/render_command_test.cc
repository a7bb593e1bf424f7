// slidelab render end to end: a saved result redrawn as PNG frames and a scenario rendered to MP4;
// no GL context or no ffmpeg exits 2 with a clear message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code;
  std::string output;  // stdout and stderr
};

Outcome Slidelab(const std::string& environment, const std::string& arguments) {
  const std::string command = environment + " " + SLIDELAB_BINARY + " " + arguments + " 2>&1";
  std::FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

const std::string kFree = std::string(SLIDELAB_SOURCE_DIR) + "/scenarios/botero_romo_free.yaml";
const std::string kShort = " --set excitation.duration=2 --set excitation.tail=0 --set simulation.output_dt=0.01";

fs::path Fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("slidelab_render_command_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(RenderCommand, ScenarioToMp4) {
  const fs::path out = Fresh("mp4");
  const Outcome run = Slidelab("", "render " + kFree + kShort + " --engines coupled,newmark --size 320x180 --fps 10 --out " +
                                       out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::exists(out / "botero_romo_free.coupled+newmark.mp4")) << run.output;
}

TEST(RenderCommand, SavedResultToPngFrames) {
  const fs::path out = Fresh("frames");
  const Outcome run = Slidelab("", "run " + kFree + kShort + " --engines coupled --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Outcome render = Slidelab("", "render " + (out / "botero_romo_free.coupled.json").string() +
                                          " --frames --size 320x180 --fps 10 --from 0.5 --to 1.0 --slow-motion 2 "
                                          "--exaggerate 5 --out " + out.string());
  ASSERT_EQ(render.exit_code, 0) << render.output;
  const fs::path frames = out / "botero_romo_free.coupled.frames";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(frames)) count += entry.path().extension() == ".png";
  EXPECT_EQ(count, 11) << "0.5 s at 10 frames/s, twice slower: 10 steps and both ends";
}

TEST(RenderCommand, NoGlContextExitsTwo) {
  // Mesa honours this override: no core profile 3.3 can be created under it.
  const Outcome run = Slidelab("MESA_GL_VERSION_OVERRIDE=2.1", "render " + kFree + kShort + " --frames --out " +
                                                                   Fresh("no_gl").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, ::testing::HasSubstr("cannot create an off-screen OpenGL 3.3 core-profile context"));
  EXPECT_THAT(run.output, ::testing::HasSubstr("MESA_GL_VERSION_OVERRIDE=2.1"));
}

TEST(RenderCommand, NoFfmpegExitsTwo) {
  const Outcome run = Slidelab("PATH=/nonexistent-slidelab-test", "render " + kFree + kShort + " --out " + Fresh("no_ffmpeg").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, ::testing::HasSubstr("MP4 output needs ffmpeg, which is not on PATH"));
}

// The window and the still are checked against the scenario's time before any engine runs: the
// render prints "ran <scenario> with <engine>" after each run, and none may appear.
TEST(RenderCommand, ABadWindowOrStillExitsTwoBeforeAnyEngineRuns) {
  for (const std::string options : {" --still 5", " --from 1.5 --to 0.5", " --from 0 --to 9", " --still 0.2 --from 0.5 --to 1",
                                    " --exaggerate 0"}) {
    const Outcome run = Slidelab("", "render " + kFree + kShort + " --engines coupled --size 320x180" + options + " --out " +
                                         Fresh("window").string());
    EXPECT_EQ(run.exit_code, 2) << options << ": " << run.output;
    EXPECT_THAT(run.output, ::testing::Not(::testing::HasSubstr("ran botero_romo_free with"))) << options;
  }
  const Outcome still = Slidelab("", "render " + kFree + kShort + " --engines coupled --still 5 --out " + Fresh("still").string());
  EXPECT_THAT(still.output, ::testing::HasSubstr("--still 5: the time must lie in the window shown, 0 .. 2 s"));
}

TEST(RenderCommand, NameNamesTheOutput) {
  const fs::path out = Fresh("name");
  const Outcome run = Slidelab("", "render " + kFree + kShort + " --engines coupled --size 320x180 --still 1 --name variant --out " +
                                       out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::exists(out / "variant.coupled.t1.png")) << run.output;
  const Outcome help = Slidelab("", "render --help");
  EXPECT_THAT(help.output, ::testing::HasSubstr("--name"));
  EXPECT_THAT(help.output, ::testing::HasSubstr("--unset"));
}

// OSMesa (and the libLLVM it needs, ~0.1 s to load) is opened only when render makes a context: the
// dynamic loader's own log (LD_DEBUG=files names every object it loads, dlopen'ed ones included)
// shows it for a still and never for a verb that draws nothing.
TEST(RenderCommand, OnlyRenderLoadsOsMesa) {
  const Outcome check = Slidelab("LD_DEBUG=files", "check " + kFree);
  ASSERT_EQ(check.exit_code, 0) << check.output;
  EXPECT_THAT(check.output, ::testing::HasSubstr("libyaml-cpp")) << "the loader's log is read";
  EXPECT_THAT(check.output, ::testing::Not(::testing::HasSubstr("libOSMesa")));
  EXPECT_THAT(check.output, ::testing::Not(::testing::HasSubstr("libLLVM")));
  const Outcome version = Slidelab("LD_DEBUG=files", "--version");
  EXPECT_THAT(version.output, ::testing::Not(::testing::HasSubstr("libOSMesa")));
  const Outcome still = Slidelab("LD_DEBUG=files", "render " + kFree + kShort + " --engines coupled --size 320x180 --still 1 "
                                                   "--out " + Fresh("loaded").string());
  ASSERT_EQ(still.exit_code, 0) << still.output;
  EXPECT_THAT(still.output, ::testing::HasSubstr("libOSMesa"));
}

// One run failing (RunError) used to stop the whole command: the other tiles are drawn, the failed
// one says why, and the command ends with exit 4. Here a saved run beside a block on a 60 degree
// slope with friction 0.1, whose sliding passes the native solver's runaway limit (1 km) at 15.8 s.
TEST(RenderCommand, AFailedRunIsDrawnAsItsReasonAndExitsFour) {
  const fs::path out = Fresh("failed");
  const Outcome run = Slidelab("", "run " + kFree + kShort + " --engines coupled --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string slope = std::string(SLIDELAB_SOURCE_DIR) + "/scenarios/agreement/incline_downslope.yaml";
  const Outcome render = Slidelab("", "render " + (out / "botero_romo_free.coupled.json").string() + " " + slope +
                                          " --engines newmark --set interface.incline_deg=60 --set interface.friction.static=0.1"
                                          " --set interface.friction.kinetic=0.1 --set excitation.duration=20"
                                          " --size 320x180 --still 1 --out " + out.string());
  EXPECT_EQ(render.exit_code, 4) << render.output;
  EXPECT_THAT(render.output, ::testing::HasSubstr("run failed: agreement_incline_downslope with newmark: the native "
                                                  "solver stopped at t = "));
  EXPECT_TRUE(fs::exists(out / "botero_romo_free.coupled+agreement_incline_downslope.newmark.t1.png")) << render.output;
  // Every run failed: nothing to draw, exit 4, no picture.
  const Outcome none = Slidelab("", "render " + slope + " --engines newmark --set interface.incline_deg=60"
                                        " --set interface.friction.static=0.1 --set interface.friction.kinetic=0.1"
                                        " --set excitation.duration=20 --size 320x180 --still 1 --out " + out.string());
  EXPECT_EQ(none.exit_code, 4) << none.output;
  EXPECT_THAT(none.output, ::testing::HasSubstr("nothing to render: every run failed"));
  EXPECT_FALSE(fs::exists(out / "agreement_incline_downslope.newmark.t1.png"));
}

TEST(RenderCommand, BadSizeExitsTwo) {
  const Outcome run = Slidelab("", "render " + kFree + " --size 1280by720");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, ::testing::HasSubstr("--size must be WIDTHxHEIGHT"));
}

}  // namespace
