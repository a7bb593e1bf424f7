#pragma once
// The style of an engine's curves in compare's plots, derived from its index in the registry (the
// order engines are added, engines/builtin_engines.cc), so that an engine added later gets its own
// without choosing one: a colour and a dash pattern, both cycling through lists of different
// lengths (10 and 9), so the pair stays unique for the first 90 engines.

#include <string>

namespace slidelab {

struct PlotStyle {
  std::string colour;  // gnuplot "#rrggbb"
  std::string dash;    // gnuplot dash pattern "(dash, gap, ...)": never solid, so that the reference
                       // (drawn solid, thicker and first) and other engines show through its gaps
};

PlotStyle PlotStyleForIndex(int index);

}  // namespace slidelab
