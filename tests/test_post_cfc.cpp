// CFC filter (post/cfc_filter.*, physics-digest §7.1): gain in the SAE J211-1 corridor,
// zero phase, step response against the closed form of the phaseless 4-pole Butterworth,
// padding without end transient, resampling, and bad input.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "post/cfc_filter.hpp"
#include "error_of.hpp"

namespace hbm {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<double> samples(std::size_t n, double dt, auto f) {
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) y[i] = f(static_cast<double>(i) * dt);
  return y;
}

// Least-squares fit y ≈ a sin(ωt) + b cos(ωt) over samples [i0, i1): amplitude and phase.
struct Fit {
  double amplitude, phase;
};
Fit fit_sine(const std::vector<double>& y, double dt, double f, std::size_t i0, std::size_t i1) {
  double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0;
  for (std::size_t i = i0; i < i1; ++i) {
    const double t = static_cast<double>(i) * dt, s = std::sin(2 * kPi * f * t), c = std::cos(2 * kPi * f * t);
    ss += s * s;
    sc += s * c;
    cc += c * c;
    ys += y[i] * s;
    yc += y[i] * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
  return {std::hypot(a, b), std::atan2(b, a)};
}

double db(double gain) { return 20 * std::log10(gain); }

// Gain of the phaseless filter from the bilinear-transform design, written out here
// independently of cfc_gain(): |H|² of one 2-pole Butterworth section at the digital
// frequency f is 1/(1 + (tan(π f T)/tan(ωd T/2))^4); forward + backward applies it once as amplitude.
double bilinear_gain(double cfc, double factor, double dt, double f) {
  const double r = std::tan(kPi * f * dt) / std::tan(2 * kPi * cfc * factor * dt / 2);
  return 1 / (1 + std::pow(r, 4));
}

struct GainCase {
  int cfc;
  CfcStandard standard;
  double factor;
};

TEST(PostCfc, GainAtClassFrequenciesInJ211Corridor) {
  const double dt = 1e-4;  // 10 kHz: the digest's crash sampling, exactly 10 x CFC 1000
  for (const GainCase gc :
       {GainCase{60, CfcStandard::sae_j211, 2.0775}, GainCase{180, CfcStandard::sae_j211, 2.0775},
        GainCase{600, CfcStandard::sae_j211, 2.0775}, GainCase{1000, CfcStandard::sae_j211, 2.0775},
        GainCase{60, CfcStandard::iso_6487, 1.25 / 0.6}, GainCase{1000, CfcStandard::iso_6487, 1.25 / 0.6}}) {
    // F_H = CFC and F_N = 1.65 CFC; J211-1 corridor at F_H +0.5/-1 dB, at F_N +0.5/-4 dB [M].
    for (const double mult : {1.0, 1.65}) {
      const double f = mult * gc.cfc;
      const std::size_t n = 6000;  // 0.6 s: >= 36 periods of the lowest frequency
      const auto x = samples(n, dt, [&](double t) { return std::sin(2 * kPi * f * t); });
      const auto y = cfc_filter(x, dt, gc.cfc, gc.standard);
      const Fit fit = fit_sine(y, dt, f, 2000, 4000);  // middle third: 200 ms from either end
      const double g = db(fit.amplitude);
      SCOPED_TRACE(testing::Message() << "CFC " << gc.cfc << " f " << f << " Hz: " << g << " dB");
      EXPECT_LE(g, 0.5);
      EXPECT_GE(g, mult == 1.0 ? -1.0 : -4.0);
      // Against the design response: 1e-9 relative. The middle is 200 ms (>= 100 decay times
      // of CFC 60) from the ends, so only round-off separates it from the steady state.
      EXPECT_NEAR(fit.amplitude, bilinear_gain(gc.cfc, gc.factor, dt, f), 1e-9);
      EXPECT_NEAR(fit.amplitude, cfc_gain(gc.cfc, dt, f, gc.standard), 1e-9);
      // Zero phase: forward + backward cancels the section's phase exactly in steady state;
      // 1e-9 rad is round-off.
      EXPECT_NEAR(fit.phase, 0.0, 1e-9);
      std::printf("  measured: CFC %4d %s f = %6.0f Hz gain %+.4f dB, |gain - design| %.1e, phase %.1e rad\n", gc.cfc,
                  gc.standard == CfcStandard::sae_j211 ? "J211" : "6487", f, g,
                  std::abs(fit.amplitude - bilinear_gain(gc.cfc, gc.factor, dt, f)), fit.phase);
    }
  }
}

TEST(PostCfc, SaeAndIsoConstantsDiffer) {
  // ISO 6487's ωd is 0.28 % higher (2.0833 vs 2.0775), so it passes slightly more at F_N.
  EXPECT_GT(cfc_gain(180, 1e-4, 297, CfcStandard::iso_6487), cfc_gain(180, 1e-4, 297, CfcStandard::sae_j211));
  EXPECT_NEAR(cfc_design_omega(60, CfcStandard::sae_j211), 2 * kPi * 60 * 2.0775, 1e-9);
  EXPECT_NEAR(cfc_design_omega(60, CfcStandard::iso_6487), 2 * kPi * 60 * 1.25 / 0.6, 1e-9);
}

TEST(PostCfc, SymmetricPulseStaysSymmetric) {
  const double dt = 1e-4;
  const std::size_t n = 2001;  // centre sample 1000 at t = 0.1 s
  const auto x = samples(n, dt, [](double t) { return std::exp(-std::pow((t - 0.1) / 0.004, 2)); });
  for (int cfc : {60, 180, 600, 1000}) {
    const auto y = cfc_filter(x, dt, cfc);
    double asym = 0, peak = 0;
    std::size_t ipeak = 0;
    for (std::size_t i = 0; i < n; ++i) {
      asym = std::max(asym, std::abs(y[i] - y[n - 1 - i]));
      if (y[i] > peak) peak = y[i], ipeak = i;
    }
    // The pulse is 0 to 1e-300 at both ends, so the start-up sees zeros and the
    // phaseless filter is exactly symmetric: only round-off (1e-12 of the peak) remains.
    EXPECT_LT(asym, 1e-12 * peak) << "CFC " << cfc;
    std::printf("  measured: CFC %4d pulse asymmetry %.1e of peak %.4f\n", cfc, asym / peak, peak);
    EXPECT_EQ(ipeak, 1000u) << "CFC " << cfc << ": the peak moved";
  }
}

TEST(PostCfc, StepResponseMatchesPhaselessButterworth) {
  // Zero-phase response |H|² = 1/(1 + (ω/ωd)^4) has the impulse response
  // h = ωd/(2√2) e^{-u}(cos u + sin u), u = ωd|t|/√2, and the step response
  // s(t) = 1 - e^{-u} cos(u)/2 for t >= 0, e^{-u} cos(u)/2 for t < 0 (derived by hand,
  // docs/theory/injury-criteria.md): s(0) = 1/2, overshoot 3.35 % at u = 3π/4.
  const double dt = 1e-5;  // 100 kHz: ωd dt/2 = 0.004 for CFC 60, bilinear warping 5e-6
  const int cfc = 60;
  const double wd = cfc_design_omega(cfc);
  const std::size_t n = 10001, i0 = 5000;  // step at the middle sample (t = 0 there)
  std::vector<double> x(n, 0.0);
  for (std::size_t i = i0; i < n; ++i) x[i] = 1.0;
  x[i0] = 0.5;  // midpoint value at the jump: the sampled step has no half-sample offset
  const auto y = cfc_filter(x, dt, cfc);
  double worst = 0, overshoot = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = (static_cast<double>(i) - static_cast<double>(i0)) * dt;
    const double u = wd * std::abs(t) / std::numbers::sqrt2;
    const double s = t >= 0 ? 1 - std::exp(-u) * std::cos(u) / 2 : std::exp(-u) * std::cos(u) / 2;
    worst = std::max(worst, std::abs(y[i] - s));
    overshoot = std::max(overshoot, y[i] - 1);
  }
  // 1e-4 of the step: the digital filter differs from the analog prototype by
  // O((ωd dt)²) = 6e-5 at this rate.
  EXPECT_LT(worst, 1e-4) << "max |filtered - closed form| " << worst;
  std::printf("  measured: step max |filtered - closed form| %.2e, overshoot %.5f\n", worst, overshoot);
  const double overshoot_closed = std::exp(-3 * kPi / 4) * std::cos(kPi / 4) / 2;  // 0.0335
  EXPECT_NEAR(overshoot, overshoot_closed, 1e-4);
  EXPECT_NEAR(y[i0], 0.5, 1e-12);  // zero phase: the filtered step passes 1/2 at the jump
}

TEST(PostCfc, PaddingLeavesNoEndTransient) {
  // Offset + ramp + slow sine, non-zero with non-zero curvature at both ends, CFC 60 at
  // 10 kHz. The ramp is continued exactly by the point reflection and passed exactly (DC
  // gain 1, zero phase); the 8 Hz sine passes with gain 1 - (8/124.6)^4 = 1 - 2e-5. The
  // reflection flips the curvature at each end, which the filter answers with an error of
  // order |y''|/ωd² = 0.2 (2π 8)² sin(1) / 783² = 7e-4: the bound is 1e-3 at both ends,
  // i.e. the end error is of the size of the signal's own curvature term, not a start-up
  // transient (without padding it would be of order 1, the first value).
  const double dt = 1e-4;
  const std::size_t n = 2501;
  const auto x = samples(n, dt, [](double t) { return 1 + 50 * t + 0.2 * std::sin(2 * kPi * 8 * t + 1); });
  const auto y = cfc_filter(x, dt, 60);
  double start = 0, end = 0;
  for (std::size_t i = 0; i < 200; ++i) {
    start = std::max(start, std::abs(y[i] - x[i]));
    end = std::max(end, std::abs(y[n - 1 - i] - x[n - 1 - i]));
  }
  EXPECT_LT(start, 1e-3) << "start error " << start;  // the curvature flip estimate above
  EXPECT_LT(end, 1e-3) << "end error " << end;
  std::printf("  measured: end error start %.2e, end %.2e (signal range 13.5)\n", start, end);
  // A constant passes unchanged, ends included: the start-up value (mean of the first
  // padded samples) is the constant itself.
  const auto c = cfc_filter(std::vector<double>(n, 3.0), dt, 60);
  for (double v : c) EXPECT_NEAR(v, 3.0, 1e-12);  // round-off of 1 = a0 + a1 + a2 + b1 + b2
}

TEST(PostCfc, PaddingLength) {
  // max(100 samples, 10 ms, 10 decay times √2/ωd): CFC 60 at 10 kHz -> 10 √2 / 783 s = 181 samples.
  EXPECT_EQ(cfc_padding(60, 1e-4, 100000), 181u);
  EXPECT_EQ(cfc_padding(1000, 1e-4, 100000), 100u);   // 10 ms = 100 samples; decay 11 samples
  EXPECT_EQ(cfc_padding(1000, 1e-5, 100000), 1000u);  // 10 ms at 100 kHz
  EXPECT_EQ(cfc_padding(60, 1e-4, 50), 49u);          // capped by the record: a reflection needs n - 1 samples
}

TEST(PostCfc, FilterOnTimeAxis) {
  const double dt = 1e-4;
  const auto t = samples(1000, dt, [](double s) { return 0.02 + s; });
  const auto x = samples(1000, dt, [](double s) { return std::sin(2 * kPi * 20 * s); });
  const auto a = cfc_filter(t, x, 180);
  const auto b = cfc_filter(x, dt, 180);
  ASSERT_EQ(a.size(), b.size());
  // Same step recovered from t to ~1e-16 relative: the outputs agree to round-off.
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-10);
}

TEST(PostCfc, ResampleUniformIsLinearInterpolation) {
  const std::vector<double> t{0.0, 0.001, 0.0035, 0.004, 0.0101};
  std::vector<double> y;
  for (double s : t) y.push_back(2 + 300 * s);  // a line is reproduced exactly by linear interpolation
  const UniformSeries u = resample_uniform(t, y, 0.0005);
  ASSERT_EQ(u.t.size(), 21u);  // 0 .. 0.0100 (0.0101 is not on the grid)
  for (std::size_t i = 0; i < u.t.size(); ++i) {
    EXPECT_NEAR(u.t[i], 0.0005 * static_cast<double>(i), 1e-15);
    EXPECT_NEAR(u.y[i], 2 + 300 * u.t[i], 1e-12);
  }
  // A kinked curve: value at 0.002 lies on the segment 0.001 - 0.0035.
  const std::vector<double> k{0, 1, 0, 0, 0};
  const UniformSeries v = resample_uniform(t, k, 0.0005);
  EXPECT_NEAR(v.y[4], 1 - (0.002 - 0.001) / 0.0025, 1e-12);
}

using test::error_of;

TEST(PostCfc, BadInputIsNamed) {
  const std::vector<double> x(100, 1.0);
  EXPECT_NE(error_of([&] { cfc_filter(x, 1e-4, 100); }).find("unknown filter class CFC 100"), std::string::npos);
  EXPECT_NE(error_of([&] { cfc_from_letter('E'); }).find("unknown filter class letter 'E'"), std::string::npos);
  EXPECT_NE(error_of([&] { cfc_filter(std::vector<double>{}, 1e-4, 60); }).find("empty"), std::string::npos);
  const std::string coarse = error_of([&] { cfc_filter(x, 2e-4, 1000); });  // 5 kHz < 10 kHz
  EXPECT_NE(coarse.find("too coarse"), std::string::npos) << coarse;
  EXPECT_NE(coarse.find("10 x CFC"), std::string::npos) << coarse;
  std::vector<double> t(100);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = 1e-4 * static_cast<double>(i);
  auto back = t;
  back[50] = back[48];
  EXPECT_NE(error_of([&] { cfc_filter(back, x, 60); }).find("not strictly increasing at sample 50"), std::string::npos);
  auto uneven = t;
  uneven[50] += 0.5e-4;
  EXPECT_NE(error_of([&] { cfc_filter(uneven, x, 60); }).find("not uniform"), std::string::npos);
  EXPECT_NE(error_of([&] { cfc_filter(std::vector<double>(99, 0.0), x, 60); }).find("mismatched lengths"),
            std::string::npos);
  EXPECT_NE(error_of([&] { resample_uniform(back, x, 1e-4); }).find("not strictly increasing"), std::string::npos);
  EXPECT_NE(error_of([&] { resample_uniform(t, x, 0.0); }).find("must be positive"), std::string::npos);
}

}  // namespace
}  // namespace hbm
