#pragma once
// 1D seat belt elements: *ELEMENT_SEATBELT with *MAT_SEATBELT (*MAT_B01),
// docs/theory/seatbelts.md. Tension only; the force is the loading curve of
// the engineering strain eps = l / l0 - 1 (l0: the unstretched length, which
// sliprings and retractors change, solver/belts.hpp); on unloading the
// unloading curve shifted along the strain axis to meet the loading curve at
// the largest strain reached (LS-DYNA Keyword User's Manual Vol. II, *MAT_B01).
// Mass MPUL l0 lumped half to each node. The internal edge elements of a 2D
// belt carry a share of the curve's force and no mass (set_shares).

#include <algorithm>
#include <cmath>
#include <vector>

#include "elements/belt_curve.hpp"
#include "elements/structural_block.hpp"

namespace hbm {

class SeatbeltBlock final : public StructuralBlock {
 public:
  /// `unload` empty: unloading and reloading along `load` (elastic).
  SeatbeltBlock(BeltCurve load, BeltCurve unload, double mpul, double lmin, int n)
      : load_(std::move(load)), unload_(std::move(unload)), mpul_(mpul), lmin_(lmin) {
    kind = StructuralKind::seatbelt;
    npe = 2;
    one_chunk = true;  // elements passing a slipring change their nodes (solver/belts.cpp)
    slack_.assign(n, 0.0), l0_.assign(n, 0.0), eps_max_.assign(n, 0.0), shift_.assign(n, 0.0);
    force_.assign(n, 0.0), length_.assign(n, 0.0), inv_meff_.assign(n, 0.0);
    deleted.assign(n, 0);
    smax_ = std::max(load_.max_slope(), unload_.empty() ? 0.0 : unload_.max_slope());
  }

  /// Initial slack SLEN per element (before initialize).
  void set_slack(std::vector<double> slack) { slack_ = std::move(slack); }
  /// Elements stored on a retractor's spool (before initialize): > 0 the fed
  /// length LFED, which is also the belt their mass comes from; 0: not stored.
  void set_stored(std::vector<double> lfed) { stored_ = std::move(lfed); }
  /// Per element (before initialize): the fraction of the curves' force it
  /// carries and the fraction of MPUL l0 it lumps to its nodes.
  void set_shares(std::vector<double> force, std::vector<double> mass) {
    share_ = std::move(force), mass_share_ = std::move(mass);
  }

  void initialize(const double* x0) override {
    for (int e = 0; e < size(); ++e) {
      length_[e] = length(x0, e);
      l0_[e] = length_[e] + slack_[e];
    }
    mass_l0_ = l0_;
    for (std::size_t e = 0; e < stored_.size(); ++e)
      if (stored_[e] > 0.0) deleted[e] = 1, mass_l0_[e] = l0_[e] = stored_[e];
  }

  /// A stored element fed off the spool (false) or wound back onto it (true).
  void set_stored_state(int e, bool stored) {
    deleted[e] = stored ? 1 : 0;
    force_[e] = 0.0, eps_max_[e] = 0.0, shift_[e] = 0.0;
  }
  bool stored(int e) const { return deleted[e] != 0; }

  void add_mass(const double*, double* mass, double*) const override {
    for (int e = 0; e < size(); ++e) {
      const double half = 0.5 * mpul_ * mass_l0_[e] * (mass_share_.empty() ? 1.0 : mass_share_[e]);
      mass[conn[2 * e]] += half;
      mass[conn[2 * e + 1]] += half;
    }
  }

  void initial_steps(const double*, const double* mass, const double*, std::vector<double>& dt) override {
    dt.assign(size(), 1e300);
    for (int e = 0; e < size(); ++e) {
      set_inv_meff(e, mass);
      dt[e] = step(e);
    }
  }

  void compute(int begin, int end, const StepContext&, const NodeArrays& nodes, ChunkResult& out) override {
    double dt_min = 1e300;
    int dt_elem = -1;
    for (int e = begin; e < end; ++e) {
      if (deleted[e]) continue;  // stored on a retractor's spool
      const std::size_t p = 3 * static_cast<std::size_t>(conn[2 * e]), q = 3 * static_cast<std::size_t>(conn[2 * e + 1]);
      const double d[3] = {nodes.x[q] - nodes.x[p], nodes.x[q + 1] - nodes.x[p + 1], nodes.x[q + 2] - nodes.x[p + 2]};
      const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const double F = share(e) * update_force(e, l / l0_[e] - 1.0);
      out.internal_energy += 0.5 * (force_[e] + F) * (l - length_[e]);  // work of the axial force, trapezoidal
      force_[e] = F, length_[e] = l;
      if (F > 0.0 && l > 0.0) {
        const double s = F / l;  // tension pulls n1 toward n2
        for (int k = 0; k < 3; ++k) nodes.f[p + k] += s * d[k], nodes.f[q + k] -= s * d[k];
      }
      const double dt = step(e);
      if (dt < dt_min) dt_min = dt, dt_elem = e;
    }
    if (dt_elem >= 0 && dt_min < out.dt_min) out.dt_min = dt_min, out.dt_min_element = dt_elem;
  }

  void output(std::vector<double>& value) const override { value = force_; }
  double output_value(int e) const override { return force_[e]; }
  const char* output_name() const override { return "axial_force"; }
  std::size_t bytes() const override { return size() * (2 * sizeof(std::int32_t) + sizeof(int) + 1 + 9 * sizeof(double)); }

  // --- for sliprings and retractors (solver/belts.hpp), between element passes ---
  /// The tension of block-local element e at length l and unstretched length l0
  /// on its present loading/unloading branch (its history is not changed).
  double trial_force(int e, double l, double l0) const { return share(e) * force_of(e, l / l0 - 1.0); }
  double unstretched(int e) const { return l0_[e]; }
  void set_unstretched(int e, double l0) { l0_[e] = l0; }
  double force(int e) const { return force_[e]; }
  /// Length at the last element pass.
  double current_length(int e) const { return length_[e]; }
  double lmin() const { return lmin_; }
  /// Element e now joins nodes n1, n2 at positions x (a belt element passing a
  /// slipring): its length, and its stable step from the masses of its new nodes.
  void reconnect(int e, int n1, int n2, const double* x, const double* mass) {
    conn[2 * e] = n1, conn[2 * e + 1] = n2;
    length_[e] = length(x, e);
    set_inv_meff(e, mass);
  }
  /// The axial stiffness bound dF/deps (largest slope of the curves).
  double max_slope() const { return smax_; }

 private:
  double share(int e) const { return share_.empty() ? 1.0 : share_[e]; }
  /// 1 / m_eff of element e's two nodes, m_eff = m1 m2 / (m1 + m2) (one massless node: the other's mass).
  void set_inv_meff(int e, const double* mass) {
    const double m1 = mass[conn[2 * e]], m2 = mass[conn[2 * e + 1]];
    const double m = m1 > 0 && m2 > 0 ? m1 * m2 / (m1 + m2) : std::max(m1, m2);
    inv_meff_[e] = m > 0.0 ? 1.0 / m : 0.0;
  }
  /// Force on the present branch: loading above the largest strain reached, else the shifted unloading curve.
  double force_of(int e, double eps) const {
    if (eps <= 0.0) return 0.0;
    if (unload_.empty() || eps >= eps_max_[e]) return load_(eps);
    return std::min(unload_(eps - shift_[e]), load_(eps_max_[e]));
  }
  double update_force(int e, double eps) {
    if (!unload_.empty() && eps > eps_max_[e]) {
      eps_max_[e] = eps;
      // The unloading curve shifted so that it passes through (eps_max, L(eps_max)).
      shift_[e] = eps - unload_.inverse(load_(eps));
    }
    return force_of(e, eps);
  }
  /// dt = sqrt(2 m_eff l0 / S): with k = S / l0 this is 2 / omega for the
  /// Gershgorin bound omega^2 <= 2 k (1/m1 + 1/m2); a uniform chain gives
  /// dt = l0 sqrt(MPUL / S) = l0 / c, the wave transit time of one element.
  double step(int e) const {
    if (!(smax_ > 0.0) || !(inv_meff_[e] > 0.0)) return 1e300;
    return std::sqrt(2.0 * l0_[e] / (share(e) * smax_ * inv_meff_[e]));
  }
  double length(const double* x, int e) const {
    const double* p = x + 3 * static_cast<std::size_t>(conn[2 * e]);
    const double* q = x + 3 * static_cast<std::size_t>(conn[2 * e + 1]);
    return std::sqrt((q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) + (q[2] - p[2]) * (q[2] - p[2]));
  }

  BeltCurve load_, unload_;
  double mpul_, lmin_, smax_ = 0.0;
  std::vector<double> slack_, stored_, share_, mass_share_, l0_, mass_l0_, eps_max_, shift_, force_, length_, inv_meff_;
};

}  // namespace hbm
