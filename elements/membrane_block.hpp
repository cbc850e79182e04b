#pragma once
// Membrane elements of one part, *SECTION_SHELL
//   ELFORM 5: Belytschko-Tsay membrane, one in-plane point with BT membrane
//             hourglass control (viscous IHQ 0-3 or stiffness IHQ 4-5);
//   ELFORM 9: fully integrated Belytschko-Tsay membrane, 2 x 2 Gauss points
//             in the plane, no hourglass control (LS-DYNA Theory Manual,
//             "Fully integrated Belytschko-Tsay membrane").
// Both use the BT co-rotational frame of the element (elements/shell_bt.hpp:
// e3 normal to the diagonals, e1 along side 1-2 projected) at x^{n+1}, the
// bilinear in-plane interpolation of the nodes projected into it, forces only
// (no rotational DOFs), plane stress, constant thickness. Strain rates use the
// mid-step coordinates x^{n+1} - dt/2 v projected into the same frame; forces
// the frame and gradients at x^{n+1}. The material axes (a, b) sit at the
// angle theta from e1 (AOPT, elements/membrane_axes.hpp); rate laws store
// their stress in those axes, total laws (elements/membrane_laws.hpp) get the
// fibre vectors F a0, F b0 from the reference geometry. ELFORM 5 with a rate
// law runs four elements at a time in lanes (lanes4), the rest one by one.
// See docs/theory/membranes.md.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "elements/lanes.hpp"
#include "elements/membrane_laws.hpp"
#include "elements/shell_like_block.hpp"

namespace hbm {

/// Membrane parameters of one block.
struct MembraneParams {
  int ihq = 1;       ///< 0-3 viscous, 4-5 stiffness (ELFORM 5; the caller rejects others)
  double qm = 0.1;   ///< hourglass coefficient QM
  double rho = 0.0;  ///< density
};

namespace membrane {

/// In-plane points: NP = 1 (centre, weight 4) or 2 x 2 Gauss (+-1/sqrt 3, weight 1),
/// with the bilinear shape-function derivatives dN_I/dxi, dN_I/deta there.
template <int NP>
struct PointRule {
  double w[NP];
  double dxi[NP][4], deta[NP][4];
  constexpr PointRule() : w{}, dxi{}, deta{} {
    constexpr double xi_n[4] = {-1, 1, 1, -1}, eta_n[4] = {-1, -1, 1, 1};
    const double g = NP == 1 ? 0.0 : 0.57735026918962576451;  // 1/sqrt(3)
    for (int p = 0; p < NP; ++p) {
      const double xi = NP == 1 ? 0.0 : xi_n[p] * g, eta = NP == 1 ? 0.0 : eta_n[p] * g;
      w[p] = NP == 1 ? 4.0 : 1.0;
      for (int I = 0; I < 4; ++I) {
        dxi[p][I] = 0.25 * xi_n[I] * (1.0 + eta * eta_n[I]);
        deta[p][I] = 0.25 * eta_n[I] * (1.0 + xi * xi_n[I]);
      }
    }
  }
};

/// Jacobian J = [x_xi x_eta; y_xi y_eta] at point p of the in-plane coordinates x, y.
template <int NP>
[[gnu::always_inline]] inline void jacobian(const PointRule<NP>& r, int p, const double* x, const double* y, double J[4]) {
  J[0] = J[1] = J[2] = J[3] = 0.0;
  for (int I = 0; I < 4; ++I) {
    J[0] += r.dxi[p][I] * x[I], J[1] += r.deta[p][I] * x[I];
    J[2] += r.dxi[p][I] * y[I], J[3] += r.deta[p][I] * y[I];
  }
}

/// Gradients B1_I = dN_I/dx, B2_I = dN_I/dy at point p and the weighted area w det J.
template <int NP>
[[gnu::always_inline]] inline double gradients(const PointRule<NP>& r, int p, const double* x, const double* y, double* b1, double* b2) {
  double J[4];
  jacobian(r, p, x, y, J);
  const double det = J[0] * J[3] - J[1] * J[2];
  const double id = 1.0 / det;
  for (int I = 0; I < 4; ++I) {
    b1[I] = (J[3] * r.dxi[p][I] - J[2] * r.deta[p][I]) * id;
    b2[I] = (-J[1] * r.dxi[p][I] + J[0] * r.deta[p][I]) * id;
  }
  return r.w[p] * det;
}

/// Tensor (xx, yy, xy) from the frame (e1, e2) to the material axes at angle theta (c, s) and back.
template <class T>
[[gnu::always_inline]] inline void to_material(T c, T s, const T in[3], T out[3]) {
  const T cc = c * c, ss = s * s, cs = c * s;
  out[0] = cc * in[0] + ss * in[1] + 2.0 * cs * in[2];
  out[1] = ss * in[0] + cc * in[1] - 2.0 * cs * in[2];
  out[2] = cs * (in[1] - in[0]) + (cc - ss) * in[2];
}
template <class T>
[[gnu::always_inline]] inline void from_material(T c, T s, const T in[3], T out[3]) {
  to_material(c, -s, in, out);
}

}  // namespace membrane

template <class Law, int NP = 1>
class MembraneBlock final : public ShellLikeBlock {
  static_assert(NP == 1 || NP == 4, "membranes integrate at 1 (ELFORM 5) or 2 x 2 (ELFORM 9) points");

 public:
  static constexpr int S = 3;  ///< stress components per point (xx, yy, xy)

  /// theta: material angle per element (radians, empty: 0); ref: reference
  /// coordinates, 12 per element (x, y, z of the 4 node slots; empty: the
  /// initial mesh); used by total laws only.
  MembraneBlock(Law law, MembraneParams p, std::vector<double> thickness, std::vector<double> theta = {},
                std::vector<double> ref = {})
      : ShellLikeBlock(std::move(thickness)), law_(std::move(law)), p_(p), ref_(std::move(ref)) {
    kind = StructuralKind::membrane;
    const std::size_t n = t_.size();
    sigma_.assign(n * NP * S, 0.0);
    state_.assign(n * NP, typename Law::State{});
    cs_.assign(2 * n, 0.0);
    theta_ = theta.empty() ? std::vector<double>(n, 0.0) : std::move(theta);
    for (std::size_t e = 0; e < n; ++e) cs_[2 * e] = std::cos(theta_[e]), cs_[2 * e + 1] = std::sin(theta_[e]);
    if (NP == 1 && p_.ihq >= 4) hg_.assign(n * 2, 0.0);
    if constexpr (Law::total) fib_.assign(n * NP * 4, 0.0);
  }

  bool rotational() const override { return false; }

  /// Total laws: the reference fibre vectors in the element's parametric
  /// coordinates, alpha_f = J_ref^{-1} f0 per point (so g_f = J alpha_f = F f0),
  /// and the stress of the initial mesh against the reference geometry.
  void initialize(const double* x0) override {
    if constexpr (Law::total) {
      for (int e = 0; e < size(); ++e) {
        double X[4], Y[4], Z[4];
        if (ref_.empty()) gather(x0, e, X, Y, Z);
        else
          for (int a = 0; a < 4; ++a) X[a] = ref_[12 * e + 3 * a], Y[a] = ref_[12 * e + 3 * a + 1], Z[a] = ref_[12 * e + 3 * a + 2];
        shell::Geometry g;
        if (!shell::corotational_geometry(X, Y, Z, g))
          throw std::invalid_argument("membrane: degenerate element in the reference geometry");
        const double c = cs_[2 * e], s = cs_[2 * e + 1];
        for (int q = 0; q < NP; ++q) {
          double J[4];
          membrane::jacobian(rule_, q, g.x, g.y, J);
          const double id = 1.0 / (J[0] * J[3] - J[1] * J[2]);
          double* al = &fib_[(static_cast<std::size_t>(e) * NP + q) * 4];
          al[0] = id * (J[3] * c - J[1] * s), al[1] = id * (-J[2] * c + J[0] * s);    // J^-1 (c, s)
          al[2] = id * (J[3] * -s - J[1] * c), al[3] = id * (-J[2] * -s + J[0] * c);  // J^-1 (-s, c)
        }
        gather(x0, e, X, Y, Z);
        if (!shell::corotational_geometry(X, Y, Z, g)) continue;
        for (int q = 0; q < NP; ++q)
          total_stress(e, q, g.x, g.y, &sigma_[(static_cast<std::size_t>(e) * NP + q) * S], 0.0);
      }
    }
  }

  /// rho t A / 4 per node (a triangle: / 3 to its 3 nodes); no rotational inertia.
  void add_mass(const double* x0, double* mass, double*) const override {
    for (int e = 0; e < size(); ++e) {
      double X[4], Y[4], Z[4];
      gather(x0, e, X, Y, Z);
      add_lumped_mass(X, Y, Z, e, p_.rho, mass, nullptr, 1.0);
    }
  }

  void initial_steps(const double* x0, const double*, const double*, std::vector<double>& dt) override {
    dt.resize(size());
    for (int e = 0; e < size(); ++e) {
      double X[4], Y[4], Z[4];
      gather(x0, e, X, Y, Z);
      shell::Geometry g;
      dt[e] = shell::corotational_geometry(X, Y, Z, g) ? shell::characteristic_length(X, Y, Z, g.area) / wave_speed() : 0.0;
    }
  }

  void compute(int begin, int end, const StepContext& ctx, const NodeArrays& nodes, ChunkResult& out) override {
    const double dt = ctx.dt, hdt = 0.5 * dt, c = wave_speed();
    double ls2_min = 1e300, energy = 0.0, hg_energy = 0.0;
    int ls_elem = -1;
    auto one = [&](int e) {
      if (deleted[e]) return;
      double X[4], Y[4], Z[4], VX[4], VY[4], VZ[4];
      for (int a = 0; a < 4; ++a) {
        const std::size_t i = 3 * static_cast<std::size_t>(conn[4 * e + a]);
        X[a] = nodes.x[i], Y[a] = nodes.x[i + 1], Z[a] = nodes.x[i + 2];
        VX[a] = nodes.v[i], VY[a] = nodes.v[i + 1], VZ[a] = nodes.v[i + 2];
      }
      shell::Geometry g;  // frame, local coordinates and one-point gradients at x^{n+1}
      if (!shell::corotational_geometry(X, Y, Z, g)) {
        if (out.inverted_element < 0) out.inverted_element = e;
        return;
      }
      // Strain rates in the frame of the mid-step configuration x^{n+1/2} = x^{n+1} - dt/2 v (as
      // shell::bt_step_t): a frame at x^{n+1} would see the stretch of an element that tilts only one
      // step late and book (dt w)^2 / 2 L^2 too much strain per step (the out-of-plane drum: IE/W 1.46).
      double XM[4], YM[4], ZM[4];
      for (int I = 0; I < 4; ++I) XM[I] = X[I] - hdt * VX[I], YM[I] = Y[I] - hdt * VY[I], ZM[I] = Z[I] - hdt * VZ[I];
      shell::Geometry gm;
      if (!shell::corotational_geometry(XM, YM, ZM, gm)) {
        if (out.inverted_element < 0) out.inverted_element = e;
        return;
      }
      double vx[4], vy[4], vxm[4], vym[4];  // in-plane velocities in the frames at x^{n+1} and x^{n+1/2}
      for (int I = 0; I < 4; ++I) {
        vx[I] = g.e1[0] * VX[I] + g.e1[1] * VY[I] + g.e1[2] * VZ[I];
        vy[I] = g.e2[0] * VX[I] + g.e2[1] * VY[I] + g.e2[2] * VZ[I];
        vxm[I] = gm.e1[0] * VX[I] + gm.e1[1] * VY[I] + gm.e1[2] * VZ[I];
        vym[I] = gm.e2[0] * VX[I] + gm.e2[1] * VY[I] + gm.e2[2] * VZ[I];
      }
      const double t = t_[e];
      double fx[4] = {0, 0, 0, 0}, fy[4] = {0, 0, 0, 0};
      bool bad = false;
      for (int q = 0; q < NP; ++q) {
        double* s = &sigma_[(static_cast<std::size_t>(e) * NP + q) * S];
        double b1[4], b2[4], wa;  // gradients and weighted area at x^{n+1}
        if constexpr (NP == 1) {
          for (int I = 0; I < 4; ++I) b1[I] = g.b1[I], b2[I] = g.b2[I];
          wa = g.area;
        } else {
          wa = membrane::gradients(rule_, q, g.x, g.y, b1, b2);
        }
        double m1[4], m2[4], wm;  // gradients and weighted area at the mid-step
        if constexpr (NP == 1) {
          for (int I = 0; I < 4; ++I) m1[I] = gm.b1[I], m2[I] = gm.b2[I];
          wm = gm.area;
        } else {
          wm = membrane::gradients(rule_, q, gm.x, gm.y, m1, m2);
        }
        if (!(wm > 0.0)) {
          bad = true;
          break;
        }
        const double dl[3] = {dot4(m1, vxm), dot4(m2, vym), 0.5 * (dot4(m2, vxm) + dot4(m1, vym))};
        double sl[3];  // force-producing stress in the frame
        if constexpr (Law::total) {
          total_stress(e, q, g.x, g.y, sl, dt);
          const double pw = 0.5 * ((s[0] + sl[0]) * dl[0] + (s[1] + sl[1]) * dl[1]) + (s[2] + sl[2]) * dl[2];
          energy += wm * t * dt * pw;
          s[0] = sl[0], s[1] = sl[1], s[2] = sl[2];
        } else {
          const double cth = cs_[2 * e], sth = cs_[2 * e + 1];
          double d[3], before[3], after[3];
          membrane::to_material(cth, sth, dl, d);
          law_.effective(s, before);
          const double deps[3] = {dt * d[0], dt * d[1], dt * d[2]};
          law_.update(deps, s, state_[static_cast<std::size_t>(e) * NP + q]);
          law_.effective(s, after);
          // Stress power with the mid-step effective stress, shear twice (tensor components).
          const double pw = 0.5 * ((before[0] + after[0]) * d[0] + (before[1] + after[1]) * d[1]) +
                            (before[2] + after[2]) * d[2];
          energy += wm * t * dt * pw;
          membrane::from_material(cth, sth, after, sl);
        }
        // f_I = w det J t B_I^T sigma (local in-plane forces).
        const double k = wa * t;
        for (int I = 0; I < 4; ++I) {
          fx[I] += k * (b1[I] * sl[0] + b2[I] * sl[2]);
          fy[I] += k * (b2[I] * sl[1] + b1[I] * sl[2]);
        }
      }
      if (bad) {
        if (out.inverted_element < 0) out.inverted_element = e;
        return;
      }
      if constexpr (NP == 1) {  // BT membrane hourglass: r_m = QM M t A B.B / 8 (shell::hourglass_stiffness)
        const double km = p_.qm * law_.hourglass_modulus() * t * g.area * g.bb / 8.0;
        const double qh[2] = {dot4(g.gamma, vx), dot4(g.gamma, vy)};
        double hq[2];
        if (p_.ihq >= 4) {
          for (int k = 0; k < 2; ++k) {
            double& h = hg_[2 * static_cast<std::size_t>(e) + k];
            const double inc = km * qh[k] * dt;
            hg_energy += (h + 0.5 * inc) * qh[k] * dt;
            hq[k] = h += inc;
          }
        } else {
          const double tau = shell::characteristic_length(X, Y, Z, g.area) / c;
          for (int k = 0; k < 2; ++k) hq[k] = km * tau * qh[k], hg_energy += hq[k] * qh[k] * dt;
        }
        for (int I = 0; I < 4; ++I) fx[I] += g.gamma[I] * hq[0], fy[I] += g.gamma[I] * hq[1];
      }
      shell::ShellForces f;
      for (int I = 0; I < 4; ++I) {
        f.fx[I] = fx[I] * g.e1[0] + fy[I] * g.e2[0];
        f.fy[I] = fx[I] * g.e1[1] + fy[I] * g.e2[1];
        f.fz[I] = fx[I] * g.e1[2] + fy[I] * g.e2[2];
      }
      scatter(nodes, e, f, false);
      // Critical step L_s / c, L_s = (1 + tri) A / max side: the minimum of L_s^2 here, one sqrt per chunk.
      double lmax2 = 0.0;
      for (int I = 0; I < 4; ++I) {
        const int J = (I + 1) & 3;
        const double dx = X[J] - X[I], dy = Y[J] - Y[I], dz = Z[J] - Z[I];
        lmax2 = std::max(lmax2, dx * dx + dy * dy + dz * dz);
      }
      const double ls2 = (triangle(e) ? 4.0 : 1.0) * g.area * g.area / lmax2;
      if (ls2 < ls2_min) ls2_min = ls2, ls_elem = e;
    };
    int e = begin;
    if constexpr (NP == 1 && Law::lanes) {  // four elements at a time; a group with a deleted or bad element runs scalar
      for (; e + kLanes <= end; e += kLanes) {
        bool any_deleted = false;
        for (int l = 0; l < kLanes; ++l) any_deleted |= deleted[e + l] != 0;
        if (any_deleted || !lanes4(e, dt, hdt, c, nodes, energy, hg_energy, ls2_min, ls_elem))
          for (int l = 0; l < kLanes; ++l) one(e + l);
      }
    }
    for (; e < end; ++e) one(e);
    out.internal_energy += energy;
    out.hourglass_energy += hg_energy;
    if (ls_elem >= 0) {
      const double dtc = std::sqrt(ls2_min) / c;
      if (dtc < out.dt_min) out.dt_min = dtc, out.dt_min_element = ls_elem;
    }
  }


  /// ELFORM 5 with a rate law on the elements e..e+3 in lanes: the same steps
  /// as the scalar path (BT frame at x^{n+1}, mid-step gradient in it, law in
  /// the material axes, forces, BT membrane hourglass, L_s). Returns false,
  /// touching no state, when one of them is degenerate (the scalar path then
  /// reports it).
  bool lanes4(int e, double dt, double hdt, double c, const NodeArrays& nodes, double& energy, double& hg_energy,
              double& ls2_min, int& ls_elem) {
    if constexpr (NP == 1 && Law::lanes) {
      using L = Lanes;
      const int idx[kLanes] = {e, e + 1, e + 2, e + 3};
      L X[4], Y[4], Z[4], VX[4], VY[4], VZ[4];
      gather_lanes<4>(nodes.x, conn.data(), idx, X, Y, Z);
      gather_lanes<4>(nodes.v, conn.data(), idx, VX, VY, VZ);
      // BT frames at x^{n+1} (forces) and at the mid-step x^{n+1/2} (strain rates), as the scalar path.
      L XM[4], YM[4], ZM[4];
      for (int I = 0; I < 4; ++I) XM[I] = X[I] - hdt * VX[I], YM[I] = Y[I] - hdt * VY[I], ZM[I] = Z[I] - hdt * VZ[I];
      shell::GeometryT<L> g, gm;
      if (!shell::corotational_geometry(X, Y, Z, g) || !shell::corotational_geometry(XM, YM, ZM, gm)) return false;
      L vx[4], vy[4], vxm[4], vym[4];
      for (int I = 0; I < 4; ++I) {
        vx[I] = g.e1[0] * VX[I] + g.e1[1] * VY[I] + g.e1[2] * VZ[I];
        vy[I] = g.e2[0] * VX[I] + g.e2[1] * VY[I] + g.e2[2] * VZ[I];
        vxm[I] = gm.e1[0] * VX[I] + gm.e1[1] * VY[I] + gm.e1[2] * VZ[I];
        vym[I] = gm.e2[0] * VX[I] + gm.e2[1] * VY[I] + gm.e2[2] * VZ[I];
      }
      L dl[3] = {L{}, L{}, L{}};
      for (int I = 0; I < 4; ++I)
        dl[0] += gm.b1[I] * vxm[I], dl[1] += gm.b2[I] * vym[I], dl[2] += gm.b2[I] * vxm[I] + gm.b1[I] * vym[I];
      dl[2] *= 0.5;
      // Law in the material axes (theta per element).
      L cth, sth, t, sg[3];
      for (int l = 0; l < kLanes; ++l) {
        const std::size_t k = static_cast<std::size_t>(e + l);
        cth[l] = cs_[2 * k], sth[l] = cs_[2 * k + 1], t[l] = t_[k];
        for (int q = 0; q < 3; ++q) sg[q][l] = sigma_[3 * k + q];
      }
      L d[3], before[3], after[3], sl[3];
      membrane::to_material(cth, sth, dl, d);
      law_.effective(sg, before);
      const L deps[3] = {dt * d[0], dt * d[1], dt * d[2]};
      law_.template update<L>(deps, sg);
      law_.effective(sg, after);
      const L pw = 0.5 * ((before[0] + after[0]) * d[0] + (before[1] + after[1]) * d[1]) + (before[2] + after[2]) * d[2];
      const L de = gm.area * t * dt * pw;
      membrane::from_material(cth, sth, after, sl);
      // Forces f = A t B^T sigma plus the BT membrane hourglass gamma hq.
      const L k = g.area * t;
      L qx = L{}, qy = L{};
      for (int I = 0; I < 4; ++I) qx += g.gamma[I] * vx[I], qy += g.gamma[I] * vy[I];
      // L_s^2 = (1 + tri)^2 A^2 / max side^2 (the triangle flag from the connectivity).
      L lmax2 = L{};
      for (int I = 0; I < 4; ++I) {
        const int J = (I + 1) & 3;
        const L dx = X[J] - X[I], dy = Y[J] - Y[I], dz = Z[J] - Z[I];
        const L s2 = dx * dx + dy * dy + dz * dz;
        lmax2 = msel_max(lmax2, s2);
      }
      L tri;
      for (int l = 0; l < kLanes; ++l) tri[l] = triangle(e + l) ? 4.0 : 1.0;
      const L ls2 = tri * g.area * g.area / lmax2;
      const L km = (p_.qm * law_.hourglass_modulus() / 8.0) * t * g.area * g.bb;
      L hq0, hq1, hp;
      if (p_.ihq >= 4) {
        L h0, h1;
        for (int l = 0; l < kLanes; ++l) h0[l] = hg_[2 * static_cast<std::size_t>(e + l)], h1[l] = hg_[2 * static_cast<std::size_t>(e + l) + 1];
        const L inc0 = km * qx * dt, inc1 = km * qy * dt;
        hp = ((h0 + 0.5 * inc0) * qx + (h1 + 0.5 * inc1) * qy) * dt;
        hq0 = h0 + inc0, hq1 = h1 + inc1;
        for (int l = 0; l < kLanes; ++l) hg_[2 * static_cast<std::size_t>(e + l)] = hq0[l], hg_[2 * static_cast<std::size_t>(e + l) + 1] = hq1[l];
      } else {
        const L tau = membrane::msqrt(ls2) / c;
        hq0 = km * tau * qx, hq1 = km * tau * qy;
        hp = (hq0 * qx + hq1 * qy) * dt;
      }
      L fx[4], fy[4];
      for (int I = 0; I < 4; ++I) {
        fx[I] = k * (g.b1[I] * sl[0] + g.b2[I] * sl[2]) + g.gamma[I] * hq0;
        fy[I] = k * (g.b2[I] * sl[1] + g.b1[I] * sl[2]) + g.gamma[I] * hq1;
      }
      for (int l = 0; l < kLanes; ++l) {
        const std::size_t ke = static_cast<std::size_t>(e + l);
        for (int q = 0; q < 3; ++q) sigma_[3 * ke + q] = sg[q][l];
        for (int I = 0; I < 4; ++I) {
          double* f = nodes.f + 3 * static_cast<std::size_t>(conn[4 * ke + I]);  // a triangle's slot 4 is node 3
          f[0] -= fx[I][l] * g.e1[0][l] + fy[I][l] * g.e2[0][l];
          f[1] -= fx[I][l] * g.e1[1][l] + fy[I][l] * g.e2[1][l];
          f[2] -= fx[I][l] * g.e1[2][l] + fy[I][l] * g.e2[2][l];
        }
        energy += de[l];
        hg_energy += hp[l];
        if (ls2[l] < ls2_min) ls2_min = ls2[l], ls_elem = e + l;
      }
      return true;
    } else {
      (void)e, (void)dt, (void)hdt, (void)c, (void)nodes, (void)energy, (void)hg_energy, (void)ls2_min, (void)ls_elem;
      return false;
    }
  }
  static Lanes msel_max(Lanes a, Lanes b) { return a > b ? a : b; }

  /// Von Mises of the effective plane stress (mean over the points).
  void output(std::vector<double>& value) const override {
    value.assign(size(), 0.0);
    for (int e = 0; e < size(); ++e) {
      double s[3];
      stress(e, s);
      value[e] = std::sqrt(s[0] * s[0] - s[0] * s[1] + s[1] * s[1] + 3.0 * s[2] * s[2]);
    }
  }
  const char* output_name() const override { return "von_mises"; }

  /// von_mises and the membrane forces per unit length N = t sigma in the
  /// element's co-rotational frame (e1 along side 1-2), mean over the points.
  std::vector<std::string> output_names() const override {
    return {"von_mises", "resultant_nxx", "resultant_nyy", "resultant_nxy"};
  }
  void outputs(std::vector<std::vector<double>>& values) const override {
    values.resize(4);
    output(values[0]);
    for (int k = 1; k < 4; ++k) values[k].assign(size(), 0.0);
    for (int e = 0; e < size(); ++e) {
      double s[3];
      local_stress(e, s);
      for (int k = 0; k < 3; ++k) values[k + 1][e] = t_[e] * s[k];
    }
  }
  std::size_t bytes() const override {
    return size() * (4 * sizeof(std::int32_t) + sizeof(int) + 1 + sizeof(double)) +
           (sigma_.size() + hg_.size() + cs_.size() + theta_.size() + fib_.size() + ref_.size()) * sizeof(double) +
           state_.size() * sizeof(typename Law::State);
  }

  /// Effective stress of element e, mean over its points: rate laws in the
  /// material axes (a, b); total laws in the co-rotational frame.
  void stress(int e, double out[3]) const {
    out[0] = out[1] = out[2] = 0.0;
    for (int q = 0; q < NP; ++q) {
      double s[3];
      const double* st = &sigma_[(static_cast<std::size_t>(e) * NP + q) * S];
      if constexpr (Law::total) s[0] = st[0], s[1] = st[1], s[2] = st[2];
      else law_.effective(st, s);
      for (int k = 0; k < 3; ++k) out[k] += s[k] / NP;
    }
  }
  /// Effective stress of element e in the co-rotational frame (e1, e2), mean over its points.
  void local_stress(int e, double out[3]) const {
    double s[3];
    stress(e, s);
    if constexpr (Law::total) out[0] = s[0], out[1] = s[1], out[2] = s[2];
    else membrane::from_material(cs_[2 * e], cs_[2 * e + 1], s, out);
  }
  /// Stored stress of element e, point 0 (the elastic trial stress under CSE 1).
  const double* stored_stress(int e) const { return &sigma_[static_cast<std::size_t>(e) * NP * S]; }

 private:
  static double dot4(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; }
  double wave_speed() const { return std::sqrt(law_.wave_modulus() / p_.rho); }

  /// Total law: stress at point q from the fibre vectors g_f = J alpha_f of the local coordinates x, y.
  void total_stress(int e, int q, const double* x, const double* y, double s[3], double dt) {
    if constexpr (Law::total) {
      double J[4];
      membrane::jacobian(rule_, q, x, y, J);
      const double* al = &fib_[(static_cast<std::size_t>(e) * NP + q) * 4];
      const double ga[2] = {J[0] * al[0] + J[1] * al[1], J[2] * al[0] + J[3] * al[1]};
      const double gb[2] = {J[0] * al[2] + J[1] * al[3], J[2] * al[2] + J[3] * al[3]};
      law_.stress(ga, gb, s, state_[static_cast<std::size_t>(e) * NP + q], dt);
    } else {
      (void)e, (void)q, (void)x, (void)y, (void)s, (void)dt;
    }
  }

  static constexpr membrane::PointRule<NP> rule_{};
  Law law_;
  MembraneParams p_;
  std::vector<double> ref_;     ///< reference coordinates (total laws), 12 per element, or empty
  std::vector<double> sigma_;   ///< NP x S per element: rate laws material axes, total laws frame
  std::vector<typename Law::State> state_;
  std::vector<double> cs_;      ///< cos, sin of the material angle per element
  std::vector<double> theta_;   ///< material angle per element
  std::vector<double> fib_;     ///< total laws: alpha_a, alpha_b per point
  std::vector<double> hg_;      ///< stiffness hourglass forces (ELFORM 5, IHQ 4-5)
};

}  // namespace hbm
