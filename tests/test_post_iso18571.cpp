// ISO/TS 18571 rating (post/iso18571.*, physics-digest §8.1): identical curves, shifted,
// scaled and noisy variants (each sub-score answers its own defect), the resampling
// front end, the corridor check and bad input.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "post/iso18571.hpp"
#include "error_of.hpp"

namespace hbm {
namespace {

constexpr double kDt = 1e-4;      // the standard's 10 kHz
constexpr std::size_t kN = 1001;  // 0.1 s

// A two-lobe response (e.g. a chest acceleration): positive peak at 40 ms, rebound at 70 ms.
double g(double t) {
  return 30 * std::exp(-std::pow((t - 0.04) / 0.012, 2)) - 10 * std::exp(-std::pow((t - 0.07) / 0.01, 2));
}

// Sample i of g delayed by `lag` samples (integer arithmetic first, so that a shifted
// copy has bit-identical values where it overlaps the original).
std::vector<double> curve(long lag = 0, double scale = 1.0) {
  std::vector<double> y(kN);
  for (std::size_t i = 0; i < kN; ++i) y[i] = scale * g(static_cast<double>(static_cast<long>(i) - lag) * kDt);
  return y;
}

// Deterministic uniform noise in [-amp, amp] (64-bit LCG, Knuth's constants).
std::vector<double> noisy(std::vector<double> y, double amp) {
  std::uint64_t s = 12345;
  for (double& v : y) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    v += amp * (2.0 * static_cast<double>(s >> 11) / 9007199254740992.0 - 1.0);
  }
  return y;
}

void print(const char* what, const Iso18571Result& r) {
  std::printf("  measured: %-14s R %.4f  Z %.4f  EP %.4f  EM %.4f  ES %.4f  shift %ld  eps_mag %.4f  eps_slope %.4f\n",
              what, r.total, r.corridor, r.phase, r.magnitude, r.slope, r.shift, r.eps_mag, r.eps_slope);
}

using test::error_of;

TEST(PostIso18571, IdenticalCurvesScoreOne) {
  const auto T = curve();
  const Iso18571Result r = iso18571_rate(T, T, kDt);
  // Exact: every error is 0 and every score formula gives 1 at 0.
  EXPECT_EQ(r.total, 1.0);
  EXPECT_EQ(r.corridor, 1.0);
  EXPECT_EQ(r.phase, 1.0);
  EXPECT_EQ(r.magnitude, 1.0);
  EXPECT_EQ(r.slope, 1.0);
  EXPECT_EQ(r.shift, 0);
  EXPECT_EQ(iso18571_grade(r.total), "excellent");
}

TEST(PostIso18571, ShiftIsSeenByPhaseOnly) {
  const auto T = curve();
  const double window = static_cast<double>(kN) * 0.2;  // ε_P* N = 200.2 samples
  for (const long lag : {50L, -30L}) {
    const auto C = curve(lag);
    const Iso18571Result r = iso18571_rate(T, C, kDt);
    print(lag > 0 ? "lag 50" : "lead 30", r);
    // The shifted overlap is bit-identical to the reference, so the best correlation is at
    // exactly the lag, E_P = (ε_P* N - |n|)/(ε_P* N), and magnitude and slope are exactly 1.
    EXPECT_EQ(r.shift, lag);
    EXPECT_NEAR(r.phase, (window - std::abs(static_cast<double>(lag))) / window, 1e-15);
    EXPECT_EQ(r.magnitude, 1.0);
    EXPECT_EQ(r.slope, 1.0);
    EXPECT_LT(r.corridor, 0.9);  // the unshifted curves disagree on the flanks
  }
  // Larger shift, lower phase score and total.
  const auto r10 = iso18571_rate(T, curve(10), kDt), r50 = iso18571_rate(T, curve(50), kDt);
  EXPECT_GT(r10.phase, r50.phase);
  EXPECT_GT(r10.total, r50.total);
  EXPECT_GT(1.0, r10.total);
}

TEST(PostIso18571, ScaleIsSeenByMagnitudeNotPhase) {
  const auto T = curve();
  const double s = 1.1;
  const auto C = curve(0, s);
  const Iso18571Result r = iso18571_rate(T, C, kDt);
  print("scale 1.1", r);
  // Correlation is scale-invariant: no shift, E_P = 1.
  EXPECT_EQ(r.shift, 0);
  EXPECT_EQ(r.phase, 1.0);
  // Slopes scale with the curve: ε_slope = 0.1 exactly, E_S = (2 - 0.1)/2 = 0.95 (round-off).
  EXPECT_NEAR(r.eps_slope, 0.1, 1e-12);
  EXPECT_NEAR(r.slope, 0.95, 1e-12);
  // Corridor by closed form of d = 0.1|T| against δi = 0.05 max|T|, δo = 0.5 max|T|.
  double tnorm = 0, z = 0;
  for (double v : T) tnorm = std::max(tnorm, std::abs(v));
  for (double v : T) {
    const double d = 0.1 * std::abs(v);
    z += d < 0.05 * tnorm ? 1.0 : std::pow((0.5 * tnorm - d) / (0.45 * tnorm), 2);
  }
  EXPECT_NEAR(r.corridor, z / static_cast<double>(kN), 1e-12);
  // The diagonal warping path would give ε_mag = Σ|C - T|/Σ|T| = 0.1, E_M = 0.8; DTW warps
  // the flanks of a smooth pulse onto values of the same size and absorbs most of a scale
  // error (measured ε_mag = 0.020, the same in the NumPy check below), so E_M lies between.
  EXPECT_GT(r.magnitude, 0.8);
  EXPECT_LT(r.magnitude, 1.0);
  // A larger scale error rates lower.
  const auto r13 = iso18571_rate(T, curve(0, 1.3), kDt), r105 = iso18571_rate(T, curve(0, 1.05), kDt);
  print("scale 1.3", r13);
  EXPECT_GT(r105.magnitude, r.magnitude);
  EXPECT_GT(r.magnitude, r13.magnitude);
  EXPECT_GT(r105.total, r.total);
  EXPECT_GT(r.total, r13.total);
  EXPECT_EQ(r13.phase, 1.0);
}

TEST(PostIso18571, NoiseIsSeenMostlyBySlope) {
  const auto T = curve();
  const auto r1 = iso18571_rate(T, noisy(T, 0.3), kDt);  // 1 % of the 30 peak
  const auto r5 = iso18571_rate(T, noisy(T, 1.5), kDt);  // 5 %
  print("noise 1%", r1);
  print("noise 5%", r5);
  EXPECT_GT(r1.total, r5.total);
  EXPECT_GT(r1.slope, r5.slope);
  // Uncorrelated noise does not move the best correlation: no shift.
  EXPECT_EQ(r1.shift, 0);
  EXPECT_EQ(r5.shift, 0);
  // Differentiation amplifies noise: the slope score falls further than magnitude and corridor.
  EXPECT_LT(r5.slope, r5.magnitude);
  EXPECT_LT(r5.slope, r5.corridor);
}

TEST(PostIso18571, MatchesIndependentNumpyImplementation) {
  // Expected scores from a separate NumPy implementation of §8.1 written for this check
  // (full DTW cost matrix with numpy.argmin back-tracking, numpy.corrcoef, numpy.gradient
  // and numpy.convolve; run once, not part of the build). Same double arithmetic in a
  // different order: agreement to 1e-9.
  struct Case {
    const char* name;
    std::vector<double> c;
    double R, Z, EP, EM, ES;
    long shift;
  };
  const auto T = curve();
  const Case cases[] = {
      {"scale 1.1", curve(0, 1.1), 0.971478499649, 0.973738798148, 1, 0.95991490195, 0.95, 0},
      {"scale 1.3", curve(0, 1.3), 0.86954065004, 0.825862112421, 1, 0.845979025357, 0.85, 0},
      {"noise 5%", noisy(T, 1.5), 0.872572334943, 1, 1, 0.863271079892, 0.499590594824, 0},
      {"lag+scale+noise", noisy(curve(20, 1.2), 0.6), 0.849670522706, 0.846359841619, 0.9000999001, 0.87905889753,
       0.776474132662, 20},
  };
  for (const Case& c : cases) {
    const Iso18571Result r = iso18571_rate(T, c.c, kDt);
    print(c.name, r);
    EXPECT_EQ(r.shift, c.shift) << c.name;
    EXPECT_NEAR(r.total, c.R, 1e-9) << c.name;
    EXPECT_NEAR(r.corridor, c.Z, 1e-9) << c.name;
    EXPECT_NEAR(r.phase, c.EP, 1e-9) << c.name;
    EXPECT_NEAR(r.magnitude, c.EM, 1e-9) << c.name;
    EXPECT_NEAR(r.slope, c.ES, 1e-9) << c.name;
  }
}

TEST(PostIso18571, ResamplingFrontEnd) {
  // The same function on the standard's grid and on an uneven, finer grid: after linear
  // resampling at 10 kHz the curves differ by the interpolation error h²|g''|/8 ~ 1e-4 of
  // the peak, far inside the inner corridor (5 %): Z = 1, and R > 0.99.
  std::vector<double> tr(kN), yr(kN), tc, yc;
  for (std::size_t i = 0; i < kN; ++i) tr[i] = static_cast<double>(i) * kDt, yr[i] = g(tr[i]);
  for (double t = -0.001; t < 0.102; t += 0.00004 + 0.00003 * std::sin(1000 * t)) tc.push_back(t), yc.push_back(g(t));
  const Iso18571Result r = iso18571_rate(tr, yr, tc, yc, 0.0, 0.1);
  print("resampled", r);
  EXPECT_EQ(r.corridor, 1.0);
  EXPECT_GT(r.total, 0.99);
  EXPECT_NE(error_of([&] { iso18571_rate(tr, yr, tc, yc, 0.0, 0.2); }).find("does not cover the interval"),
            std::string::npos);
  EXPECT_NE(error_of([&] { iso18571_rate(tr, yr, tc, yc, 0.05, 0.05); }).find("is empty"), std::string::npos);
}

TEST(PostIso18571, CorridorFraction) {
  // y = sin 2πt on [0, 1]: |y| <= 0.5 for 1/3 of the period. Trapezoid sample weights
  // misplace at most half a step (5e-5 s) at each of the 4 crossings: within 2e-4.
  std::vector<double> t(10001), y(10001);
  for (std::size_t i = 0; i < t.size(); ++i)
    t[i] = static_cast<double>(i) * 1e-4, y[i] = std::sin(2 * std::numbers::pi * t[i]);
  const std::vector<double> tb{-1.0, 2.0}, lo{-0.5, -0.5}, hi{0.5, 0.5};
  EXPECT_NEAR(corridor_fraction(t, y, tb, lo, tb, hi), 1.0 / 3.0, 2e-4);
  EXPECT_NEAR(corridor_fraction(t, y, tb, hi, tb, lo), 1.0 / 3.0, 2e-4);  // bound order does not matter
  // Bounds covering only [0, 0.5]: the fraction over that half (sin <= 0.5 on [0, 1/12] and
  // [5/12, 1/2]: 1/6 of 1/2 -> 1/3 again, by symmetry).
  const std::vector<double> th{0.0, 0.5};
  EXPECT_NEAR(corridor_fraction(t, y, th, lo, th, hi), 1.0 / 3.0, 4e-4);
  const std::vector<double> far{5.0, 6.0};
  EXPECT_NE(error_of([&] { corridor_fraction(t, y, far, lo, far, hi); }).find("no sample"), std::string::npos);
}

TEST(PostIso18571, GradeBands) {
  EXPECT_EQ(iso18571_grade(0.95), "excellent");
  EXPECT_EQ(iso18571_grade(0.94), "good");
  EXPECT_EQ(iso18571_grade(0.80), "fair");
  EXPECT_EQ(iso18571_grade(0.58), "poor");
}

TEST(PostIso18571, DegenerateCurves) {
  // A zero reference: the corridor counts exactly matching samples, a constant curve has no
  // correlation (no shift), 0/0 errors count as 0 and x/0 as infinite (score 0).
  const std::vector<double> zero(100, 0.0), one(100, 1.0);
  const Iso18571Result same = iso18571_rate(zero, zero, kDt);
  EXPECT_EQ(same.total, 1.0);
  const Iso18571Result off = iso18571_rate(zero, one, kDt);
  EXPECT_EQ(off.corridor, 0.0);
  EXPECT_EQ(off.shift, 0);
  EXPECT_EQ(off.phase, 1.0);
  EXPECT_EQ(off.magnitude, 0.0);
  EXPECT_EQ(off.slope, 1.0);  // both slopes are 0: equal slopes
  EXPECT_NEAR(off.total, 0.4, 1e-15);
}

TEST(PostIso18571, BadInputIsNamed) {
  const auto T = curve();
  EXPECT_NE(error_of([&] { iso18571_rate(T, std::vector<double>(kN - 1, 0.0), kDt); }).find("mismatched lengths"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              iso18571_rate(std::vector<double>(10, 1.0), std::vector<double>(10, 1.0), kDt);
            }).find("need at least 20"),
            std::string::npos);
  Iso18571Params p;
  p.wz = 0.5;
  EXPECT_NE(error_of([&] { iso18571_rate(T, T, kDt, p); }).find("weights"), std::string::npos);
  std::vector<double> t(kN);
  for (std::size_t i = 0; i < kN; ++i) t[i] = static_cast<double>(i) * kDt;
  auto bad = t;
  bad[7] = bad[6];
  EXPECT_NE(error_of([&] { iso18571_rate(bad, T, t, T, 0.0, 0.05); }).find("not strictly increasing at sample 7"),
            std::string::npos);
}

}  // namespace
}  // namespace hbm
