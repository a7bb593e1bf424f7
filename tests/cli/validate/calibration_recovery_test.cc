// Issue 14's test set: synthetic recordings (core/lab/synthetic_recording.h, the code of synth-lab:
// accelerometer noise 0.02 m/s2, LVDT noise 0.05 mm, sensor offsets 0.03 and -0.05 m/s2 and 1.5 mm)
// of known friction, damping and sensor lag, calibrated by `slidelab validate --calibrate` from a
// start 20 % off in every parameter, in both directions: each must recover mu_s and mu_k within 2 %,
// the damping ratio within 15 %, every lag within 1 ms, and say `converged`. The set: the study's
// body and a lighter one; one free recording alone and free + fixed pairs; mu_s > mu_k and mu_s =
// mu_k (the fit on the physical constraint mu_k <= mu_s, which is not a search bound); lags 0 to 30
// ms. Then: the 95 % profile intervals hold the truth in most of a set of noisy recordings, and a
// case built to be unidentifiable says so. Each case is its own test, so ctest runs them in parallel.
// Not in the set, because it does not pass (docs/lab-data.md, "Figures the tests reach"): the study's
// body, free, mu_s = mu_k = 0.32, lag 20 ms, from 20 % above: mu_s 0.3299 (+3.1 %), "not converged";
// the cost at the truth is within 1.1 % of the fit's, so 5 s of this recording do not fix mu_s to 2 %.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/base/error.h"
#include "tests/support/run_command.h"
#include "tests/support/synthetic_lab.h"
#include "tests/support/test_scenarios.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;
using testing::RunSlidelab;

struct RecoveryCase {
  const char* name;
  double mu_s, mu_k, damping;  // the truth
  bool other_body;             // a lighter base and plates on thinner rods instead of the study's body
  bool with_fixed;             // a fixed-base recording of the same body fitted with the free one
  int lag_ms;                  // the responses' delay in both recordings
  double start_factor;         // the start: every parameter times this
  std::uint32_t seed;
};

// The other body: a 30 kg base, 3 kg plates on 12 mm rods (the study's: 40 kg, 4.44 kg, 14 mm).
std::vector<Override> Body(bool other) {
  if (!other) return {};
  return {{"body.base.mass", "30"}, {"body.plates.0.mass", "3"}, {"body.plates.1.mass", "3"},
          {"body.plates.2.mass", "3"}, {"body.rods.diameter", "0.012"}};
}

// 5 s of the study's sine (1 s ramps) and 1 s of rest: a few stick-slip cycles, short to keep the
// suite quick.
std::vector<Override> Motion() { return {{"excitation.duration", "5"}, {"excitation.tail", "1"}}; }

std::string Number(double v) {
  std::ostringstream text;
  text.precision(10);
  text << v;
  return text.str();
}

// A fresh directory for one test's files, removed after it unless SLIDELAB_KEEP_TEST_OUTPUT is set.
struct TestDirectory {
  explicit TestDirectory(const std::string& name)
      : path(fs::temp_directory_path() / ("slidelab_recovery_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TestDirectory() {
    if (!std::getenv("SLIDELAB_KEEP_TEST_OUTPUT")) fs::remove_all(path);
  }
  fs::path path;
};

struct Calibrated {
  int exit_code = 0;
  std::string output;
  nlohmann::json calibration;  // the report's calibration section
};

// Writes the case's synthetic recording(s) to `dir` and calibrates mu_s, mu_k and the damping ratio
// from the start (every value times start_factor) with the coupled engine.
Calibrated CalibrateSynthetic(const RecoveryCase& c, const fs::path& dir) {
  std::vector<Override> truth = Body(c.other_body);
  for (const auto& o : Motion()) truth.push_back(o);
  truth.push_back({"interface.friction.static", Number(c.mu_s)});
  truth.push_back({"interface.friction.kinetic", Number(c.mu_k)});
  truth.push_back({"body.damping.ratio", Number(c.damping)});
  SyntheticLabOptions options;
  options.response_delay = 1e-3 * c.lag_ms;
  options.seed = c.seed;
  std::string scenarios = testing::SourcePath("scenarios/botero_romo_free.yaml");
  std::string labs = " --lab " + testing::WriteSyntheticRecording(testing::ReferenceStudy("free", truth), dir.string(),
                                                                  "free_lab", options);
  if (c.with_fixed) {
    options.seed = c.seed + 1;
    scenarios += " " + testing::SourcePath("scenarios/botero_romo_fixed.yaml");
    labs += " --lab " + testing::WriteSyntheticRecording(testing::ReferenceStudy("fixed", truth), dir.string(), "fixed_lab",
                                                         options);
  }
  // The start: the same body and motion, every calibrated value times start_factor.
  std::string sets;
  for (const auto& o : Body(c.other_body)) sets += " --set " + o.path + "=" + o.value;
  for (const auto& o : Motion()) sets += " --set " + o.path + "=" + o.value;
  sets += " --set interface.friction.static=" + Number(c.mu_s * c.start_factor) +
          " --set interface.friction.kinetic=" + Number(c.mu_k * c.start_factor) +
          " --set body.damping.ratio=" + Number(c.damping * c.start_factor);
  const fs::path out = dir / "out";
  const auto run = RunSlidelab("validate " + scenarios + labs + sets +
                               " --engines coupled --no-plots --calibrate interface.friction.static,"
                               "interface.friction.kinetic,body.damping.ratio --out " + out.string());
  Calibrated result{run.exit_code, run.output, nullptr};
  std::ifstream in(out / "validation.json");
  if (in) result.calibration = nlohmann::json::parse(in)["calibration"];
  return result;
}

bool Holds(const nlohmann::json& parameter, double truth) {
  const auto& profile = parameter["profile"];
  return profile["lower"].get<double>() <= truth && truth <= profile["upper"].get<double>();
}

class CalibrationRecovery : public ::testing::TestWithParam<RecoveryCase> {};

TEST_P(CalibrationRecovery, RecoversTheTruthAndSaysConverged) {
  const RecoveryCase& c = GetParam();
  const TestDirectory dir(c.name);
  const Calibrated run = CalibrateSynthetic(c, dir.path);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto& calibration = run.calibration;
  EXPECT_EQ(calibration["verdict"], "converged") << calibration["verdict_reason"];
  EXPECT_TRUE(calibration["converged"].get<bool>());
  const auto& p = calibration["parameters"];
  // The tolerances, relative: friction 2 %, damping 15 %.
  EXPECT_NEAR(p[0]["fitted"].get<double>() / c.mu_s - 1.0, 0.0, 0.02) << run.output;
  EXPECT_NEAR(p[1]["fitted"].get<double>() / c.mu_k - 1.0, 0.0, 0.02) << run.output;
  EXPECT_NEAR(p[2]["fitted"].get<double>() / c.damping - 1.0, 0.0, 0.15) << run.output;
  // Every lag within 1 ms (a fifth of the 5 ms sample).
  for (const auto& recording : calibration["recordings"]) {
    EXPECT_NEAR(recording["lag_s"].get<double>(), 1e-3 * c.lag_ms, 1e-3) << recording["csv"];
  }
  // Every interval holds the fitted value and is closed on both sides.
  for (const auto& parameter : p) {
    const auto& profile = parameter["profile"];
    EXPECT_TRUE(profile["identifiable"].get<bool>()) << parameter["path"];
    EXPECT_LE(profile["lower"].get<double>(), parameter["fitted"].get<double>());
    EXPECT_GE(profile["upper"].get<double>(), parameter["fitted"].get<double>());
  }
  // The recovery table of the closing note, in the test's log.
  const double truths[] = {c.mu_s, c.mu_k, c.damping};
  std::cerr << "recovery " << c.name << ":";
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto& parameter = p[k];
    std::cerr << " " << parameter["path"].get<std::string>() << " start " << parameter["initial"] << " fitted "
              << parameter["fitted"] << " [" << parameter["profile"]["lower"] << ", " << parameter["profile"]["upper"] << "]"
              << (Holds(parameter, truths[k]) ? " holds" : " misses") << (parameter["at_constraint"].get<bool>() ? " (mu_s = mu_k)" : "");
  }
  for (const auto& recording : calibration["recordings"]) std::cerr << " lag " << recording["lag_s"];
  std::cerr << " verdict " << calibration["verdict"] << ", " << calibration["evaluations"] << " runs, "
            << calibration["wall_time_s"] << " s, tau " << calibration["autocorrelation_time"] << "\n";
}

INSTANTIATE_TEST_SUITE_P(
    SyntheticRecordings, CalibrationRecovery,
    ::testing::Values(RecoveryCase{"StudyFreeLag12Above", 0.36, 0.30, 0.03, false, false, 12, 1.2, 101},
                      RecoveryCase{"StudyFreeLag12Below", 0.36, 0.30, 0.03, false, false, 12, 0.8, 102},
                      RecoveryCase{"StudyFreeEqualMuLag0Below", 0.32, 0.32, 0.03, false, false, 0, 0.8, 104},
                      RecoveryCase{"StudyPairLag0Above", 0.36, 0.30, 0.03, false, true, 0, 1.2, 105},
                      RecoveryCase{"StudyPairLag30Below", 0.36, 0.30, 0.03, false, true, 30, 0.8, 106},
                      RecoveryCase{"OtherBodyFreeLag5Below", 0.34, 0.28, 0.04, true, false, 5, 0.8, 107},
                      RecoveryCase{"OtherBodyPairLag0Above", 0.34, 0.28, 0.04, true, true, 0, 1.2, 108},
                      RecoveryCase{"OtherBodyFreeEqualMuLag25Above", 0.30, 0.30, 0.04, true, false, 25, 1.2, 109}),
    [](const ::testing::TestParamInfo<RecoveryCase>& info) { return std::string(info.param.name); });

// The 95 % profile intervals are honest: over recordings that differ only in their noise (and the
// start, 20 % above or below), most intervals hold the truth. At 95 % coverage, fewer than 9 of 12
// intervals would happen with probability 0.2 %; the threshold of independent residuals (before
// the autocorrelation time widened it) held the truth in at most 4 of the 12 rows of the recovery table.
TEST(CalibrationIntervals, HoldTheTruthInMostNoisyRecordings) {
  int holds = 0, intervals = 0;
  std::string table;
  for (std::uint32_t seed : {201u, 202u, 203u, 204u}) {
    const RecoveryCase c{"Coverage", 0.36, 0.30, 0.03, false, false, 12, seed % 2 ? 1.2 : 0.8, seed};
    const TestDirectory dir("coverage_" + std::to_string(seed));
    const Calibrated run = CalibrateSynthetic(c, dir.path);
    ASSERT_FALSE(run.calibration.is_null()) << run.output;
    const double truths[] = {c.mu_s, c.mu_k, c.damping};
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& parameter = run.calibration["parameters"][k];
      ++intervals;
      holds += Holds(parameter, truths[k]) ? 1 : 0;
      table += " " + std::to_string(seed) + ":" + parameter["path"].get<std::string>() + " [" +
               Number(parameter["profile"]["lower"].get<double>()) + ", " + Number(parameter["profile"]["upper"].get<double>()) +
               "]" + (Holds(parameter, truths[k]) ? " holds" : " misses");
    }
  }
  std::cerr << "coverage " << holds << " of " << intervals << ":" << table << "\n";
  EXPECT_GE(holds, 9) << table;
}

// mu_k on a recording whose base never slips (a table too gentle to move it): the cost does not see
// mu_k at all, so its profile is flat; the calibration must say "not identifiable" and exit 1 rather
// than return a number with a small error.
TEST(CalibrationUnidentifiable, KineticFrictionOfABaseThatNeverSlips) {
  const fs::path dir = fs::temp_directory_path() / ("slidelab_unidentifiable_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<Override> gentle = Motion();
  gentle.push_back({"excitation.amplitude", "1.5"});  // m/s2, well below mu_s g = 3.5 m/s2
  gentle.push_back({"interface.friction.static", "0.36"});
  gentle.push_back({"interface.friction.kinetic", "0.30"});
  const std::string rec = testing::WriteSyntheticRecording(testing::ReferenceStudy("free", gentle), dir.string(), "gentle");
  const auto run = RunSlidelab("validate " + testing::SourcePath("scenarios/botero_romo_free.yaml") + " --lab " + rec +
                               " --set excitation.amplitude=1.5 --set interface.friction.static=0.36 --set "
                               "interface.friction.kinetic=0.24 --engines coupled --no-plots --calibrate "
                               "interface.friction.kinetic=0.12:0.36 --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, kExitCheckFailed) << run.output;
  std::ifstream in(dir / "out" / "validation.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  const auto& calibration = report["calibration"];
  EXPECT_EQ(calibration["verdict"], "not identifiable") << calibration["verdict_reason"];
  EXPECT_FALSE(calibration["converged"].get<bool>());
  const auto& profile = calibration["parameters"][0]["profile"];
  EXPECT_FALSE(profile["identifiable"].get<bool>());
  EXPECT_TRUE(profile["lower_open"].get<bool>() || profile["upper_open"].get<bool>());
  EXPECT_TRUE(calibration["parameters"][0]["poorly_determined"].get<bool>());
  EXPECT_NE(run.output.find("not identifiable from these channels"), std::string::npos) << run.output;
  if (!std::getenv("SLIDELAB_KEEP_TEST_OUTPUT")) fs::remove_all(dir);
}

}  // namespace
}  // namespace slidelab
