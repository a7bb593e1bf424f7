#include "engines/api/plot_style.h"

#include <array>

namespace slidelab {

namespace {

// Matplotlib's tab10 hues (the grey left out: the table's curve is grey), ordered so that the
// engines registered first keep the colours they had when each entry chose its own: newmark green,
// decoupled orange, coupled blue, bullet red, ode purple, mujoco brown.
constexpr std::array<const char*, 10> kColours = {"#2ca02c", "#ff7f0e", "#1f77b4", "#d62728", "#9467bd",
                                                   "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#393b79"};

// gnuplot dash patterns (lengths in line widths, dash then gap): each a different rhythm, with gaps
// of at least 4 so the lines beneath show. gnuplot's numbered types stop at 5 and dt 6 and above
// draw solid, which is why the entries no longer name a number.
constexpr std::array<const char*, 9> kDashes = {
    "(10,4,3,4)",            // dash-dot (newmark)
    "(10,5)",                // dashes (decoupled)
    "(20,6)",                // long dashes (coupled, when it is not the reference)
    "(10,4,3,4,3,4)",        // dash-dot-dot (bullet)
    "(3,5)",                 // dots (ode)
    "(20,4,8,4)",            // long-short (mujoco)
    "(5,5)",                 // short dashes
    "(20,4,3,4,3,4,3,4)",    // long dash, three dots
    "(3,4,3,4,12,4)",        // two dots, a dash
};

}  // namespace

PlotStyle PlotStyleForIndex(int index) {
  const auto i = static_cast<std::size_t>(index < 0 ? 0 : index);
  return {kColours[i % kColours.size()], kDashes[i % kDashes.size()]};
}

}  // namespace slidelab
