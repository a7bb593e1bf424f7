#pragma once
// Ground-motion intensity of a record taken, as everywhere in slidelab, as piecewise linear in
// acceleration between samples and integrated from rest: each measure is exact for that signal.

#include <span>

namespace slidelab {

struct RecordIntensity {
  double pga = 0.0;        // m/s^2, peak |a|
  double pgv = 0.0;        // m/s, peak |v|, v integrated from rest (extrema inside an interval included)
  double pgd = 0.0;        // m, peak |u|, u integrated from rest (extrema inside an interval included)
  double arias = 0.0;      // m/s, Arias intensity pi / (2 g) int a^2 dt
  double d5_95 = 0.0;      // s, significant duration: time from 5 % to 95 % of the Arias intensity
};

// Which measures to compute (pga always: it costs nothing): a caller that needs fewer skips the
// others' work (pgd's roots, d5_95's second pass). The ones left out stay 0.
struct IntensitySelection {
  bool pgv = true;
  bool pgd = true;
  bool arias = true;
  bool d5_95 = true;
};

// `acceleration` in m/s^2 at t = i dt (dt > 0 s). An empty or all-zero record gives zeros. The
// measures selected are the same numbers, to the last bit, whatever else is selected.
RecordIntensity ComputeIntensity(std::span<const double> acceleration, double dt, IntensitySelection which = {});

}  // namespace slidelab
