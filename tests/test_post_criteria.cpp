// Injury criteria (post/injury_criteria.*, physics-digest §7.2-7.4) against closed forms,
// independent brute-force searches and hand-computed values.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "post/injury_criteria.hpp"
#include "error_of.hpp"

namespace hbm {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<double> axis(std::size_t n, double dt) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<double>(i) * dt;
  return t;
}

using test::error_of;

TEST(PostCriteria, Resultant) {
  const std::vector<double> x{3, 0, -1}, y{4, 0, 2}, z{12, 5, -2};
  const auto r = resultant(x, y, z);
  EXPECT_DOUBLE_EQ(r[0], 13.0);
  EXPECT_DOUBLE_EQ(r[1], 5.0);
  EXPECT_DOUBLE_EQ(r[2], 3.0);
}

// Half-sine a = A sin(π (t - s)/T) on [s, s + T]. For a window of width Δ centred on the
// pulse, ∫a = (2AT/π) sin(πΔ/2T), so HIC(Δ) = Δ^-1.5 (2AT/π)^2.5 sin^2.5(πΔ/2T); centring
// is optimal for a symmetric single peak, and HIC(Δ) rises up to Δ* where
// x cot x = 0.6 (x = πΔ*/2T, Δ* = 0.670 T), then falls.
double half_sine_hic(double A, double T, double width) {
  return std::pow(width, -1.5) * std::pow(2 * A * T / kPi, 2.5) * std::pow(std::sin(kPi * width / (2 * T)), 2.5);
}

TEST(PostCriteria, HicOfHalfSineMatchesClosedForm) {
  const double A = 80, T = 0.030, s = 0.010, dt = 1e-4;
  const auto t = axis(601, dt);
  std::vector<double> a(t.size(), 0.0);
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= s && t[i] <= s + T) a[i] = A * std::sin(kPi * (t[i] - s) / T);
  // x cot x = 0.6 by Newton (independent of the code under test).
  double x = 1.0;
  for (int it = 0; it < 50; ++it) {
    const double f = x / std::tan(x) - 0.6, df = 1 / std::tan(x) - x / std::pow(std::sin(x), 2);
    x -= f / df;
  }
  const double opt = 2 * T * x / kPi;  // 20.1 ms
  ASSERT_NEAR(opt / T, 0.670, 1e-3);
  // HIC15: 15 ms < Δ*, so the widest window, centred. HIC36: Δ* < 36 ms, the free optimum.
  const double hic15 = half_sine_hic(A, T, 0.015), hic36 = half_sine_hic(A, T, opt);
  const HicResult h15 = hic(t, a, kHic15Window), h36 = hic(t, a, kHic36Window);
  std::printf("  measured: HIC15 %.3f vs closed form %.3f (%.2e rel), window %.4f-%.4f s\n", h15.value, hic15,
              h15.value / hic15 - 1, h15.t1, h15.t2);
  std::printf("  measured: HIC36 %.3f vs closed form %.3f (%.2e rel), window %.4f s (closed form %.4f)\n", h36.value,
              hic36, h36.value / hic36 - 1, h36.t2 - h36.t1, opt);
  // Issue 9: within 0.5 %. (Expected error: trapezoid rule (π dt/T)²/12 = 1e-5 on the
  // integral, x2.5 in HIC, plus the window ends on samples, second order at the optimum.)
  EXPECT_NEAR(h15.value / hic15, 1.0, 5e-3);
  EXPECT_NEAR(h36.value / hic36, 1.0, 5e-3);
  EXPECT_NEAR(h15.t1, 0.0175, 0.5 * dt);  // centred on 25 ms
  EXPECT_NEAR(h15.t2, 0.0325, 0.5 * dt);
  EXPECT_NEAR(h36.t2 - h36.t1, opt, 1.5 * dt);  // the free optimum, to the nearest sample pair
  EXPECT_NEAR(0.5 * (h36.t1 + h36.t2), 0.025, 1.0 * dt);
}

TEST(PostCriteria, HicWindowSearchExactOnTwoPeaks) {
  // Two half-sines: 90 g over 10 ms from 10 ms, 80 g over 14 ms from 26 ms. HIC15 lies on
  // the second (wider) peak; HIC36 spans both. Expected optimum: brute force over all
  // sample pairs in this test with the exact (analytic) integral of the pulse.
  struct Peak {
    double A, s, T;
  };
  const Peak peaks[2] = {{90, 0.010, 0.010}, {80, 0.026, 0.014}};
  const double dt = 1e-4;
  const auto t = axis(801, dt);
  std::vector<double> a(t.size(), 0.0), F(t.size(), 0.0);
  for (std::size_t i = 0; i < t.size(); ++i)
    for (const Peak& p : peaks) {
      if (t[i] >= p.s && t[i] <= p.s + p.T) a[i] += p.A * std::sin(kPi * (t[i] - p.s) / p.T);
      const double u = std::min(std::max(t[i], p.s), p.s + p.T);
      F[i] += p.A * p.T / kPi * (1 - std::cos(kPi * (u - p.s) / p.T));  // antiderivative
    }
  for (const double W : {kHic15Window, kHic36Window}) {
    double best = 0, b1 = 0, b2 = 0;
    const auto w = static_cast<std::size_t>(std::lround(W / dt));
    for (std::size_t i = 0; i < t.size(); ++i)
      for (std::size_t j = i + 1; j < t.size() && j <= i + w; ++j) {
        const double d = t[j] - t[i], m = (F[j] - F[i]) / d;
        if (m > 0 && d * std::pow(m, 2.5) > best) best = d * std::pow(m, 2.5), b1 = t[i], b2 = t[j];
      }
    const HicResult h = hic(t, a, W);
    std::printf("  measured: HIC%.0f %.3f [%.4f, %.4f] vs brute force %.3f [%.4f, %.4f] (%.2e rel)\n", W * 1e3, h.value,
                h.t1, h.t2, best, b1, b2, h.value / best - 1);
    // Trapezoid vs exact integral: (π dt/T)²/12 <= 8e-5 relative on the integral, x2.5 -> 2e-4;
    // bound 5e-4. The optimum is flat to second order, so that perturbation may move an end
    // by a sample: t1, t2 within 1.5 samples.
    EXPECT_NEAR(h.value / best, 1.0, 5e-4);
    EXPECT_NEAR(h.t1, b1, 1.5 * dt);
    EXPECT_NEAR(h.t2, b2, 1.5 * dt);
  }
  // Any time spacing: extra samples in the quiet lead-in (a = 0 there) change neither the
  // integrals nor the best windows, so the result is the same to round-off.
  std::vector<double> tu, au;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 0.005) tu.push_back(t[i] + 0.3 * dt), au.push_back(0.0);
    tu.push_back(t[i]), au.push_back(a[i]);
  }
  std::sort(tu.begin(), tu.end());
  const HicResult hu = hic(tu, au, kHic36Window), h36 = hic(t, a, kHic36Window);
  EXPECT_NEAR(hu.value, h36.value, 1e-9 * h36.value);
  EXPECT_DOUBLE_EQ(hu.t1, h36.t1);
  EXPECT_GT(hic(t, a, kHic15Window).t1, 0.026);  // HIC15 on the second peak only
  EXPECT_LT(hic(t, a, kHic36Window).t1, 0.020);  // HIC36 starts on the first
  // Negative acceleration never contributes a window with negative mean.
  std::vector<double> neg(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) neg[i] = -a[i];
  EXPECT_EQ(hic(t, neg, kHic15Window).value, 0.0);
}

TEST(PostCriteria, ClipOnPlateaus) {
  // Trapezoid: 0 -> 60 g over 2 ms, 2 ms plateau, back over 2 ms. Time at or above L is
  // 2 ms + 2·2 ms (1 - L/60): it equals 3 ms at L = 60 (1 - 1/4) = 45 g, for either variant.
  const std::vector<double> t{0.0, 0.010, 0.012, 0.014, 0.016, 0.030};
  const std::vector<double> a{0.0, 0.0, 60.0, 60.0, 0.0, 0.0};
  // Piecewise-linear curve, so the result is exact up to the bisection's 1e-13 relative.
  const ClipResult c = clip_cumulative(t, a), s = clip_single(t, a);
  EXPECT_NEAR(c.level, 45.0, 1e-9);
  EXPECT_NEAR(s.level, 45.0, 1e-9);
  EXPECT_NEAR(s.t2 - s.t1, 0.003, 1e-12);
  EXPECT_NEAR(s.t1, 0.0115, 1e-12);  // where the rise passes 45 g
  // A plateau longer than 3 ms: the clip is the plateau itself.
  const std::vector<double> a5{0.0, 0.0, 50.0, 50.0, 0.0, 0.0};
  const std::vector<double> t5{0.0, 0.010, 0.0101, 0.0151, 0.0152, 0.030};
  EXPECT_DOUBLE_EQ(clip_cumulative(t5, a5).level, 50.0);
  // Two 2 ms plateaus at 60 g separated by a 5 ms valley at 10 g (0.1 ms edges): cumulative
  // 4 ms above 60 g -> 60 g; continuous intervals above any L > 10 g are < 2.2 ms, so the
  // single-peak clip is the valley level, 10 g.
  const std::vector<double> t2{0.0, 0.0100, 0.0101, 0.0121, 0.0122, 0.0172, 0.0173, 0.0193, 0.0194, 0.030};
  const std::vector<double> a2{0.0, 0.0, 60.0, 60.0, 10.0, 10.0, 60.0, 60.0, 0.0, 0.0};
  EXPECT_NEAR(clip_cumulative(t2, a2).level, 60.0, 1e-9);
  EXPECT_NEAR(clip_single(t2, a2).level, 10.0, 1e-9);
  EXPECT_NE(error_of([&] {
              clip_cumulative(std::vector<double>{0, 0.001}, std::vector<double>{1, 2});
            }).find("shorter than the duration"),
            std::string::npos);
}

TEST(PostCriteria, Bric) {
  const std::vector<double> wx{0, -30, 10}, wy{5, 20, 0}, wz{0, 0, 10};
  // Peaks 30, 20, 10 rad/s against the digest's average critical values 66.25/56.45/42.87:
  // sqrt(0.45283² + 0.35430² + 0.23326²) = 0.62048 (hand).
  EXPECT_NEAR(bric(wx, wy, wz), 0.62048, 1e-5);  // 5 digits of the hand value
  EXPECT_NEAR(bric(wx, wy, wz, kBricMps), std::hypot(30 / 66.30, 20 / 53.80, 10 / 41.50), 1e-14);
  // Each axis its own channel: swapping x and z changes the value (pyisomme's bug would not).
  EXPECT_GT(std::abs(bric(wz, wy, wx) - bric(wx, wy, wz)), 0.1);
}

TEST(PostCriteria, NijFourModesByHand) {
  // Hybrid III 50M intercepts 6806 / 6160 N, 310 / 135 N·m; My_OC = My - 0.01778 Fx.
  const std::vector<double> t{0.000, 0.001, 0.002, 0.003};
  const std::vector<double> fz{3403, 3403, -3080, -6160};
  const std::vector<double> my{50, -40, 20, 155};
  const std::vector<double> fx{1000, -500, 2000, 0};
  const NijResult r = nij(t, fx, fz, my, nij_intercepts("hybrid3_50m"));
  // By hand (tolerance: round-off):
  //  0: My_OC = 50 - 17.78 = 32.22 flexion, tension: 3403/6806 + 32.22/310 = 0.5 + 0.10393548 -> NTF
  //  1: My_OC = -40 + 8.89 = -31.11 extension:        0.5 + 31.11/135 = 0.5 + 0.23044444 -> NTE
  //  2: My_OC = 20 - 35.56 = -15.56 (the correction flips the sign), compression:
  //                                                 3080/6160 + 15.56/135 = 0.5 + 0.11525926 -> NCE
  //  3: My_OC = 155 flexion, compression:            6160/6160 + 155/310 = 1.5 -> NCF
  EXPECT_NEAR(r.ntf.value, 0.60393548387, 1e-10);
  EXPECT_NEAR(r.nte.value, 0.73044444444, 1e-10);
  EXPECT_NEAR(r.nce.value, 0.61525925926, 1e-10);
  EXPECT_NEAR(r.ncf.value, 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(r.ntf.t, 0.000);
  EXPECT_DOUBLE_EQ(r.nte.t, 0.001);
  EXPECT_DOUBLE_EQ(r.nce.t, 0.002);
  EXPECT_DOUBLE_EQ(r.max.t, 0.003);
  EXPECT_NEAR(r.max.value, 1.5, 1e-12);
  // Without the condyle correction sample 2 is flexion: NCF there = 0.5 + 20/310.
  const NijResult u = nij(t, {}, fz, my, nij_intercepts("hybrid3_50m"), 0.0);
  EXPECT_NEAR(u.series[2], 0.5 + 20.0 / 310.0, 1e-12);
  EXPECT_EQ(u.nce.value, 0.0);
  // Child intercepts from the table: 3YO 2120 N, 68 / 27 N·m.
  const NijIntercepts y3 = nij_intercepts("hybrid3_3yo");
  EXPECT_EQ(y3.fz_tension, 2120);
  EXPECT_EQ(y3.my_extension, 27);
  EXPECT_NE(error_of([&] { nij(t, {}, fz, my, y3); }).find("Fx is needed"), std::string::npos);
  EXPECT_NE(error_of([&] { nij_intercepts("hybrid4"); }).find("unknown dummy 'hybrid4'"), std::string::npos);
  EXPECT_NE(error_of([&] {
              nij(t, fx, std::vector<double>{1, 2}, my, y3);
            }).find("mismatched lengths"),
            std::string::npos);
}

TEST(PostCriteria, ViscousCriterionExactOnCubic) {
  // D = c t³: the 5-point stencil is exact for polynomials to degree 4, so V = 3c t² and
  // VC = SF 3c² t⁵ / DC exactly (round-off); the maximum is at the last interior sample.
  const double c = 200, dt = 1e-4;
  const auto t = axis(501, dt);
  std::vector<double> d(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) d[i] = c * std::pow(t[i], 3);
  const VcConstants h3 = vc_constants("H3");
  EXPECT_EQ(h3.scale, 1.3);
  EXPECT_EQ(h3.deformation_constant, 0.229);
  const VcResult r = viscous_criterion(t, d, h3, 0);
  const double tm = t[t.size() - 3];
  EXPECT_NEAR(r.value, 1.3 * 3 * c * c * std::pow(tm, 5) / 0.229, 1e-12);
  EXPECT_DOUBLE_EQ(r.t, tm);
  for (std::size_t i = 2; i + 2 < t.size(); i += 50)
    EXPECT_NEAR(r.series[i], 1.3 * 3 * c * c * std::pow(t[i], 5) / 0.229, 1e-12);
  EXPECT_EQ(r.series[0], 0.0);  // no stencil at the first/last two samples
}

TEST(PostCriteria, ViscousCriterionOfSineAfterCfc180) {
  // D = D0 sin(ωt) over a half period, f = 10 Hz, D0 = 40 mm, Hybrid III 50M:
  // VC = SF D0² ω sin(2ωt) / (2 DC), max 1.3·0.04²·2π·10/(2·0.229) = 0.285343 m/s at t = 12.5 ms.
  const double D0 = 0.04, w = 2 * kPi * 10, dt = 1e-4;
  const auto t = axis(501, dt);
  std::vector<double> d(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) d[i] = D0 * std::sin(w * t[i]);
  const VcResult r = viscous_criterion(t, d, vc_constants("H3"));  // CFC 180 first
  const double expected = 1.3 * D0 * D0 * w / (2 * 0.229);
  std::printf("  measured: VCmax %.6f vs closed form %.6f (%.2e rel) at %.4f s\n", r.value, expected,
              r.value / expected - 1, r.t);
  // 1e-4 relative: CFC 180 passband loss at 10 Hz (10/374)^4 = 5e-7, stencil error
  // (ω dt)^4/30 = 5e-11, the peak lies on a sample; the ends (sin = 0, curvature 0) reflect cleanly.
  EXPECT_NEAR(r.value / expected, 1.0, 1e-4);
  EXPECT_NEAR(r.t, 0.0125, 0.5 * dt);
  std::vector<double> uneven = t;
  uneven[100] += 0.3e-4;
  EXPECT_NE(error_of([&] { viscous_criterion(uneven, d, vc_constants("H3")); }).find("not uniform"), std::string::npos);
  EXPECT_NE(error_of([&] { vc_constants("Q3"); }).find("unknown dummy code 'Q3'"), std::string::npos);
}

TEST(PostCriteria, ChestDeflectionFromNodeMotion) {
  // Sternum node a, spine node b; both translate along y at 0.3 m/s (rigid motion adds no
  // deflection) while a is pushed back along x by δ(t) = 0.03 sin(50 t): distance
  // deflection = δ exactly (to round-off).
  const auto t = axis(201, 1e-4);
  std::vector<Vec3> a, b, ra, rb;
  for (double s : t) {
    const double delta = 0.03 * std::sin(50 * s);
    b.push_back({0.0, 0.3 * s, 0.0});
    a.push_back({0.1 - delta, 0.3 * s, 0.0});
    // A rigid rotation of the pair about z by θ = 10 s rad: no change of distance;
    // along the fixed x axis the "deflection" is 0.1 (1 - cos θ).
    const double th = 10 * s;
    rb.push_back({0.0, 0.0, 0.0});
    ra.push_back({0.1 * std::cos(th), 0.1 * std::sin(th), 0.0});
  }
  const auto d = deflection_distance(a, b);
  const auto dx = deflection_along(a, b, {2.0, 0.0, 0.0});  // normalised inside
  const auto rd = deflection_distance(ra, rb);
  const auto rx = deflection_along(ra, rb, {1.0, 0.0, 0.0});
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(d[i], 0.03 * std::sin(50 * t[i]), 1e-15);
    EXPECT_NEAR(dx[i], 0.03 * std::sin(50 * t[i]), 1e-15);
    EXPECT_NEAR(rd[i], 0.0, 1e-15);
    EXPECT_NEAR(rx[i], 0.1 * (1 - std::cos(10 * t[i])), 1e-15);
  }
  EXPECT_NE(error_of([&] { deflection_distance(a, std::vector<Vec3>(3)); }).find("mismatched lengths"),
            std::string::npos);
}

TEST(PostCriteria, RmaxOverChannels) {
  // Four chest points relative to the spine; channel 2 moves by (-0.02, 0.01, 0)·s(t),
  // s = sin(πt/T) peaking at 1 at t = 5 ms: Rmax = sqrt(0.02² + 0.01²) there.
  const auto t = axis(101, 1e-4);
  std::vector<std::vector<Vec3>> ch(4);
  for (double s : t) {
    const double p = std::sin(kPi * s / 0.010);
    ch[0].push_back({0.15 - 0.010 * p, 0.05, 0.02});
    ch[1].push_back({0.15 - 0.012 * p, -0.05, 0.02});
    ch[2].push_back({0.14 - 0.020 * p, 0.05 + 0.010 * p, -0.02});
    ch[3].push_back({0.14, -0.05, -0.02 + 0.005 * p});
  }
  const RmaxResult r = rmax(t, ch);
  EXPECT_NEAR(r.value, std::sqrt(0.02 * 0.02 + 0.01 * 0.01), 1e-15);
  EXPECT_EQ(r.channel, 2u);
  EXPECT_NEAR(r.t, 0.005, 1e-15);
  // IR-TRACC geometry (§7.4): at zero angles the point is (L, 0, δ); θy = 90° gives (δ, 0, -L).
  const Vec3 p0 = irtracc_point(0.1, 0, 0, 0.01565), p1 = irtracc_point(0.1, kPi / 2, 0, 0.01565);
  EXPECT_NEAR(p0[0], 0.1, 1e-15);
  EXPECT_NEAR(p0[2], 0.01565, 1e-15);
  EXPECT_NEAR(p1[0], 0.01565, 1e-15);
  EXPECT_NEAR(p1[2], -0.1, 1e-15);
}

TEST(PostCriteria, RirvNormaliser) {
  const IrvTable irv = irv_table_3yo();
  EXPECT_DOUBLE_EQ(rirv(irv, "HIC", 285), 0.5);
  EXPECT_DOUBLE_EQ(rirv(irv, "lower_neck_Fz", -690), 0.5);  // compression against a compressive IRV
  EXPECT_DOUBLE_EQ(rirv(irv, "sternum_displacement", 0.017), 0.5);
  EXPECT_DOUBLE_EQ(rirv(irv, "VCmax", 0.37), 0.5);
  EXPECT_DOUBLE_EQ(rirv(irv, "head_excursion", 0.55), 1.0);
  EXPECT_DOUBLE_EQ(rirv(irv, "lower_neck_Mx", 33), 2.0);
  EXPECT_DOUBLE_EQ(rirv(irv, "lower_neck_Fy", 273), 1.0);
  EXPECT_DOUBLE_EQ(rirv(irv, "Nij", 0.8), 0.8);
  const std::string e = error_of([&] { rirv(irv, "BrIC", 1); });
  EXPECT_NE(e.find("no reference value for 'BrIC' in table '3-year-old'"), std::string::npos) << e;
  IrvTable custom{"custom", {{"HIC", 700.0}, {"bad", 0.0}}};  // configurable table
  EXPECT_DOUBLE_EQ(rirv(custom, "HIC", 350), 0.5);
  EXPECT_NE(error_of([&] { rirv(custom, "bad", 1); }).find("is 0"), std::string::npos);
}

TEST(PostCriteria, BadTimeAxisIsNamed) {
  const std::vector<double> t{0.0, 0.001, 0.001, 0.003}, a{1, 2, 3, 4};
  EXPECT_NE(error_of([&] { hic(t, a, kHic15Window); }).find("HIC: time is not strictly increasing at sample 2"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              hic(std::vector<double>{0, 1}, a, kHic15Window);
            }).find("mismatched lengths"),
            std::string::npos);
  EXPECT_NE(error_of([&] { hic(std::vector<double>{}, std::vector<double>{}, kHic15Window); }).find("empty"),
            std::string::npos);
  EXPECT_NE(error_of([&] { resultant(a, a, std::vector<double>{1}); }).find("mismatched lengths"), std::string::npos);
}

}  // namespace
}  // namespace hbm
