#pragma once
// *SECTION_SHELL ELFORM 2 (Belytschko-Lin-Tsay) elements of one part: the
// per-element kernel of elements/shell_bt.hpp over a chunk, with the
// through-thickness stresses, law states and stored hourglass forces in
// contiguous arrays. Acts on translational and rotational DOFs.
// With an eroding law (shell::ErodingShellLaw) an element is deleted when
// enough of its points have failed or its step falls below TDEL/DTMIN: its
// forces stop and its accumulated internal energy moves to the eroded energy
// (docs/theory/erosion.md). A *MAT_NULL block computes nothing.
// contiguous arrays. Acts on translational and rotational DOFs. With
// ShellParams::thickness_update (*CONTROL_SHELL ISTUPD 1) the per-element
// thickness follows the kernel's mid-surface normal strain.
// The elastic law without the thickness update runs four elements at a time
// in lanes (the same templated kernel, shell::bt_step_t<Lanes>); other laws,
// groups with a deleted or degenerate element and the remainder run one by one.

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "elements/shell_erosion.hpp"
#include "elements/lanes.hpp"
#include "elements/shell_laws.hpp"
#include "elements/shell_like_block.hpp"

namespace hbm {

template <class Law>
class ShellBlock final : public ShellLikeBlock {
 public:
  /// `thickness`: per element (from *ELEMENT_SHELL_THICKNESS or the section's T1);
  /// `rotascl`: *CONTROL_SHELL ROTASCL, a factor on the rotational inertia.
  ShellBlock(Law law, shell::ShellParams p, std::vector<double> thickness, double rotascl = 1.0)
      : ShellLikeBlock(std::move(thickness)), law_(std::move(law)), p_(p), rotascl_(rotascl) {
    kind = StructuralKind::shell;
    const std::size_t n = t_.size();
    sigma_.assign(n * shell::kStressComponents * p_.nip, 0.0);
    state_.assign(n * p_.nip, typename Law::State{});
    hg_.assign(n * shell::kHourglassForces, 0.0);  // hourglass (IHQ 4-5) and drill moments (all IHQ)
    if constexpr (shell::law_erodes<Law>()) eroder_.init(law_, n, p_.nip);
  }

  bool rotational() const override { return true; }

  void initialize(const double*) override {}

  void add_mass(const double* x0, double* mass, double* inertia) const override {
    const double E = law_.elastic_modulus(), nu = law_.poisson_ratio();
    const bool stiff = shell::law_carries_stress<Law>() && E > 0.0;
    for (int e = 0; e < size(); ++e) {
      double X[4], Y[4], Z[4];
      gather(x0, e, X, Y, Z);
      const double A = shell_area(X, Y, Z), t = t_[e];
      const double Ls = shell::characteristic_length(X, Y, Z, A);
      const double s = stiff ? rotational_inertia_scale(p_.shear_factor, E, nu, Ls, t, A) : 1.0;
      add_lumped_mass(X, Y, Z, e, p_.rho, mass, inertia, rotascl_ * s);
    }
  }

  void initial_steps(const double* x0, const double*, const double*, std::vector<double>& dt) override {
    dt.resize(size());
    for (int e = 0; e < size(); ++e) {
      double X[4], Y[4], Z[4];
      gather(x0, e, X, Y, Z);
      if constexpr (!shell::law_carries_stress<Law>()) {
        dt[e] = 1e300;  // no stiffness: no step limit (as ChunkResult's "none")
        continue;
      }
      dt[e] = shell::critical_step(X, Y, Z, law_.elastic_modulus(), law_.poisson_ratio(), p_.rho);
    }
  }

  /// Laws with a lane update (four elements at a time); at most kMaxLanePoints through the thickness.
  static constexpr bool kLaneLaw = std::is_same_v<Law, shell::ShellElasticLaw>;
  static constexpr int kMaxLanePoints = 10;

  /// Lane path off (tests: compare the lane and the scalar paths).
  void set_lanes(bool on) { lanes_ = on; }

  void compute(int begin, int end, const StepContext& ctx, const NodeArrays& nodes, ChunkResult& out) override {
    if constexpr (!shell::law_carries_stress<Law>()) return;  // *MAT_NULL: mass only
    int e = begin;
    if constexpr (kLaneLaw) {
      if (lanes_ && !p_.thickness_update && p_.nip <= kMaxLanePoints)
        for (; e + kLanes <= end; e += kLanes) {
          bool any_deleted = false;
          for (int l = 0; l < kLanes; ++l) any_deleted |= deleted[e + l] != 0;
          if (any_deleted || !lanes4(e, ctx.dt, nodes, out))
            for (int l = 0; l < kLanes; ++l) one(e + l, ctx, nodes, out);
        }
    }
    for (; e < end; ++e) one(e, ctx, nodes, out);
  }

  /// Failed through-thickness points of element e (0 for laws that cannot fail).
  int failed_points(int e) const {
    if constexpr (shell::law_erodes<Law>())
      return shell::ShellEroder::failed_layers(law_, &state_[static_cast<std::size_t>(e) * p_.nip], 1, p_.nip);
    return 0;
  }

  /// Law state of point k of element e (bottom first).
  const typename Law::State& point_state(int e, int k) const { return state_[static_cast<std::size_t>(e) * p_.nip + k]; }
  const Law& law() const { return law_; }

  int points() const override { return p_.nip; }
  void point_values(int e, double* stress, double* plastic) const override {
    const std::size_t k = static_cast<std::size_t>(e) * p_.nip;
    shell_point_values(law_, &sigma_[k * shell::kStressComponents], &state_[k], p_.nip, stress, plastic);
  }

  /// Largest von Mises stress (plane stress part) over the thickness points.
  void output(std::vector<double>& value) const override { von_mises_max(sigma_, p_.nip, value); }
  const char* output_name() const override { return "von_mises_max"; }

  /// von_mises_max and the stress resultants per unit length in the element's
  /// co-rotational frame (e1 along the first side): N (force), M (moment), Q (shear).
  std::vector<std::string> output_names() const override { return resultant_names(); }
  void outputs(std::vector<std::vector<double>>& values) const override {
    resultant_values(sigma_, 1, p_.nip, p_.lobatto, values);
    output(values[0]);
  }
  std::size_t bytes() const override {
    return size() * (4 * sizeof(std::int32_t) + sizeof(int) + 1 + sizeof(double)) +
           (sigma_.size() + hg_.size()) * sizeof(double) + eroder_.bytes() + state_.size() * sizeof(typename Law::State);
  }

  /// Through-thickness stresses of element e (5 per point, co-rotational, bottom first).
  const double* stress(int e) const { return &sigma_[static_cast<std::size_t>(e) * shell::kStressComponents * p_.nip]; }

 private:
  /// One element by the scalar kernel (the reference of the lane path).
  void one(int e, const StepContext& ctx, const NodeArrays& nodes, ChunkResult& out) {
    constexpr int S = shell::kStressComponents;
    if (deleted[e]) return;
    shell::ShellNodes n;
    for (int a = 0; a < 4; ++a) {
      const std::size_t i = 3 * static_cast<std::size_t>(conn[4 * e + a]);
      n.x[a] = nodes.x[i], n.y[a] = nodes.x[i + 1], n.z[a] = nodes.x[i + 2];
      n.vx[a] = nodes.v[i], n.vy[a] = nodes.v[i + 1], n.vz[a] = nodes.v[i + 2];
      n.wx[a] = nodes.w[i], n.wy[a] = nodes.w[i + 1], n.wz[a] = nodes.w[i + 2];
    }
    shell::ShellParams p = p_;
    p.thickness = t_[e];
    shell::ShellForces f;
    const shell::StepResult r =
        shell::bt_step(n, p, law_, ctx.dt, &sigma_[static_cast<std::size_t>(e) * S * p_.nip],
                       &state_[static_cast<std::size_t>(e) * p_.nip],
                       hg_.empty() ? nullptr : &hg_[static_cast<std::size_t>(e) * shell::kHourglassForces], f);
    if (!r.ok) {
      if constexpr (shell::law_erodes<Law>()) {
        erode(e, out);  // a degenerated element of an eroding material is deleted
      } else if (out.inverted_element < 0) {
        out.inverted_element = e;
      }
      return;
    }
    t_[e] = r.thickness;
    out.internal_energy += r.internal_energy;
    out.hourglass_energy += r.hourglass_energy;
    scatter(nodes, e, f, true);
    if constexpr (shell::law_erodes<Law>()) {
      if (eroder_.must_delete(e, r.internal_energy, failed_points(e), r.dt_crit)) {
        erode(e, out);
        return;
      }
    }
    if (r.dt_crit < out.dt_min) out.dt_min = r.dt_crit, out.dt_min_element = e;
  }

  /// Elements e..e+3 in lanes by shell::bt_step_t<Lanes> (kLaneLaw, no
  /// thickness update): the same arithmetic as one(), results stored and
  /// summed in element order. Returns false, touching nothing, when one of
  /// the four is degenerate (one() then reports it).
  bool lanes4(int e, double dt, const NodeArrays& nodes, ChunkResult& out) {
    constexpr int S = shell::kStressComponents;
    const int ns = S * p_.nip;
    const int idx[kLanes] = {e, e + 1, e + 2, e + 3};
    shell::ShellNodesT<Lanes> n;
    gather_lanes<4>(nodes.x, conn.data(), idx, n.x, n.y, n.z);
    gather_lanes<4>(nodes.v, conn.data(), idx, n.vx, n.vy, n.vz);
    gather_lanes<4>(nodes.w, conn.data(), idx, n.wx, n.wy, n.wz);
    Lanes t, sg[S * kMaxLanePoints], hg[shell::kHourglassForces];
    const bool stiff = !hg_.empty();  // always: hourglass forces (IHQ 4-5) and drill moments
    for (int l = 0; l < kLanes; ++l) {
      const std::size_t k = static_cast<std::size_t>(e + l);
      t[l] = t_[k];
      for (int q = 0; q < ns; ++q) sg[q][l] = sigma_[k * ns + q];
      if (stiff)
        for (int m = 0; m < shell::kHourglassForces; ++m) hg[m][l] = hg_[k * shell::kHourglassForces + m];
    }
    typename Law::State st[kMaxLanePoints]{};  // the elastic law has no state
    shell::ShellForcesT<Lanes> f;
    const shell::StepResultT<Lanes> r = shell::bt_step_t<Lanes>(n, p_, t, law_, dt, sg, st, stiff ? hg : nullptr, f);
    if (!r.ok) return false;
    for (int l = 0; l < kLanes; ++l) {
      const std::size_t k = static_cast<std::size_t>(e + l);
      for (int q = 0; q < ns; ++q) sigma_[k * ns + q] = sg[q][l];
      if (stiff)
        for (int m = 0; m < shell::kHourglassForces; ++m) hg_[k * shell::kHourglassForces + m] = hg[m][l];
      out.internal_energy += r.internal_energy[l];
      out.hourglass_energy += r.hourglass_energy[l];
      for (int a = 0; a < 4; ++a) {  // a triangle's slot 4 is node 3 in the connectivity
        const std::size_t i = 3 * static_cast<std::size_t>(conn[4 * k + a]);
        nodes.f[i] -= f.fx[a][l], nodes.f[i + 1] -= f.fy[a][l], nodes.f[i + 2] -= f.fz[a][l];
        nodes.m[i] -= f.mx[a][l], nodes.m[i + 1] -= f.my[a][l], nodes.m[i + 2] -= f.mz[a][l];
      }
      if (r.dt_crit[l] < out.dt_min) out.dt_min = r.dt_crit[l], out.dt_min_element = e + l;
    }
    return true;
  }

  /// Deletes element e: no more forces, its internal energy becomes eroded energy.
  void erode(int e, ChunkResult& out) { eroder_.erode(e, deleted, out); }

  static double shell_area(const double* X, const double* Y, const double* Z) {
    shell::Geometry g;
    return shell::corotational_geometry(X, Y, Z, g) ? g.area : 0.0;
  }

  Law law_;
  shell::ShellParams p_;
  double rotascl_;
  std::vector<double> sigma_;
  std::vector<typename Law::State> state_;
  std::vector<double> hg_;
  shell::ShellEroder eroder_;  ///< deletion bookkeeping (eroding laws only)
  bool lanes_ = true;           ///< lane path on (kLaneLaw)
};

}  // namespace hbm
