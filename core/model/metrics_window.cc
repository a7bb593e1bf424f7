#include "core/model/metrics_window.h"

#include <cmath>
#include <sstream>

#include "core/base/error.h"

namespace slidelab {

namespace {

std::string Number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

MetricsWindow ParseMetricsWindow(const std::string& text, const std::string& option) {
  std::istringstream in(text);
  MetricsWindow window;
  char comma = 0;
  if (!(in >> window.start >> comma >> window.end) || comma != ',' || !(in >> std::ws).eof() ||
      !std::isfinite(window.start) || !std::isfinite(window.end)) {
    throw InputError(option + ": must be T0,T1 in s (e.g. 20,30) (got '" + text + "')");
  }
  return window;
}

void CheckMetricsWindow(const MetricsWindow& window, double end_time, const std::string& where) {
  if (window.start >= 0.0 && window.start < window.end && window.end <= end_time) return;
  throw InputError(where + ": the window must satisfy 0 <= T0 < T1 <= the run's end (" + Number(end_time) +
                   " s) (got " + Number(window.start) + "," + Number(window.end) + ")");
}

std::string DescribeWindow(const std::optional<MetricsWindow>& window) {
  if (!window) return "whole run";
  return Number(window->start) + " to " + Number(window->end) + " s";
}

}  // namespace slidelab
