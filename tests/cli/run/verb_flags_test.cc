// One spelling of a flag across verbs: --plots / --no-plots on run, compare and validate, the old
// --plot and --no-plot still accepted with a one-line note (docs/outputs.md: Renamed).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "tests/support/run_command.h"
#include "tests/support/test_scenarios.h"

namespace slidelab {
namespace {

namespace fs = std::filesystem;
using testing::RunSlidelab;

class VerbFlags : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("slidelab_flags_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                        "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Out(const std::string& name) const { return (dir_ / name).string(); }
  int Pngs(const std::string& name) const {
    int count = 0;
    if (!fs::exists(dir_ / name)) return 0;
    for (const auto& entry : fs::directory_iterator(dir_ / name)) count += entry.path().extension() == ".png";
    return count;
  }
  const std::string free_ = testing::SourcePath("scenarios/botero_romo_free.yaml") + " --set excitation.duration=2";
  fs::path dir_;
};

TEST_F(VerbFlags, RunTakesPlotsAndTheOldPlotWithANote) {
  ASSERT_EQ(std::system("command -v gnuplot >/dev/null 2>&1"), 0) << "this test needs gnuplot (gnuplot-nox)";
  const auto plots = RunSlidelab("run " + free_ + " --engines newmark --plots --out " + Out("plots"));
  ASSERT_EQ(plots.exit_code, 0) << plots.output;
  EXPECT_EQ(Pngs("plots"), 1);
  EXPECT_EQ(plots.output.find("note:"), std::string::npos) << plots.output;
  const auto old = RunSlidelab("run " + free_ + " --engines newmark --plot --out " + Out("old"));
  ASSERT_EQ(old.exit_code, 0) << old.output;
  EXPECT_EQ(Pngs("old"), 1);
  EXPECT_NE(old.output.find("slidelab: note: --plot is now --plots; the old spelling is accepted until slidelab 0.2.0\n"),
            std::string::npos)
      << old.output;
  const auto none = RunSlidelab("run " + free_ + " --engines newmark --no-plots --out " + Out("none"));
  ASSERT_EQ(none.exit_code, 0) << none.output;
  EXPECT_EQ(Pngs("none"), 0);
  EXPECT_TRUE(fs::exists(dir_ / "none" / "botero_romo_free.newmark.json"));
}

TEST_F(VerbFlags, ValidateAndCompareTakeNoPlotsAndTheOldNoPlotWithANote) {
  const std::string lab = " --lab " + testing::SourcePath("data/examples/free_lab.csv") + " --engines newmark";
  const std::string study = testing::SourcePath("scenarios/botero_romo_free.yaml");
  const auto validate = RunSlidelab("validate " + study + lab + " --no-plots --out " + Out("v_new"));
  ASSERT_EQ(validate.exit_code, 0) << validate.output;
  EXPECT_EQ(Pngs("v_new"), 0);
  EXPECT_EQ(validate.output.find("note:"), std::string::npos) << validate.output;
  const auto old_validate = RunSlidelab("validate " + study + lab + " --no-plot --out " + Out("v_old"));
  ASSERT_EQ(old_validate.exit_code, 0) << old_validate.output;
  EXPECT_EQ(Pngs("v_old"), 0);
  EXPECT_NE(old_validate.output.find("slidelab: note: --no-plot is now --no-plots"), std::string::npos) << old_validate.output;

  const auto old_compare = RunSlidelab("compare " + study + " --engines coupled,newmark --no-plot --out " + Out("c_old"));
  ASSERT_EQ(old_compare.exit_code, 0) << old_compare.output;
  EXPECT_EQ(Pngs("c_old"), 0);
  EXPECT_NE(old_compare.output.find("slidelab: note: --no-plot is now --no-plots"), std::string::npos) << old_compare.output;
  EXPECT_NE(testing::RunShell("cat " + Out("c_old") + "/botero_romo_free.compare.md").output.find("Plots not drawn (--no-plots)."),
            std::string::npos);
}

TEST_F(VerbFlags, HelpShowsTheOneSpellingOnly) {
  for (const char* verb : {"run", "compare", "validate"}) {
    const auto help = RunSlidelab(std::string(verb) + " --help");
    ASSERT_EQ(help.exit_code, 0) << verb;
    EXPECT_NE(help.output.find("--plots"), std::string::npos) << help.output;
    EXPECT_NE(help.output.find("--no-plots"), std::string::npos) << help.output;
    EXPECT_NE(help.output.find("--no-progress"), std::string::npos) << help.output;
    // The old spellings are hidden: neither is followed by what ends a flag's name in the help.
    for (const char* old : {"--plot ", "--plot,", "--no-plot ", "--no-plot,"}) {
      EXPECT_EQ(help.output.find(old), std::string::npos) << verb << ": " << old << "\n" << help.output;
    }
  }
}

}  // namespace
}  // namespace slidelab
