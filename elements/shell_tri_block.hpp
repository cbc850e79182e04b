#pragma once
// C0 triangular shells of one part: *SECTION_SHELL ELFORM 4, and the
// triangles (n4 == n3) of an ELFORM 2 part under *CONTROL_SHELL ESORT 1.
// The kernel of elements/shell_tri.hpp over a chunk, with the
// through-thickness stresses, law states and the stored curl force of each
// element in contiguous arrays. Connectivity keeps four slots (node 3
// repeated) like the other shell blocks. Acts on translational and
// rotational DOFs. With an eroding law (shell::ErodingShellLaw) an element
// is deleted when enough of its points have failed or its step falls below
// TDEL/DTMIN (elements/shell_erosion.hpp, docs/theory/erosion.md).

#include <cstddef>
#include <vector>

#include "elements/shell_erosion.hpp"
#include "elements/shell_laws.hpp"
#include "elements/shell_like_block.hpp"
#include "elements/shell_tri.hpp"

namespace hbm {

template <class Law>
class ShellTriBlock final : public ShellLikeBlock {
 public:
  /// `thickness`: per element; `rotascl`: *CONTROL_SHELL ROTASCL. p.ihq and p.qm are unused (no hourglass modes).
  ShellTriBlock(Law law, shell::ShellParams p, std::vector<double> thickness, double rotascl = 1.0)
      : ShellLikeBlock(std::move(thickness)), law_(std::move(law)), p_(p), rotascl_(rotascl) {
    kind = StructuralKind::shell_tri;
    const std::size_t n = t_.size();
    sigma_.assign(n * shell::kStressComponents * p_.nip, 0.0);
    state_.assign(n * p_.nip, typename Law::State{});
    qc_.assign(n, 0.0);
    if constexpr (shell::law_erodes<Law>()) eroder_.init(law_, n, p_.nip);
  }

  bool rotational() const override { return true; }

  void initialize(const double*) override {}

  void add_mass(const double* x0, double* mass, double* inertia) const override {
    const double E = law_.elastic_modulus(), nu = law_.poisson_ratio();
    for (int e = 0; e < size(); ++e) {
      double X[4], Y[4], Z[4];
      gather(x0, e, X, Y, Z);
      shell::TriGeometry g;
      if (!shell::tri_geometry(X, Y, Z, g)) continue;
      const double s =
          rotational_inertia_scale(p_.shear_factor, E, nu, shell::tri_characteristic_length(g), t_[e], g.area);
      add_lumped_mass(X, Y, Z, e, p_.rho, mass, inertia, rotascl_ * s);
    }
  }

  void initial_steps(const double* x0, const double*, const double*, std::vector<double>& dt) override {
    dt.resize(size());
    for (int e = 0; e < size(); ++e) {
      double X[4], Y[4], Z[4];
      gather(x0, e, X, Y, Z);
      dt[e] = shell::tri_critical_step(X, Y, Z, law_.elastic_modulus(), law_.poisson_ratio(), p_.rho);
    }
  }

  void compute(int begin, int end, const StepContext& ctx, const NodeArrays& nodes, ChunkResult& out) override {
    constexpr int S = shell::kStressComponents;
    for (int e = begin; e < end; ++e) {
      if (deleted[e]) continue;
      shell::ShellNodes n;
      for (int a = 0; a < 4; ++a) {
        const std::size_t i = 3 * static_cast<std::size_t>(conn[4 * e + (a == 3 ? 2 : a)]);
        n.x[a] = nodes.x[i], n.y[a] = nodes.x[i + 1], n.z[a] = nodes.x[i + 2];
        n.vx[a] = nodes.v[i], n.vy[a] = nodes.v[i + 1], n.vz[a] = nodes.v[i + 2];
        n.wx[a] = nodes.w[i], n.wy[a] = nodes.w[i + 1], n.wz[a] = nodes.w[i + 2];
      }
      shell::ShellParams p = p_;
      p.thickness = t_[e];
      shell::ShellForces f;
      const shell::StepResult r =
          shell::c0_tri_step(n, p, law_, ctx.dt, &sigma_[static_cast<std::size_t>(e) * S * p_.nip],
                             &state_[static_cast<std::size_t>(e) * p_.nip], &qc_[e], f);
      if (!r.ok) {
        if constexpr (shell::law_erodes<Law>()) {
          eroder_.erode(e, deleted, out);  // a degenerated element of an eroding material is deleted
        } else if (out.inverted_element < 0) {
          out.inverted_element = e;
        }
        continue;
      }
      t_[e] = r.thickness;
      out.internal_energy += r.internal_energy;
      scatter(nodes, e, f, true);
      if constexpr (shell::law_erodes<Law>()) {
        if (eroder_.must_delete(e, r.internal_energy, failed_points(e), r.dt_crit)) {
          eroder_.erode(e, deleted, out);
          continue;
        }
      }
      if (r.dt_crit < out.dt_min) out.dt_min = r.dt_crit, out.dt_min_element = e;
    }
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
  std::vector<std::string> output_names() const override { return resultant_names(); }
  void outputs(std::vector<std::vector<double>>& values) const override {
    resultant_values(sigma_, 1, p_.nip, p_.lobatto, values);
    output(values[0]);
  }
  void output(std::vector<double>& value) const override { von_mises_max(sigma_, p_.nip, value); }
  const char* output_name() const override { return "von_mises_max"; }
  std::size_t bytes() const override {
    return size() * (4 * sizeof(std::int32_t) + sizeof(int) + 1 + 2 * sizeof(double)) + sigma_.size() * sizeof(double) +
           state_.size() * sizeof(typename Law::State) + eroder_.bytes();
  }

  /// Through-thickness stresses of element e (5 per point, co-rotational, bottom first).
  const double* stress(int e) const { return &sigma_[static_cast<std::size_t>(e) * shell::kStressComponents * p_.nip]; }

 private:
  Law law_;
  shell::ShellParams p_;
  double rotascl_;
  std::vector<double> sigma_;
  std::vector<typename Law::State> state_;
  std::vector<double> qc_;  ///< stored curl force of the assumed shear field, per element
  shell::ShellEroder eroder_;  ///< deletion bookkeeping (eroding laws only)
};

}  // namespace hbm
