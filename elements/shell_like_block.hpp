#pragma once
// What shell and membrane blocks share: four-node connectivity (a triangle
// repeats node 3 as node 4), one thickness per element, gathering element
// coordinates, lumped nodal masses and scattering the kernel's nodal forces
// (and moments) into the solver's arrays.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "elements/shell_bt.hpp"
#include "elements/structural_block.hpp"

namespace hbm {

class ShellLikeBlock : public StructuralBlock {
 public:
  /// Current thickness of element e (changes only with *CONTROL_SHELL ISTUPD 1).
  double thickness(int e) const { return t_[e]; }

 protected:
  explicit ShellLikeBlock(std::vector<double> thickness) : t_(std::move(thickness)) {
    npe = 4;
    deleted.assign(t_.size(), 0);
  }

  bool triangle(int e) const { return conn[4 * e + 3] == conn[4 * e + 2]; }

  void gather(const double* x, int e, double* X, double* Y, double* Z) const {
    for (int a = 0; a < 4; ++a) {
      const std::size_t i = 3 * static_cast<std::size_t>(conn[4 * e + a]);
      X[a] = x[i], Y[a] = x[i + 1], Z[a] = x[i + 2];
    }
  }

  /// Adds rho t A / 4 per node (a triangle: / 3 to its 3 nodes) and, when
  /// `inertia` is not null, `inertia_scale` times the kernel's rotational inertia.
  void add_lumped_mass(const double* X, const double* Y, const double* Z, int e, double rho, double* mass,
                       double* inertia, double inertia_scale) const {
    const shell::NodalMass m = shell::lumped_mass(X, Y, Z, rho, t_[e]);
    for (int a = 0; a < (triangle(e) ? 3 : 4); ++a) {
      mass[conn[4 * e + a]] += m.m[a];
      if (inertia) inertia[conn[4 * e + a]] += inertia_scale * m.inertia[a];
    }
  }

  /// Subtracts the internal forces (and moments when `moments`) of element e;
  /// a triangle's repeated slot 4 goes to node 3.
  void scatter(const NodeArrays& nodes, int e, const shell::ShellForces& f, bool moments) const {
    for (int a = 0; a < 4; ++a) {
      const std::size_t i = 3 * static_cast<std::size_t>(conn[4 * e + (a == 3 && triangle(e) ? 2 : a)]);
      nodes.f[i] -= f.fx[a], nodes.f[i + 1] -= f.fy[a], nodes.f[i + 2] -= f.fz[a];
      if (moments) nodes.m[i] -= f.mx[a], nodes.m[i + 1] -= f.my[a], nodes.m[i + 2] -= f.mz[a];
    }
  }

  /// Factor on the rotational inertia m (t^2 + A)/12 of a shell node so that
  /// the mode of uniform nodal rotation against transverse shear,
  /// omega^2 = 12 SHRF G / (rho (t^2 + A)) at an interior node, cannot beat the
  /// membrane step L_s/c (omega = 2c/L_s): 3 SHRF (G/E)(1 - nu^2) L_s^2 / (t^2 + A)
  /// (about 1.24 for a square thin element, nu = 0). Free-edge nodes of a
  /// one-element-wide strip need about 1.5 times more (measured: TSSFAC 0.9
  /// unstable with the interior factor, stable with 1.5 times it), so the
  /// factor is doubled; never below 1.
  static double rotational_inertia_scale(double shrf, double E, double nu, double Ls, double t, double A) {
    const double G = E / (2.0 * (1.0 + nu));
    return std::max(1.0, 2.0 * 3.0 * shrf * (G / E) * (1.0 - nu * nu) * Ls * Ls / (t * t + A));
  }

  /// Largest von Mises stress (plane stress part) over the nip points of each
  /// element; sigma holds 5 nip doubles per element.
  /// Names of von_mises_max and the stress resultants per unit length in the
  /// element's co-rotational frame: N (force), M (moment), Q (shear).
  static std::vector<std::string> resultant_names() {
    return {"von_mises_max", "resultant_nxx", "resultant_nyy", "resultant_nxy", "resultant_mxx",
            "resultant_myy", "resultant_mxy", "resultant_qyz", "resultant_qzx"};
  }
  /// values[1..8] per element: the resultants of the through-thickness stresses,
  /// the mean over `inplane` in-plane points (stored point major: sigma[5 (g nip + k)]
  /// per element); values[0] is left to the caller (von_mises_max).
  void resultant_values(const std::vector<double>& sigma, int inplane, int nip, bool lobatto,
                        std::vector<std::vector<double>>& values) const {
    values.resize(9);
    for (int k = 1; k < 9; ++k) values[k].assign(size(), 0.0);
    const shell::ThicknessRule& rule = shell::thickness_rule(nip, lobatto);
    const std::size_t per = static_cast<std::size_t>(inplane) * nip * shell::kStressComponents;
    for (int e = 0; e < size(); ++e)
      for (int g = 0; g < inplane; ++g) {
        const double* sg = &sigma[e * per + static_cast<std::size_t>(g) * nip * shell::kStressComponents];
        const shell::Resultants r = shell::integrate_resultants(sg, t_[e], rule);
        const double v[8] = {r.n[0], r.n[1], r.n[2], r.m[0], r.m[1], r.m[2], r.q[0], r.q[1]};
        for (int k = 0; k < 8; ++k) values[k + 1][e] += v[k] / inplane;
      }
  }

  void von_mises_max(const std::vector<double>& sigma, int nip, std::vector<double>& value) const {
    value.assign(size(), 0.0);
    for (int e = 0; e < size(); ++e)
      for (int k = 0; k < nip; ++k) {
        const double* s = &sigma[(static_cast<std::size_t>(e) * nip + k) * shell::kStressComponents];
        const double vm = std::sqrt(s[0] * s[0] - s[0] * s[1] + s[1] * s[1] + 3 * (s[2] * s[2] + s[3] * s[3] + s[4] * s[4]));
        value[e] = std::max(value[e], vm);
      }
  }

  /// point_values of `n` consecutive points: stored stresses (5 per point: xx yy xy yz zx,
  /// co-rotational) widened to 6 (zz = 0), and the law's plastic strain.
  template <class Law, class State>
  static void shell_point_values(const Law& law, const double* sigma, const State* state, int n, double* stress,
                                 double* plastic) {
    for (int k = 0; k < n; ++k) {
      const double* s = &sigma[static_cast<std::size_t>(k) * shell::kStressComponents];
      const double v[6] = {s[0], s[1], 0.0, s[2], s[3], s[4]};
      for (int c = 0; c < 6; ++c) stress[6 * k + c] = v[c];
      if constexpr (requires { law.plastic_strain(state[k]); }) plastic[k] = law.plastic_strain(state[k]);
      else plastic[k] = 0.0;
    }
  }

  std::vector<double> t_;  ///< thickness per element (current, with the thickness update)
};

}  // namespace hbm
