#include "cli/common/summary_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <functional>

namespace slidelab::cli {

namespace {

double Lookup(const std::vector<std::pair<std::string, double>>& values, const std::string& name) {
  for (const auto& [key, value] : values) {
    if (key == name) return value;
  }
  return 0.0;
}

// The peaks method in a cell: its first clause, a star when it has more (a note under the table).
std::string PeaksCell(const std::string& method) {
  const std::size_t clause = method.find(';');
  return clause == std::string::npos ? method : method.substr(0, clause) + " *";
}

}  // namespace

void PrintSummaryTable(const std::vector<RunSummary>& runs, std::ostream& out) {
  if (runs.empty()) return;
  struct Row {
    std::string label;
    std::function<std::string(const RunSummary&)> cell;
  };
  auto number = [](double value, const char* format) {
    std::string text = fmt::format(fmt::runtime(format), value);
    // A value that rounds to zero is printed 0.000, whatever the sign of its rounding residue.
    if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
    return text;
  };
  std::vector<Row> rows = {
      {"permanent sliding (mm)", [&](const RunSummary& r) { return number(1e3 * r.summary.permanent_sliding, "{:.3f}"); }},
      {"peaks over", [&](const RunSummary& r) { return DescribeWindow(r.summary.window); }},
      {"peaks taken", [&](const RunSummary& r) { return PeaksCell(r.summary.peaks_method); }},
      {"peak |sliding| (mm)", [&](const RunSummary& r) { return number(1e3 * r.summary.max_abs_sliding, "{:.3f}"); }},
      {"sliding peak-to-peak (mm)", [&](const RunSummary& r) { return number(1e3 * r.summary.sliding_peak_to_peak, "{:.3f}"); }},
      {"slip episodes", [&](const RunSummary& r) { return std::to_string(r.summary.slip_episodes); }},
      {"first slip time (s)", [&](const RunSummary& r) {
         return r.summary.first_slip_time ? number(*r.summary.first_slip_time, "{:.4f}") : std::string("-"); }},
      {"table acc at first slip (m/s2)", [&](const RunSummary& r) {
         return r.summary.table_acc_at_first_slip ? number(*r.summary.table_acc_at_first_slip, "{:.3f}") : std::string("-"); }},
      {"rigid yield acc (m/s2)", [&](const RunSummary& r) { return number(r.summary.rigid_yield_acc, "{:.3f}"); }},
      {"peak |base acc| (m/s2)", [&](const RunSummary& r) { return number(Lookup(r.summary.peak_abs_acc, "base_acc"), "{:.3f}"); }},
  };
  const int plates = std::max_element(runs.begin(), runs.end(), [](auto& a, auto& b) { return a.plates < b.plates; })->plates;
  for (int i = 1; i <= plates; ++i) {
    const std::string channel = "plate" + std::to_string(i) + "_acc";
    rows.push_back({"peak |" + channel + "| (m/s2)", [&, channel, i](const RunSummary& r) {
                      return i <= r.plates ? number(Lookup(r.summary.peak_abs_acc, channel), "{:.3f}") : std::string("-"); }});
  }
  rows.push_back({"peak rod stress (MPa)", [&](const RunSummary& r) { return number(1e-6 * r.summary.peak_rod_stress, "{:.2f}"); }});
  for (const char* energy : {"energy_input", "energy_transmitted", "energy_friction", "energy_damping"}) {
    rows.push_back({std::string(energy) + " (J)", [&, energy](const RunSummary& r) {
                      return number(Lookup(r.summary.energy_final, energy), "{:.3f}"); }});
  }
  rows.push_back({"max |energy residual| / scale", [&](const RunSummary& r) { return number(r.summary.relative_residual, "{:.1e}"); }});
  rows.push_back({"natural frequencies (Hz)", [&](const RunSummary& r) {
                    std::string text;
                    for (double f : r.summary.natural_frequencies_hz) text += (text.empty() ? "" : " ") + fmt::format("{:.2f}", f);
                    return text.empty() ? std::string("-") : text; }});

  std::size_t label_width = 0;
  for (const auto& row : rows) label_width = std::max(label_width, row.label.size());
  std::vector<std::size_t> widths;
  for (const auto& run : runs) {
    std::size_t width = std::max(run.scenario.size(), run.engine.size());
    for (const auto& row : rows) width = std::max(width, row.cell(run).size());
    widths.push_back(width);
  }
  auto line = [&](const std::string& label, const std::function<std::string(std::size_t)>& cell) {
    out << fmt::format("{:<{}}", label, label_width);
    for (std::size_t c = 0; c < runs.size(); ++c) out << fmt::format("  {:>{}}", cell(c), widths[c]);
    out << "\n";
  };
  line("scenario", [&](std::size_t c) { return runs[c].scenario; });
  line("engine", [&](std::size_t c) { return runs[c].engine; });
  for (const auto& row : rows) line(row.label, [&](std::size_t c) { return row.cell(runs[c]); });
  for (const auto& run : runs) {
    if (PeaksCell(run.summary.peaks_method) != run.summary.peaks_method) {
      out << "* " << run.scenario << " / " << run.engine << ": peaks taken " << run.summary.peaks_method << "\n";
    }
  }
}

}  // namespace slidelab::cli
