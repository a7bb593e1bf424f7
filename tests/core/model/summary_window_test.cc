// Summarize over a metrics window, with the values an engine located between rows (issue #13).
#include <gtest/gtest.h>

#include "core/base/error.h"
#include "core/model/metrics_window.h"
#include "core/model/summary.h"
#include "tests/support/test_scenarios.h"

namespace slidelab {
namespace {

// A rigid block's Result of five rows, t = 0..4 s, with base_acc 1, -2, 3, -4, 5 m/s2 and a
// sliding that rises to 0.3 m at t = 2 and falls back.
Result FiveRows() {
  Scenario s = testing::RigidBlock(1.0, 0.1, 0.1);
  Result result = MakeResult("test", s);
  result.scenario = std::make_shared<const Scenario>(s);
  const ChannelLayout layout(0);
  const double base[] = {1, -2, 3, -4, 5}, sliding[] = {0.0, 0.1, 0.3, 0.2, 0.2};
  for (int r = 0; r < 5; ++r) {
    std::vector<double> row(layout.count, 0.0);
    row[layout.time] = r;
    row[layout.base_acc] = base[r];
    row[layout.sliding_disp] = sliding[r];
    row[layout.sticking] = 1.0;
    result.AppendRow(row.data());
  }
  return result;
}

double Peak(const Summary& summary, const std::string& channel) {
  for (const auto& [name, value] : summary.peak_abs_acc) {
    if (name == channel) return value;
  }
  return -1.0;
}

TEST(SummaryWindow, PeaksAreOverTheRowsInsideTheWindow) {
  const Result result = FiveRows();
  EXPECT_EQ(Peak(Summarize(result), "base_acc"), 5.0);
  const Summary windowed = Summarize(result, MetricsWindow{0.5, 3.0});
  EXPECT_EQ(Peak(windowed, "base_acc"), 4.0);  // rows 1..3
  EXPECT_DOUBLE_EQ(windowed.max_abs_sliding, 0.3);
  EXPECT_DOUBLE_EQ(windowed.sliding_peak_to_peak, 0.2);  // 0.1 to 0.3; the whole run's is 0.3
  EXPECT_DOUBLE_EQ(Summarize(result).sliding_peak_to_peak, 0.3);
  EXPECT_DOUBLE_EQ(windowed.permanent_sliding, 0.2);  // always the end of the run
}

TEST(SummaryWindow, ValuesBetweenRowsCountWhereTheyFall) {
  Result result = FiveRows();
  const ChannelLayout layout(0);
  result.between_rows.assign(layout.count, {});
  result.between_rows[layout.base_acc].Add(1.5, -7.0);
  result.between_rows[layout.base_acc].Add(3.5, 9.0);
  result.between_rows[layout.sliding_disp].Add(2.5, 0.35);
  result.peaks_method = "exact (between rows)";
  EXPECT_EQ(Peak(Summarize(result), "base_acc"), 9.0);
  const Summary windowed = Summarize(result, MetricsWindow{0.5, 3.0});
  EXPECT_EQ(Peak(windowed, "base_acc"), 7.0);  // 3.5 s lies outside
  EXPECT_DOUBLE_EQ(windowed.max_abs_sliding, 0.35);
  const nlohmann::ordered_json j = SummaryToJson(windowed);
  EXPECT_EQ(j["peaks_method"], "exact (between rows)");
  EXPECT_EQ(j["window_s"], nlohmann::ordered_json::array({0.5, 3.0}));
  EXPECT_EQ(SummaryToJson(Summarize(result))["window_s"], "whole run");
  // The keys users already read are all still there.
  for (const char* key : {"permanent_sliding", "max_abs_sliding", "sliding_peak_to_peak", "peak_abs_acc", "peak_rod_stress"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
}

TEST(MetricsWindow, ParsesAndChecksT0BeforeT1InsideTheRun) {
  const MetricsWindow w = ParseMetricsWindow("20,30", "--window");
  EXPECT_EQ(w.start, 20.0);
  EXPECT_EQ(w.end, 30.0);
  EXPECT_NO_THROW(CheckMetricsWindow(w, 34.0, "--window"));
  for (const char* bad : {"20", "20;30", "a,b", "20,30,40", ""}) EXPECT_THROW(ParseMetricsWindow(bad, "--window"), InputError) << bad;
  try {
    CheckMetricsWindow({30.0, 20.0}, 34.0, "--window");
    FAIL();
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("--window"), std::string::npos) << message;
    EXPECT_NE(message.find("T0 < T1"), std::string::npos) << message;
    EXPECT_NE(message.find("30,20"), std::string::npos) << message;
  }
  EXPECT_THROW(CheckMetricsWindow({20.0, 40.0}, 34.0, "--window"), InputError);   // past the end
  EXPECT_THROW(CheckMetricsWindow({-1.0, 10.0}, 34.0, "--window"), InputError);   // before the start
  EXPECT_EQ(DescribeWindow(std::nullopt), "whole run");
  EXPECT_EQ(DescribeWindow(w), "20 to 30 s");
}

}  // namespace
}  // namespace slidelab
