#pragma once
// The prescribed table motion along the plane, exact at any time: acceleration, velocity,
// displacement and jerk, built from the scenario's excitation (docs/physics.md: excitation).
// The acceleration is stored as segments, each a line plus up to three sinusoids, so the
// native formulations can integrate the body's response to it in closed form.

#include <array>
#include <vector>

#include "core/model/scenario.h"

namespace slidelab {

// amplitude * sin(omega * t + phase), t the absolute time in s.
struct Sinusoid {
  double amplitude = 0.0;  // m/s^2
  double omega = 0.0;      // rad/s, > 0
  double phase = 0.0;      // rad
};

struct MotionSegment {
  double t_begin = 0.0;    // s
  double t_end = 0.0;      // s
  double acc_begin = 0.0;  // m/s^2, linear part at t_begin
  double acc_slope = 0.0;  // m/s^3, linear part's slope
  std::array<Sinusoid, 3> terms{};
  int term_count = 0;
  double vel_begin = 0.0;   // m/s, table velocity at t_begin
  double disp_begin = 0.0;  // m, table displacement at t_begin
  // The sinusoids' integration constants, sum A/w cos(w t_begin + p) and sum A/w^2 sin(w t_begin + p),
  // kept so an evaluation costs one sine and one cosine per term (set by TableMotion).
  double terms_vel_offset = 0.0;   // m/s
  double terms_disp_offset = 0.0;  // m
};

// Which limit to take at a breakpoint, where acceleration and jerk may jump.
enum class Side { kRight, kLeft };

// The table's state at one time.
struct MotionSample {
  double acceleration = 0.0;  // m/s^2
  double velocity = 0.0;      // m/s
  double displacement = 0.0;  // m
  double jerk = 0.0;          // m/s^3
};

// The table's motion: anything that gives a, v, u and jerk at a time. The native solver needs
// only this for a rigid block; a flexible body also needs the segments (TableMotion).
// Acceleration and jerk may jump at breakpoints: there they take the limit from `side`.
class Motion {
 public:
  virtual ~Motion() = default;
  virtual double acceleration(double t, Side side = Side::kRight) const = 0;  // m/s^2
  virtual double velocity(double t) const = 0;                                // m/s
  virtual double displacement(double t) const = 0;                            // m
  virtual double jerk(double t, Side side = Side::kRight) const = 0;          // m/s^3
  // The first time after t where acceleration or jerk may jump (infinity when none).
  virtual double next_breakpoint(double t) const = 0;
  // All four at once (a motion may share work between them).
  virtual MotionSample Evaluate(double t, Side side) const {
    return {acceleration(t, side), velocity(t), displacement(t), jerk(t, side)};
  }
};

class TableMotion : public Motion {
 public:
  static TableMotion FromExcitation(const Excitation& excitation);
  // From segments whose vel_begin/disp_begin of the first are the initial state; the rest are
  // filled by integration.
  explicit TableMotion(std::vector<MotionSegment> segments);

  double acceleration(double t, Side side = Side::kRight) const override;
  double velocity(double t) const override;
  double displacement(double t) const override;
  double jerk(double t, Side side = Side::kRight) const override;
  double next_breakpoint(double t) const override;
  MotionSample Evaluate(double t, Side side) const override;
  // The same four values written where the caller keeps them: a MotionSample returned through
  // memory is read back in 16-byte words, which the callee's 8-byte stores cannot forward (a stall
  // at each of the native solver's table samples).
  void EvaluateInto(double t, Side side, double* acc_out, double* vel_out, double* disp_out, double* jerk_out) const;

  const std::vector<MotionSegment>& segments() const { return segments_; }
  // Index of the segment holding t (the last one for t at or past its end; -1 before the start).
  // At a boundary between two segments, kRight gives the later one and kLeft the earlier.
  int segment_index(double t, Side side = Side::kRight) const;
  double end_time() const { return segments_.empty() ? 0.0 : segments_.back().t_end; }

  // The segment's state evaluated at t (t may lie outside it: it extrapolates).
  static double SegmentAcceleration(const MotionSegment& segment, double t);
  static double SegmentVelocity(const MotionSegment& segment, double t);
  static double SegmentDisplacement(const MotionSegment& segment, double t);
  static double SegmentJerk(const MotionSegment& segment, double t);

 private:
  std::vector<MotionSegment> segments_;
  double uniform_dt_ = 0.0;  // > 0 when all segments share one length from t = 0 (records)
};

}  // namespace slidelab
