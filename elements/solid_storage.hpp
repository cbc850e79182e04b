#pragma once
// Per-element state common to every solid block: the law, stress and law state
// per integration point, accumulated internal energy, initial volume.

#include <cmath>
#include <vector>

#include "elements/lanes.hpp"
#include "elements/solid_block.hpp"
#include "elements/solid_common.hpp"
#include "materials/lane_update.hpp"
#include "materials/material.hpp"
#include "solver/lane_tensor.hpp"

namespace hbm {

/// Storage and bookkeeping shared by the solid formulations; NP points per element.
template <class Law, int NP>
class SolidBlockStorage : public SolidBlock {
 public:
  SolidBlockStorage(Law law, SolidFormulation f, int num_elements)
      : law_(std::move(law)), tdel_(law_deletion_step(law_)), bulk_viscosity_(law_bulk_viscosity(law_)) {
    formulation = f;
    npe = nodes_per_element(f);
    stress_.assign(static_cast<std::size_t>(num_elements) * NP, Sym6{});
    state_.assign(static_cast<std::size_t>(num_elements) * NP, law_.initial_state());
    energy_.assign(num_elements, 0.0);
    v0_.assign(num_elements, 0.0);
    deleted.assign(num_elements, 0);
  }

  void output(std::vector<double>& stress, std::vector<double>& plastic, std::vector<double>& history) const override {
    output_points<Law, NP>(law_, stress_, state_, stress, plastic, history);
  }
  std::vector<std::string> history_names() const override { return law_history_names<Law>(); }
  int points() const override { return NP; }
  void point_values(int e, double* stress, double* plastic) const override {
    for (int p = 0; p < NP; ++p) {
      const std::size_t k = static_cast<std::size_t>(e) * NP + p;
      const Sym6& s = stress_[k];
      const double v[6] = {s.xx, s.yy, s.zz, s.xy, s.yz, s.zx};
      for (int c = 0; c < 6; ++c) stress[6 * p + c] = v[c];
      plastic[p] = law_.plastic_strain(state_[k]);
    }
  }
  double density() const override { return law_.density(); }
  double initial_wave_modulus() const override { return law_.initial_wave_modulus(); }
  bool erodes() const override { return law_can_fail<Law>(law_); }
  std::size_t bytes() const override {
    const std::size_t per_element = nodes_per_elem() * sizeof(std::int32_t) + sizeof(int) + 1 + 2 * sizeof(double) +
                                    NP * (sizeof(Sym6) + sizeof(typename Law::State));
    return size() * per_element + (mass_scale.size() + step_scale.size()) * sizeof(double) + extra_bytes();
  }

  void initial_steps(const double* x0, double q2, std::vector<double>& dt) const override {
    const double c = std::sqrt(law_.initial_wave_modulus() / law_.density());
    const double q2e = bulk_viscosity_ ? q2 : 0.0;
    dt.resize(this->size());
    for (int e = 0; e < this->size(); ++e)
      dt[e] = stable_step(step_factor(e) * characteristic_length(x0, e), c, 0.0, 0.0, q2e, xi_hg_);
  }

 protected:
  virtual std::size_t extra_bytes() const { return 0; }
  /// L_e of element e at coordinates x (LS-DYNA: V/A_max for hexes, smallest altitude for tets).
  virtual double characteristic_length(const double* x, int e) const = 0;

  double scale(int e) const { return mass_scale.empty() ? 1.0 : mass_scale[e]; }
  /// Free-surface factor F_e of element e's step (1 where none is set).
  double step_factor(int e) const { return step_scale.empty() ? 1.0 : step_scale[e]; }

  /// An inverted element erodes when its law can fail; otherwise it stops the run.
  void handle_inverted(int e, ChunkResult& out) {
    if (erodes()) {
      erode(e, out);
    } else if (out.inverted_element < 0) {
      out.inverted_element = e;
    }
  }

  /// Deletes element e once (a failed point and TDEL in the same step count once).
  void erode(int e, ChunkResult& out) {
    if (deleted[e]) return;
    deleted[e] = 1;
    out.eroded_energy += energy_[e];
    ++out.deleted_now;
  }

  /// Calls batch(lanes, count) for the live elements of [begin, end) in
  /// groups of `W` (the last group may be shorter).
  template <int W, class Batch>
  void for_each_batch(int begin, int end, Batch&& batch) {
    int lanes[W];
    int k = 0;
    for (int e = begin; e < end; ++e) {
      if (deleted[e]) continue;
      lanes[k++] = e;
      if (k == W) {
        batch(lanes, W);
        k = 0;
      }
    }
    if (k > 0) batch(lanes, k);
  }

  /// Result of the one-point stress update of an element.
  struct OnePoint {
    Sym6 sigma;          ///< Cauchy stress at n+1 (without bulk viscosity)
    double q = 0;        ///< bulk-viscosity pressure
    double rho = 0;      ///< current (scaled) density
    double wave = 0;     ///< dilatational wave speed
    double modulus = 0;  ///< rho0 c^2 from the law
    double trd = 0;      ///< tr(D)
    double l13 = 0;      ///< V^(1/3)
    double energy = 0;   ///< internal energy increment incl. bulk viscosity
    bool failed = false;
    Mat3 R{1, 0, 0, 0, 1, 0, 0, 0, 1};
  };

  /// Law-independent kinematics of the one-point update for a batch, all
  /// lanes at once: D = sym(L) and the Hughes-Winget rotation R of the
  /// mid-step spin (L = VL / V^{n+1/2}), the rotated stress R sigma^n R^T and
  /// V^(1/3) of the current volume (for bulk viscosity and viscous hourglass).
  struct OnePointKinematics {
    Lanes d[6];      ///< rate of deformation, Voigt order
    Lanes R[9];      ///< incremental rotation, row-major
    Lanes sigma[6];  ///< R sigma^n R^T
    Lanes l13;       ///< V^(1/3), 0 for non-positive volumes
  };

  /// Fills `k` for the elements idx[0..kLanes) from V L (`VL`, row-major),
  /// the mid-step volume `vm` and the current volume `vol`.
  void one_point_kinematics(const int* idx, const Lanes* VL, Lanes vm, Lanes vol, double dt,
                            OnePointKinematics& k) const {
    const Lanes iv = vm > 0.0 ? 1.0 / vm : Lanes{};
    Lanes L[9];
    for (int c = 0; c < 9; ++c) L[c] = VL[c] * iv;
    k.d[0] = L[0], k.d[1] = L[4], k.d[2] = L[8];
    k.d[3] = 0.5 * (L[1] + L[3]), k.d[4] = 0.5 * (L[5] + L[7]), k.d[5] = 0.5 * (L[6] + L[2]);
    hughes_winget<Lanes>(0.5 * dt * (L[7] - L[5]), 0.5 * dt * (L[2] - L[6]), 0.5 * dt * (L[3] - L[1]), k.R);
    Lanes s[6];
    for (int l = 0; l < kLanes; ++l) {
      const Sym6& st = stress_[idx[l]];
      s[0][l] = st.xx, s[1][l] = st.yy, s[2][l] = st.zz, s[3][l] = st.xy, s[4][l] = st.yz, s[5][l] = st.zx;
    }
    rotate_sym(k.R, s, k.sigma);
    k.l13 = cbrt_lanes(vol);
  }

  /// One-point (constant strain) update of element e in lane l of a batch
  /// whose kinematics `k` are computed: law update, bulk viscosity, midpoint
  /// internal energy. `F` is evaluated only for hyperelastic laws.
  template <class DeformationGradient>
  OnePoint one_point_update(int e, int l, const OnePointKinematics& k, double vm, double vol, const StepContext& ctx,
                            DeformationGradient&& F) {
    PointInput in;
    in.dt = ctx.dt;
    const Sym6 d{k.d[0][l], k.d[1][l], k.d[2][l], k.d[3][l], k.d[4][l], k.d[5][l]};
    in.deps = ctx.dt * d;
    for (int c = 0; c < 9; ++c) in.R[c] = k.R[c][l];
    in.J = vol / v0_[e];
    if constexpr (Law::needs_deformation_gradient) in.F = F();
    OnePoint o;
    o.sigma = sym_lane(k.sigma, l);
    const PointResult res = law_.update(in, o.sigma, state_[e]);
    o.R = in.R;
    o.failed = res.failed;
    finish_point(e, l, k, vm, vol, ctx, res.wave_modulus, o);
    return o;
  }

  /// The one-point updates of a batch: ok[l] (a live lane with positive volumes)
  /// and, for the ok lanes, o[l]. A lane law (materials/lane_update.hpp) takes one
  /// update_lanes call for the four lanes; other laws one update() per lane.
  void one_point_updates(const int* idx, int active, const OnePointKinematics& k, Lanes vm, Lanes vol,
                         const StepContext& ctx, const Lanes* F, bool* ok, OnePoint* o) {
    bool all_ok = true;
    for (int l = 0; l < kLanes; ++l) {
      ok[l] = l < active && vol[l] > 0.0 && vm[l] > 0.0;
      all_ok = all_ok && ok[l];
    }
    if constexpr (LaneUpdateLaw<Law>) {
      LanePointInput in;
      in.dt = ctx.dt;
      for (int c = 0; c < 6; ++c) in.deps[c] = ctx.dt * k.d[c];
      for (int c = 0; c < 9; ++c) {
        in.R[c] = k.R[c];
        if constexpr (Law::needs_deformation_gradient) in.F[c] = F[c];
        else in.F[c] = lanes_of(c % 4 == 0 ? 1.0 : 0.0);
      }
      Lanes v0{};
      for (int l = 0; l < kLanes; ++l) v0[l] = v0_[idx[l]];
      in.J = vol / (v0 > 0.0 ? v0 : lanes_of(1.0));
      Lanes sigma[6];
      for (int c = 0; c < 6; ++c) sigma[c] = k.sigma[c];
      typename Law::State* s[kLanes];
      for (int l = 0; l < kLanes; ++l) s[l] = &state_[idx[l]];
      if (!all_ok) {
        // Lanes without a valid element (padding, inverted) update a scratch state at rest,
        // all with the same inputs (lane_update.hpp's contract), and are discarded.
        thread_local typename Law::State scratch;
        scratch = law_.initial_state();
        for (int l = 0; l < kLanes; ++l) {
          if (ok[l]) continue;
          s[l] = &scratch;
          for (int c = 0; c < 6; ++c) in.deps[c][l] = 0.0, sigma[c][l] = 0.0;
          for (int c = 0; c < 9; ++c) in.R[c][l] = in.F[c][l] = c % 4 == 0 ? 1.0 : 0.0;
          in.J[l] = 1.0;
        }
      }
      const Lanes m = law_.update_lanes(in, sigma, s);
      for (int l = 0; l < kLanes; ++l) {
        if (!ok[l]) continue;
        o[l].sigma = sym_lane(sigma, l);
        o[l].R = lane_mat3(k.R, l);
        finish_point(idx[l], l, k, vm[l], vol[l], ctx, m[l], o[l]);
      }
    } else {
      for (int l = 0; l < kLanes; ++l)
        if (ok[l]) o[l] = one_point_update(idx[l], l, k, vm[l], vol[l], ctx, [&] { return lane_mat3(F, l); });
    }
  }

  /// The law-independent rest of a one-point update, o.sigma holding the law's
  /// stress at n+1: stored stress, density, wave speed, bulk viscosity and the
  /// midpoint internal energy increment.
  void finish_point(int e, int l, const OnePointKinematics& k, double vm, double vol, const StepContext& ctx,
                    double wave_modulus, OnePoint& o) {
    const double dt = ctx.dt;
    const Sym6 d{k.d[0][l], k.d[1][l], k.d[2][l], k.d[3][l], k.d[4][l], k.d[5][l]};
    const Sym6 sigma_old = sym_lane(k.sigma, l);
    stress_[e] = o.sigma;
    o.modulus = wave_modulus;
    const double rho0 = law_.density() * scale(e);
    o.rho = rho0 * v0_[e] / vol;
    o.wave = std::sqrt(wave_modulus / rho0);
    o.trd = d.trace();
    o.l13 = k.l13[l];
    if (o.trd < 0.0) o.q = bulk_viscosity(o.rho, o.l13, o.wave, o.trd, q1(ctx), q2(ctx));
    o.energy = (0.5 * ddot(sigma_old + o.sigma, dt * d) - o.q * o.trd * dt) * vm;
  }

  /// Accumulates an element's energy and step into the chunk result; an
  /// element whose step fell below the law's TDEL is deleted.
  void account(int e, double energy, double dt_stable, ChunkResult& out) {
    energy_[e] += energy;
    out.internal_energy += energy;
    if (dt_stable < tdel_) {
      erode(e, out);
      return;
    }
    if (dt_stable < out.dt_min) {
      out.dt_min = dt_stable;
      out.dt_min_element = e;
    }
  }

  /// Artificial bulk viscosity coefficients of this law's elements: *CONTROL_BULK_VISCOSITY's,
  /// or 0 for a law that turns it off (the foams' BVFLAG = 0).
  double q1(const StepContext& ctx) const { return bulk_viscosity_ ? ctx.q1 : 0.0; }
  double q2(const StepContext& ctx) const { return bulk_viscosity_ ? ctx.q2 : 0.0; }

  Law law_;
  double tdel_ = 0.0;           ///< deletion step (TDEL) of the law
  bool bulk_viscosity_ = true;  ///< the law wants the artificial bulk viscosity
  double xi_hg_ = 0.0;          ///< damping ratio of viscous hourglass forces in the step (ELFORM 1, IHQ 1-3)
  std::vector<Sym6> stress_;
  std::vector<typename Law::State> state_;
  std::vector<double> energy_;  ///< accumulated internal energy per element
  std::vector<double> v0_;      ///< initial volume per element
};

}  // namespace hbm
