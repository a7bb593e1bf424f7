#pragma once
// The table as the native solver reads it: each step asks for the table at the same few times
// several times over, so the last few samples and the last breakpoint looked up are kept. The
// cache is the sampler's own state (one sampler per run), not hidden in const reads.

#include <array>

#include "core/model/table_motion.h"

namespace slidelab {

// The table at one time, evaluated once.
struct TableSample {
  double t = -1.0;  // s
  Side side = Side::kRight;
  double a = 0.0, v = 0.0, u = 0.0, jerk = 0.0;  // m/s^2, m/s, m, m/s^3
};

class TableSampler {
 public:
  explicit TableSampler(const Motion& table) : table_(table), segmented_(dynamic_cast<const TableMotion*>(&table)) {}

  const Motion& motion() const { return table_; }

  // The sample at t from `side`; valid until four other samples have been asked for.
  const TableSample& At(double t, Side side) {
    for (const auto& sample : memo_) {
      if (sample.t == t && sample.side == side) return sample;
    }
    TableSample& sample = memo_[next_];
    next_ = (next_ + 1) % static_cast<int>(memo_.size());
    sample.t = t;
    sample.side = side;
    if (segmented_) {
      segmented_->EvaluateInto(t, side, &sample.a, &sample.v, &sample.u, &sample.jerk);
      return sample;
    }
    const MotionSample m = table_.Evaluate(t, side);
    sample.a = m.acceleration;
    sample.v = m.velocity;
    sample.u = m.displacement;
    sample.jerk = m.jerk;
    return sample;
  }

  // The table's first breakpoint after t (s).
  double NextBreakpoint(double t) {
    if (t != breakpoint_from_) {
      breakpoint_from_ = t;
      breakpoint_ = table_.next_breakpoint(t);
    }
    return breakpoint_;
  }

 private:
  const Motion& table_;
  const TableMotion* segmented_;  // the same table when it is a TableMotion (evaluated in place), else null
  std::array<TableSample, 4> memo_;
  int next_ = 0;
  double breakpoint_from_ = -1.0, breakpoint_ = 0.0;  // s
};

}  // namespace slidelab
