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
//    (e1 along side 1-2, e3 normal); strain at the element centre in that frame
//    on the inner (z = -t/2), mid and outer (z = +t/2) surfaces: the membrane
//    Hencky strain plus z kappa, kappa the curvature from the nodal fibres
//    (each node's total rotation since t = 0 applied to the element's initial
//    normal), zz = ln(t / t0), transverse shear 0.
// Shear strains are tensor components (half the engineering shear).
//  * beams (/elout/beam): the section resultants N, Q_s, Q_t, M_s, M_t, torque of
//    the blocks (the states.h5 element results; trusses: N, the rest 0) and, for
//    Hughes-Liu beams, the axial stress and plastic strain per section point.
//
// The shells' nodal rotations are not state of the solver (the shell kernel
// integrates curvature rates): advance(), called after every Simulation::step,
// integrates R^{n+1} = exp(dt w^{n+1/2}) R^n for the chosen shells' nodes only
// (a few nodes; nothing is added to the element pass).

#include <string>
#include <vector>

#include "post/results.hpp"
#include "solver/rotation.hpp"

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
  bool empty() const { return kinds_[0].ids.empty() && kinds_[1].ids.empty() && beam_.ids.empty(); }
  /// *DATABASE_HISTORY_BEAM beams (Hughes-Liu, Belytschko-Schwer, trusses; muscle
  /// elements go to /muscles) and their section point counts (0: resultants only).
  const std::vector<int>& beam_ids() const { return beam_.ids; }
  const std::vector<int>& beam_points() const { return beam_.points; }
  /// The beams' resultants and section-point values at the current state.
  EloutBeamSample sample_beams();
  const std::vector<std::string>& notes() const { return notes_; }

  /// Integrates the chosen shells' nodal rotations over the step just taken
  /// (call after every Simulation::step; sample() refuses a missed cycle).
  void advance();

  /// Samples the elements of kind k at the simulation's current state.
  EloutSample sample(EloutKind k);

 private:
  struct Chosen {
    int block = -1;   ///< into Simulation::blocks() (solids) or structural_blocks() (shells)
    int local = -1;   ///< block-local element
    double t0 = 0.0;  ///< shells: thickness at t = 0
    int rot[4] = {-1, -1, -1, -1};  ///< shells: slots in rot_ of the four nodes (-1: no rotational DOFs)
  };
  struct Kind {
    std::vector<int> ids, points;
    std::vector<Chosen> chosen;
    int P = 0;  ///< largest point count
    std::vector<double> stress, strain, plastic;
  };
  const Kind& kind(EloutKind k) const { return kinds_[static_cast<int>(k)]; }

  struct Beams {
    std::vector<int> ids, points;
    std::vector<Chosen> chosen;
    std::vector<char> truss;          ///< per chosen: a truss (axial force only)
    std::vector<int> blocks;          ///< distinct blocks of the chosen resultant beams
    int P = 1;
    std::vector<double> resultants, axial, plastic, stress_scratch;
  };
  const Simulation& sim_;
  Kind kinds_[2];
  Beams beam_;
  std::vector<int> rot_nodes_;  ///< nodes of the chosen shells whose rotations are integrated
  std::vector<Mat3> rot_;       ///< their rotations since t = 0
  double t_last_ = 0.0;         ///< time of the last advance()
  long cycle_ = 0;              ///< cycle of the last advance()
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

/// Centre strains of a shell (4 nodes, a triangle repeats node 3) on its inner,
/// mid and outer surfaces, 3 x 6 (Voigt xx yy zz xy yz zx, co-rotational frame):
/// eps(z) = eps_m + z kappa for xx yy xy at z = -t/2, 0, t/2, zz = ln(t / t0),
/// yz = zx = 0. kappa from the nodal fibres d_I = R_I n0 (n0 the initial normal,
/// R_I node I's rotation since t = 0) in the current frame: k_xx = B1.d_x,
/// k_yy = B2.d_y, k_xy = (B2.d_x + B1.d_y)/2: the BT bending rates (Belytschko, Lin
/// and Tsay 1984; elements/shell_bt.hpp) with total rotations, d = n + theta x n.
/// False when either geometry is degenerate.
bool shell_surface_strains(const double* X0, const double* Y0, const double* Z0, const double* X, const double* Y,
                           const double* Z, const Mat3 R[4], double t, double t0, double eps[18]);

}  // namespace hbm
