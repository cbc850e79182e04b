// Element time histories, history.h5 /elout (solver/element_output.hpp).

#include "solver/element_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "elements/muscle_line.hpp"
#include "elements/shell_bt.hpp"
#include "elements/truss.hpp"
#include "elements/shell_like_block.hpp"
#include "elements/solid_block.hpp"
#include "solver/simulation.hpp"
#include "solver/sym_eigen.hpp"

namespace hbm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kXi[8] = {-1, 1, 1, -1, -1, 1, 1, -1};  // hex8 node natural coordinates (LS-DYNA order)
constexpr double kEta[8] = {-1, -1, 1, 1, -1, -1, 1, 1};
constexpr double kZeta[8] = {-1, -1, -1, -1, 1, 1, 1, 1};

/// dN_a/d(xi, eta, zeta) of the trilinear hex at (xi, eta, zeta), 3 per node.
void hex8_derivatives(double xi, double eta, double ze, double* dN) {
  for (int a = 0; a < 8; ++a) {
    dN[3 * a + 0] = kXi[a] * (1 + kEta[a] * eta) * (1 + kZeta[a] * ze) / 8;
    dN[3 * a + 1] = kEta[a] * (1 + kXi[a] * xi) * (1 + kZeta[a] * ze) / 8;
    dN[3 * a + 2] = kZeta[a] * (1 + kXi[a] * xi) * (1 + kEta[a] * eta) / 8;
  }
}

/// Shape-function derivatives at integration point p of a solid block's element:
/// ELFORM 1 the centre, ELFORM 2 the Gauss point (+-1/sqrt3) near node p (the
/// order of elements/hex8_selective.hpp), tets the constant gradient. n: nodes.
int solid_point_derivatives(const SolidBlock& b, int p, double* dN) {
  if (b.npe == 4) {  // N = (1 - xi - eta - zeta, xi, eta, zeta)
    const double d[12] = {-1, -1, -1, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    std::copy(d, d + 12, dN);
    return 4;
  }
  if (b.points() == 8) {
    const double g = 0.57735026918962576451;  // 1/sqrt(3)
    hex8_derivatives(kXi[p] * g, kEta[p] * g, kZeta[p] * g, dN);
  } else {
    hex8_derivatives(0, 0, 0, dN);
  }
  return 8;
}

}  // namespace

void hencky_strain(const double F[9], double eps[6]) {
  const Mat3 f{F[0], F[1], F[2], F[3], F[4], F[5], F[6], F[7], F[8]};
  const PrincipalAxes ax = principal_axes(left_cauchy_green(f));
  std::array<double, 3> c{};
  for (int i = 0; i < 3; ++i) c[i] = ax.value[i] > 0 ? 0.5 * std::log(ax.value[i]) : kNaN;
  const Sym6 e = spectral_sum(ax, c);
  eps[0] = e.xx, eps[1] = e.yy, eps[2] = e.zz, eps[3] = e.xy, eps[4] = e.yz, eps[5] = e.zx;
}

bool solid_deformation_gradient(const double* dN, int n, const double* X, const double* x, double F[9]) {
  // J0_ij = sum_a X_a,i dN_a/dxi_j, J likewise; F = J J0^-1.
  Mat3 J0{}, J{};
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        J0[3 * i + j] += X[3 * a + i] * dN[3 * a + j];
        J[3 * i + j] += x[3 * a + i] * dN[3 * a + j];
      }
  const double d = det(J0);
  if (!(std::abs(d) > 0.0)) return false;
  const Mat3 inv{(J0[4] * J0[8] - J0[5] * J0[7]) / d, (J0[2] * J0[7] - J0[1] * J0[8]) / d,
                 (J0[1] * J0[5] - J0[2] * J0[4]) / d, (J0[5] * J0[6] - J0[3] * J0[8]) / d,
                 (J0[0] * J0[8] - J0[2] * J0[6]) / d, (J0[2] * J0[3] - J0[0] * J0[5]) / d,
                 (J0[3] * J0[7] - J0[4] * J0[6]) / d, (J0[1] * J0[6] - J0[0] * J0[7]) / d,
                 (J0[0] * J0[4] - J0[1] * J0[3]) / d};
  const Mat3 f = matmul(J, inv);
  std::copy(f.begin(), f.end(), F);
  return true;
}

bool shell_membrane_strain(const double* X0, const double* Y0, const double* Z0, const double* X, const double* Y,
                           const double* Z, double eps[3]) {
  shell::Geometry g0, g;
  if (!shell::corotational_geometry(X0, Y0, Z0, g0) || !shell::corotational_geometry(X, Y, Z, g)) return false;
  // In-plane F from the initial frame to the current one (centre gradient of the
  // initial projection): F_ab = sum_I x_a,I dN_I/dX_b.
  double F[4] = {0, 0, 0, 0};
  for (int I = 0; I < 4; ++I) {
    F[0] += g.x[I] * g0.b1[I], F[1] += g.x[I] * g0.b2[I];
    F[2] += g.y[I] * g0.b1[I], F[3] += g.y[I] * g0.b2[I];
  }
  // b = F F^T, eps = 1/2 ln b = alpha I + beta b (two eigenvalues l1 >= l2).
  const double a = F[0] * F[0] + F[1] * F[1], b = F[2] * F[2] + F[3] * F[3], c = F[0] * F[2] + F[1] * F[3];
  const double m = 0.5 * (a + b), r = std::hypot(0.5 * (a - b), c);
  const double l1 = m + r, l2 = m - r;
  if (!(l2 > 0.0)) return false;
  const double beta = r > 0.0 ? 0.5 * std::log1p(2.0 * r / l2) / (2.0 * r) : 0.5 / m;
  const double alpha = 0.5 * std::log(l1) - beta * l1;
  eps[0] = alpha + beta * a, eps[1] = alpha + beta * b, eps[2] = beta * c;
  return true;
}

bool shell_surface_strains(const double* X0, const double* Y0, const double* Z0, const double* X, const double* Y,
                           const double* Z, const Mat3 R[4], double t, double t0, double eps[18]) {
  shell::Geometry g0, g;
  double em[3];
  if (!shell_membrane_strain(X0, Y0, Z0, X, Y, Z, em)) return false;
  if (!shell::corotational_geometry(X0, Y0, Z0, g0) || !shell::corotational_geometry(X, Y, Z, g)) return false;
  const Vec3 n0{g0.e3[0], g0.e3[1], g0.e3[2]};
  double k[3] = {0, 0, 0};
  for (int I = 0; I < 4; ++I) {  // fibre d_I = R_I n0 in the current frame
    const Vec3 d = mul(R[I], n0);
    const double dx = g.e1[0] * d[0] + g.e1[1] * d[1] + g.e1[2] * d[2];
    const double dy = g.e2[0] * d[0] + g.e2[1] * d[1] + g.e2[2] * d[2];
    k[0] += g.b1[I] * dx, k[1] += g.b2[I] * dy, k[2] += 0.5 * (g.b2[I] * dx + g.b1[I] * dy);
  }
  const double zz = t0 > 0 && t > 0 ? std::log(t / t0) : 0.0;
  for (int s = 0; s < 3; ++s) {  // inner, mid, outer
    const double z = 0.5 * t * (s - 1);
    double* e = eps + 6 * s;
    e[0] = em[0] + z * k[0], e[1] = em[1] + z * k[1], e[2] = zz, e[3] = em[2] + z * k[2], e[4] = 0.0, e[5] = 0.0;
  }
  return true;
}

ElementOutput::ElementOutput(const Simulation& sim) : sim_(sim), t_last_(sim.time()), cycle_(sim.cycle()) {
  const Model& m = sim.model();
  // Solids: model index -> (block, local).
  if (!m.output.history_solids.empty()) {
    std::vector<Chosen> where(m.solids.size());
    for (std::size_t b = 0; b < sim.blocks().size(); ++b) {
      const SolidBlock& blk = *sim.blocks()[b];
      for (int e = 0; e < blk.size(); ++e) where[blk.element_index[e]] = {static_cast<int>(b), e, 0.0};
    }
    Kind& k = kinds_[0];
    for (int i : m.output.history_solids) {
      const Chosen& c = where[static_cast<std::size_t>(i)];
      if (c.block < 0) {
        notes_.push_back(fmt::format("{}: solid element {} (*DATABASE_HISTORY_SOLID) is in a rigid part: not in /elout",
                                     m.where(m.solids.loc[i]), m.solids.id[i]));
        continue;
      }
      k.ids.push_back(m.solids.id[i]);
      k.points.push_back(sim.blocks()[c.block]->points());
      k.chosen.push_back(c);
    }
  }
  if (!m.output.history_shells.empty()) {
    std::vector<Chosen> where(m.shells.size());
    for (std::size_t b = 0; b < sim.structural_blocks().size(); ++b) {
      const StructuralBlock& blk = *sim.structural_blocks()[b];
      if (blk.kind != StructuralKind::shell && blk.kind != StructuralKind::shell_tri &&
          blk.kind != StructuralKind::membrane)
        continue;
      const auto* sl = dynamic_cast<const ShellLikeBlock*>(&blk);
      for (int e = 0; e < blk.size(); ++e)
        where[blk.element_index[e]] = {static_cast<int>(b), e, sl ? sl->thickness(e) : 0.0};
    }
    Kind& k = kinds_[1];
    for (int i : m.output.history_shells) {
      const Chosen& c = where[static_cast<std::size_t>(i)];
      const char* why = c.block < 0                                              ? "is in a rigid part"
                        : sim.structural_blocks()[c.block]->points() == 0 ? "is a membrane (no element output yet)"
                                                                                  : nullptr;
      if (why) {
        notes_.push_back(fmt::format("{}: shell element {} (*DATABASE_HISTORY_SHELL) {}: not in /elout",
                                     m.where(m.shells.loc[i]), m.shells.id[i], why));
        continue;
      }
      k.ids.push_back(m.shells.id[i]);
      k.points.push_back(sim.structural_blocks()[c.block]->points());
      k.chosen.push_back(c);
      if (!sim.structural_blocks()[c.block]->rotational() || !sim.has_rotations()) continue;
      const StructuralBlock& blk = *sim.structural_blocks()[c.block];
      for (int a = 0; a < 4; ++a) {
        const int node = blk.conn[4 * static_cast<std::size_t>(c.local) + a];
        const auto it = std::find(rot_nodes_.begin(), rot_nodes_.end(), node);
        k.chosen.back().rot[a] = static_cast<int>(it - rot_nodes_.begin());
        if (it == rot_nodes_.end()) rot_nodes_.push_back(node);
      }
    }
    rot_.assign(rot_nodes_.size(), Mat3{1, 0, 0, 0, 1, 0, 0, 0, 1});
  }
  if (!m.output.history_beams.empty()) {
    static const std::vector<std::string> kResultants{"axial_force", "shear_force_s", "shear_force_t",
                                                      "moment_s",    "moment_t",      "torque"};
    struct Where {
      int block = -1, local = -1;
    };
    std::vector<Where> where(m.beams.size());
    for (std::size_t b = 0; b < sim.structural_blocks().size(); ++b) {
      const StructuralBlock& blk = *sim.structural_blocks()[b];
      if (blk.kind != StructuralKind::beam && blk.kind != StructuralKind::truss) continue;
      for (int e = 0; e < blk.size(); ++e) where[blk.element_index[e]] = {static_cast<int>(b), e};
    }
    for (int i : m.output.history_beams) {
      const Where& w = where[static_cast<std::size_t>(i)];
      const StructuralBlock* blk = w.block < 0 ? nullptr : sim.structural_blocks()[w.block].get();
      if (blk && dynamic_cast<const MuscleBlock*>(blk)) continue;  // a muscle: /muscles
      const bool truss = blk && dynamic_cast<const TrussBlock*>(blk);
      const bool resultant = blk && !truss && blk->output_names() == kResultants;
      if (!truss && !resultant) {
        notes_.push_back(fmt::format("{}: beam element {} (*DATABASE_HISTORY_BEAM) {}: not in /elout",
                                     m.where(m.beams.loc[i]), m.beams.id[i],
                                     blk ? "is a discrete beam (no element output yet)" : "is in a rigid part"));
        continue;
      }
      beam_.ids.push_back(m.beams.id[i]);
      beam_.points.push_back(truss ? 0 : blk->points());
      beam_.chosen.push_back({w.block, w.local, 0.0});
      beam_.truss.push_back(truss ? 1 : 0);
      if (!truss && std::find(beam_.blocks.begin(), beam_.blocks.end(), w.block) == beam_.blocks.end())
        beam_.blocks.push_back(w.block);
    }
    for (int p : beam_.points) beam_.P = std::max(beam_.P, p);
    const std::size_t E = beam_.ids.size(), P = static_cast<std::size_t>(beam_.P);
    beam_.resultants.assign(E * 6, kNaN);
    beam_.axial.assign(E * P, kNaN);
    beam_.plastic.assign(E * P, kNaN);
    beam_.stress_scratch.assign(P * 6, 0.0);
  }
  for (Kind& k : kinds_) {
    k.P = k.points.empty() ? 0 : *std::max_element(k.points.begin(), k.points.end());
    const std::size_t E = k.ids.size(), P = static_cast<std::size_t>(k.P);
    k.stress.assign(E * P * 6, kNaN);
    k.plastic.assign(E * P, kNaN);
  }
  kinds_[0].strain.assign(kinds_[0].ids.size() * kinds_[0].P * 6, kNaN);
  kinds_[1].strain.assign(kinds_[1].ids.size() * 3 * 6, kNaN);
}

EloutBeamSample ElementOutput::sample_beams() {
  // Resultant beams: the blocks' element results, one pass per block at output times.
  std::vector<std::vector<std::vector<double>>> res(beam_.blocks.size());
  for (std::size_t j = 0; j < beam_.blocks.size(); ++j) sim_.structural_blocks()[beam_.blocks[j]]->outputs(res[j]);
  const std::size_t P = static_cast<std::size_t>(beam_.P);
  for (std::size_t i = 0; i < beam_.chosen.size(); ++i) {
    const Chosen& c = beam_.chosen[i];
    const StructuralBlock& b = *sim_.structural_blocks()[c.block];
    double* r = &beam_.resultants[6 * i];
    if (beam_.truss[i]) {
      r[0] = b.output_value(c.local);
      for (int k = 1; k < 6; ++k) r[k] = 0.0;  // a pin-jointed bar carries no shear, moment or torque
      continue;
    }
    const std::size_t j =
        static_cast<std::size_t>(std::find(beam_.blocks.begin(), beam_.blocks.end(), c.block) - beam_.blocks.begin());
    for (int k = 0; k < 6; ++k) r[k] = res[j][k][static_cast<std::size_t>(c.local)];
    const int np = beam_.points[i];
    if (np == 0) continue;
    b.point_values(c.local, beam_.stress_scratch.data(), &beam_.plastic[i * P]);
    for (int p = 0; p < np; ++p) beam_.axial[i * P + p] = beam_.stress_scratch[6 * p];
  }
  return {sim_.time(), beam_.resultants.data(), beam_.axial.data(), beam_.plastic.data()};
}

void ElementOutput::advance() {
  const double dt = sim_.time() - t_last_;
  t_last_ = sim_.time(), cycle_ = sim_.cycle();
  if (rot_nodes_.empty()) return;
  const std::vector<double>& w = sim_.angular_velocities();
  for (std::size_t i = 0; i < rot_nodes_.size(); ++i) {  // R^{n+1} = exp(dt w^{n+1/2}) R^n, w in global axes
    const std::size_t n = 3 * static_cast<std::size_t>(rot_nodes_[i]);
    rot_[i] = matmul(rotation_of({dt * w[n], dt * w[n + 1], dt * w[n + 2]}), rot_[i]);
  }
}

EloutSample ElementOutput::sample(EloutKind which) {
  Kind& k = kinds_[static_cast<int>(which)];
  if (which == EloutKind::shell && !rot_nodes_.empty() && cycle_ != sim_.cycle())
    throw std::logic_error("ElementOutput::sample: advance() was not called after every step");
  const std::vector<double>& x = sim_.coordinates();
  const std::vector<double>& x0 = sim_.initial_coordinates();
  const std::size_t P = static_cast<std::size_t>(k.P);
  for (std::size_t i = 0; i < k.chosen.size(); ++i) {
    const Chosen& c = k.chosen[i];
    double* s = &k.stress[i * P * 6];
    double* ep = &k.plastic[i * P];
    if (which == EloutKind::solid) {
      const SolidBlock& b = *sim_.blocks()[c.block];
      b.point_values(c.local, s, ep);
      const int npe = b.npe;
      double X[24], xc[24], dN[24], F[9];
      for (int a = 0; a < npe; ++a)
        for (int d = 0; d < 3; ++d) {
          const std::size_t n = 3 * static_cast<std::size_t>(b.conn[static_cast<std::size_t>(npe) * c.local + a]) + d;
          X[3 * a + d] = x0[n], xc[3 * a + d] = x[n];
        }
      for (int p = 0; p < k.points[i]; ++p) {
        double* eps = &k.strain[(i * P + p) * 6];
        const int n = solid_point_derivatives(b, p, dN);
        if (solid_deformation_gradient(dN, n, X, xc, F)) hencky_strain(F, eps);
        else std::fill(eps, eps + 6, kNaN);
      }
      continue;
    }
    const StructuralBlock& b = *sim_.structural_blocks()[c.block];
    b.point_values(c.local, s, ep);
    double X0[4], Y0[4], Z0[4], X[4], Y[4], Z[4];
    for (int a = 0; a < 4; ++a) {
      const std::size_t n = 3 * static_cast<std::size_t>(b.conn[4 * static_cast<std::size_t>(c.local) + a]);
      X0[a] = x0[n], Y0[a] = x0[n + 1], Z0[a] = x0[n + 2];
      X[a] = x[n], Y[a] = x[n + 1], Z[a] = x[n + 2];
    }
    Mat3 R[4];
    for (int a = 0; a < 4; ++a) R[a] = c.rot[a] < 0 ? Mat3{1, 0, 0, 0, 1, 0, 0, 0, 1} : rot_[c.rot[a]];
    const auto* sl = dynamic_cast<const ShellLikeBlock*>(&b);
    double* eps = &k.strain[i * 18];
    const double t = sl ? sl->thickness(c.local) : 0.0;
    if (!shell_surface_strains(X0, Y0, Z0, X, Y, Z, R, t, c.t0, eps)) std::fill(eps, eps + 18, kNaN);
  }
  return {sim_.time(), k.stress.data(), k.strain.data(), k.plastic.data()};
}

}  // namespace hbm
