// ISO/TS 18571 rating: physics-digest §8.1 (structure and tie rules as in the
// yeonsoo-p/ISO18571 reference scorer the digest cites).
#include "post/iso18571.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "post/cfc_filter.hpp"

namespace hbm {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_params(const Iso18571Params& p) {
  if (!(p.a0 >= 0 && p.b0 > p.a0))
    throw std::invalid_argument(fmt::format("ISO 18571: corridor widths need 0 <= a0 < b0 (a0 {}, b0 {})", p.a0, p.b0));
  if (!(p.eps_p > 0 && p.eps_p < 1))
    throw std::invalid_argument(fmt::format("ISO 18571: eps_p {} not in (0, 1)", p.eps_p));
  if (!(p.eps_m > 0)) throw std::invalid_argument(fmt::format("ISO 18571: eps_m {} must be positive", p.eps_m));
  if (!(p.eps_s > 0)) throw std::invalid_argument(fmt::format("ISO 18571: eps_s {} must be positive", p.eps_s));
  if (!(p.dtw_band > 0 && p.dtw_band <= 1))
    throw std::invalid_argument(fmt::format("ISO 18571: dtw_band {} not in (0, 1]", p.dtw_band));
  const double w = p.wz + p.wp + p.wm + p.ws;
  if (std::abs(w - 1.0) > 1e-12)
    throw std::invalid_argument(fmt::format("ISO 18571: weights wz + wp + wm + ws = {} (must be 1)", w));
}

// 1. Corridor score Z on the unshifted curves.
double corridor_score(std::span<const double> T, std::span<const double> C, const Iso18571Params& p) {
  double tnorm = 0;
  for (double v : T) tnorm = std::max(tnorm, std::abs(v));
  const std::size_t n = T.size();
  double sum = 0;
  if (tnorm == 0) {  // implementation choice (§8.1): fraction of exactly matching samples
    for (std::size_t i = 0; i < n; ++i) sum += T[i] == C[i] ? 1.0 : 0.0;
    return sum / static_cast<double>(n);
  }
  const double di = p.a0 * tnorm, d_o = p.b0 * tnorm;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = std::abs(T[i] - C[i]);
    sum += d < di ? 1.0 : d > d_o ? 0.0 : std::pow((d_o - d) / (d_o - di), p.kz);
  }
  return sum / static_cast<double>(n);
}

// Pearson correlation of x and y (same length); NaN when either is constant, so that
// no shift wins on it (strict ">" comparisons, as the reference scorer's NaN).
double pearson(std::span<const double> x, std::span<const double> y) {
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double a = x[i] - mx, b = y[i] - my;
    sxy += a * b;
    sxx += a * a;
    syy += b * b;
  }
  if (sxx == 0 || syy == 0) return std::numeric_limits<double>::quiet_NaN();
  return sxy / std::sqrt(sxx * syy);
}

// 3. DTW of c to t (squared local cost, Sakoe-Chiba band |i - j| < r, steps (-1,0),
// (0,-1), (-1,-1) of weight 1; back-tracking takes the first minimum in the order
// vertical, horizontal, diagonal). Returns ε_mag = Σ|c_w - t_w| / Σ|t_w| on the path.
// Memory: one direction byte per band cell plus two rows of costs.
double dtw_magnitude_error(std::span<const double> c, std::span<const double> t, double band) {
  const std::size_t n = c.size();
  const std::size_t r =
      std::min(n, std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(band * static_cast<double>(n)))));
  const std::size_t w = 2 * r - 1;          // band cell k <-> column j = i + k - (r - 1)
  std::vector<std::uint8_t> dir(n * w, 0);  // 0 vertical (i-1, j), 1 horizontal (i, j-1), 2 diagonal
  std::vector<double> prev(w, kInf), cur(w, kInf);
  for (std::size_t i = 0; i < n; ++i) {
    std::fill(cur.begin(), cur.end(), kInf);
    const std::size_t jlo = i + 1 >= r ? i + 1 - r : 0, jhi = std::min(n - 1, i + r - 1);
    for (std::size_t j = jlo; j <= jhi; ++j) {
      const std::size_t k = j + r - 1 - i;
      const double cost = (c[i] - t[j]) * (c[i] - t[j]);
      if (i == 0 && j == 0) {
        cur[k] = cost;
        continue;
      }
      const double v = i > 0 && k + 1 < w ? prev[k + 1] : kInf;  // (i-1, j)
      const double h = j > 0 && k > 0 ? cur[k - 1] : kInf;       // (i, j-1)
      const double d = i > 0 && j > 0 ? prev[k] : kInf;          // (i-1, j-1)
      std::uint8_t best = i > 0 ? 0 : 1;                         // candidates exist only inside the matrix
      double m = i > 0 ? v : h;
      if (j > 0 && h < m) {
        m = h;
        best = 1;
      }
      if (i > 0 && j > 0 && d < m) {
        m = d;
        best = 2;
      }
      cur[k] = cost + m;
      dir[i * w + k] = best;
    }
    std::swap(prev, cur);
  }
  double num = 0, den = 0;
  std::size_t i = n - 1, j = n - 1;
  while (true) {
    num += std::abs(c[i] - t[j]);
    den += std::abs(t[j]);
    if (i == 0 && j == 0) break;
    switch (dir[i * w + (j + r - 1 - i)]) {
      case 0:
        --i;
        break;
      case 1:
        --j;
        break;
      default:
        --i;
        --j;
        break;
    }
  }
  if (den == 0) return num == 0 ? 0.0 : kInf;
  return num / den;
}

// 4. Derivative (numpy.gradient: central inside, one-sided at the ends) smoothed by a
// 9-point moving average; the first/last four samples average the first/last 1, 3, 5, 7.
std::vector<double> smoothed_slope(std::span<const double> y, double dt) {
  const std::size_t n = y.size();
  std::vector<double> g(n), s(n);
  g[0] = (y[1] - y[0]) / dt;
  g[n - 1] = (y[n - 1] - y[n - 2]) / dt;
  for (std::size_t i = 1; i + 1 < n; ++i) g[i] = (y[i + 1] - y[i - 1]) / (2 * dt);
  for (std::size_t idx = 0; idx < 4; ++idx) {
    const std::size_t nr = 2 * idx + 1;
    double a = 0, b = 0;
    for (std::size_t q = 0; q < nr; ++q) {
      a += g[q];
      b += g[n - 1 - q];
    }
    s[idx] = a / static_cast<double>(nr);
    s[n - 1 - idx] = b / static_cast<double>(nr);
  }
  for (std::size_t i = 4; i + 4 < n; ++i) {
    double a = 0;
    for (std::size_t q = i - 4; q <= i + 4; ++q) a += g[q];
    s[i] = a / 9.0;
  }
  return s;
}

double interp_at(std::span<const double> t, std::span<const double> y, double x) {
  if (t.size() == 1) return y[0];
  auto it = std::upper_bound(t.begin(), t.end(), x);
  std::size_t k = it == t.begin() ? 0 : static_cast<std::size_t>(it - t.begin()) - 1;
  k = std::min(k, t.size() - 2);
  return y[k] + (x - t[k]) / (t[k + 1] - t[k]) * (y[k + 1] - y[k]);
}

}  // namespace

Iso18571Result iso18571_rate(std::span<const double> T, std::span<const double> C, double dt, const Iso18571Params& p) {
  require_same_length(T, C, "ISO 18571 reference", "comparison");
  check_params(p);
  if (T.size() < 20) throw std::invalid_argument(fmt::format("ISO 18571: {} samples (need at least 20)", T.size()));
  if (!(dt > 0)) throw std::invalid_argument(fmt::format("ISO 18571: time step {} s must be positive", dt));
  const std::size_t n = T.size();
  Iso18571Result r;
  r.corridor = corridor_score(T, C, p);

  // 2. Phase: best Pearson correlation over shifts m = 0 .. floor(eps_p N); for each m the
  // left shift (comparison lags: T[0:N-m] vs C[m:N]) is tried before the right shift;
  // only a strictly larger correlation replaces the best, so ties keep the smaller shift.
  const auto window = static_cast<std::size_t>(std::floor(static_cast<double>(n) * p.eps_p)) + 1;
  double best = pearson(T, C);
  long shift = 0;
  for (std::size_t m = 1; m < window; ++m) {
    const double left = pearson(T.subspan(0, n - m), C.subspan(m));
    if (left > best) {
      best = left;
      shift = static_cast<long>(m);
    }
    const double right = pearson(T.subspan(m), C.subspan(0, n - m));
    if (right > best) {
      best = right;
      shift = -static_cast<long>(m);
    }
  }
  r.shift = shift;
  r.correlation = best;
  const double threshold = static_cast<double>(n) * p.eps_p;
  const double ashift = static_cast<double>(std::labs(shift));
  r.phase = shift == 0 ? 1.0 : ashift >= threshold ? 0.0 : std::pow((threshold - ashift) / threshold, p.kp);
  const std::size_t m = static_cast<std::size_t>(std::labs(shift));
  const std::span<const double> Ts = shift >= 0 ? T.subspan(0, n - m) : T.subspan(m);
  const std::span<const double> Cs = shift >= 0 ? C.subspan(m) : C.subspan(0, n - m);

  // 3. Magnitude.
  r.eps_mag = dtw_magnitude_error(Cs, Ts, p.dtw_band);
  r.magnitude = r.eps_mag == 0 ? 1.0 : r.eps_mag > p.eps_m ? 0.0 : std::pow((p.eps_m - r.eps_mag) / p.eps_m, p.km);

  // 4. Slope.
  const std::vector<double> sc = smoothed_slope(Cs, dt), st = smoothed_slope(Ts, dt);
  double num = 0, den = 0;
  for (std::size_t i = 0; i < sc.size(); ++i) {
    num += std::abs(sc[i] - st[i]);
    den += std::abs(st[i]);
  }
  r.eps_slope = den == 0 ? (num == 0 ? 0.0 : kInf) : num / den;
  r.slope = r.eps_slope <= 0 ? 1.0 : r.eps_slope >= p.eps_s ? 0.0 : (p.eps_s - r.eps_slope) / p.eps_s;

  r.total = p.wz * r.corridor + p.wp * r.phase + p.wm * r.magnitude + p.ws * r.slope;
  return r;
}

Iso18571Result iso18571_rate(std::span<const double> t_ref, std::span<const double> reference,
                             std::span<const double> t_cae, std::span<const double> comparison, double t_begin,
                             double t_end, const Iso18571Params& p, double dt) {
  require_same_length(t_ref, reference, "ISO 18571 reference time", "reference");
  require_same_length(t_cae, comparison, "ISO 18571 comparison time", "comparison");
  require_time_axis(t_ref, "ISO 18571 reference");
  require_time_axis(t_cae, "ISO 18571 comparison");
  if (!(dt > 0)) throw std::invalid_argument(fmt::format("ISO 18571: time step {} s must be positive", dt));
  if (!(t_end > t_begin))
    throw std::invalid_argument(fmt::format("ISO 18571: interval [{}, {}] s is empty", t_begin, t_end));
  const double tol = 1e-9 * dt;
  auto covers = [&](std::span<const double> t, const char* what) {
    if (t.front() > t_begin + tol || t.back() < t_end - tol)
      throw std::invalid_argument(fmt::format("ISO 18571: the {} ([{}, {}] s) does not cover the interval [{}, {}] s",
                                              what, t.front(), t.back(), t_begin, t_end));
  };
  covers(t_ref, "reference");
  covers(t_cae, "comparison");
  const auto steps = static_cast<std::size_t>(std::floor((t_end - t_begin) / dt + 1e-9));
  std::vector<double> T(steps + 1), C(steps + 1);
  for (std::size_t i = 0; i <= steps; ++i) {
    const double x = std::min(t_begin + static_cast<double>(i) * dt, t_end);
    T[i] = interp_at(t_ref, reference, x);
    C[i] = interp_at(t_cae, comparison, x);
  }
  return iso18571_rate(T, C, dt, p);
}

std::string_view iso18571_grade(double total) {
  if (total > 0.94) return "excellent";
  if (total > 0.80) return "good";
  if (total > 0.58) return "fair";
  return "poor";
}

double corridor_fraction(std::span<const double> t, std::span<const double> y, std::span<const double> t1,
                         std::span<const double> b1, std::span<const double> t2, std::span<const double> b2) {
  require_same_length(t, y, "corridor check time", "curve");
  require_same_length(t1, b1, "corridor bound 1 time", "bound 1");
  require_same_length(t2, b2, "corridor bound 2 time", "bound 2");
  require_time_axis(t, "corridor check curve");
  require_time_axis(t1, "corridor bound 1");
  require_time_axis(t2, "corridor bound 2");
  const double lo = std::max({t.front(), t1.front(), t2.front()}), hi = std::min({t.back(), t1.back(), t2.back()});
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= lo && t[i] <= hi) idx.push_back(i);
  if (idx.empty())
    throw std::invalid_argument(fmt::format(
        "corridor check: the curve has no sample in the time range both bounds cover ([{}, {}] s)", lo, hi));
  double inside = 0, total = 0;
  for (std::size_t q = 0; q < idx.size(); ++q) {
    const std::size_t i = idx[q];
    const double left = q > 0 ? t[i] - t[idx[q - 1]] : 0.0, right = q + 1 < idx.size() ? t[idx[q + 1]] - t[i] : 0.0;
    const double wgt = idx.size() == 1 ? 1.0 : 0.5 * (left + right);
    const double u = interp_at(t1, b1, t[i]), v = interp_at(t2, b2, t[i]);
    total += wgt;
    if (y[i] >= std::min(u, v) && y[i] <= std::max(u, v)) inside += wgt;
  }
  return inside / total;
}

}  // namespace hbm
