#pragma once
// Belytschko-Lin-Tsay shell, LS-DYNA *SECTION_SHELL ELFORM 2 (Belytschko, Lin &
// Tsay, CMAME 42 (1984) 225-251; LS-DYNA Theory Manual, "Belytschko-Lin-Tsay
// shell"): a co-rotational, one-point (element centre) Mindlin plate on a flat
// projection of the quadrilateral, with Belytschko-Tsay hourglass control
// (Belytschko & Tsay, IJNME 19 (1983) 405-419). Stress lives per
// through-thickness point in the co-rotational frame as the plane-stress
// vector (sigma_xx, sigma_yy, sigma_xy, sigma_yz, sigma_zx), sigma_zz = 0.
// Triangles (n3 == n4) run as the degenerate quadrilateral with the collapsed
// node unless *CONTROL_SHELL ESORT sends them to the C0 triangle
// (elements/shell_tri.hpp; see docs/theory/shells.md for what that implies).
//
// Self-contained kernel on plain data: one element per call, no allocation,
// no virtual calls; the caller owns the per-point stress and law state and
// the kHourglassForces stored values of each element (5 hourglass forces, 4
// drill moments). Every formula is a template
// on the number type T: double (one element) or Lanes (four elements, one
// per lane, elements/lanes.hpp), so the lane path of ShellBlock runs the very
// same code as the scalar reference. See docs/theory/shells.md for the
// formulation.

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "elements/lanes.hpp"
#include "elements/shell_section.hpp"

namespace hbm::shell {

/// Current coordinates x^{n+1}, translational velocity v^{n+1/2} and angular
/// velocity w^{n+1/2} of the 4 nodes (global axes). A triangle repeats node 3
/// as node 4 (same coordinates and velocities).
template <class T>
struct ShellNodesT {
  T x[4], y[4], z[4];
  T vx[4], vy[4], vz[4];
  T wx[4], wy[4], wz[4];
};
using ShellNodes = ShellNodesT<double>;

/// Internal nodal forces and moments, global axes, with the sign of hex8:
/// internal power = sum f.v + m.w, the solver subtracts them (f -= internal).
template <class T>
struct ShellForcesT {
  T fx[4], fy[4], fz[4], mx[4], my[4], mz[4];
};
using ShellForces = ShellForcesT<double>;

/// Section and control data of one element block.
struct ShellParams {
  double thickness;     ///< t at the start of the step
  int nip;              ///< points through the thickness (Gauss 1..10, Lobatto 2..10)
  bool lobatto;         ///< Lobatto rule (*CONTROL_SHELL INTGRD 1) instead of Gauss
  double shear_factor;  ///< SHRF, scales the transverse shear strain rates (5/6 usual)
  int ihq;              ///< hourglass type: 0-3 viscous, >= 4 stiffness (the caller rejects what it does not honour)
  double qm;            ///< hourglass coefficient QM (LS-DYNA default 0.1)
  double rho;           ///< density
  bool thickness_update = false;  ///< *CONTROL_SHELL ISTUPD 1: t follows the mid-surface normal strain
};

inline constexpr int kStressComponents = 5;  ///< sigma_xx, yy, xy, yz, zx per point
inline constexpr int kHourglassForces = 9;   ///< Q_Bx, Q_By, Q_w, Q_Mx, Q_My, then the 4 nodal drill moments
/// Drill stabilisation coefficient c_d: k_d = c_d E t^3 A B.B / 192, the bending
/// hourglass scale (an hbm addition, not in LS-DYNA's explicit BT: without it the
/// free nodal drill is a near-mechanism of faceted curved meshes; see
/// docs/theory/shells.md, "BT on the Scordelis-Lo roof: diagnosis").
inline constexpr double kDrillStiffness = 0.1;

/// Plane-stress hypoelastic Hooke law (sigma_zz = 0) in the co-rotational
/// frame; transverse shear with G (the kernel scales those strains by SHRF).
/// Increments are tensor components (deps_xy = half the engineering shear).
struct ShellElasticLaw {
  double E = 0.0, nu = 0.0;
  struct State {};

  double elastic_modulus() const { return E; }
  double poisson_ratio() const { return nu; }
  /// sigma += C deps, C the plane-stress stiffness (Hughes, The FEM (1987) eq. 2.7.24).
  /// T: double or Lanes (four elements of the lane path).
  template <class T>
  void update(const T deps[5], double /*dt*/, T sigma[5], State& /*s*/) const {
    const double c = E / (1.0 - nu * nu), g2 = E / (1.0 + nu);  // E/(1-nu^2), 2G
    sigma[0] += c * (deps[0] + nu * deps[1]);
    sigma[1] += c * (deps[1] + nu * deps[0]);
    sigma[2] += g2 * deps[2];
    sigma[3] += g2 * deps[3];
    sigma[4] += g2 * deps[4];
  }
};

/// Normal strain rate d_zz at a point under sigma_zz = 0, for the thickness
/// update: the law's own `thickness_strain_rate(d, state)` when it has one
/// (a plasticity law knows its plastic part: incompressible plastic flow gives
/// d_zz = -(d_xx + d_yy) for that part), else the isotropic elastic value
/// -nu/(1-nu) (d_xx + d_yy). d: the point's rate of deformation (xx yy xy yz zx).
template <class Law>
double thickness_strain_rate(const Law& law, const double d[5], const typename Law::State& s) {
  if constexpr (requires { law.thickness_strain_rate(d, s); }) {
    return law.thickness_strain_rate(d, s);
  } else {
    const double nu = law.poisson_ratio();
    return -nu / (1.0 - nu) * (d[0] + d[1]);
  }
}

/// Co-rotational frame and one-point gradient of the flat projection.
template <class T>
struct GeometryT {
  T e1[3], e2[3], e3[3];  ///< local axes (rows of the rotation global -> local)
  T x[4], y[4], z[4];     ///< local node coordinates about the node average (z: warp)
  T b1[4], b2[4];         ///< B_1I = dN_I/dx, B_2I = dN_I/dy at the centre
  T gamma[4];             ///< hourglass shape vector gamma_I = h_I - (h.x) B_1I - (h.y) B_2I
  T area;                 ///< A of the projection, 2A = |r31 x r42|
  T bb;                   ///< B_aI B_aI
};
using Geometry = GeometryT<double>;

inline constexpr double kHourglassVector[4] = {1.0, -1.0, 1.0, -1.0};  // h

/// BT frame (LS-DYNA Theory Manual, eqs. for the BT local system):
/// e3 = r31 x r42 / |r31 x r42| (normal to both diagonals), e1 = the side 1-2
/// r21 minus its e3 part, normalised, e2 = e3 x e1. Local coordinates are the
/// projections of x_I - x_avg; B from the projected (flat) quadrilateral.
/// Returns false for a degenerate element (zero diagonal cross product or
/// side 1-2 along the normal); g is then unspecified. With T = Lanes: false
/// when any lane is degenerate.
template <class T>
[[gnu::always_inline]] inline bool corotational_geometry(const T* X, const T* Y, const T* Z, GeometryT<T>& g) {
  const T r31[3] = {X[2] - X[0], Y[2] - Y[0], Z[2] - Z[0]};
  const T r42[3] = {X[3] - X[1], Y[3] - Y[1], Z[3] - Z[1]};
  T s3[3] = {r31[1] * r42[2] - r31[2] * r42[1], r31[2] * r42[0] - r31[0] * r42[2],
             r31[0] * r42[1] - r31[1] * r42[0]};
  const T n3 = lane_sqrt(s3[0] * s3[0] + s3[1] * s3[1] + s3[2] * s3[2]);
  const T r21[3] = {X[1] - X[0], Y[1] - Y[0], Z[1] - Z[0]};
  const T l21 = lane_sqrt(r21[0] * r21[0] + r21[1] * r21[1] + r21[2] * r21[2]);
  if (!all_lanes(n3 > 0.0) || !all_lanes(l21 > 0.0)) return false;
  for (int i = 0; i < 3; ++i) g.e3[i] = s3[i] / n3;
  const T a = r21[0] * g.e3[0] + r21[1] * g.e3[1] + r21[2] * g.e3[2];
  T s1[3] = {r21[0] - a * g.e3[0], r21[1] - a * g.e3[1], r21[2] - a * g.e3[2]};
  const T n1 = lane_sqrt(s1[0] * s1[0] + s1[1] * s1[1] + s1[2] * s1[2]);
  if (!all_lanes(n1 > 1e-12 * l21)) return false;
  for (int i = 0; i < 3; ++i) g.e1[i] = s1[i] / n1;
  g.e2[0] = g.e3[1] * g.e1[2] - g.e3[2] * g.e1[1];
  g.e2[1] = g.e3[2] * g.e1[0] - g.e3[0] * g.e1[2];
  g.e2[2] = g.e3[0] * g.e1[1] - g.e3[1] * g.e1[0];

  const T cx = 0.25 * (X[0] + X[1] + X[2] + X[3]);
  const T cy = 0.25 * (Y[0] + Y[1] + Y[2] + Y[3]);
  const T cz = 0.25 * (Z[0] + Z[1] + Z[2] + Z[3]);
  for (int I = 0; I < 4; ++I) {
    const T d[3] = {X[I] - cx, Y[I] - cy, Z[I] - cz};
    g.x[I] = g.e1[0] * d[0] + g.e1[1] * d[1] + g.e1[2] * d[2];
    g.y[I] = g.e2[0] * d[0] + g.e2[1] * d[1] + g.e2[2] * d[2];
    g.z[I] = g.e3[0] * d[0] + g.e3[1] * d[1] + g.e3[2] * d[2];
  }
  // 2A = x31 y42 + x24 y31 (flat projection); equals |r31 x r42| up to round-off.
  const T* x = g.x;
  const T* y = g.y;
  const T a2 = (x[2] - x[0]) * (y[3] - y[1]) + (x[1] - x[3]) * (y[2] - y[0]);
  if (!all_lanes(a2 > 0.0)) return false;
  g.area = 0.5 * a2;
  const T ia = 1.0 / a2;
  // One-point gradient at the centre (BT eq. 17): B = 1/(2A) [y24 y31 y42 y13; x42 x13 x24 x31].
  g.b1[0] = (y[1] - y[3]) * ia, g.b1[1] = (y[2] - y[0]) * ia, g.b1[2] = (y[3] - y[1]) * ia, g.b1[3] = (y[0] - y[2]) * ia;
  g.b2[0] = (x[3] - x[1]) * ia, g.b2[1] = (x[0] - x[2]) * ia, g.b2[2] = (x[1] - x[3]) * ia, g.b2[3] = (x[2] - x[0]) * ia;
  T hx{}, hy{};
  g.bb = T{};
  for (int I = 0; I < 4; ++I) {
    hx += kHourglassVector[I] * x[I], hy += kHourglassVector[I] * y[I];
    g.bb += g.b1[I] * g.b1[I] + g.b2[I] * g.b2[I];
  }
  for (int I = 0; I < 4; ++I) g.gamma[I] = kHourglassVector[I] - hx * g.b1[I] - hy * g.b2[I];
  return true;
}

/// Nodal velocity and angular velocity in the local frame of g.
template <class T>
struct LocalVelocitiesT {
  T vx[4], vy[4], vz[4], tx[4], ty[4];  // tz (drill) carries no stiffness
};
using LocalVelocities = LocalVelocitiesT<double>;

template <class T>
inline LocalVelocitiesT<T> local_velocities(const GeometryT<T>& g, const ShellNodesT<T>& n) {
  LocalVelocitiesT<T> l;
  for (int I = 0; I < 4; ++I) {
    l.vx[I] = g.e1[0] * n.vx[I] + g.e1[1] * n.vy[I] + g.e1[2] * n.vz[I];
    l.vy[I] = g.e2[0] * n.vx[I] + g.e2[1] * n.vy[I] + g.e2[2] * n.vz[I];
    l.vz[I] = g.e3[0] * n.vx[I] + g.e3[1] * n.vy[I] + g.e3[2] * n.vz[I];
    l.tx[I] = g.e1[0] * n.wx[I] + g.e1[1] * n.wy[I] + g.e1[2] * n.wz[I];
    l.ty[I] = g.e2[0] * n.wx[I] + g.e2[1] * n.wy[I] + g.e2[2] * n.wz[I];
  }
  return l;
}

/// Velocity strains at the centre, tensor components (BT eqs. 22-26 with
/// v = v_m - z e3 x theta): d = dm + z kappa for xx, yy, xy; transverse
/// shear ds = (d_yz, d_zx), constant through the thickness; and the
/// generalised hourglass rates qh = gamma . (theta_x, theta_y, v_z, v_x, v_y).
template <class T>
struct RatesT {
  T dm[3];     ///< d_xx = B1.vx, d_yy = B2.vy, d_xy = (B2.vx + B1.vy)/2
  T kappa[3];  ///< k_xx = B1.ty, k_yy = -B2.tx, k_xy = (B2.ty - B1.tx)/2
  T ds[2];     ///< d_yz = (B2.vz - N.tx)/2, d_zx = (B1.vz + N.ty)/2, N_I = 1/4
  T qh[5];     ///< hourglass rates: bending x, y; out-of-plane w; membrane x, y
};
using Rates = RatesT<double>;

template <class T>
inline RatesT<T> strain_rates(const GeometryT<T>& g, const LocalVelocitiesT<T>& l) {
  RatesT<T> r{};
  T txm{}, tym{};
  for (int I = 0; I < 4; ++I) {
    const T b1 = g.b1[I], b2 = g.b2[I], gm = g.gamma[I];
    r.dm[0] += b1 * l.vx[I], r.dm[1] += b2 * l.vy[I], r.dm[2] += b2 * l.vx[I] + b1 * l.vy[I];
    r.kappa[0] += b1 * l.ty[I], r.kappa[1] -= b2 * l.tx[I], r.kappa[2] += b2 * l.ty[I] - b1 * l.tx[I];
    r.ds[0] += b2 * l.vz[I], r.ds[1] += b1 * l.vz[I];
    txm += l.tx[I], tym += l.ty[I];
    r.qh[0] += gm * l.tx[I], r.qh[1] += gm * l.ty[I], r.qh[2] += gm * l.vz[I];
    r.qh[3] += gm * l.vx[I], r.qh[4] += gm * l.vy[I];
  }
  r.dm[2] *= 0.5, r.kappa[2] *= 0.5;
  r.ds[0] = 0.5 * (r.ds[0] - 0.25 * txm);
  r.ds[1] = 0.5 * (r.ds[1] + 0.25 * tym);
  return r;
}

/// Rate of deformation at height z = zeta t/2 (tensor components xx yy xy yz zx):
/// d = d_m + z kappa in the plane, the transverse shear constant through the thickness.
template <class T>
inline void point_strain_rate(const RatesT<T>& r, T z, T d[5]) {
  d[0] = r.dm[0] + z * r.kappa[0], d[1] = r.dm[1] + z * r.kappa[1], d[2] = r.dm[2] + z * r.kappa[2];
  d[3] = r.ds[0], d[4] = r.ds[1];
}

/// Stress resultants per unit length: N = int sigma dz, M = int z sigma dz
/// (xx, yy, xy), Q = int sigma dz (yz, zx).
template <class T>
struct ResultantsT {
  T n[3], m[3], q[2];
};
using Resultants = ResultantsT<double>;

/// Resultants of the point stresses sigma[5 p + c] by the rule (nip, lobatto) over thickness t.
template <class T>
inline ResultantsT<T> integrate_resultants(const T* sigma, T t, const ThicknessRule& rule) {
  ResultantsT<T> r{};
  for (int p = 0; p < rule.n; ++p) {
    const T* s = sigma + kStressComponents * p;
    const T wt = 0.5 * t * rule.w[p], z = 0.5 * t * rule.zeta[p];
    for (int c = 0; c < 3; ++c) r.n[c] += wt * s[c], r.m[c] += wt * z * s[c];
    r.q[0] += wt * s[3], r.q[1] += wt * s[4];
  }
  return r;
}

/// Local nodal forces of the resultants, the transpose of strain_rates (BT eqs. 31-32):
/// f_x = A (B1 N_xx + B2 N_xy), f_y = A (B2 N_yy + B1 N_xy), f_z = A (B1 Q_zx + B2 Q_yz),
/// m_x = -A (B2 M_yy + B1 M_xy + Q_yz/4), m_y = A (B1 M_xx + B2 M_xy + Q_zx/4).
/// Hourglass generalised forces hq (order of Rates::qh) add gamma_I hq.
template <class T>
struct LocalForcesT {
  T fx[4], fy[4], fz[4], mx[4], my[4];
};
using LocalForces = LocalForcesT<double>;

template <class T>
inline LocalForcesT<T> local_forces(const GeometryT<T>& g, const ResultantsT<T>& r, const T hq[5]) {
  LocalForcesT<T> f;
  const T A = g.area;
  for (int I = 0; I < 4; ++I) {
    const T b1 = g.b1[I], b2 = g.b2[I], gm = g.gamma[I];
    f.fx[I] = A * (b1 * r.n[0] + b2 * r.n[2]) + gm * hq[3];
    f.fy[I] = A * (b2 * r.n[1] + b1 * r.n[2]) + gm * hq[4];
    f.fz[I] = A * (b1 * r.q[1] + b2 * r.q[0]) + gm * hq[2];
    f.mx[I] = -A * (b2 * r.m[1] + b1 * r.m[2] + 0.25 * r.q[0]) + gm * hq[0];
    f.my[I] = A * (b1 * r.m[0] + b2 * r.m[2] + 0.25 * r.q[1]) + gm * hq[1];
  }
  return f;
}

/// Local forces to global axes: f = f_x e1 + f_y e2 + f_z e3 (moments alike, no drill moment).
template <class T>
inline void to_global(const GeometryT<T>& g, const LocalForcesT<T>& l, ShellForcesT<T>& f) {
  for (int I = 0; I < 4; ++I) {
    f.fx[I] = l.fx[I] * g.e1[0] + l.fy[I] * g.e2[0] + l.fz[I] * g.e3[0];
    f.fy[I] = l.fx[I] * g.e1[1] + l.fy[I] * g.e2[1] + l.fz[I] * g.e3[1];
    f.fz[I] = l.fx[I] * g.e1[2] + l.fy[I] * g.e2[2] + l.fz[I] * g.e3[2];
    f.mx[I] = l.mx[I] * g.e1[0] + l.my[I] * g.e2[0];
    f.my[I] = l.mx[I] * g.e1[1] + l.my[I] * g.e2[1];
    f.mz[I] = l.mx[I] * g.e1[2] + l.my[I] * g.e2[2];
  }
}

/// True when node 4 repeats node 3 (a triangle given as a degenerate quadrilateral).
inline bool is_triangle(const double* X, const double* Y, const double* Z) {
  return X[2] == X[3] && Y[2] == Y[3] && Z[2] == Z[3];
}

/// 1 + beta of characteristic_length: 2 for a triangle, else 1 (per lane for Lanes).
inline double triangle_factor(const double* X, const double* Y, const double* Z) {
  return is_triangle(X, Y, Z) ? 2.0 : 1.0;
}
inline Lanes triangle_factor(const Lanes* X, const Lanes* Y, const Lanes* Z) {
  Lanes f;
  for (int l = 0; l < kLanes; ++l)
    f[l] = X[2][l] == X[3][l] && Y[2][l] == Y[3][l] && Z[2][l] == Z[3][l] ? 2.0 : 1.0;
  return f;
}

/// LS-DYNA shell characteristic length (ISDO 0): L_s = (1 + beta) A / max side,
/// beta = 0 for quadrilaterals, 1 for triangles (then L_s is the smallest altitude).
template <class T>
inline T characteristic_length(const T* X, const T* Y, const T* Z, T area) {
  T lmax2{};
  for (int I = 0; I < 4; ++I) {
    const int J = (I + 1) % 4;
    const T dx = X[J] - X[I], dy = Y[J] - Y[I], dz = Z[J] - Z[I];
    lmax2 = lane_max(lmax2, dx * dx + dy * dy + dz * dz);
  }
  return triangle_factor(X, Y, Z) * area / lane_sqrt(lmax2);
}

/// Plate wave speed c = sqrt(E / (rho (1 - nu^2))).
inline double plate_wave_speed(double E, double nu, double rho) { return std::sqrt(E / (rho * (1.0 - nu * nu))); }

/// Critical step of one element at coordinates X, Y, Z: dt = L_s / c (LS-DYNA Theory Manual, shell time step).
inline double critical_step(const double* X, const double* Y, const double* Z, double E, double nu, double rho) {
  Geometry g;
  if (!corotational_geometry(X, Y, Z, g)) return 0.0;
  return characteristic_length(X, Y, Z, g.area) / plate_wave_speed(E, nu, rho);
}

/// Lumped nodal mass and rotational inertia of one element.
struct NodalMass {
  double m[4];        ///< translational mass per node slot
  double inertia[4];  ///< rotational inertia per node slot (same about every axis)
};

/// rho t A split equally over the distinct nodes (1/4 each; a triangle gives
/// 1/3 to nodes 1-3 and 0 to the repeated slot 4); rotational inertia per node
/// I = m (t^2/12 + A/12): the first term is the rotary inertia of the lamina,
/// the second an LS-DYNA-style scaling that keeps rotational frequencies below
/// the membrane ones so that dt = L_s / c stays stable.
inline NodalMass lumped_mass(const double* X, const double* Y, const double* Z, double rho, double t) {
  NodalMass nm{};
  Geometry g;
  if (!corotational_geometry(X, Y, Z, g)) return nm;
  const bool tri = is_triangle(X, Y, Z);
  const double m = rho * t * g.area / (tri ? 3.0 : 4.0);
  const double ir = m * (t * t + g.area) / 12.0;
  for (int I = 0; I < 4; ++I) nm.m[I] = (tri && I == 3) ? 0.0 : m, nm.inertia[I] = (tri && I == 3) ? 0.0 : ir;
  return nm;
}

/// Hourglass stiffnesses per unit generalised displacement (Belytschko-Tsay;
/// LS-DYNA Theory Manual, BT hourglass control), order of Rates::qh:
/// r_theta = QM E t^3 A B.B / 192 (bending), r_w = QM SHRF G t^3 B.B / 12 (w),
/// r_m = QM E t A B.B / 8 (membrane).
/// t: the element thickness (per lane for T = Lanes; p.thickness is not read).
template <class T>
inline void hourglass_stiffness(const GeometryT<T>& g, const ShellParams& p, T t, double E, double nu, T r[5]) {
  const double G = 0.5 * E / (1.0 + nu);
  r[0] = r[1] = p.qm * E * t * t * t * g.area * g.bb / 192.0;
  r[2] = p.qm * p.shear_factor * G * t * t * t * g.bb / 12.0;
  r[3] = r[4] = p.qm * E * t * g.area * g.bb / 8.0;
}

/// What one element step produced (energies are increments over dt).
template <class T>
struct StepResultT {
  bool ok;             ///< false: degenerate geometry (any lane), forces zeroed, state untouched
  T internal_energy;   ///< A dt sum_p w_p t/2 sigma_mid : d (stress power, mid-step stress)
  T hourglass_energy;  ///< dt hq_mid . qh
  T dt_crit;           ///< L_s / c at x^{n+1}
  T thickness;         ///< t for the next step (t unless p.thickness_update)
};
using StepResult = StepResultT<double>;

/// One BT element step: strain rates at the mid-step configuration
/// x^{n+1/2} = x^{n+1} - dt/2 v (frame and B there, as hex8 does for L), the
/// law updated at each of p.nip points with deps = dt (dm + z kappa, SHRF ds),
/// resultants and hourglass forces, nodal forces with the frame and B at x^{n+1}.
/// With p.thickness_update the result's thickness is t exp(dt mean d_zz),
/// mean d_zz = sum_p w_p/2 thickness_strain_rate (the forces of this step use t).
/// t: thickness at the start of the step (p.thickness is not read);
/// sigma: 5 p.nip values (co-rotational), state: p.nip law states, hg: the
/// element's kHourglassForces stored values: the 5 hourglass forces (used for
/// ihq 4-5) and the 4 drill moments (any ihq; null: no drill stabilisation). Law: elastic_modulus(), poisson_ratio(), update(deps, dt, sigma, State&).
/// T = Lanes runs four elements (the law's update must take lanes; no
/// thickness update); on a degenerate lane it returns ok = false touching nothing.
template <class T, class Law>
StepResultT<T> bt_step_t(const ShellNodesT<T>& n, const ShellParams& p, T t, const Law& law, double dt, T* sigma,
                         typename Law::State* state, T* hg, ShellForcesT<T>& out) {
  StepResultT<T> res{false, T{}, T{}, T{}, t};
  const double hdt = 0.5 * dt;
  T xm[4], ym[4], zm[4];
  for (int I = 0; I < 4; ++I) xm[I] = n.x[I] - hdt * n.vx[I], ym[I] = n.y[I] - hdt * n.vy[I], zm[I] = n.z[I] - hdt * n.vz[I];
  GeometryT<T> gm, gc;
  if (!corotational_geometry(xm, ym, zm, gm) || !corotational_geometry(n.x, n.y, n.z, gc)) {
    out = ShellForcesT<T>{};
    return res;
  }
  const auto lv = local_velocities(gm, n);
  const RatesT<T> r = strain_rates(gm, lv);
  const ThicknessRule& rule = thickness_rule(p.nip, p.lobatto);
  const double E = law.elastic_modulus(), nu = law.poisson_ratio();

  // Material update per point and the stress power with the mid-step stress.
  T work{}, dzz{};
  for (int k = 0; k < rule.n; ++k) {
    T* s = sigma + kStressComponents * k;
    T d[5];
    point_strain_rate(r, 0.5 * t * rule.zeta[k], d);
    const T deps[5] = {dt * d[0], dt * d[1], dt * d[2], p.shear_factor * dt * d[3], p.shear_factor * dt * d[4]};
    T old[5];
    std::copy(s, s + 5, old);
    law.update(deps, dt, s, state[k]);
    T pw{};  // (sigma^n + sigma^{n+1})/2 : d, shear terms twice (tensor components)
    for (int c = 0; c < 5; ++c) pw += (c >= 2 ? 1.0 : 0.5) * (old[c] + s[c]) * d[c];
    work += 0.5 * t * rule.w[k] * pw;
    if constexpr (std::is_same_v<T, double>)
      if (p.thickness_update) dzz += 0.5 * rule.w[k] * thickness_strain_rate(law, d, state[k]);
  }
  res.internal_energy = gm.area * dt * work;
  if constexpr (std::is_same_v<T, double>)
    if (p.thickness_update) res.thickness = t * std::exp(dt * dzz);
  const ResultantsT<T> R = integrate_resultants(sigma, t, rule);

  // Hourglass: viscous hq = (r L_s / c) qh (IHQ 0-3) or stiffness hq += r qh dt (IHQ 4-5).
  T kh[5], hq[5];
  hourglass_stiffness(gc, p, t, E, nu, kh);
  const double c = plate_wave_speed(E, nu, p.rho);
  const T ls = characteristic_length(n.x, n.y, n.z, gc.area);
  T hp{};
  if (p.ihq >= 4) {
    for (int m = 0; m < 5; ++m) {
      const T inc = kh[m] * r.qh[m] * dt;
      hp += (hg[m] + 0.5 * inc) * r.qh[m];
      hq[m] = hg[m] += inc;
    }
  } else {
    const T tau = ls / c;
    for (int m = 0; m < 5; ++m) hq[m] = kh[m] * tau * r.qh[m], hp += hq[m] * r.qh[m];
  }
  auto lf = local_forces(gc, R, hq);
  // Drill stabilisation: the nodal rotation about e3 follows the element's in-plane
  // spin omega = (B1.vy - B2.vx)/2; M_I += k_d (theta_z,I - omega) dt, power-conjugate
  // forces f_x,J = B2_J sum M / 2, f_y,J = -B1_J sum M / 2 (zero for rigid motions).
  T md[4] = {T{}, T{}, T{}, T{}}, msum{};
  if (hg) {
    T om{};
    for (int I = 0; I < 4; ++I) om += 0.5 * (gm.b1[I] * lv.vy[I] - gm.b2[I] * lv.vx[I]);
    const T kd = kDrillStiffness * E * t * t * t * gc.area * gc.bb / 192.0;
    for (int I = 0; I < 4; ++I) {
      const T tz = gm.e3[0] * n.wx[I] + gm.e3[1] * n.wy[I] + gm.e3[2] * n.wz[I];
      const T inc = kd * (tz - om) * dt;
      hp += (hg[5 + I] + 0.5 * inc) * (tz - om);
      md[I] = hg[5 + I] += inc;
      msum += md[I];
    }
    for (int J = 0; J < 4; ++J) lf.fx[J] += 0.5 * msum * gc.b2[J], lf.fy[J] -= 0.5 * msum * gc.b1[J];
  }
  res.hourglass_energy = hp * dt;

  to_global(gc, lf, out);
  for (int I = 0; I < 4; ++I) out.mx[I] += md[I] * gc.e3[0], out.my[I] += md[I] * gc.e3[1], out.mz[I] += md[I] * gc.e3[2];
  res.dt_crit = ls / c;
  res.ok = true;
  return res;
}

/// One element, the scalar reference (thickness p.thickness).
template <class Law>
StepResult bt_step(const ShellNodes& n, const ShellParams& p, const Law& law, double dt, double* sigma,
                   typename Law::State* state, double* hg, ShellForces& out) {
  return bt_step_t<double>(n, p, p.thickness, law, dt, sigma, state, hg, out);
}

}  // namespace hbm::shell
