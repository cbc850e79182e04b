#pragma once
// Mass properties of rigid bodies: mass, first moment and second moment
// S = ∫ rho x x^T dV about the global origin, integrated element by element
// by Gauss quadrature (exact for trilinear solids and flat bilinear shells).
// The inertia tensor about the centre c is I = tr(S_c) 1 - S_c with
// S_c = S - m c c^T.

#include <array>

namespace hbm {

struct MassMoments {
  double m = 0;
  std::array<double, 3> o{};  ///< reference point: the first point added
  std::array<double, 3> s{};  ///< first moment about o
  std::array<double, 9> S{};  ///< second moment about o, row-major
  bool has_ref = false;

  // Moments about a point of the body, not the origin: about the origin, a body 650 mm away has
  // S ~ m 4e5 mm^2, and the inertia of a line of nodes about its own line (exactly 0) came out of
  // the cancellation as 1e-12 of the largest, a positive inertia that cut the step to 0.01 us.
  void add_point(double mass, const double* x) {
    if (!has_ref) o = {x[0], x[1], x[2]}, has_ref = true;
    const double r[3] = {x[0] - o[0], x[1] - o[1], x[2] - o[2]};
    m += mass;
    for (int i = 0; i < 3; ++i) {
      s[i] += mass * r[i];
      for (int j = 0; j < 3; ++j) S[3 * i + j] += mass * r[i] * r[j];
    }
  }
  /// Adds a tensor J (row-major) directly to S (a thickness term, nodal inertia).
  void add_second(const std::array<double, 9>& J) {
    for (int k = 0; k < 9; ++k) S[k] += J[k];
  }
  std::array<double, 3> centre() const { return {o[0] + s[0] / m, o[1] + s[1] / m, o[2] + s[2] / m}; }
  /// Inertia tensor about the centre (row-major).
  std::array<double, 9> inertia() const;
};

/// Hexahedron (degenerate shapes allowed) of density rho, nodes x[8][3], 3x3x3 Gauss.
void add_solid(MassMoments& mm, const double (*x)[3], double rho);
/// Bilinear shell (triangle: x[3] == x[2]) of density rho and thickness t, 3x3
/// Gauss over the mid-surface plus the through-thickness term rho t^3/12 n n^T.
void add_shell(MassMoments& mm, const double (*x)[3], double rho, double t);
/// Line element of mass per length rho_a between x[0] and x[1] (2-point Gauss).
void add_line(MassMoments& mm, const double (*x)[3], double rho_a);

}  // namespace hbm
