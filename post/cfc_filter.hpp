#pragma once
// Channel frequency class (CFC) filtering of crash test / simulation histories
// (SAE J211-1, ISO 6487) and resampling of uneven histories onto a uniform time
// axis. Formulas: shared/reference/physics-digest.md §7.1; docs/theory/injury-criteria.md.
// Pure functions on spans of doubles: no solver dependency.

#include <span>
#include <string_view>
#include <vector>

namespace hbm {

/// Which design constant turns the class into the filter's corner: SAE J211-1
/// (ωd = 2π·CFC·2.0775) or ISO 6487 / pyisomme (ωd = 2π·CFC·1.25/0.6).
enum class CfcStandard { sae_j211, iso_6487 };

/// One two-pole Butterworth section y[i] = a0 x[i] + a1 x[i-1] + a2 x[i-2] + b1 y[i-1] + b2 y[i-2].
struct CfcCoefficients {
  double a0 = 0, a1 = 0, a2 = 0, b1 = 0, b2 = 0;
};

/// The class, checked: 60, 180, 600 or 1000, else std::invalid_argument naming it.
int checked_cfc_class(int cfc);
/// Filter class letter (ISO 6487 / ISO-MME channel codes) A/B/C/D -> CFC 1000/600/180/60.
int cfc_from_letter(char letter);
/// Design angular frequency ωd (rad/s) of the class under the chosen standard.
double cfc_design_omega(int cfc, CfcStandard standard = CfcStandard::sae_j211);
/// Lowest sample rate (Hz) accepted for a class: 10 x CFC (see cfc_filter.cpp).
double cfc_min_sample_rate(int cfc);
/// Coefficients of the section for a sampling interval dt (s); checks the class and the rate.
CfcCoefficients cfc_coefficients(int cfc, double dt, CfcStandard standard = CfcStandard::sae_j211);
/// Number of point-reflected samples added at each end of a record of n samples.
std::size_t cfc_padding(int cfc, double dt, std::size_t n, CfcStandard standard = CfcStandard::sae_j211);
/// Amplitude gain of the phaseless (forward + backward) filter at frequency f (Hz):
/// 1 / (1 + (tan(π f dt) / tan(ωd dt / 2))^4), the bilinear-transform response squared.
double cfc_gain(int cfc, double dt, double f, CfcStandard standard = CfcStandard::sae_j211);

/// Phaseless CFC filter of samples y taken every dt seconds (padding and start-up as
/// in the digest §7.1). Throws std::invalid_argument for an empty record, dt <= 0,
/// an unknown class or a sample rate below cfc_min_sample_rate.
std::vector<double> cfc_filter(std::span<const double> y, double dt, int cfc,
                               CfcStandard standard = CfcStandard::sae_j211);
/// Same on a time axis t, which must be strictly increasing and uniform (within
/// 0.1 % of the mean step; else resample_uniform first).
std::vector<double> cfc_filter(std::span<const double> t, std::span<const double> y, int cfc,
                               CfcStandard standard = CfcStandard::sae_j211);

/// A history on a uniform time axis.
struct UniformSeries {
  std::vector<double> t, y;
  double dt = 0;
};

/// Linear interpolation of (t, y) onto t0, t0 + dt, ... up to the last time
/// (included when it lies on the grid to 1e-9 of dt). t strictly increasing.
UniformSeries resample_uniform(std::span<const double> t, std::span<const double> y, double dt);

/// Shared input checks (what names the channel in the message):
/// t non-empty and strictly increasing; y the same length as t.
void require_time_axis(std::span<const double> t, std::string_view what);
void require_same_length(std::span<const double> a, std::span<const double> b, std::string_view what_a,
                         std::string_view what_b);
/// Mean step of a strictly increasing axis, which must be uniform within rel_tol.
double uniform_step(std::span<const double> t, std::string_view what, double rel_tol = 1e-3);

}  // namespace hbm
