#pragma once
// Element time histories (history.h5 /elout, *DATABASE_ELOUT with
// *DATABASE_HISTORY_SOLID / _SHELL): per chosen element and integration point
// the stress, the strain and the effective plastic strain at output times.
//
// The element pass is untouched: sampling reads the blocks' stored point
// values (SolidBlock / StructuralBlock::point_values, one virtual call per
// chosen element and output) and computes the strain from the nodal
// coordinates x^{n+1} and x0. Conventions (docs/hdf5-schema.md):
//  * solids: Cauchy stress in global axes; Hencky (logarithmic) strain
//    ln V = 1/2 ln(F F^T) at each integration point, global axes;
//  * shells: stress at each stored point in the element's co-rotational frame
//    (e1 along side 1-2, e3 normal); strain: the element-centre mid-surface
//    (membrane) Hencky strain in that frame, zz = ln(t / t0); no bending part.
// Shear strains are tensor components (half the engineering shear).

#include <string>
#include <vector>

#include "post/results.hpp"

namespace hbm {

class Simulation;
class SolidBlock;
class StructuralBlock;

class ElementOutput {
 public:
  /// Maps Model::output.history_solids / history_shells to their blocks. Elements
  /// that are not sampled (rigid parts, membranes) are listed in notes().
  explicit ElementOutput(const Simulation& sim);

  const std::vector<int>& ids(EloutKind k) const { return kind(k).ids; }
  const std::vector<int>& points(EloutKind k) const { return kind(k).points; }
  bool empty() const { return kinds_[0].ids.empty() && kinds_[1].ids.empty(); }
  const std::vector<std::string>& notes() const { return notes_; }

  /// Samples the elements of kind k at the simulation's current state.
  EloutSample sample(EloutKind k);

 private:
  struct Chosen {
    int block = -1;   ///< into Simulation::blocks() (solids) or structural_blocks() (shells)
    int local = -1;   ///< block-local element
    double t0 = 0.0;  ///< shells: thickness at t = 0
  };
  struct Kind {
    std::vector<int> ids, points;
    std::vector<Chosen> chosen;
    int P = 0;  ///< largest point count
    std::vector<double> stress, strain, plastic;
  };
  const Kind& kind(EloutKind k) const { return kinds_[static_cast<int>(k)]; }

  const Simulation& sim_;
  Kind kinds_[2];
  std::vector<std::string> notes_;
};

/// Hencky strain 1/2 ln(F F^T) of a deformation gradient (row-major), Voigt xx yy zz xy yz zx.
void hencky_strain(const double F[9], double eps[6]);

/// F = dx/dX at a point of a solid element from the shape-function derivatives
/// dN_a/dxi (3 per node, n nodes), the reference and current node coordinates
/// (3 per node). False when the reference Jacobian is singular.
bool solid_deformation_gradient(const double* dN, int n, const double* X, const double* x, double F[9]);

/// Element-centre membrane Hencky strain of a shell (4 nodes, a triangle repeats
/// node 3) in its current co-rotational frame: eps = {xx, yy, xy}. False when
/// either geometry is degenerate.
bool shell_membrane_strain(const double* X0, const double* Y0, const double* Z0, const double* X, const double* Y,
                           const double* Z, double eps[3]);

}  // namespace hbm
