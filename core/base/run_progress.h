#pragma once
// How far an engine's run has got, for whoever shows it (the cli's progress line): the engines call
// At(simulated time) as they go, as often as every step, since all it costs is one comparison; the
// callback hears of it at most about a thousand times a run. A default RunProgress reports nothing.

#include <functional>
#include <limits>

namespace slidelab {

class RunProgress {
 public:
  using Callback = std::function<void(double time_s, double duration_s)>;

  RunProgress() = default;
  // `duration_s`: the simulated time the whole run covers (the excitation and its tail).
  RunProgress(Callback callback, double duration_s);

  void At(double time_s) {
    if (time_s >= next_) Report(time_s);
  }
  // A run made of passes over the whole duration (decoupled: the body, then the block): pass
  // `index` of `count` reports as the `index`-th `count`-th of the duration.
  void BeginPass(int index, int count);

 private:
  void Report(double time_s);

  Callback callback_;
  double duration_ = 0.0;
  double next_ = std::numeric_limits<double>::infinity();  // time of the next report, this pass's
  double pass_start_ = 0.0;
  double pass_share_ = 1.0;
};

}  // namespace slidelab
