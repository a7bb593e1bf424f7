#pragma once
// The span of a run its summary figures are taken over (`--window T0,T1` of run and compare, the
// scenario's compare.window): e.g. the steady part of a sine, leaving out its ramps.

#include <optional>
#include <string>

namespace slidelab {

struct MetricsWindow {
  double start = 0.0;  // s
  double end = 0.0;    // s
};

// Parses "T0,T1" (s) given to `option` (e.g. "--window"). Throws InputError naming the option, the
// rule and the value.
MetricsWindow ParseMetricsWindow(const std::string& text, const std::string& option);

// Throws InputError unless 0 <= start < end <= end_time (s, the run's end); `where` names the option
// or the file, line and key.
void CheckMetricsWindow(const MetricsWindow& window, double end_time, const std::string& where);

// "whole run" or "T0 to T1 s", for tables and reports.
std::string DescribeWindow(const std::optional<MetricsWindow>& window);

}  // namespace slidelab
