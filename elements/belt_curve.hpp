#pragma once
// The force curves of seat belts (elements/seatbelt.hpp) and of their
// retractors and pretensioners (solver/belts.hpp); also read at resolution for
// the longitudinal modulus of 2D belts (decks/resolve_belts.cpp).

#include <algorithm>
#include <cstddef>
#include <vector>

namespace hbm {

/// A non-decreasing piecewise-linear force curve: linear extrapolation beyond
/// the last point (the last segment's slope), 0 below the first abscissa and
/// for a non-positive argument (no compression).
struct BeltCurve {
  std::vector<double> x, y;
  bool empty() const { return x.empty(); }
  double operator()(double t) const {
    if (t <= 0.0 || x.empty()) return 0.0;
    if (t <= x.front())
      return x.front() > 0.0 ? y.front() * t / x.front() : y.front();  // from (0, 0) to the first point
    const std::size_t n = x.size();
    if (t >= x[n - 1]) return n < 2 ? y[n - 1] : y[n - 1] + slope_at(n - 1) * (t - x[n - 1]);
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), t) - x.begin());
    const double dx = x[i] - x[i - 1];
    return dx > 0.0 ? y[i - 1] + (y[i] - y[i - 1]) * (t - x[i - 1]) / dx : y[i];
  }
  /// The smallest t > 0 with f(t) >= F (the curve's last abscissa-extrapolation beyond its end).
  double inverse(double F) const {
    if (x.empty() || F <= 0.0) return 0.0;
    const double x0 = std::max(x.front(), 0.0);
    if (F <= y.front()) return x.front() > 0.0 && y.front() > 0.0 ? x.front() * F / y.front() : x0;
    for (std::size_t i = 1; i < x.size(); ++i)
      if (y[i] >= F)
        return y[i] > y[i - 1] ? x[i - 1] + (x[i] - x[i - 1]) * (F - y[i - 1]) / (y[i] - y[i - 1]) : x[i - 1];
    const double s = x.size() < 2 ? 0.0 : slope_at(x.size() - 1);
    return s > 0.0 ? x.back() + (F - y.back()) / s : x.back();
  }
  /// The largest slope dF/dx (the stiffness bound of the stable step).
  double max_slope() const {
    double s = x.size() == 1 && x[0] > 0.0 ? y[0] / x[0] : 0.0;
    if (!x.empty() && x.front() > 0.0) s = std::max(s, y.front() / x.front());
    for (std::size_t i = 1; i < x.size(); ++i) s = std::max(s, slope_at(i));
    return s;
  }

 private:
  double slope_at(std::size_t i) const {  // of the segment ending at point i
    const double dx = x[i] - x[i - 1];
    return dx > 0.0 ? (y[i] - y[i - 1]) / dx : 0.0;
  }
};

}  // namespace hbm
