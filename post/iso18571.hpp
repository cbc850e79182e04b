#pragma once
// ISO/TS 18571 objective rating of a comparison (CAE) curve against a reference
// (test) curve: corridor, phase, magnitude (DTW) and slope scores and their weighted
// total; plus a plain corridor check. Formulas and defaults:
// shared/reference/physics-digest.md §8.1; docs/theory/injury-criteria.md.

#include <span>
#include <string_view>
#include <vector>

namespace hbm {

/// Parameters (§8.1 defaults).
struct Iso18571Params {
  double a0 = 0.05;                               ///< inner corridor half-width / max|T|
  double b0 = 0.50;                               ///< outer corridor half-width / max|T|
  double kz = 2;                                  ///< corridor exponent
  double eps_p = 0.2;                             ///< largest shift as a fraction of N (1 - init_min)
  double kp = 1;                                  ///< phase exponent
  double eps_m = 0.5;                             ///< magnitude error giving score 0
  double km = 1;                                  ///< magnitude exponent
  double eps_s = 2.0;                             ///< slope error giving score 0
  double wz = 0.4, wp = 0.2, wm = 0.2, ws = 0.2;  ///< weights (sum 1)
  double dtw_band = 0.1;                          ///< Sakoe-Chiba radius as a fraction of the shifted length
};

/// Scores in [0, 1] and the errors behind them.
struct Iso18571Result {
  double total = 0;        ///< R = wz Z + wp E_P + wm E_M + ws E_S
  double corridor = 0;     ///< Z
  double phase = 0;        ///< E_P
  double magnitude = 0;    ///< E_M
  double slope = 0;        ///< E_S
  long shift = 0;          ///< n_ε in samples: > 0 when the comparison lags the reference
  double correlation = 0;  ///< Pearson correlation at that shift
  double eps_mag = 0, eps_slope = 0;
};

/// Rating of comparison vs reference sampled on the same uniform axis (step dt s; the
/// standard resamples to 10 kHz, see the overload below). At least 20 samples.
Iso18571Result iso18571_rate(std::span<const double> reference, std::span<const double> comparison, double dt,
                             const Iso18571Params& p = {});
/// Rating over [t_begin, t_end]: both curves (own time axes, strictly increasing,
/// covering the interval) are resampled linearly at dt (1e-4 s = 10 kHz by default).
Iso18571Result iso18571_rate(std::span<const double> t_ref, std::span<const double> reference,
                             std::span<const double> t_cae, std::span<const double> comparison, double t_begin,
                             double t_end, const Iso18571Params& p = {}, double dt = 1e-4);

/// Rating band of a total R ([M] in the digest): "excellent" R > 0.94, "good" > 0.80,
/// "fair" > 0.58, else "poor".
std::string_view iso18571_grade(double total);

/// Fraction of time a curve lies inside a corridor: between two bound curves (each on
/// its own time axis, either order), over the part of the curve's time range that both
/// bounds cover; samples weighted by their share of the time axis (trapezoid).
double corridor_fraction(std::span<const double> t, std::span<const double> y, std::span<const double> t_bound1,
                         std::span<const double> bound1, std::span<const double> t_bound2,
                         std::span<const double> bound2);

}  // namespace hbm
