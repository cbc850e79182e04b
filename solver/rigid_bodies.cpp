#include "solver/rigid_bodies.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "solver/simulation.hpp"
#include "solver/structural_factory.hpp"

namespace hbm {

namespace {

/// One Newton step of the polar decomposition, R (3 - R^T R)/2: removes the
/// round-off drift of R from orthogonality (quadratically convergent).
Mat3 orthonormalized(const Mat3& R) {
  const Mat3 RtR = matmul(transpose(R), R);
  Mat3 C{};
  for (int k = 0; k < 9; ++k) C[k] = (k % 4 == 0 ? 1.5 : 0.0) - 0.5 * RtR[k];
  return matmul(R, C);
}

/// Translational (bits 0-2) and rotational (bits 3-5) held DOFs of an LS-DYNA
/// constraint code 0-7 (none, x, y, z, xy, yz, zx, xyz).
std::uint8_t code_bits(int code) {
  static constexpr std::uint8_t kBits[8] = {0, 1, 2, 4, 3, 6, 5, 7};
  return code >= 0 && code < 8 ? kBits[code] : 0;
}

}  // namespace

int RigidBodies::body_of_part(int part_index) const {
  return part_index >= 0 && static_cast<std::size_t>(part_index) < part_body_.size() ? part_body_[part_index] : -1;
}

void RigidBodies::add_force(int b, const Vec3& f, const Vec3& p) {
  RigidBody& rb = bodies_[b];
  const Vec3 r{p[0] - rb.centre[0], p[1] - rb.centre[1], p[2] - rb.centre[2]};
  const Vec3 m = cross(r, f);
  for (int k = 0; k < 3; ++k) rb.force[k] += f[k], rb.moment[k] += m[k];
}

void RigidBodies::add_moment(int b, const Vec3& m) {
  for (int k = 0; k < 3; ++k) bodies_[b].moment[k] += m[k];
}

// ------------------------------------------------------------------ set-up

void RigidBodies::build_part_bodies(const Model& m, const std::vector<double>& x0) {
  const std::size_t np = m.parts.size();
  // Union of merged rigid parts: every part points at its lead.
  std::vector<int> lead(np);
  std::iota(lead.begin(), lead.end(), 0);
  auto find = [&](int p) {
    while (lead[p] != p) p = lead[p] = lead[lead[p]];
    return p;
  };
  for (const RigidMerge& g : m.rigid.merges) {
    for (int p : {g.lead_part, g.constrained_part})
      if (!part_is_rigid(m, p))
        throw SetupError(fmt::format("{}: *CONSTRAINED_RIGID_BODIES: part {} is not rigid (*MAT_RIGID)", m.where(g.loc),
                                     m.parts[p].id));
    const int a = find(g.lead_part), c = find(g.constrained_part);
    if (a != c) lead[c] = a;
  }
  part_body_.assign(np, -1);
  for (std::size_t p = 0; p < np; ++p) {
    if (!part_is_rigid(m, static_cast<int>(p))) continue;
    const int root = find(static_cast<int>(p));
    if (part_body_[root] < 0) {
      part_body_[root] = static_cast<int>(bodies_.size());
      RigidBody b;
      b.origin = RigidBody::Origin::part;
      b.id = m.parts[root].id;
      b.loc = m.parts[root].loc;
      bodies_.push_back(std::move(b));
      element_mass_.emplace_back();
    }
    part_body_[p] = part_body_[root];
    bodies_[part_body_[p]].parts.push_back(static_cast<int>(p));
  }
  // Nodes and element mass of the rigid parts.
  auto claim = [&](int node, int b, SourceLoc loc, const char* what) {
    int& owner = node_body_[node];
    if (owner >= 0 && owner != b)
      throw SetupError(fmt::format("{}: {}: node {} belongs to rigid bodies {} and {}; merge them with "
                                   "*CONSTRAINED_RIGID_BODIES",
                                   m.where(loc), what, m.node_ids[node], bodies_[owner].id, bodies_[b].id));
    owner = b;
  };
  auto density = [&](int part) { return m.materials[m.parts[part].material_index].density(); };
  const SolidElements& s = m.solids;
  for (std::size_t e = 0; e < s.size(); ++e) {
    const int b = part_body_[s.part_index[e]];
    if (b < 0) continue;
    double x[8][3];
    for (int a = 0; a < 8; ++a) {
      claim(s.nodes[e][a], b, s.loc[e], "*ELEMENT_SOLID");
      for (int d = 0; d < 3; ++d) x[a][d] = x0[3 * s.nodes[e][a] + d];
    }
    add_solid(element_mass_[b], x, density(s.part_index[e]));
  }
  std::map<int, std::vector<int>> shells_of_part;
  for (std::size_t e = 0; e < m.shells.size(); ++e)
    if (part_body_[m.shells.part_index[e]] >= 0) shells_of_part[m.shells.part_index[e]].push_back(static_cast<int>(e));
  for (const auto& [p, elems] : shells_of_part) {
    const Part& part = m.parts[p];
    const std::vector<double> t = shell_thicknesses(m, m.shell_sections[part.section_index], elems);
    const int b = part_body_[p];
    for (std::size_t i = 0; i < elems.size(); ++i) {
      const int e = elems[i];
      double x[4][3];
      for (int a = 0; a < 4; ++a) {
        claim(m.shells.nodes[e][a], b, m.shells.loc[e], "*ELEMENT_SHELL");
        for (int d = 0; d < 3; ++d) x[a][d] = x0[3 * m.shells.nodes[e][a] + d];
      }
      add_shell(element_mass_[b], x, density(p), t[i]);
    }
  }
  for (std::size_t e = 0; e < m.beams.size(); ++e) {
    const int p = m.beams.part_index[e];
    const int b = part_body_[p];
    if (b < 0) continue;
    const SectionBeam& sec = m.beam_sections[m.parts[p].section_index];
    double area = 0.0;
    if (sec.elform == 3) area = sec.a;
    else if (sec.elform == 1)
      area = sec.cst == 1 ? 0.25 * M_PI * (sec.ts1 * sec.ts1 - sec.tt1 * sec.tt1) : sec.ts1 * sec.tt1;
    double x[2][3];
    for (int a = 0; a < 2; ++a) {
      claim(m.beams.nodes[e][a], b, m.beams.loc[e], "*ELEMENT_BEAM");
      for (int d = 0; d < 3; ++d) x[a][d] = x0[3 * m.beams.nodes[e][a] + d];
    }
    if (sec.elform == 6) {  // discrete beam: mass RO * VOL, half at each node
      const double me = 0.5 * density(p) * sec.vol;
      element_mass_[b].add_point(me, x[0]);
      element_mass_[b].add_point(me, x[1]);
    } else {
      add_line(element_mass_[b], x, density(p) * area + sec.nsm);
    }
  }
  for (std::size_t e = 0; e < m.discretes.size(); ++e)
    if (part_body_[m.discretes.part_index[e]] >= 0)
      throw SetupError(fmt::format("{}: *ELEMENT_DISCRETE {}: a discrete element cannot be part of a rigid body "
                                   "(part {} has *MAT_RIGID)",
                                   m.where(m.discretes.loc[e]), m.discretes.id[e], m.parts[m.discretes.part_index[e]].id));
  for (const ExtraNodes& xn : m.rigid.extra_nodes) {
    const int b = body_of_part(xn.part_index);
    if (b < 0)
      throw SetupError(fmt::format("{}: *CONSTRAINED_EXTRA_NODES: part {} is not rigid (*MAT_RIGID)", m.where(xn.loc),
                                   m.parts[xn.part_index].id));
    for (int node : xn.nodes) claim(node, b, xn.loc, "*CONSTRAINED_EXTRA_NODES");
  }
}

void RigidBodies::build_nodal_bodies(const Model& m) {
  auto add = [&](RigidBody&& b, const std::vector<int>& nodes, const char* what) {
    const int bi = static_cast<int>(bodies_.size());
    for (int node : nodes) {
      if (node_body_[node] >= 0)
        throw SetupError(fmt::format("{}: {} {}: node {} already belongs to rigid body {}", m.where(b.loc), what, b.id,
                                     m.node_ids[node], bodies_[node_body_[node]].id));
      node_body_[node] = bi;
    }
    bodies_.push_back(std::move(b));
    element_mass_.emplace_back();
  };
  for (const NodalRigidBody& nrb : m.rigid.nodal_bodies) {
    RigidBody b;
    b.origin = RigidBody::Origin::nodal;
    b.id = nrb.pid;
    b.loc = nrb.loc;
    add(std::move(b), nrb.nodes, "*CONSTRAINED_NODAL_RIGID_BODY");
  }
  for (const Spotweld& w : m.rigid.spotwelds) {
    if (w.ep < 1e20)
      throw SetupError(fmt::format("{}: *CONSTRAINED_SPOTWELD {}: field EP: failure by the plastic strain of the welded "
                                   "shells is not implemented (leave EP at 1e20; SN, SS, N, M and TF are)",
                                   m.where(w.loc), w.id));
    RigidBody b;
    b.origin = RigidBody::Origin::spotweld;
    b.id = w.id;
    b.loc = w.loc;
    b.weld = &w;
    add(std::move(b), {w.n1, w.n2}, "*CONSTRAINED_SPOTWELD");
  }
}

void RigidBodies::finish_body(RigidBody& b, const Model& m, const std::vector<double>& x0, std::vector<double>& mass,
                              double* inertia) {
  const std::size_t bi = static_cast<std::size_t>(&b - bodies_.data());
  MassMoments mm = element_mass_[bi];
  // Nodal masses and inertias (deformable elements sharing the nodes,
  // *ELEMENT_MASS, *ELEMENT_INERTIA) join the body as point masses; an
  // isotropic nodal inertia J adds S += J/2 (since I = tr(S) 1 - S).
  std::vector<double> full_mean(b.nodes.size(), 0.0);
  for (const NodalInertia& ni : m.nodal_inertias) {
    const auto it = std::lower_bound(b.nodes.begin(), b.nodes.end(), ni.node);
    if (it == b.nodes.end() || *it != ni.node) continue;
    const Mat3 J{ni.ixx, ni.ixy, ni.ixz, ni.ixy, ni.iyy, ni.iyz, ni.ixz, ni.iyz, ni.izz};
    const double tr = J[0] + J[4] + J[8];
    Mat3 S{};
    for (int k = 0; k < 9; ++k) S[k] = (k % 4 == 0 ? 0.5 * tr : 0.0) - J[k];
    mm.add_second(S);
    full_mean[it - b.nodes.begin()] += tr / 3.0;
  }
  for (std::size_t k = 0; k < b.nodes.size(); ++k) {
    const int node = b.nodes[k];
    mm.add_point(mass[node], &x0[3 * node]);
    b.node_mass.push_back(mass[node]);
    b.node_inertia.push_back(inertia ? inertia[node] : 0.0);
    mass[node] = 0.0;
    if (inertia) {
      const double iso = inertia[node] - full_mean[k];  // the part not from *ELEMENT_INERTIA tensors
      if (iso > 0.0) mm.add_second({0.5 * iso, 0, 0, 0, 0.5 * iso, 0, 0, 0, 0.5 * iso});
      inertia[node] = 0.0;
    }
  }
  Vec3 centre{};
  Mat3 I{};
  bool given = false;
  auto take_given = [&](double tm, const std::array<double, 3>& xc, int centre_node, const std::array<double, 6>& t,
                        const Mat3* axes) {
    given = true;
    b.mass = tm;
    centre = centre_node >= 0 ? Vec3{x0[3 * centre_node], x0[3 * centre_node + 1], x0[3 * centre_node + 2]} : xc;
    I = {t[0], t[1], t[2], t[1], t[3], t[4], t[2], t[4], t[5]};
    if (axes) I = matmul(transpose(*axes), matmul(I, *axes));  // local tensor to global: E^T I E
  };
  if (b.origin == RigidBody::Origin::part)
    for (const PartInertia& pi : m.rigid.part_inertias)
      if (body_of_part(pi.part_index) == static_cast<int>(bi)) {
        const Mat3* ax = pi.cid >= 0 ? &m.rigid.coordinate_systems[pi.cid].axes : nullptr;
        take_given(pi.mass, pi.centre, pi.node, pi.inertia, pi.ircs == 1 ? ax : nullptr);
      }
  const NodalRigidBody* nrb = nullptr;
  if (b.origin == RigidBody::Origin::nodal) {
    nrb = &*std::find_if(m.rigid.nodal_bodies.begin(), m.rigid.nodal_bodies.end(),
                         [&](const NodalRigidBody& n) { return n.loc.line == b.loc.line && n.loc.file == b.loc.file && n.pid == b.id; });
    if (nrb->has_inertia) take_given(nrb->mass, nrb->centre, nrb->centre_node, nrb->inertia, nullptr);
  }
  if (!given) {
    b.mass = mm.m;
    if (!(mm.m > 0.0))
      throw SetupError(fmt::format("{}: rigid body {} has no mass (its elements and nodes carry none)", m.where(b.loc), b.id));
    centre = mm.centre();
    I = mm.inertia();
  }
  if (!(b.mass > 0.0))
    throw SetupError(fmt::format("{}: rigid body {}: mass must be > 0", m.where(b.loc), b.id));
  b.inertia = I;
  b.centre0 = b.centre = centre;
  Eigen::Matrix3d Ie;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Ie(i, j) = 0.5 * (I[3 * i + j] + I[3 * j + i]);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(Ie);
  Eigen::Matrix3d V = es.eigenvectors();
  if (V.determinant() < 0) V.col(2) = -V.col(2);
  // Scale of the round-off: the largest moment, or for a body of point masses the trace of their second
  // moment about its first point (a body whose mass sits at one point has I = 0 and noise of either sign).
  const double imax = std::max(es.eigenvalues().maxCoeff(), 0.0);
  const double scale = given ? imax : std::max(imax, mm.S[0] + mm.S[4] + mm.S[8]);
  for (int k = 0; k < 3; ++k) {
    const double ik = es.eigenvalues()(k);
    if (ik < -1e-9 * scale)
      throw SetupError(fmt::format("{}: rigid body {}: the inertia tensor is not positive (principal value {:g})",
                                   m.where(b.loc), b.id, ik));
    b.principal[k] = ik > 1e-12 * scale ? ik : 0.0;  // a line or point body has no inertia about some axes
    for (int d = 0; d < 3; ++d) b.axes[3 * k + d] = V(d, k);
  }
  b.local.resize(3 * b.nodes.size());
  for (std::size_t k = 0; k < b.nodes.size(); ++k)
    for (int d = 0; d < 3; ++d) b.local[3 * k + d] = x0[3 * b.nodes[k] + d] - centre[d];
  // Constraints: *MAT_RIGID CMO/CON1/CON2 of the lead part, or the _SPC card of a nodal rigid body.
  double cmo = 0, con1 = 0, con2 = 0;
  SourceLoc cloc = b.loc;
  if (b.origin == RigidBody::Origin::part) {
    const Material& mat = m.materials[m.parts[b.parts.front()].material_index];
    const auto& p = std::get<MatRigidParams>(mat.params);
    cmo = p.cmo, con1 = p.con1, con2 = p.con2, cloc = mat.loc;
  } else if (nrb) {
    cmo = nrb->cmo, con1 = nrb->con1, con2 = nrb->con2;
  }
  if (cmo > 0.0) {
    b.held = static_cast<std::uint8_t>(code_bits(static_cast<int>(con1)) | code_bits(static_cast<int>(con2)) << 3);
  } else if (cmo < 0.0) {
    const int cid = static_cast<int>(con1);
    const auto it = std::find_if(m.rigid.coordinate_systems.begin(), m.rigid.coordinate_systems.end(),
                                 [&](const CoordinateSystem& c) { return c.id == cid; });
    if (it == m.rigid.coordinate_systems.end())
      throw SetupError(fmt::format("{}: rigid body {}: field CON1: coordinate system {} is not defined", m.where(cloc),
                                   b.id, cid));
    b.held_axes = it->axes;
    const long code = std::lround(con2);
    for (int k = 0; k < 6; ++k)
      if ((code / static_cast<long>(std::pow(10, 5 - k))) % 10) b.held |= static_cast<std::uint8_t>(1u << k);
  }
}

void RigidBodies::setup(const Model& m, const std::vector<double>& x0, std::vector<double>& mass, double* inertia) {
  model_ = &m;
  x0_ = x0;
  node_body_.assign(m.num_nodes(), -1);
  build_part_bodies(m, x0);
  build_nodal_bodies(m);
  if (bodies_.empty()) {
    node_body_.clear();
    return;
  }
  for (std::size_t i = 0; i < node_body_.size(); ++i)
    if (node_body_[i] >= 0) bodies_[node_body_[i]].nodes.push_back(static_cast<int>(i));
  for (RigidBody& b : bodies_) finish_body(b, m, x0, mass, inertia);
  element_mass_.clear();
  mask_.assign(node_body_.size(), 0);
  for (std::size_t i = 0; i < node_body_.size(); ++i) mask_[i] = node_body_[i] >= 0;
  // Nodal constraints on slaved nodes would fight the body.
  for (const Spc& s : m.spcs)
    if (node_body_[s.node] >= 0)
      throw SetupError(fmt::format("{}: node {} is constrained (*BOUNDARY_SPC or *NODE TC/RC) but moves with rigid body "
                                   "{}; constrain the body instead (*MAT_RIGID CMO, CON1, CON2)",
                                   m.where(s.loc), m.node_ids[s.node], bodies_[node_body_[s.node]].id));
  for (const PrescribedMotion& p : m.prescribed)
    if (node_body_[p.node] >= 0)
      throw SetupError(fmt::format("{}: *BOUNDARY_PRESCRIBED_MOTION_NODE/SET: node {} moves with rigid body {}; "
                                   "prescribe the body's motion with *BOUNDARY_PRESCRIBED_MOTION_RIGID",
                                   m.where(p.loc), m.node_ids[p.node], bodies_[node_body_[p.node]].id));
  for (const PrescribedMotionRigid& p : m.rigid.prescribed) {
    const int b = body_of_part(p.part_index);
    if (b < 0)
      throw SetupError(fmt::format("{}: *BOUNDARY_PRESCRIBED_MOTION_RIGID: part {} is not rigid", m.where(p.loc),
                                   m.parts[p.part_index].id));
    if (!((p.dof >= 1 && p.dof <= 3) || (p.dof >= 5 && p.dof <= 7)) || p.vad < 0 || p.vad > 2)
      throw SetupError(fmt::format("{}: *BOUNDARY_PRESCRIBED_MOTION_RIGID: DOF {} with VAD {} is not implemented (DOF "
                                   "1-3, 5-7 with VAD 0, 1, 2 are)",
                                   m.where(p.loc), p.dof, p.vad));
    prescribed_.push_back({b, p.dof, p.vad, p.curve_index >= 0 ? &m.curves[p.curve_index] : nullptr, p.sf, p.birth,
                           p.death});
    const long rot = std::count_if(prescribed_.begin(), prescribed_.end(),
                                   [&](const Prescribed& q) { return q.body == b && q.dof >= 5; });
    if (rot + 3 > kMaxFixed)
      throw SetupError(fmt::format("{}: *BOUNDARY_PRESCRIBED_MOTION_RIGID: more than {} rotational prescriptions on "
                                   "rigid body {}",
                                   m.where(p.loc), kMaxFixed - 3, bodies_[b].id));
  }
  fixed_rot_.reserve(kMaxFixed);
  for (const BodyLoad& l : m.body_loads)
    loads_.push_back({l.axis, l.curve_index >= 0 ? &m.curves[l.curve_index] : nullptr, l.sf, l.parts});
}

// ------------------------------------------------------------------ motion

Vec3 RigidBodies::body_load(const RigidBody& b, double t) const {
  Vec3 F{};
  for (const Load& l : loads_) {
    if (!l.parts.empty()) {
      const bool hit = std::any_of(b.parts.begin(), b.parts.end(), [&](int p) {
        return std::find(l.parts.begin(), l.parts.end(), p) != l.parts.end();
      });
      if (!hit) continue;
    }
    // LS-DYNA body loads: a positive value accelerates the base in +axis, the body feels -axis.
    F[l.axis] -= b.mass * (l.curve ? l.sf * (*l.curve)(t) : l.sf);
  }
  return F;
}

Vec3 RigidBodies::damping_force(const RigidBody& b, double t, const Vec3& v) const {
  Vec3 c{};
  for (const MassDamping& d : model_->damping) {
    const double coef = d.curve_index >= 0 ? d.value * model_->curves[d.curve_index](t) : d.value;
    if (d.parts.empty()) {
      for (int k = 0; k < 3; ++k) c[k] += coef * d.scale[k];
    } else if (std::any_of(b.parts.begin(), b.parts.end(), [&](int p) {
                 return std::find(d.parts.begin(), d.parts.end(), p) != d.parts.end();
               })) {
      for (int k = 0; k < 3; ++k) c[k] = std::max(c[k], coef * d.scale[k]);
    }
  }
  return {-c[0] * b.mass * v[0], -c[1] * b.mass * v[1], -c[2] * b.mass * v[2]};
}

void RigidBodies::gather(const RigidBody& b, const double* x, const double* f, const double* mom, Vec3& F,
                         Vec3& M) const {
  F = b.force;
  M = b.moment;
  for (const int node : b.nodes) {
    const std::size_t j = 3 * static_cast<std::size_t>(node);
    const Vec3 fi{f[j], f[j + 1], f[j + 2]};
    const Vec3 r{x[j] - b.centre[0], x[j + 1] - b.centre[1], x[j + 2] - b.centre[2]};
    const Vec3 mi = cross(r, fi);
    for (int k = 0; k < 3; ++k) F[k] += fi[k], M[k] += mi[k] + (mom ? mom[j + k] : 0.0);
  }
}

namespace {

/// World inverse inertia applied to L: A diag(1/I) A^T L (zero where I = 0).
Vec3 omega_of(const Mat3& A, const Vec3& principal, const Vec3& L) {
  Vec3 pi = mul_t(A, L);
  for (int k = 0; k < 3; ++k) pi[k] = principal[k] > 0.0 ? pi[k] / principal[k] : 0.0;
  return mul(A, pi);
}

/// Free rotation over h with body angular momentum: Strang splitting into
/// exact rotations about the principal axes 1(h/2) 2(h/2) 3(h) 2(h/2) 1(h/2)
/// (Dullweber, Leimkuhler & McLachlan 1997). A: body -> global.
void free_rotation(Mat3& A, const Vec3& principal, const Vec3& L, double h) {
  Vec3 pi = mul_t(A, L);
  static constexpr int kAxis[5] = {0, 1, 2, 1, 0};
  static constexpr double kFrac[5] = {0.5, 0.5, 1.0, 0.5, 0.5};
  for (int s = 0; s < 5; ++s) {
    const int k = kAxis[s];
    if (!(principal[k] > 0.0)) continue;
    Vec3 phi{};
    phi[k] = kFrac[s] * h * pi[k] / principal[k];
    const Mat3 Rk = rotation_of(phi);
    A = matmul(A, Rk);
    pi = mul_t(Rk, pi);
  }
}

}  // namespace

// *CONSTRAINED_SPOTWELD failure: (|fn|/SN)^N + (|fs|/SS)^M >= 1 with the
// force the weld transmits to N2, f_w = m2 a - f2 (a: the weld's acceleration;
// the weld is short, so its rotation is neglected here), n along N1->N2
// (coincident nodes: all shear); or t >= TF.
bool RigidBodies::weld_fails(const RigidBody& b, double t, const double* x, const double* f) const {
  const Spotweld& w = *b.weld;
  if (t >= w.tf) return true;
  if (!(w.sn > 0.0) && !(w.ss > 0.0)) return false;
  Vec3 F{};
  for (const int node : b.nodes)
    for (int k = 0; k < 3; ++k) F[k] += f[3 * static_cast<std::size_t>(node) + k];
  const std::size_t k2 = b.nodes[0] == w.n2 ? 0 : 1;
  const std::size_t j2 = 3 * static_cast<std::size_t>(w.n2), j1 = 3 * static_cast<std::size_t>(w.n1);
  Vec3 fw{}, d{x[j2] - x[j1], x[j2 + 1] - x[j1 + 1], x[j2 + 2] - x[j1 + 2]};
  for (int k = 0; k < 3; ++k) fw[k] = b.node_mass[k2] * F[k] / b.mass - f[j2 + k];
  const double len = std::sqrt(dot(d, d));
  const double fn = len > 0.0 ? dot(fw, d) / len : 0.0;
  const double fs = std::sqrt(std::max(dot(fw, fw) - fn * fn, 0.0));
  const double en = w.n > 0.0 ? w.n : 2.0, es = w.m > 0.0 ? w.m : 2.0;  // exponents; 0 read as 2
  double crit = 0.0;
  if (w.sn > 0.0) crit += std::pow(std::abs(fn) / w.sn, en);
  if (w.ss > 0.0) crit += std::pow(fs / w.ss, es);
  return crit >= 1.0;
}

// The nodes of a failed weld become deformable again: they take back their
// mass and make this step's nodal update themselves.
double RigidBodies::release(RigidBody& b, double dtc, double dt_prev, double dt, const double* f, double* fext, double* x,
                            double* v, double* mass, double* inertia) {
  b.failed = true;
  double work = 0.0;
  for (std::size_t k = 0; k < b.nodes.size(); ++k) {
    const int node = b.nodes[k];
    const std::size_t j = 3 * static_cast<std::size_t>(node);
    mass[node] = b.node_mass[k];
    if (inertia) inertia[node] = b.node_inertia[k];
    node_body_[node] = -1;
    mask_[node] = 0;
    for (int d = 0; d < 3; ++d) {
      const double vold = v[j + d];
      const double vnew = mass[node] > 0.0 ? vold + dtc * f[j + d] / mass[node] : vold;
      work += fext[j + d] * 0.5 * (dt_prev * vold + dt * vnew);
      fext[j + d] = 0.0;
      v[j + d] = vnew;
      x[j + d] += dt * vnew;
    }
  }
  return work;
}

double RigidBodies::update(double t_n, double dtc, double dt_prev, double dt, const double* f, const double* mom,
                           double* fext, double* x, double* v, double* w, double* mass, double* inertia) {
  double work = 0.0;
  const double t_half = t_n + 0.5 * dt;
  for (std::size_t bi = 0; bi < bodies_.size(); ++bi) {
    RigidBody& b = bodies_[bi];
    if (b.failed) continue;
    if (b.weld && weld_fails(b, t_n, x, f)) {
      work += release(b, dtc, dt_prev, dt, f, fext, x, v, mass, inertia);
      continue;
    }
    Vec3 F, M;
    gather(b, x, f, mom, F, M);
    const Vec3 Fg = body_load(b, t_n);
    const Vec3 v_old = b.velocity;
    // *DAMPING_GLOBAL / _PART_MASS act on the body's centre: F = -d m v (as on deformable nodes).
    const Vec3 Fd = damping_force(b, t_n, v_old);
    for (int k = 0; k < 3; ++k) F[k] += Fg[k] + Fd[k];
    for (int k = 0; k < 3; ++k) b.accel[k] = F[k] / b.mass;
    // Translation: leapfrog, then held and prescribed components.
    Vec3 vel{}, v_free{};
    for (int k = 0; k < 3; ++k) v_free[k] = vel[k] = v_old[k] + dtc * F[k] / b.mass;
    for (int k = 0; k < 3; ++k)
      if (b.held & (1u << k)) {
        const Vec3 e{b.held_axes[3 * k], b.held_axes[3 * k + 1], b.held_axes[3 * k + 2]};
        const double c = dot(vel, e);
        for (int d = 0; d < 3; ++d) vel[d] -= c * e[d];
      }
    // Rotation: held and prescribed angular velocity components (axis, value).
    auto& fixed_rot = fixed_rot_;  // reused: no allocation per cycle after the first
    fixed_rot.clear();
    for (int k = 0; k < 3; ++k)
      if (b.held & (kDofRx << k)) fixed_rot.push_back({{b.held_axes[3 * k], b.held_axes[3 * k + 1], b.held_axes[3 * k + 2]}, 0.0});
    for (const Prescribed& p : prescribed_) {
      if (p.body != static_cast<int>(bi) || t_n < p.birth || t_n > p.death) continue;
      auto value = [&](double t) { return p.curve ? p.sf * (*p.curve)(t) : p.sf; };
      if (p.dof <= 3) {
        const int k = p.dof - 1;
        if (p.vad == 0) vel[k] = value(t_half);
        else if (p.vad == 1) vel[k] = v_old[k] + dtc * value(t_n);
        else vel[k] = (b.centre0[k] + value(t_n + dt) - b.centre[k]) / dt;
      } else {
        const int k = p.dof - 5;
        Vec3 e{};
        e[k] = 1.0;
        const double wk = p.vad == 0 ? value(t_half)
                          : p.vad == 1 ? b.omega[k] + dtc * value(t_n)
                                       : (value(t_n + dt) - b.angle[k]) / dt;
        fixed_rot.push_back({e, wk});
      }
    }
    // The body's a^n is that of its motion: F / M where free, the constraint's where held or prescribed.
    if (dtc > 0.0)
      for (int k = 0; k < 3; ++k) b.accel[k] = (vel[k] - v_old[k]) / dtc;
    const Vec3 L_old = b.momentum;
    Vec3 L{};
    for (int k = 0; k < 3; ++k) L[k] = L_old[k] + dtc * M[k];
    const Mat3 A0 = matmul(b.rotation, transpose(b.axes));  // body (principal) -> global
    Mat3 R_new;
    Vec3 omega_new;
    if (fixed_rot.empty()) {
      Mat3 A = A0;
      free_rotation(A, b.principal, L, dt);
      R_new = matmul(A, b.axes);
    } else {
      // L + sum lambda_j e_j with e_j . I^-1 (L + sum lambda e) = value_j: the
      // reaction moment acts along the constrained axes only.
      const std::size_t nc = fixed_rot.size();
      // At most kMaxFixed rows (checked at set-up): fixed-capacity, no heap allocation.
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxFixed, kMaxFixed> G(nc, nc);
      Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxFixed, 1> rhs(nc);
      const Vec3 w_free = omega_of(A0, b.principal, L);
      for (std::size_t i = 0; i < nc; ++i) {
        const Vec3 wi = omega_of(A0, b.principal, fixed_rot[i].first);
        for (std::size_t j = 0; j < nc; ++j) G(j, i) = dot(fixed_rot[j].first, wi);
        rhs(i) = fixed_rot[i].second - dot(fixed_rot[i].first, w_free);
      }
      const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxFixed, 1> lam = G.colPivHouseholderQr().solve(rhs);
      Vec3 L_c = L;
      for (std::size_t i = 0; i < nc; ++i)
        for (int d = 0; d < 3; ++d) L_c[d] += lam(i) * fixed_rot[i].first[d];
      Vec3 wc = omega_of(A0, b.principal, L_c);
      for (const auto& [e, val] : fixed_rot) {  // exact for bodies without inertia about e
        const double c = dot(wc, e);
        for (int d = 0; d < 3; ++d) wc[d] += (val - c) * e[d];
      }
      // The reaction's angular impulse L_c - L works with the mean of the old and new angular
      // velocity (for equal steps the centred rule; exact for a jump at the start).
      for (int d = 0; d < 3; ++d) work += (L_c[d] - L[d]) * 0.5 * (b.omega[d] + wc[d]);
      L = L_c;
      R_new = matmul(rotation_of({dt * wc[0], dt * wc[1], dt * wc[2]}), b.rotation);
    }
    R_new = orthonormalized(R_new);
    omega_new = rotation_vector(matmul(R_new, transpose(b.rotation)));
    for (int d = 0; d < 3; ++d) omega_new[d] /= dt;
    // Work of the body load and damping over the centred interval; of the reaction's impulse
    // m (v - v_free) with the mean of the old and new velocity (as for the rotation above).
    for (int k = 0; k < 3; ++k) {
      const double disp = 0.5 * (dt_prev * v_old[k] + dt * vel[k]);
      work += Fg[k] * disp + b.mass * (vel[k] - v_free[k]) * 0.5 * (v_old[k] + vel[k]);
      damping_work_ -= Fd[k] * disp;
    }
    for (int k = 0; k < 3; ++k) {
      b.centre[k] += dt * vel[k];
      b.angle[k] += dt * omega_new[k];
    }
    b.velocity = vel;
    b.momentum = L;
    b.rotation = R_new;
    b.omega = omega_new;
    b.force = {};
    b.moment = {};
    for (std::size_t k = 0; k < b.nodes.size(); ++k) {
      const std::size_t j = 3 * static_cast<std::size_t>(b.nodes[k]);
      const Vec3 r = mul(R_new, {b.local[3 * k], b.local[3 * k + 1], b.local[3 * k + 2]});
      for (int d = 0; d < 3; ++d) {
        const double xn = b.centre[d] + r[d];
        const double vn = (xn - x[j + d]) / dt;
        work += fext[j + d] * 0.5 * (dt_prev * v[j + d] + dt * vn);
        fext[j + d] = 0.0;
        x[j + d] = xn;
        v[j + d] = vn;
        if (w) w[j + d] = omega_new[d];
      }
    }
  }
  return work;
}

double RigidBodies::kinetic_energy(double t, double dtc, const double* x, const double* f, const double* mom) const {
  double ke = 0.0;
  for (const RigidBody& b : bodies_) {
    if (b.failed) continue;
    Vec3 F, M;
    gather(b, x, f, mom, F, M);
    const Vec3 Fg = body_load(b, t);
    const Mat3 A = matmul(b.rotation, transpose(b.axes));
    const Vec3 wmid = omega_of(A, b.principal, b.momentum);
    for (int k = 0; k < 3; ++k) {
      const bool held = b.held & (1u << k);
      const double vnext = held ? b.velocity[k] : b.velocity[k] + dtc * (F[k] + Fg[k]) / b.mass;
      ke += 0.5 * b.mass * b.velocity[k] * vnext + 0.5 * wmid[k] * (b.momentum[k] + (b.held ? 0.0 : dtc * M[k]));
    }
  }
  return ke;
}

double RigidBodies::pending_work(double t, double half) const {
  double w = 0.0;
  for (const RigidBody& b : bodies_) {
    if (b.failed) continue;
    const Vec3 Fg = body_load(b, t);
    for (int k = 0; k < 3; ++k) w += Fg[k] * half * b.velocity[k];
  }
  return w;
}

void RigidBodies::apply_initial_velocities(std::vector<double>& v, double* w) {
  for (RigidBody& b : bodies_) {
    Vec3 vc{}, om{};
    const std::array<double, 3>* gv = nullptr;
    const std::array<double, 3>* gw = nullptr;
    if (b.origin == RigidBody::Origin::part)
      for (const PartInertia& pi : model_->rigid.part_inertias)
        if (body_of_part(pi.part_index) == static_cast<int>(&b - bodies_.data())) gv = &pi.v, gw = &pi.w;
    if (gv && (dot(*gv, *gv) > 0.0 || dot(*gw, *gw) > 0.0)) {
      vc = *gv, om = *gw;
    } else {
      // Least-squares rigid field v_i = vc + om x r_i over the body's nodes.
      Eigen::MatrixXd Aq(3 * b.nodes.size(), 6);
      Eigen::VectorXd rhs(3 * b.nodes.size());
      bool any = false;
      for (std::size_t k = 0; k < b.nodes.size(); ++k) {
        const double* r = &b.local[3 * k];
        const double* vi = &v[3 * static_cast<std::size_t>(b.nodes[k])];
        // om x r = [ 0 r2 -r1 ; -r2 0 r0 ; r1 -r0 0 ] om
        const double rows[3][6] = {{1, 0, 0, 0, r[2], -r[1]}, {0, 1, 0, -r[2], 0, r[0]}, {0, 0, 1, r[1], -r[0], 0}};
        for (int d = 0; d < 3; ++d) {
          for (int c = 0; c < 6; ++c) Aq(3 * k + d, c) = rows[d][c];
          rhs(3 * k + d) = vi[d];
          any = any || vi[d] != 0.0;
        }
      }
      if (any) {
        const Eigen::VectorXd s = Aq.completeOrthogonalDecomposition().solve(rhs);
        vc = {s(0), s(1), s(2)}, om = {s(3), s(4), s(5)};
      }
    }
    b.velocity = vc;
    b.omega = om;
    b.momentum = mul(b.inertia, om);
    for (std::size_t k = 0; k < b.nodes.size(); ++k) {
      const Vec3 r{b.local[3 * k], b.local[3 * k + 1], b.local[3 * k + 2]};
      const Vec3 wr = cross(om, r);
      const std::size_t j = 3 * static_cast<std::size_t>(b.nodes[k]);
      for (int d = 0; d < 3; ++d) {
        v[j + d] = vc[d] + wr[d];
        if (w) w[j + d] = om[d];
      }
    }
  }
}

}  // namespace hbm
