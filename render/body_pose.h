#pragma once
// Where everything is at time t, from one Result's channels, interpolated linearly between samples:
// the table at table_disp, the base at table_disp + X sliding_disp, plate i at the base plus
// X plate<i>_disp (X the exaggeration factor; 1 draws to scale). A modal body's top is its plate 1.

#include <string>
#include <vector>

#include "core/model/result.h"

namespace slidelab::render {

struct BodyPose {
  double time = 0.0;              // s
  double table_x = 0.0;           // m, absolute (the table's displacement)
  double base_x = 0.0;            // m, absolute, exaggerated sliding
  std::vector<double> plate_x;    // m, absolute, exaggerated sliding and deformation
  double sliding_disp = 0.0;      // m, as computed (not exaggerated), for the overlay
  bool sticking = true;
};

class PoseSampler {
 public:
  // Throws InputError naming the engine when a channel the scene needs is missing.
  PoseSampler(const Result& result, double exaggeration);
  double start_time() const { return time_->front(); }
  double end_time() const { return time_->back(); }
  BodyPose At(double t) const;  // t clamped to the result's time range

 private:
  const std::vector<double>* time_;
  const std::vector<double>* table_disp_;
  const std::vector<double>* sliding_disp_;
  const std::vector<double>* sticking_;
  std::vector<const std::vector<double>*> plate_disp_;
  double exaggeration_;
};

}  // namespace slidelab::render
