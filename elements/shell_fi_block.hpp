#pragma once
// *SECTION_SHELL ELFORM 16 (fully integrated shell) elements of one part: the
// per-element kernel of elements/shell_fi.hpp over a chunk, with the stresses
// and law states of the 4 in-plane x NIP points in contiguous arrays. Acts
// on translational and rotational DOFs. Quadrilaterals only (the factory
// rejects triangles in ELFORM 16 parts).
// With an eroding law (shell::ErodingShellLaw) an element is deleted when
// enough layers have failed (a layer fails when any of its 4 in-plane points
// has; elements/shell_erosion.hpp) or its step falls below TDEL/DTMIN
// (docs/theory/erosion.md).

#include <algorithm>
#include <cmath>
#include <vector>

#include "elements/shell_erosion.hpp"
#include "elements/shell_fi.hpp"
#include "elements/shell_laws.hpp"
#include "elements/shell_like_block.hpp"

namespace hbm {

template <class Law>
class ShellFiBlock final : public ShellLikeBlock {
 public:
  /// `thickness`: per element (from *ELEMENT_SHELL_THICKNESS or the section's T1).
  ShellFiBlock(Law law, shell::ShellParams p, std::vector<double> thickness)
      : ShellLikeBlock(std::move(thickness)), law_(std::move(law)), p_(p) {
    kind = StructuralKind::shell;
    const std::size_t n = t_.size();
    sigma_.assign(n * shell::kFiPoints * p_.nip * shell::kStressComponents, 0.0);
    state_.assign(n * shell::kFiPoints * p_.nip, typename Law::State{});
    if constexpr (shell::law_erodes<Law>()) eroder_.init(law_, n, p_.nip);
  }

  bool rotational() const override { return true; }

  void initialize(const double*) override {}

  void add_mass(const double* x0, double* mass, double* inertia) const override {
    const double E = law_.elastic_modulus(), nu = law_.poisson_ratio();
    for (int e = 0; e < size(); ++e) {
      double X[4], Y[4], Z[4];
      gather(x0, e, X, Y, Z);
      shell::FiGeometry g;
      const double A = shell::fi_geometry(X, Y, Z, g) ? g.area : 0.0;
      const double s = A > 0.0 ? shell::fi_inertia_scale(E, nu, p_.shear_factor, t_[e], A,
                                                         shell::characteristic_length(X, Y, Z, A))
                               : 1.0;
      add_lumped_mass(X, Y, Z, e, p_.rho, mass, inertia, s);
    }
  }

  void initial_steps(const double* x0, const double*, const double*, std::vector<double>& dt) override {
    dt.resize(size());
    for (int e = 0; e < size(); ++e) {
      double X[4], Y[4], Z[4];
      gather(x0, e, X, Y, Z);
      dt[e] = shell::critical_step(X, Y, Z, law_.elastic_modulus(), law_.poisson_ratio(), p_.rho);
    }
  }

  void compute(int begin, int end, const StepContext& ctx, const NodeArrays& nodes, ChunkResult& out) override {
    const std::size_t per = static_cast<std::size_t>(shell::kFiPoints) * p_.nip;
    for (int e = begin; e < end; ++e) {
      if (deleted[e]) continue;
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
      const shell::StepResult r = shell::fi_step(n, p, law_, ctx.dt,
                                                 &sigma_[static_cast<std::size_t>(e) * per * shell::kStressComponents],
                                                 &state_[static_cast<std::size_t>(e) * per], f);
      if (!r.ok) {
        if constexpr (shell::law_erodes<Law>()) {
          eroder_.erode(e, deleted, out);  // a degenerated element of an eroding material is deleted
        } else if (out.inverted_element < 0) {
          out.inverted_element = e;
        }
        continue;
      }
      out.internal_energy += r.internal_energy;
      scatter(nodes, e, f, true);
      if constexpr (shell::law_erodes<Law>()) {
        if (eroder_.must_delete(e, r.internal_energy, failed_layers(e), r.dt_crit)) {
          eroder_.erode(e, deleted, out);
          continue;
        }
      }
      if (r.dt_crit < out.dt_min) out.dt_min = r.dt_crit, out.dt_min_element = e;
    }
  }

  /// Failed layers of element e: through-thickness positions where any of the
  /// 4 in-plane points has failed (0 for laws that cannot fail).
  int failed_layers(int e) const {
    if constexpr (shell::law_erodes<Law>())
      return shell::ShellEroder::failed_layers(law_, &state_[static_cast<std::size_t>(e) * shell::kFiPoints * p_.nip],
                                               shell::kFiPoints, p_.nip);
    return 0;
  }

  /// Law state of in-plane point g, layer k of element e.
  const typename Law::State& point_state(int e, int g, int k) const {
    return state_[(static_cast<std::size_t>(e) * shell::kFiPoints + g) * p_.nip + k];
  }
  const Law& law() const { return law_; }

  /// 4 in-plane points x NIP (point major, bottom first), co-rotational.
  int points() const override { return shell::kFiPoints * p_.nip; }
  void point_values(int e, double* stress, double* plastic) const override {
    const std::size_t k = static_cast<std::size_t>(e) * shell::kFiPoints * p_.nip;
    shell_point_values(law_, &sigma_[k * shell::kStressComponents], &state_[k], points(), stress, plastic);
  }

  /// Largest von Mises stress (plane stress part) over the 4 x NIP points.
  std::vector<std::string> output_names() const override { return resultant_names(); }
  void outputs(std::vector<std::vector<double>>& values) const override {
    resultant_values(sigma_, shell::kFiPoints, p_.nip, p_.lobatto, values);
    output(values[0]);
  }
  void output(std::vector<double>& value) const override {
    constexpr int S = shell::kStressComponents;
    const std::size_t per = static_cast<std::size_t>(shell::kFiPoints) * p_.nip;
    value.assign(size(), 0.0);
    for (int e = 0; e < size(); ++e)
      for (std::size_t k = 0; k < per; ++k) {
        const double* s = &sigma_[(static_cast<std::size_t>(e) * per + k) * S];
        const double vm = std::sqrt(s[0] * s[0] - s[0] * s[1] + s[1] * s[1] + 3 * (s[2] * s[2] + s[3] * s[3] + s[4] * s[4]));
        value[e] = std::max(value[e], vm);
      }
  }
  const char* output_name() const override { return "von_mises_max"; }
  std::size_t bytes() const override {
    return size() * (4 * sizeof(std::int32_t) + sizeof(int) + 1 + sizeof(double)) + sigma_.size() * sizeof(double) +
           state_.size() * sizeof(typename Law::State) + eroder_.bytes();
  }

  /// Stresses of element e: 4 in-plane points x NIP x 5 (co-rotational; point major, bottom first).
  const double* stress(int e) const {
    return &sigma_[static_cast<std::size_t>(e) * shell::kFiPoints * p_.nip * shell::kStressComponents];
  }

 private:
  Law law_;
  shell::ShellParams p_;
  std::vector<double> sigma_;
  std::vector<typename Law::State> state_;
  shell::ShellEroder eroder_;  ///< deletion bookkeeping (eroding laws only)
};

}  // namespace hbm
