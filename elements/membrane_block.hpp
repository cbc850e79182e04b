#pragma once
// *SECTION_SHELL ELFORM 5 (Belytschko-Tsay membrane) elements of one part:
// the BT co-rotational frame and one-point gradient of elements/shell_bt.hpp
// with membrane strains only: no bending, no transverse shear, no rotational
// DOFs (forces only). One in-plane point; plane stress (sigma_xx, sigma_yy,
// sigma_xy) in the co-rotational frame, which is also the material frame
// (AOPT 0: a along the element's first side 1-2 projected, b = e3 x a).
// Membrane hourglass control only (the BT membrane mode, viscous IHQ 1-3 or
// stiffness IHQ 4-5). Thickness is constant (no thickness update).
// See docs/theory/structural.md, "Membranes (ELFORM 5)".
//
// Law interface: State; wave_modulus() (M with c = sqrt(M / rho));
// hourglass_modulus(); update(deps[3], sigma[3], State&) on the stored
// stress (deps tensor components, deps_xy = half the engineering shear);
// effective(sigma[3], out[3]): the stress that produces forces and is output.

#include <algorithm>
#include <cmath>
#include <vector>

#include "elements/shell_like_block.hpp"

namespace hbm {

namespace membrane {

/// *MAT_ELASTIC as a plane-stress Hooke law (the in-plane part of shell::ShellElasticLaw).
struct ElasticLaw {
  double E = 0.0, nu = 0.0;
  struct State {};
  double wave_modulus() const { return E / (1.0 - nu * nu); }
  double hourglass_modulus() const { return E; }
  void update(const double deps[3], double sigma[3], State&) const {
    double d5[5] = {deps[0], deps[1], deps[2], 0.0, 0.0}, s5[5] = {sigma[0], sigma[1], sigma[2], 0.0, 0.0};
    shell::ShellElasticLaw::State st;
    shell::ShellElasticLaw{E, nu}.update(d5, 0.0, s5, st);
    sigma[0] = s5[0], sigma[1] = s5[1], sigma[2] = s5[2];
  }
  void effective(const double sigma[3], double out[3]) const { out[0] = sigma[0], out[1] = sigma[1], out[2] = sigma[2]; }
};

/// *MAT_FABRIC (034), basic form: linear orthotropic plane stress in the
/// material axes a, b (= the co-rotational e1, e2): with nu_ba = PRBA and
/// nu_ab = PRBA EA / EB (symmetric compliance, S_ab = -nu_ba / EB = -nu_ab / EA),
/// D = 1 / (1 - nu_ab nu_ba):
///   sigma_a += D (EA deps_a + nu_ba EA deps_b), sigma_b += D (EB deps_b + nu_ab EB deps_a),
///   sigma_ab += 2 GAB deps_ab.
/// CSE 1 (compressive stress elimination): the stored stress is the elastic
/// trial stress; the effective stress is that stress with negative principal
/// values set to 0 (see docs/theory/structural.md for why the trial stress is kept).
struct FabricLaw {
  double ea = 0, eb = 0, prba = 0, gab = 0;
  bool cse = false;
  struct State {};
  double nu_ab() const { return prba * ea / eb; }
  double wave_modulus() const { return std::max(ea, eb) / (1.0 - nu_ab() * prba); }
  double hourglass_modulus() const { return std::max(ea, eb); }
  void update(const double deps[3], double sigma[3], State&) const {
    const double d = 1.0 / (1.0 - nu_ab() * prba);
    sigma[0] += d * ea * (deps[0] + prba * deps[1]);
    sigma[1] += d * eb * (deps[1] + nu_ab() * deps[0]);
    sigma[2] += 2.0 * gab * deps[2];
  }
  void effective(const double s[3], double out[3]) const {
    out[0] = s[0], out[1] = s[1], out[2] = s[2];
    if (!cse) return;
    // Principal stresses of the 2x2 tensor and its spectral reconstruction with max(sigma_i, 0).
    const double m = 0.5 * (s[0] + s[1]), h = 0.5 * (s[0] - s[1]);
    const double r = std::sqrt(h * h + s[2] * s[2]);
    const double s1 = m + r, s2 = m - r;
    if (s2 >= 0.0) return;          // both tensile: unchanged
    if (s1 <= 0.0) {                // both compressive: slack
      out[0] = out[1] = out[2] = 0.0;
      return;
    }
    // Only s1 > 0 survives: sigma = s1 n n, n the principal direction of s1.
    // n n = (I + (sigma - m I) / r) / 2 (r > 0 here since s1 > s2).
    out[0] = 0.5 * s1 * (1.0 + h / r);
    out[1] = 0.5 * s1 * (1.0 - h / r);
    out[2] = 0.5 * s1 * (s[2] / r);
  }
};

}  // namespace membrane

/// Membrane parameters of one block.
struct MembraneParams {
  int ihq = 1;       ///< 0-3 viscous, 4-5 stiffness (the caller rejects others)
  double qm = 0.1;   ///< hourglass coefficient QM
  double rho = 0.0;  ///< density
};

template <class Law>
class MembraneBlock final : public ShellLikeBlock {
 public:
  static constexpr int S = 3;  ///< stored stress components per element (xx, yy, xy co-rotational)

  MembraneBlock(Law law, MembraneParams p, std::vector<double> thickness)
      : ShellLikeBlock(std::move(thickness)), law_(std::move(law)), p_(p) {
    kind = StructuralKind::membrane;
    const std::size_t n = t_.size();
    sigma_.assign(n * S, 0.0);
    state_.assign(n, typename Law::State{});
    if (p_.ihq >= 4) hg_.assign(n * 2, 0.0);
  }

  bool rotational() const override { return false; }
  void initialize(const double*) override {}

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
    for (int e = begin; e < end; ++e) {
      if (deleted[e]) continue;
      shell::ShellNodes n{};  // angular velocities stay 0: they do not enter the membrane rates
      double xm[4], ym[4], zm[4];
      for (int a = 0; a < 4; ++a) {
        const std::size_t i = 3 * static_cast<std::size_t>(conn[4 * e + a]);
        n.x[a] = nodes.x[i], n.y[a] = nodes.x[i + 1], n.z[a] = nodes.x[i + 2];
        n.vx[a] = nodes.v[i], n.vy[a] = nodes.v[i + 1], n.vz[a] = nodes.v[i + 2];
        xm[a] = n.x[a] - hdt * n.vx[a], ym[a] = n.y[a] - hdt * n.vy[a], zm[a] = n.z[a] - hdt * n.vz[a];
      }
      // Rates at the mid-step configuration, forces with the frame at x^{n+1} (as bt_step).
      shell::Geometry gm, gc;
      if (!shell::corotational_geometry(xm, ym, zm, gm) || !shell::corotational_geometry(n.x, n.y, n.z, gc)) {
        if (out.inverted_element < 0) out.inverted_element = e;
        continue;
      }
      const shell::Rates r = shell::strain_rates(gm, shell::local_velocities(gm, n));
      double* s = &sigma_[static_cast<std::size_t>(e) * S];
      const double t = t_[e];
      double before[3], after[3];
      law_.effective(s, before);
      const double deps[3] = {dt * r.dm[0], dt * r.dm[1], dt * r.dm[2]};
      law_.update(deps, s, state_[e]);
      law_.effective(s, after);
      // Stress power with the mid-step effective stress, shear twice (tensor components).
      const double pw = 0.5 * ((before[0] + after[0]) * r.dm[0] + (before[1] + after[1]) * r.dm[1]) +
                        (before[2] + after[2]) * r.dm[2];
      out.internal_energy += gm.area * t * dt * pw;

      // BT membrane hourglass (shell::hourglass_stiffness r_m = QM E t A B.B / 8).
      const double ls = shell::characteristic_length(n.x, n.y, n.z, gc.area);
      const double km = p_.qm * law_.hourglass_modulus() * t * gc.area * gc.bb / 8.0;
      double hq[5] = {0, 0, 0, 0, 0}, hp = 0.0;
      for (int k = 0; k < 2; ++k) {
        const double q = r.qh[3 + k];
        if (p_.ihq >= 4) {
          double& h = hg_[2 * static_cast<std::size_t>(e) + k];
          const double inc = km * q * dt;
          hp += (h + 0.5 * inc) * q;
          hq[3 + k] = h += inc;
        } else {
          hq[3 + k] = km * (ls / c) * q;
          hp += hq[3 + k] * q;
        }
      }
      out.hourglass_energy += hp * dt;

      shell::Resultants R{};
      for (int k = 0; k < 3; ++k) R.n[k] = t * after[k];
      shell::ShellForces f;
      shell::to_global(gc, shell::local_forces(gc, R, hq), f);
      const double dtc = ls / c;
      if (dtc < out.dt_min) out.dt_min = dtc, out.dt_min_element = e;
      scatter(nodes, e, f, false);
    }
  }

  /// Von Mises of the effective plane stress.
  void output(std::vector<double>& value) const override {
    value.assign(size(), 0.0);
    for (int e = 0; e < size(); ++e) {
      double s[3];
      stress(e, s);
      value[e] = std::sqrt(s[0] * s[0] - s[0] * s[1] + s[1] * s[1] + 3.0 * s[2] * s[2]);
    }
  }
  const char* output_name() const override { return "von_mises"; }
  std::size_t bytes() const override {
    return size() * (4 * sizeof(std::int32_t) + sizeof(int) + 1 + sizeof(double)) +
           (sigma_.size() + hg_.size()) * sizeof(double) + state_.size() * sizeof(typename Law::State);
  }

  /// Effective (force-producing) stress of element e, co-rotational = material axes (xx, yy, xy).
  void stress(int e, double out[3]) const { law_.effective(&sigma_[static_cast<std::size_t>(e) * S], out); }
  /// Stored stress of element e (the elastic trial stress under CSE 1).
  const double* stored_stress(int e) const { return &sigma_[static_cast<std::size_t>(e) * S]; }

 private:
  double wave_speed() const { return std::sqrt(law_.wave_modulus() / p_.rho); }

  Law law_;
  MembraneParams p_;
  std::vector<double> sigma_;
  std::vector<typename Law::State> state_;
  std::vector<double> hg_;
};

}  // namespace hbm
