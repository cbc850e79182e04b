// CFC filter (SAE J211-1 / ISO 6487): physics-digest §7.1.
#include "post/cfc_filter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hbm {

int checked_cfc_class(int cfc) {
  if (cfc == 60 || cfc == 180 || cfc == 600 || cfc == 1000) return cfc;
  throw std::invalid_argument(fmt::format("unknown filter class CFC {} (known: 60, 180, 600, 1000)", cfc));
}

int cfc_from_letter(char letter) {
  switch (letter) {  // ISO-MME filter class letters (digest §7.1, pyisomme channel.py)
    case 'A':
      return 1000;
    case 'B':
      return 600;
    case 'C':
      return 180;
    case 'D':
      return 60;
    default:
      throw std::invalid_argument(fmt::format("unknown filter class letter '{}' (known: A B C D)", letter));
  }
}

double cfc_design_omega(int cfc, CfcStandard standard) {
  // §7.1: SAE J211-1 uses ωd = 2π·CFC·2.0775; ISO 6487 (as coded in pyisomme) 2π·CFC·1.25/0.6.
  const double factor = standard == CfcStandard::sae_j211 ? 2.0775 : 1.25 / 0.6;
  return 2.0 * std::numbers::pi * checked_cfc_class(cfc) * factor;
}

// Sampling rule: at least 10 samples per period of the class frequency (1/dt >= 10 CFC),
// the usual J211 recommendation read from memory [M] and consistent with the digest's
// "sample at >= 10 kHz for crash data" for CFC 1000. The hard limit of the bilinear
// design is ωd dt < π (1/dt > 4.2 CFC), where tan(ωd dt/2) changes sign.
double cfc_min_sample_rate(int cfc) { return 10.0 * checked_cfc_class(cfc); }

CfcCoefficients cfc_coefficients(int cfc, double dt, CfcStandard standard) {
  if (!(dt > 0) || !std::isfinite(dt))
    throw std::invalid_argument(fmt::format("CFC {} filter: sampling interval {} s must be positive", cfc, dt));
  const double rate = 1.0 / dt;
  if (rate < cfc_min_sample_rate(cfc) * (1 - 1e-9))
    throw std::invalid_argument(fmt::format(
        "CFC {} filter: sample rate {:.6g} Hz is too coarse (need at least 10 x CFC = {:.6g} Hz; dt <= {:.6g} s)", cfc,
        rate, cfc_min_sample_rate(cfc), 1.0 / cfc_min_sample_rate(cfc)));
  // §7.1 coefficients: ωa = tan(ωd T/2), D = 1 + √2 ωa + ωa².
  const double wa = std::tan(cfc_design_omega(cfc, standard) * dt / 2.0);
  const double d = 1.0 + std::numbers::sqrt2 * wa + wa * wa;
  CfcCoefficients c;
  c.a0 = wa * wa / d;
  c.a1 = 2.0 * c.a0;
  c.a2 = c.a0;
  c.b1 = -2.0 * (wa * wa - 1.0) / d;
  c.b2 = (-1.0 + std::numbers::sqrt2 * wa - wa * wa) / d;
  return c;
}

std::size_t cfc_padding(int cfc, double dt, std::size_t n, CfcStandard standard) {
  // §7.1 pads with >= 100 point-reflected samples. pyisomme means 10 ms of data (its
  // "0.01 * sampling interval" reads as 0.01 s / dt); we take the largest of 100 samples,
  // 10 ms and 10 decay times of the section (τ = 1/(ζ ωd), ζ = 1/√2: 18 ms for CFC 60),
  // so the start-up transient has decayed by e^-10 before the first real sample.
  const double tau = std::numbers::sqrt2 / cfc_design_omega(cfc, standard);
  const double want = std::max({100.0, std::ceil(0.010 / dt - 1e-9), std::ceil(10.0 * tau / dt - 1e-9)});
  const std::size_t pad = static_cast<std::size_t>(want);
  return n == 0 ? 0 : std::min(pad, n - 1);  // a point reflection needs that many samples after the first
}

double cfc_gain(int cfc, double dt, double f, CfcStandard standard) {
  const double wa = std::tan(cfc_design_omega(cfc, standard) * dt / 2.0);
  const double r = std::tan(std::numbers::pi * f * dt) / wa;
  return 1.0 / (1.0 + r * r * r * r);  // |H|² of one section = 1/(1+r⁴); forward+backward squares |H|
}

namespace {

// One pass of the section over x (in place, forward), started as in §7.1: the first
// two outputs are the mean of the first (up to) 10 inputs.
void section_pass(std::vector<double>& x, const CfcCoefficients& c) {
  const std::size_t n = x.size();
  const std::size_t m = std::min<std::size_t>(10, n);
  double y0 = 0;
  for (std::size_t i = 0; i < m; ++i) y0 += x[i];
  y0 /= static_cast<double>(m);
  if (n < 3) {
    std::fill(x.begin(), x.end(), y0);
    return;
  }
  double x2 = x[0], x1 = x[1];  // inputs i-2, i-1
  double y2 = y0, y1 = y0;      // outputs i-2, i-1
  x[0] = y0;
  x[1] = y0;
  for (std::size_t i = 2; i < n; ++i) {
    const double xi = x[i];
    const double yi = c.a0 * xi + c.a1 * x1 + c.a2 * x2 + c.b1 * y1 + c.b2 * y2;
    x2 = x1;
    x1 = xi;
    y2 = y1;
    y1 = yi;
    x[i] = yi;
  }
}

}  // namespace

std::vector<double> cfc_filter(std::span<const double> y, double dt, int cfc, CfcStandard standard) {
  if (y.empty()) throw std::invalid_argument(fmt::format("CFC {} filter: empty history", cfc));
  const CfcCoefficients c = cfc_coefficients(cfc, dt, standard);
  const std::size_t n = y.size();
  const std::size_t pad = cfc_padding(cfc, dt, n, standard);
  // Point reflection about both end samples (§7.1): 2 y0 - y_i before, 2 y_N - y_{N-i} after.
  std::vector<double> w(n + 2 * pad);
  for (std::size_t i = 0; i < pad; ++i) {
    w[pad - 1 - i] = 2.0 * y[0] - y[i + 1];
    w[pad + n + i] = 2.0 * y[n - 1] - y[n - 2 - i];
  }
  std::copy(y.begin(), y.end(), w.begin() + static_cast<std::ptrdiff_t>(pad));
  section_pass(w, c);  // forward
  std::reverse(w.begin(), w.end());
  section_pass(w, c);  // backward (same start-up from the far end)
  std::reverse(w.begin(), w.end());
  return {w.begin() + static_cast<std::ptrdiff_t>(pad), w.begin() + static_cast<std::ptrdiff_t>(pad + n)};
}

std::vector<double> cfc_filter(std::span<const double> t, std::span<const double> y, int cfc, CfcStandard standard) {
  require_same_length(t, y, "time", fmt::format("CFC {} filter input", cfc));
  checked_cfc_class(cfc);
  if (t.size() == 1) return {y[0]};
  return cfc_filter(y, uniform_step(t, fmt::format("CFC {} filter input", cfc)), cfc, standard);
}

void require_time_axis(std::span<const double> t, std::string_view what) {
  if (t.empty()) throw std::invalid_argument(fmt::format("{}: empty history", what));
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) throw std::invalid_argument(fmt::format("{}: time[{}] is not finite", what, i));
    if (i > 0 && !(t[i] > t[i - 1]))
      throw std::invalid_argument(
          fmt::format("{}: time is not strictly increasing at sample {} ({} after {})", what, i, t[i], t[i - 1]));
  }
}

void require_same_length(std::span<const double> a, std::span<const double> b, std::string_view what_a,
                         std::string_view what_b) {
  if (a.size() != b.size())
    throw std::invalid_argument(
        fmt::format("mismatched lengths: {} has {} samples, {} has {}", what_a, a.size(), what_b, b.size()));
}

double uniform_step(std::span<const double> t, std::string_view what, double rel_tol) {
  require_time_axis(t, what);
  if (t.size() < 2) throw std::invalid_argument(fmt::format("{}: needs at least 2 samples for a time step", what));
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double h = t[i] - t[i - 1];
    if (std::abs(h - dt) > rel_tol * dt)
      throw std::invalid_argument(fmt::format(
          "{}: time step is not uniform at sample {} ({} s vs mean {} s); use resample_uniform first", what, i, h, dt));
  }
  return dt;
}

UniformSeries resample_uniform(std::span<const double> t, std::span<const double> y, double dt) {
  require_same_length(t, y, "time", "values");
  require_time_axis(t, "resample_uniform");
  if (!(dt > 0) || !std::isfinite(dt))
    throw std::invalid_argument(fmt::format("resample_uniform: step {} s must be positive", dt));
  UniformSeries out;
  out.dt = dt;
  const double span = t.back() - t.front();
  const auto steps = static_cast<std::size_t>(std::floor(span / dt + 1e-9));
  out.t.resize(steps + 1);
  out.y.resize(steps + 1);
  std::size_t k = 0;  // segment [t[k], t[k+1]] holding the current time
  for (std::size_t i = 0; i <= steps; ++i) {
    const double ti = std::min(t.front() + static_cast<double>(i) * dt, t.back());
    while (k + 2 < t.size() && t[k + 1] < ti) ++k;
    out.t[i] = t.front() + static_cast<double>(i) * dt;
    if (t.size() == 1) {
      out.y[i] = y[0];
      continue;
    }
    const double s = (ti - t[k]) / (t[k + 1] - t[k]);
    out.y[i] = y[k] + s * (y[k + 1] - y[k]);
  }
  return out;
}

}  // namespace hbm
