#pragma once
// *SECTION_BEAM ELFORM 1 (Hughes-Liu) elements of one part: the kernel of
// elements/beam_hl.hpp over a chunk, with the nodal directors, section-point
// stresses and law states in contiguous arrays. Acts on translational and
// rotational DOFs. One section (and so one integration rule) per block.

#include <cmath>
#include <cstdint>
#include <vector>

#include "elements/beam_hl.hpp"
#include "elements/structural_block.hpp"

namespace hbm {

/// Block-wide data of a Hughes-Liu part.
struct BeamParams {
  double rho = 0.0;           ///< density
  double nsm = 0.0;           ///< non-structural mass per length (*SECTION_BEAM NSM)
  double shear_factor = 1.0;  ///< SHRF
};

template <class Law>
class BeamBlock final : public StructuralBlock {
 public:
  /// `reference`: per element, a vector whose part normal to n1→n2 is the
  /// initial s axis (n3 − n1, or beam::default_reference); the factory has
  /// checked that it is not along the axis.
  BeamBlock(Law law, beam::Section section, BeamParams p, std::vector<double> reference)
      : law_(std::move(law)), sec_(section), p_(p), ref_(std::move(reference)) {
    kind = StructuralKind::beam;
    npe = 2;
    const std::size_t n = ref_.size() / 3;
    deleted.assign(n, 0);
    dir_.assign(6 * n, 0.0);
    sigma_.assign(n * beam::kStressComponents * sec_.n, 0.0);
    state_.assign(n * sec_.n, typename Law::State{});
    lumped_.assign(n, beam::Lumped{});
    force_.assign(n, 0.0);
  }

  bool rotational() const override { return true; }

  void initialize(const double* x0) override {
    for (int e = 0; e < size(); ++e) {
      const double* a = x0 + 3 * static_cast<std::size_t>(conn[2 * e]);
      const double* b = x0 + 3 * static_cast<std::size_t>(conn[2 * e + 1]);
      double* s = &dir_[6 * static_cast<std::size_t>(e)];
      beam::initial_director(a, b, &ref_[3 * static_cast<std::size_t>(e)], s);
      for (int i = 0; i < 3; ++i) s[3 + i] = s[i];
      const double L = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
      lumped_[e] = beam::lumped(L, E(), G(), p_.shear_factor, p_.rho, p_.nsm, sec_);
    }
  }

  void add_mass(const double*, double* mass, double* inertia) const override {
    for (int e = 0; e < size(); ++e)
      for (int a = 0; a < 2; ++a) {
        mass[conn[2 * e + a]] += lumped_[e].mass;
        if (inertia) inertia[conn[2 * e + a]] += lumped_[e].inertia;
      }
  }

  void initial_steps(const double* x0, const double*, const double*, std::vector<double>& dt) override {
    dt.resize(size());
    for (int e = 0; e < size(); ++e) {
      const double* a = x0 + 3 * static_cast<std::size_t>(conn[2 * e]);
      const double* b = x0 + 3 * static_cast<std::size_t>(conn[2 * e + 1]);
      const double L = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
      dt[e] = beam::critical_step(L, E(), G(), p_.shear_factor, p_.rho, sec_, lumped_[e]);
    }
  }

  void compute(int begin, int end, const StepContext& ctx, const NodeArrays& nodes, ChunkResult& out) override {
    constexpr int S = beam::kStressComponents;
    for (int e = begin; e < end; ++e) {
      if (deleted[e]) continue;
      beam::BeamNodes n;
      for (int a = 0; a < 2; ++a) {
        const std::size_t i = 3 * static_cast<std::size_t>(conn[2 * e + a]);
        for (int k = 0; k < 3; ++k) n.x[a][k] = nodes.x[i + k], n.v[a][k] = nodes.v[i + k], n.w[a][k] = nodes.w[i + k];
      }
      beam::BeamForces f;
      const std::size_t e_ = static_cast<std::size_t>(e);
      const beam::StepResult r = beam::hl_step(n, sec_, law_, p_.shear_factor, ctx.dt, &dir_[6 * e_],
                                               &sigma_[e_ * S * sec_.n], &state_[e_ * sec_.n], f);
      if (!r.ok) {
        if (out.inverted_element < 0) out.inverted_element = e;
        continue;
      }
      force_[e] = r.axial_force;
      out.internal_energy += r.internal_energy;
      const double dt = beam::critical_step(r.length, E(), G(), p_.shear_factor, p_.rho, sec_, lumped_[e]);
      if (dt < out.dt_min) out.dt_min = dt, out.dt_min_element = e;
      for (int a = 0; a < 2; ++a) {
        const std::size_t i = 3 * static_cast<std::size_t>(conn[2 * e + a]);
        for (int k = 0; k < 3; ++k) nodes.f[i + k] -= f.f[a][k], nodes.m[i + k] -= f.m[a][k];
      }
    }
  }

  void output(std::vector<double>& value) const override { value = force_; }
  const char* output_name() const override { return "axial_force"; }

  /// Section points (history.h5 /elout/beam): stress {rr, 0, 0, rs, 0, rt} in the
  /// co-rotational frame and the law's plastic strain (0 for laws without).
  int points() const override { return sec_.n; }
  void point_values(int e, double* stress_out, double* plastic) const override {
    const double* sg = stress(e);
    for (int k = 0; k < sec_.n; ++k) {
      const double* p = sg + beam::kStressComponents * k;
      const double v[6] = {p[0], 0.0, 0.0, p[1], 0.0, p[2]};
      for (int c = 0; c < 6; ++c) stress_out[6 * k + c] = v[c];
      const auto& st = state_[static_cast<std::size_t>(e) * sec_.n + k];
      if constexpr (requires { law_.plastic_strain(st); }) plastic[k] = law_.plastic_strain(st);
      else plastic[k] = 0.0;
    }
  }

  /// axial_force and the other section resultants from the section-point
  /// stresses in the co-rotational frame (r along n1-n2, s, t; point k at
  /// s = y_k, t = z_k): Q_s = int sigma_rs dA, Q_t = int sigma_rt dA,
  /// M_s = int t sigma_rr dA, M_t = int s sigma_rr dA (positive: the +t / +s
  /// fibres stretch), torque T = int (s sigma_rt - t sigma_rs) dA.
  std::vector<std::string> output_names() const override {
    return {"axial_force", "shear_force_s", "shear_force_t", "moment_s", "moment_t", "torque"};
  }
  void outputs(std::vector<std::vector<double>>& values) const override {
    values.resize(6);
    output(values[0]);
    for (int k = 1; k < 6; ++k) values[k].assign(size(), 0.0);
    for (int e = 0; e < size(); ++e) {
      const double* sg = stress(e);
      for (int k = 0; k < sec_.n; ++k) {
        const double* p = sg + beam::kStressComponents * k;
        const double w = sec_.w[k], y = sec_.y[k], z = sec_.z[k];
        values[1][e] += w * p[1];
        values[2][e] += w * p[2];
        values[3][e] += w * z * p[0];
        values[4][e] += w * y * p[0];
        values[5][e] += w * (y * p[2] - z * p[1]);
      }
    }
  }
  std::size_t bytes() const override {
    return size() * (2 * sizeof(std::int32_t) + sizeof(int) + 1 + sizeof(beam::Lumped) + 4 * sizeof(double)) +
           (dir_.size() + sigma_.size()) * sizeof(double) + state_.size() * sizeof(typename Law::State);
  }

  /// Section-point stresses of element e (σ_rr, σ_rs, σ_rt per point, co-rotational).
  const double* stress(int e) const { return &sigma_[static_cast<std::size_t>(e) * beam::kStressComponents * sec_.n]; }
  const beam::Section& section() const { return sec_; }
  const beam::Lumped& lumped_mass(int e) const { return lumped_[e]; }

 private:
  double E() const { return law_.elastic_modulus(); }
  double G() const { return law_.shear_modulus(); }

  Law law_;
  beam::Section sec_;
  BeamParams p_;
  std::vector<double> ref_;    ///< 3 per element: initial s-axis reference
  std::vector<double> dir_;    ///< 6 per element: ŝ at node 1 and node 2
  std::vector<double> sigma_;  ///< 3 per section point per element
  std::vector<typename Law::State> state_;
  std::vector<beam::Lumped> lumped_;
  std::vector<double> force_;  ///< axial force after the last pass
};

}  // namespace hbm
