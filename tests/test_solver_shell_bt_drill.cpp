// Diagnosis of the Belytschko-Tsay (ELFORM 2) softness on the Scordelis-Lo
// roof: a linear static solve with the tangent stiffness of the BT kernel
// (elements/shell_bt.hpp) built by central differences of its internal force
// over one tiny step from the unstressed state (IHQ 4, stiffness hourglass),
// on the quarter roof of tests/test_solver_shell_benchmarks.cpp (same mesh,
// constraints and self weight). It reproduces the explicit runs (16 x 16:
// 1.490 here, 1.49 there; ELFORM 16 1.016 in both) in well under a second.
//
// Finding (docs/theory/shells.md, "BT on the roof"): the nodal rotation about
// the shell normal (drill) carries no stiffness in BT, but on a faceted
// curved mesh each element sees a neighbour node's drill theta_r partly as a
// rotation about its own in-plane axis, +-theta_r sin(delta/2) on its two
// sides (delta: angle between the facets). That pattern is linear across the
// element with zero mean, so the one-point transverse shear (which uses the
// mean rotation) never sees it, and only the bending curvature (a twist)
// does. The drill field then cancels the twist that in-plane rotation
// produces on a curved surface, a near-mechanism whose energy does not vanish
// with refinement. ELFORM 16 (2 x 2 points, MITC4 shear on the edges)
// penalises the same pattern with the transverse shear, so its drills stay
// small (about 3 % of BT's on this roof). Holding the nodal drill (a penalty
// on the rotation about the cylinder normal) brings BT to 0.997 at 16 x 16;
// the kernel's drill stabilisation (shell_bt.hpp, kDrillStiffness) to 0.999.

#include <gtest/gtest.h>

#include <stdexcept>

#include <Eigen/Sparse>
#include <cmath>
#include <cstdio>
#include <vector>

#include "elements/shell_bt.hpp"
#include "elements/shell_fi.hpp"

namespace hbm::shell {
namespace {

/// 24 x 24 tangent of one element, DOFs (ux uy uz rx ry rz) per node, by
/// central differences of bt_step / fi_step forces over a step dt from zero stress.
void element_stiffness(int elform, const double* X, const double* Y, const double* Z, const ShellParams& p,
                       const ShellElasticLaw& law, double K[24][24]) {
  const double dt = 1e-7;  // x perturbed by 1e-7 of a unit velocity: geometric terms O(dt) cancel centrally
  for (int j = 0; j < 24; ++j) {
    double f2[2][24];
    for (int s = 0; s < 2; ++s) {
      ShellNodes n{};
      double* comp[6] = {n.vx, n.vy, n.vz, n.wx, n.wy, n.wz};
      comp[j % 6][j / 6] = s == 0 ? 1.0 : -1.0;
      for (int I = 0; I < 4; ++I)  // end-of-step coordinates, so that the mid-step ones are X + dt/2 v
        n.x[I] = X[I] + dt * n.vx[I], n.y[I] = Y[I] + dt * n.vy[I], n.z[I] = Z[I] + dt * n.vz[I];
      double sigma[kStressComponents * kMaxThicknessPoints * kFiPoints] = {};
      ShellElasticLaw::State st[kMaxThicknessPoints * kFiPoints];
      double hg[kHourglassForces] = {};
      ShellForces f{};
      if (elform == 2) {
        ASSERT_TRUE(bt_step(n, p, law, dt, sigma, st, hg, f).ok);
      } else {
        ASSERT_TRUE(fi_step(n, p, law, dt, sigma, st, f).ok);
      }
      for (int I = 0; I < 4; ++I) {
        const double v[6] = {f.fx[I], f.fy[I], f.fz[I], f.mx[I], f.my[I], f.mz[I]};
        for (int k = 0; k < 6; ++k) f2[s][6 * I + k] = v[k];
      }
    }
    for (int i = 0; i < 24; ++i) K[i][j] = (f2[0][i] - f2[1][i]) / (2.0 * dt);
  }
}

/// Linear Scordelis-Lo quarter roof, n x n (MacNeal & Harder 1985, test 4):
/// free-edge mid-span deflection / 0.3024. drill_penalty: a spring k E t^3 on
/// each node's rotation about the cylinder normal (0: none, the model as given);
/// a tiny 1e-8 E t^3 one on the global z rotation keeps the free-drill
/// matrix regular (it moves the answer by < 1e-4).
double linear_roof_ratio(int elform, int n, double drill_penalty) {
  const double R = 25.0, L = 50.0, t = 0.25, E = 4.32e8, q = 90.0, phi0 = 40.0 * M_PI / 180.0;
  const ShellParams p{t, 2, false, 5.0 / 6.0, 4, 0.1, 1.0};
  const ShellElasticLaw law{E, 0.0};
  const int nn = (n + 1) * (n + 1), N = 6 * nn;
  std::vector<double> X(nn), Y(nn), Z(nn);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const int a = j * (n + 1) + i;
      const double phi = phi0 * j / n;
      X[a] = 0.5 * L * i / n, Y[a] = R * std::sin(phi), Z[a] = R * std::cos(phi);
    }
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd F = Eigen::VectorXd::Zero(N);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, nd[4] = {a, a + 1, a + n + 2, a + n + 1};
      double ex[4], ey[4], ez[4], K[24][24];
      for (int I = 0; I < 4; ++I) ex[I] = X[nd[I]], ey[I] = Y[nd[I]], ez[I] = Z[nd[I]];
      element_stiffness(elform, ex, ey, ez, p, law, K);
      Geometry g;
      if (!corotational_geometry(ex, ey, ez, g)) throw std::runtime_error("degenerate roof element");
      for (int I = 0; I < 4; ++I) F[6 * nd[I] + 2] -= 0.25 * q * g.area;  // self weight, lumped
      for (int r = 0; r < 24; ++r)
        for (int c = 0; c < 24; ++c)
          if (K[r][c] != 0.0) trip.emplace_back(6 * nd[r / 6] + r % 6, 6 * nd[c / 6] + c % 6, K[r][c]);
    }
  // Constraints of the explicit benchmark: symmetry at x = 0 and y = 0, diaphragm at x = L/2.
  std::vector<char> fixed(N, 0);
  for (int a = 0; a < nn; ++a) {
    if (X[a] < 1e-9) fixed[6 * a + 0] = fixed[6 * a + 4] = fixed[6 * a + 5] = 1;
    if (std::abs(Y[a]) < 1e-9) fixed[6 * a + 1] = fixed[6 * a + 3] = fixed[6 * a + 5] = 1;
    if (X[a] > 0.5 * L - 1e-9) fixed[6 * a + 1] = fixed[6 * a + 2] = fixed[6 * a + 3] = 1;
    const double phi = std::atan2(Y[a], Z[a]), nr[3] = {0.0, std::sin(phi), std::cos(phi)};
    for (int r = 1; r < 3; ++r)
      for (int c = 1; c < 3; ++c) trip.emplace_back(6 * a + 3 + r, 6 * a + 3 + c, drill_penalty * E * t * t * t * nr[r] * nr[c]);
  }
  for (int d = 0; d < N; ++d) {
    trip.emplace_back(d, d, fixed[d] ? 1e20 : (d % 6 == 5 ? 1e-8 * E * t * t * t : 0.0));
    if (fixed[d]) F[d] = 0.0;
  }
  Eigen::SparseMatrix<double> K(N, N);
  K.setFromTriplets(trip.begin(), trip.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(K);
  const Eigen::VectorXd u = lu.solve(F);
  const int edge = n * (n + 1);  // x = 0, phi = 40 deg
  return -u[6 * edge + 2] / 0.3024;
}

// The linear solve reproduces the explicit ELFORM 16 benchmark (1.016 at 16 x 16).
TEST(ShellBtDrill, LinearRoofFullyIntegratedMatchesExplicitRun) {
  const double r = linear_roof_ratio(16, 16, 0.0);
  std::printf("linear roof ELFORM 16, 16 x 16: %.4f\n", r);
  EXPECT_NEAR(r, 1.0162, 2e-3);  // explicit run 1.016 (settled to 1e-3); same kernel, linearised
}

// BT with the nodal drill held by a spring: converges to the reference
// (without the kernel's drill stabilisation: 4 x 4 1.120, 8 x 8 1.019,
// 16 x 16 0.997), i.e. the rest of the element is right.
TEST(ShellBtDrill, LinearRoofBelytschkoTsayWithDrillHeldConverges) {
  const double r8 = linear_roof_ratio(2, 8, 1.0), r16 = linear_roof_ratio(2, 16, 1.0);
  std::printf("linear roof BT, drill held: 8 x 8 %.4f, 16 x 16 %.4f\n", r8, r16);
  EXPECT_NEAR(r16, 1.0, 0.05);  // issue tolerance 5 %
  EXPECT_LT(std::abs(r16 - 1.0), std::abs(r8 - 1.0));  // converging
}

// The roof with the kernel as it is, drill stabilisation included (before it:
// 1.490 at 16 x 16, 1.530 at 8 x 8, 1.703 at 4 x 4, the values of the
// explicit runs); with it 0.9991 (8 x 8: 1.053).
TEST(ShellBtDrill, LinearRoofBelytschkoTsay) {
  const double r = linear_roof_ratio(2, 16, 0.0);
  std::printf("linear roof BT, 16 x 16: %.4f\n", r);
  EXPECT_NEAR(r, 1.0, 0.05);  // issue tolerance 5 %
}

}  // namespace
}  // namespace hbm::shell
