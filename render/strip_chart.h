#pragma once
// The inset strip chart of one channel over the animation's time window, with a cursor at the
// frame's time: a light panel, the zero line, the curve, the cursor, and its range labels.

#include <string>
#include <vector>

#include "render/overlay.h"

namespace slidelab::render {

class StripChart {
 public:
  // `time` (s) and `values` (in the unit of `label`), drawn over [from, to]; `range` is the value
  // span the vertical axis covers, symmetric about zero (shared by tiles so they compare).
  StripChart(const std::vector<double>& time, const std::vector<double>& values, double from, double to,
             double range, std::string label);
  void Draw(const PixelRect& area, double cursor_time, Overlay* overlay) const;

 private:
  std::vector<double> sample_time_, sample_value_;  // the curve, a few points per pixel
  double from_, to_, range_;
  std::string label_;
};

}  // namespace slidelab::render
