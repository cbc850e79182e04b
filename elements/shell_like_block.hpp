#pragma once
// What shell and membrane blocks share: four-node connectivity (a triangle
// repeats node 3 as node 4), one thickness per element, gathering element
// coordinates, lumped nodal masses and scattering the kernel's nodal forces
// (and moments) into the solver's arrays.

#include <cstddef>
#include <vector>

#include "elements/shell_bt.hpp"
#include "elements/structural_block.hpp"

namespace hbm {

class ShellLikeBlock : public StructuralBlock {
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

  std::vector<double> t_;  ///< thickness per element
};

}  // namespace hbm
