// Injury criteria: physics-digest §7.2 (head, head excursion), §7.3 (neck), §7.4 (chest); rIRV table from issue 9.
#include "post/injury_criteria.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "post/cfc_filter.hpp"

namespace hbm {

namespace {
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& v) { return std::sqrt(dot(v, v)); }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
}  // namespace

std::vector<double> resultant(std::span<const double> x, std::span<const double> y, std::span<const double> z) {
  require_same_length(x, y, "x channel", "y channel");
  require_same_length(x, z, "x channel", "z channel");
  std::vector<double> r(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) r[i] = std::sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
  return r;
}

// ---- HIC (§7.2) ------------------------------------------------------------------

HicResult hic(std::span<const double> t, std::span<const double> a_g, double max_window) {
  require_same_length(t, a_g, "time", "HIC acceleration");
  require_time_axis(t, "HIC");
  if (!(max_window > 0)) throw std::invalid_argument(fmt::format("HIC: window {} s must be positive", max_window));
  const std::size_t n = t.size();
  // Cumulative trapezoid integral of the sampled curve: ∫_{t_i}^{t_j} a dt = c[j] - c[i].
  std::vector<double> c(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) c[i] = c[i - 1] + 0.5 * (a_g[i] + a_g[i - 1]) * (t[i] - t[i - 1]);
  const double w = max_window * (1 + 1e-9);  // a window of exactly max_window samples survives round-off in t
  HicResult best{0.0, t[0], t[0]};
  for (std::size_t i = 0; i + 1 < n; ++i) {
    for (std::size_t j = i + 1; j < n && t[j] - t[i] <= w; ++j) {
      const double d = t[j] - t[i];
      const double mean = (c[j] - c[i]) / d;
      if (mean <= 0) continue;                             // (mean)^2.5 is defined for a positive mean only
      const double v = d * mean * mean * std::sqrt(mean);  // d · mean^2.5
      if (v > best.value) best = {v, t[i], t[j]};
    }
  }
  return best;
}

// ---- 3 ms clip (§7.2) -------------------------------------------------------------

namespace {

void require_clip_input(std::span<const double> t, std::span<const double> a, double duration, const char* what) {
  require_same_length(t, a, "time", what);
  require_time_axis(t, what);
  if (!(duration > 0)) throw std::invalid_argument(fmt::format("{}: duration {} s must be positive", what, duration));
  if (t.back() - t.front() < duration)
    throw std::invalid_argument(
        fmt::format("{}: the record ({} s) is shorter than the duration {} s", what, t.back() - t.front(), duration));
}

// Part of segment k (linear between samples) where a >= level: [s, e], empty when s > e.
std::pair<double, double> part_above(std::span<const double> t, std::span<const double> a, std::size_t k,
                                     double level) {
  const double t0 = t[k], t1 = t[k + 1], a0 = a[k], a1 = a[k + 1];
  const bool in0 = a0 >= level, in1 = a1 >= level;
  if (in0 && in1) return {t0, t1};
  if (!in0 && !in1) return {1.0, 0.0};
  const double tc = t0 + (level - a0) / (a1 - a0) * (t1 - t0);  // crossing
  return in0 ? std::pair{t0, tc} : std::pair{tc, t1};
}

struct Above {
  double total = 0;    // time at or above the level
  double longest = 0;  // longest continuous interval
  double first = 0, last = 0, run_s = 0, run_e = 0;
};

Above above(std::span<const double> t, std::span<const double> a, double level) {
  Above r;
  bool any = false, in_run = false;
  double cur_s = 0, cur_e = 0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const auto [s, e] = part_above(t, a, k, level);
    if (s > e) {
      in_run = false;
      continue;
    }
    r.total += e - s;
    if (!any) r.first = s;
    any = true;
    r.last = e;
    if (in_run && s == cur_e) {
      cur_e = e;
    } else {
      cur_s = s;
      cur_e = e;
    }
    in_run = e == t[k + 1];  // the run continues only if it reaches the segment's end
    if (cur_e - cur_s > r.longest) {
      r.longest = cur_e - cur_s;
      r.run_s = cur_s;
      r.run_e = cur_e;
    }
  }
  return r;
}

// Largest level whose measure (total or longest) is >= duration, by bisection on the
// level: the measure is continuous and non-increasing in it.
template <class Measure>
ClipResult clip_search(std::span<const double> t, std::span<const double> a, double duration, Measure measure,
                       bool single) {
  auto [mn, mx] = std::minmax_element(a.begin(), a.end());
  double lo = *mn, hi = *mx;
  auto result = [&](double level) {
    const Above ab = above(t, a, level);
    return single ? ClipResult{level, ab.run_s, ab.run_e} : ClipResult{level, ab.first, ab.last};
  };
  if (measure(above(t, a, hi)) >= duration) return result(hi);
  for (int it = 0; it < 200 && hi - lo > 1e-13 * std::max(std::abs(hi), std::abs(lo)); ++it) {
    const double mid = 0.5 * (lo + hi);
    (measure(above(t, a, mid)) >= duration ? lo : hi) = mid;
  }
  return result(lo);
}

}  // namespace

ClipResult clip_cumulative(std::span<const double> t, std::span<const double> a, double duration) {
  require_clip_input(t, a, duration, "3 ms clip (cumulative)");
  const auto total_time = [](const Above& ab) { return ab.total; };
  return clip_search(t, a, duration, total_time, false);
}

ClipResult clip_single(std::span<const double> t, std::span<const double> a, double duration) {
  require_clip_input(t, a, duration, "3 ms clip (single)");
  const auto longest_interval = [](const Above& ab) { return ab.longest; };
  return clip_search(t, a, duration, longest_interval, true);
}

// ---- BrIC (§7.2) ------------------------------------------------------------------

double bric(std::span<const double> wx, std::span<const double> wy, std::span<const double> wz,
            const BricCritical& critical) {
  require_same_length(wx, wy, "BrIC wx", "BrIC wy");
  require_same_length(wx, wz, "BrIC wx", "BrIC wz");
  if (wx.empty()) throw std::invalid_argument("BrIC: empty history");
  auto peak = [](std::span<const double> w) {
    double m = 0;
    for (double v : w) m = std::max(m, std::abs(v));
    return m;
  };
  // Each axis its own channel (the digest notes pyisomme's x-for-all bug).
  const double rx = peak(wx) / critical.wx, ry = peak(wy) / critical.wy, rz = peak(wz) / critical.wz;
  return std::sqrt(rx * rx + ry * ry + rz * rz);
}

// ---- Head excursion (§7.2) --------------------------------------------------------

ExcursionFrame checked_excursion_frame(const ExcursionFrame& f) {
  ExcursionFrame n;
  const std::pair<const Vec3*, Vec3*> axes[3] = {
      {&f.forward, &n.forward}, {&f.lateral, &n.lateral}, {&f.vertical, &n.vertical}};
  const char* names[3] = {"forward", "lateral", "vertical"};
  for (int k = 0; k < 3; ++k) {
    const Vec3& a = *axes[k].first;
    const double l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!(l > 0) || !std::isfinite(l))
      throw std::invalid_argument(fmt::format("head excursion: the {} axis is the zero vector", names[k]));
    *axes[k].second = {a[0] / l, a[1] / l, a[2] / l};
  }
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const Vec3 &a = *axes[i].second, &b = *axes[j].second;
      const double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
      if (std::abs(d) > 1e-6)
        throw std::invalid_argument(fmt::format("head excursion: the {} and {} axes are not orthogonal (cosine {:.6g})",
                                                names[i], names[j], d));
    }
  return n;
}

ExcursionResult head_excursion(std::span<const double> t, std::span<const Vec3> head, std::span<const Vec3> reference,
                               std::span<const std::array<double, 9>> rotation, const ExcursionFrame& frame_in) {
  require_time_axis(t, "head excursion");
  if (head.size() != t.size())
    throw std::invalid_argument(
        fmt::format("head excursion: mismatched lengths: head has {} samples, time has {}", head.size(), t.size()));
  if (!reference.empty() && reference.size() != t.size())
    throw std::invalid_argument(fmt::format("head excursion: mismatched lengths: reference has {} samples, time has {}",
                                            reference.size(), t.size()));
  if (!rotation.empty() && rotation.size() != t.size())
    throw std::invalid_argument(fmt::format("head excursion: mismatched lengths: rotation has {} samples, time has {}",
                                            rotation.size(), t.size()));
  const ExcursionFrame e = checked_excursion_frame(frame_in);
  // Q^T p: the relative position in the reference body's axes (global at t = 0).
  auto body = [&](std::size_t i) {
    Vec3 p = head[i];
    if (!reference.empty()) p = sub(p, reference[i]);
    if (rotation.empty()) return p;
    const auto& q = rotation[i];
    return Vec3{q[0] * p[0] + q[3] * p[1] + q[6] * p[2], q[1] * p[0] + q[4] * p[1] + q[7] * p[2],
                q[2] * p[0] + q[5] * p[1] + q[8] * p[2]};
  };
  const Vec3 p0 = body(0);
  ExcursionResult r;
  for (auto& s : r.series) s.resize(t.size());
  r.forward.t = r.lateral.t = r.vertical.t = r.resultant.t = t[0];
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Vec3 d = sub(body(i), p0);
    const double c[3] = {dot(d, e.forward), dot(d, e.lateral), dot(d, e.vertical)};
    for (int k = 0; k < 3; ++k) r.series[static_cast<std::size_t>(k)][i] = c[k];
    r.series[3][i] = norm(d);
    if (c[0] > r.forward.value) r.forward = {c[0], t[i]};
    if (std::abs(c[1]) > std::abs(r.lateral.value)) r.lateral = {c[1], t[i]};
    if (std::abs(c[2]) > std::abs(r.vertical.value)) r.vertical = {c[2], t[i]};
    if (r.series[3][i] > r.resultant.value) r.resultant = {r.series[3][i], t[i]};
  }
  return r;
}

// ---- Nij (§7.3) -------------------------------------------------------------------

NijIntercepts nij_intercepts(std::string_view dummy) {
  // §7.3 table: {Fz tension, Fz compression, My flexion, My extension}.
  static const std::map<std::string, NijIntercepts, std::less<>> table = {
      {"hybrid3_50m", {6806, 6160, 310, 135}},  // [V pyisomme]
      {"hybrid3_5f", {4287, 3880, 155, 67}},    // in position [V]
      {"hybrid3_5f_oop", {3880, 3880, 155, 61}},
      {"thor", {4200, 6400, 88.1, 117}},      // as coded in pyisomme [V code; M origin]
      {"hybrid3_6yo", {2800, 2800, 93, 37}},  // OOP [M FMVSS 208]
      {"hybrid3_3yo", {2120, 2120, 68, 27}},  // OOP [M FMVSS 208]
      {"crabi_12m", {1460, 1460, 43, 17}},    // OOP [M FMVSS 208]
  };
  if (auto it = table.find(dummy); it != table.end()) return it->second;
  std::string known;
  for (const auto& [k, v] : table) known += fmt::format("{}{}", known.empty() ? "" : ", ", k);
  throw std::invalid_argument(fmt::format("Nij: unknown dummy '{}' (known: {})", dummy, known));
}

NijResult nij(std::span<const double> t, std::span<const double> fx, std::span<const double> fz,
              std::span<const double> my, const NijIntercepts& c, double condyle_offset) {
  require_same_length(t, fz, "time", "Nij Fz");
  require_same_length(t, my, "time", "Nij My");
  if (fx.empty()) {
    if (condyle_offset != 0)
      throw std::invalid_argument(
          fmt::format("Nij: Fx is needed for the occipital condyle correction (offset {} m); pass offset 0 to skip it",
                      condyle_offset));
  } else {
    require_same_length(t, fx, "time", "Nij Fx");
  }
  require_time_axis(t, "Nij");
  for (double v : {c.fz_tension, c.fz_compression, c.my_flexion, c.my_extension})
    if (!(v > 0)) throw std::invalid_argument(fmt::format("Nij: intercepts must be positive (got {})", v));
  NijResult r;
  r.series.resize(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double moc = my[i] - (fx.empty() ? 0.0 : fx[i] * condyle_offset);  // My_OC = My - Fx·d
    const bool tension = fz[i] >= 0, flexion = moc >= 0;
    const double v = std::abs(fz[i]) / (tension ? c.fz_tension : c.fz_compression) +
                     std::abs(moc) / (flexion ? c.my_flexion : c.my_extension);
    r.series[i] = v;
    NijPeak& p = tension ? (flexion ? r.ntf : r.nte) : (flexion ? r.ncf : r.nce);
    if (v > p.value) p = {v, t[i]};
    if (v > r.max.value) r.max = {v, t[i]};
  }
  return r;
}

// ---- VC (§7.4) --------------------------------------------------------------------

VcConstants vc_constants(std::string_view code) {
  // §7.4 (pyisomme vc.py): ISO-MME dummy code -> {SF, DC in m}.
  static const std::map<std::string, VcConstants, std::less<>> table = {
      {"H3", {1.3, 0.229}}, {"HF", {1.3, 0.187}}, {"HM", {1.3, 0.254}}, {"Y6", {1.3, 0.122}},
      {"Y7", {1.3, 0.143}}, {"YA", {1.3, 0.166}}, {"BS", {1.0, 0.175}}, {"E2", {1.0, 0.140}},
      {"ER", {1.0, 0.140}}, {"S2", {1.0, 0.138}}, {"WF", {1.0, 0.138}}, {"WS", {1.0, 0.170}},
  };
  if (auto it = table.find(code); it != table.end()) return it->second;
  throw std::invalid_argument(
      fmt::format("VC: unknown dummy code '{}' (known: H3 HF HM Y6 Y7 YA BS E2 ER S2 WF WS)", code));
}

VcResult viscous_criterion(std::span<const double> t, std::span<const double> deflection, const VcConstants& c,
                           int cfc) {
  require_same_length(t, deflection, "time", "VC deflection");
  const double dt = uniform_step(t, "VC deflection");
  if (!(c.deformation_constant > 0))
    throw std::invalid_argument(fmt::format("VC: deformation constant {} m must be positive", c.deformation_constant));
  const std::vector<double> d =
      cfc == 0 ? std::vector<double>(deflection.begin(), deflection.end()) : cfc_filter(deflection, dt, cfc);
  const std::size_t n = d.size();
  VcResult r;
  r.series.assign(n, 0.0);
  r.t = t[0];
  for (std::size_t i = 2; i + 2 < n; ++i) {
    const double v = (8.0 * (d[i + 1] - d[i - 1]) - (d[i + 2] - d[i - 2])) / (12.0 * dt);  // 5-point stencil
    r.series[i] = c.scale * v * d[i] / c.deformation_constant;
    if (r.series[i] > r.value) {
      r.value = r.series[i];
      r.t = t[i];
    }
  }
  return r;
}

// ---- Chest deflection, Rmax (§7.4) ------------------------------------------------

namespace {
void require_pair(std::span<const Vec3> a, std::span<const Vec3> b) {
  if (a.size() != b.size())
    throw std::invalid_argument(fmt::format(
        "chest deflection: mismatched lengths: point a has {} samples, point b has {}", a.size(), b.size()));
  if (a.empty()) throw std::invalid_argument("chest deflection: empty history");
}
}  // namespace

std::vector<double> deflection_distance(std::span<const Vec3> a, std::span<const Vec3> b) {
  require_pair(a, b);
  const double l0 = norm(sub(a[0], b[0]));
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = l0 - norm(sub(a[i], b[i]));
  return d;
}

std::vector<double> deflection_along(std::span<const Vec3> a, std::span<const Vec3> b, const Vec3& axis) {
  require_pair(a, b);
  const double l = norm(axis);
  if (!(l > 0)) throw std::invalid_argument("chest deflection: the axis is the zero vector");
  const Vec3 e{axis[0] / l, axis[1] / l, axis[2] / l};
  const Vec3 r0 = sub(a[0], b[0]);
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec3 dr = sub(r0, sub(a[i], b[i]));
    d[i] = dr[0] * e[0] + dr[1] * e[1] + dr[2] * e[2];
  }
  return d;
}

RmaxResult rmax(std::span<const double> t, std::span<const std::vector<Vec3>> channels) {
  require_time_axis(t, "Rmax");
  if (channels.empty()) throw std::invalid_argument("Rmax: no deflection channels");
  RmaxResult r;
  r.t = t[0];
  for (std::size_t k = 0; k < channels.size(); ++k) {
    const auto& ch = channels[k];
    if (ch.size() != t.size())
      throw std::invalid_argument(
          fmt::format("Rmax: mismatched lengths: channel {} has {} samples, time has {}", k, ch.size(), t.size()));
    for (std::size_t i = 0; i < ch.size(); ++i) {
      const double R = norm(sub(ch[i], ch[0]));  // R(t) = |ΔX, ΔY, ΔZ| from t = 0
      if (R > r.value) r = {R, t[i], k};
    }
  }
  return r;
}

Vec3 irtracc_point(double length, double theta_y, double theta_z, double delta) {
  const double cy = std::cos(theta_y), sy = std::sin(theta_y), cz = std::cos(theta_z), sz = std::sin(theta_z);
  return {delta * sy + length * cy * cz, length * sz, delta * cy - length * sy * cz};
}

// ---- rIRV ------------------------------------------------------------------------

IrvTable irv_table_3yo() {
  // Issue 9's 3-year-old table (SI: m, N, N·m, m/s).
  return {"3-year-old",
          {{"HIC", 570.0},
           {"head_excursion", 0.55},
           {"Nij", 1.0},
           {"lower_neck_Fy", 273.0},
           {"lower_neck_Fz", -1380.0},
           {"lower_neck_Mx", 16.5},
           {"sternum_displacement", 0.034},
           {"VCmax", 0.74}}};
}

double rirv(const IrvTable& table, std::string_view criterion, double value) {
  auto it = table.values.find(criterion);
  if (it == table.values.end()) {
    std::string known;
    for (const auto& [k, v] : table.values) known += fmt::format("{}{}", known.empty() ? "" : ", ", k);
    throw std::invalid_argument(
        fmt::format("rIRV: no reference value for '{}' in table '{}' (known: {})", criterion, table.name, known));
  }
  if (it->second == 0)
    throw std::invalid_argument(fmt::format("rIRV: reference value of '{}' in table '{}' is 0", criterion, table.name));
  return value / it->second;
}

}  // namespace hbm
