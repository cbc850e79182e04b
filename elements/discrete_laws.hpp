#pragma once
// Force laws of discrete (spring/damper) elements: *MAT_SPRING_ELASTIC (S01),
// *MAT_DAMPER_VISCOUS (S02), *MAT_SPRING_NONLINEAR_ELASTIC (S04) and the
// elastic form of *MAT_SPRING_GENERAL_NONLINEAR (S06). F is the axial force
// (tension positive) from the deflection dl = l - l0 + OFFSET and its rate.
// LS-DYNA Keyword User's Manual Vol. II, *MAT_S01-S06.

#include <algorithm>
#include <cmath>
#include <variant>
#include <vector>

#include "solver/model.hpp"

namespace hbm {

/// A force-deflection curve extrapolated with its end slopes on both sides
/// (LS-DYNA extrapolates discrete-element curves linearly).
class SpringCurve {
 public:
  SpringCurve() = default;
  explicit SpringCurve(const Curve& c) : x_(c.x), y_(c.y) {
    for (std::size_t i = 0; i + 1 < x_.size(); ++i)
      max_slope_ = std::max(max_slope_, std::abs((y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i])));
  }
  double operator()(double t) const {
    const std::size_t n = x_.size();
    if (n == 1) return y_[0];
    std::size_t i = static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), t) - x_.begin());
    i = std::clamp<std::size_t>(i, 1, n - 1) - 1;  // segment [i, i+1], end segments extended
    return y_[i] + (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]) * (t - x_[i]);
  }
  /// Largest |slope| (the stiffness bound for the stable step).
  double max_slope() const { return max_slope_; }

 private:
  std::vector<double> x_, y_;
  double max_slope_ = 0.0;
};

/// S01: F = K dl.
struct SpringElastic {
  double k = 0;
  double force(double dl, double /*rate*/) const { return k * dl; }
  double stiffness() const { return k; }
  double damping() const { return 0.0; }
};

/// S02: F = DC dl/dt.
struct DamperViscous {
  double c = 0;
  double force(double /*dl*/, double rate) const { return c * rate; }
  double stiffness() const { return 0.0; }
  double damping() const { return c; }
};

/// S04: F = LCD(dl), times LCR(dl/dt) when given; S06 without hysteresis.
struct SpringNonlinearElastic {
  SpringCurve f;
  SpringCurve rate_factor;
  bool has_rate = false;
  double force(double dl, double rate) const { return has_rate ? f(dl) * rate_factor(rate) : f(dl); }
  double stiffness() const { return f.max_slope(); }
  double damping() const { return 0.0; }
};

using DiscreteLaw = std::variant<SpringElastic, DamperViscous, SpringNonlinearElastic>;

}  // namespace hbm
