#include "cli/validate/profile_plot.h"

#include <fmt/format.h>

#include <cstdio>
#include <stdexcept>

#include "cli/common/gnuplot.h"

namespace slidelab::cli {

void PlotProfiles(const std::string& title, const std::vector<CalibrationParameter>& parameters,
                  const std::vector<ParameterProfile>& profiles, double cost_min, const std::string& png_path) {
  const std::string data_path = png_path + ".data.tmp";
  AtomicFile png(png_path);
  std::FILE* data = std::fopen(data_path.c_str(), "w");
  if (!data) throw std::runtime_error(data_path + ": cannot be written");
  // One gnuplot data block (index) per parameter: value, cost rise.
  for (const auto& profile : profiles) {
    for (std::size_t i = 0; i < profile.values.size(); ++i) {
      std::fprintf(data, "%.10g %.8g\n", profile.values[i], std::max(0.0, profile.costs[i] - cost_min));
    }
    std::fprintf(data, "\n\n");
  }
  std::fclose(data);
  std::string script = fmt::format(
      "set terminal pngcairo size 900,{height} enhanced font 'Sans,11'\n"
      "set output '{out}'\n"
      "set multiplot layout {rows},1 title '{title}'\n"
      "set grid\nset key outside right top box\nset lmargin at screen 0.12\nset rmargin at screen 0.72\n"
      "set ylabel 'cost rise (sum of NRMSE^2)'\n",
      fmt::arg("height", 300 * profiles.size() + 80), fmt::arg("out", GnuplotPath(png.temporary())),
      fmt::arg("rows", profiles.size()), fmt::arg("title", GnuplotEscape(title)));
  for (std::size_t k = 0; k < profiles.size(); ++k) {
    const ParameterProfile& p = profiles[k];
    script += fmt::format(
        "set xlabel '{name}'\nunset arrow\n"
        "set arrow from {lo},graph 0 to {lo},graph 1 nohead dt 2 lc rgb '#1f77b4'\n"
        "set arrow from {hi},graph 0 to {hi},graph 1 nohead dt 2 lc rgb '#1f77b4'\n"
        "plot '{data}' index {k} using 1:2 with linespoints lw 1.4 pt 7 lc rgb '#d62728' title 'profile{flat}', "
        "{threshold} with lines dt 2 lc rgb '#202020' title '95 % threshold'\n",
        fmt::arg("name", GnuplotEscape(parameters[k].path)), fmt::arg("lo", p.lower), fmt::arg("hi", p.upper),
        fmt::arg("data", GnuplotPath(data_path)), fmt::arg("k", k), fmt::arg("threshold", p.threshold),
        fmt::arg("flat", p.identifiable() ? "" : " (not identifiable)"));
  }
  script += "unset multiplot\n";
  DrawWithGnuplot(script, data_path, &png);
}

}  // namespace slidelab::cli
