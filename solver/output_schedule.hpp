#pragma once
// When to write: at t = 0, then each time a multiple of the interval is
// reached, and at the end. Interval 0 means first and last only.

#include <cmath>

namespace hbm {

class OutputSchedule {
 public:
  explicit OutputSchedule(double interval) : interval_(interval) {}
  /// True when an output is due at time t (call once per cycle, in order).
  bool due(double t) {
    if (interval_ <= 0.0) return false;
    // Relative slack of 1e-9 intervals so that rounding of t does not skip a state.
    if (t + 1e-9 * interval_ < next_) return false;
    while (next_ <= t + 1e-9 * interval_) next_ += interval_;
    return true;
  }
  void start_after(double t0) { next_ = t0 + interval_; }
  /// Whether due(t) would return true (does not advance).
  bool would_be_due(double t) const { return interval_ > 0.0 && t + 1e-9 * interval_ >= next_; }

 private:
  double interval_;
  double next_ = 0.0;
};

}  // namespace hbm
