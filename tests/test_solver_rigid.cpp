// Rigid bodies (solver/rigid_bodies.cpp): mass properties from elements,
// torque-free rotation (momentum conservation, the intermediate-axis flip),
// gravity, constraints, prescribed motion carrying a deformable block,
// nodal rigid bodies, extra nodes, *PART_INERTIA. SI units.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>

#include "solver/rigid_mass.hpp"
#include "solver/simulation.hpp"
#include "solver_test_models.hpp"

namespace hbm {
namespace {

MatRigidParams rigid(double rho) {
  MatRigidParams p;
  p.rho = rho;
  p.E = 2e11;
  p.nu = 0.3;
  return p;
}

/// A rigid a x b x c box (nx*ny*nz hexes) centred at the origin.
Model rigid_box(int nx, int ny, int nz, double a, double b, double c, double rho) {
  Model m = test::box_model(nx, ny, nz, a, b, c, rigid(rho));
  for (std::size_t i = 0; i < m.num_nodes(); ++i) {
    m.coordinates[3 * i] -= 0.5 * a;
    m.coordinates[3 * i + 1] -= 0.5 * b;
    m.coordinates[3 * i + 2] -= 0.5 * c;
  }
  m.control.dt_init = 1e-4;
  return m;
}

/// Sets the initial velocities of every node to the rigid field v + w x x.
void spin(Model& m, const std::array<double, 3>& v, const std::array<double, 3>& w) {
  for (std::size_t i = 0; i < m.num_nodes(); ++i) {
    const double* x = &m.coordinates[3 * i];
    const std::array<double, 3> wx{w[1] * x[2] - w[2] * x[1], w[2] * x[0] - w[0] * x[2], w[0] * x[1] - w[1] * x[0]};
    m.initial_velocities.push_back({static_cast<int>(i), {v[0] + wx[0], v[1] + wx[1], v[2] + wx[2]}, {}});
  }
}

/// Angular momentum from the motion itself: R I0 R^T w at the mid-step, with w the angular
/// velocity of the last rotation increment (over dt) and R turned back by w dt/2 to the mid-step
/// (not the stored momentum state).
std::array<double, 3> angular_momentum(const RigidBody& b, double dt) {
  // R_mid = exp(-dt/2 [w]) R (Rodrigues).
  const auto& w = b.omega;
  const double th = 0.5 * dt * std::hypot(w[0], w[1], w[2]);
  std::array<double, 9> E{1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (th > 0) {
    const double k[3] = {-w[0] / std::hypot(w[0], w[1], w[2]), -w[1] / std::hypot(w[0], w[1], w[2]),
                         -w[2] / std::hypot(w[0], w[1], w[2])};
    const double c = std::cos(th), s = std::sin(th), v = 1 - c;
    E = {c + k[0] * k[0] * v,        k[0] * k[1] * v - k[2] * s, k[0] * k[2] * v + k[1] * s,
         k[1] * k[0] * v + k[2] * s, c + k[1] * k[1] * v,        k[1] * k[2] * v - k[0] * s,
         k[2] * k[0] * v - k[1] * s, k[2] * k[1] * v + k[0] * s, c + k[2] * k[2] * v};
  }
  std::array<double, 9> R{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int q = 0; q < 3; ++q) R[3 * i + j] += E[3 * i + q] * b.rotation[3 * q + j];
  const auto& I = b.inertia;
  std::array<double, 3> rtw{}, irtw{}, L{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rtw[i] += R[3 * j + i] * w[j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) irtw[i] += I[3 * i + j] * rtw[j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) L[i] += R[3 * i + j] * irtw[j];
  return L;
}

TEST(RigidMass, HexBoxAndShellPlateMatchClosedForms) {
  // Exact: a 2x1x0.5 box of density 1000, and a distorted mesh of it must give the same values.
  const double a = 2.0, b = 1.0, c = 0.5, rho = 1000.0;
  Model m = rigid_box(3, 2, 2, a, b, c, rho);
  // Move interior nodes: the integration is exact for any trilinear mesh of the box.
  for (std::size_t i = 0; i < m.num_nodes(); ++i) {
    double* x = &m.coordinates[3 * i];
    if (std::abs(std::abs(x[0]) - 0.5 * a) > 1e-9 && std::abs(std::abs(x[1]) - 0.5 * b) > 1e-9 &&
        std::abs(std::abs(x[2]) - 0.5 * c) > 1e-9)
      x[0] += 0.1, x[1] -= 0.05, x[2] += 0.03;
  }
  m.control.end_time = 1e-4;
  Simulation sim(m);
  ASSERT_EQ(sim.rigid_bodies().size(), 1u);
  const RigidBody& rb = sim.rigid_bodies().body(0);
  const double mass = rho * a * b * c;
  // Tolerances: round-off of a 27-point quadrature over 12 elements (relative 1e-12).
  EXPECT_NEAR(rb.mass, mass, 1e-12 * mass);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(rb.centre0[k], 0.0, 1e-12);
  EXPECT_NEAR(rb.inertia[0], mass * (b * b + c * c) / 12, 1e-12 * mass);
  EXPECT_NEAR(rb.inertia[4], mass * (a * a + c * c) / 12, 1e-12 * mass);
  EXPECT_NEAR(rb.inertia[8], mass * (a * a + b * b) / 12, 1e-12 * mass);
  EXPECT_NEAR(rb.inertia[1], 0.0, 1e-12 * mass);
  // Nodes carry no mass of their own any more (the body has it); the total counts it once.
  for (double mn : sim.nodal_mass()) EXPECT_EQ(mn, 0.0);
  EXPECT_NEAR(sim.total_mass(), mass, 1e-12 * mass);

  // A flat plate lx x ly x t: Izz = m (lx^2 + ly^2)/12, Ixx = m (ly^2 + t^2)/12.
  MassMoments mm;
  const double lx = 0.4, ly = 0.3, t = 0.01;
  const double x[4][3] = {{0, 0, 0}, {lx, 0, 0}, {lx, ly, 0}, {0, ly, 0}};
  add_shell(mm, x, rho, t);
  const double mp = rho * lx * ly * t;
  const auto I = mm.inertia();
  EXPECT_NEAR(mm.m, mp, 1e-12 * mp);
  EXPECT_NEAR(I[8], mp * (lx * lx + ly * ly) / 12, 1e-12 * mp);
  EXPECT_NEAR(I[0], mp * (ly * ly + t * t) / 12, 1e-12 * mp);
}

TEST(RigidBody, LineOfNodesFarFromTheOriginHasNoInertiaAboutItsLine) {
  // The end row of a 2D belt strap and its 1D node (a nodal rigid body; the node sits on the row),
  // placed 10 m from the origin, as vehicle models often are. Its inertia about its own line is 0.
  // Accumulated about the origin it came out as 3e-11 of the largest, above the solver's cut-off for
  // "no inertia" (1e-12, rigid_bodies.cpp); in the driver deck, 0.7 m from the origin, a row straight to
  // the deck's 10 digits gave the same (the belt's step fell to 0.01 us).
  const double d[3] = {-3.29046393, 10.1536901, 5.4841066}, far[3] = {3000.0, -5000.0, 10000.0};
  const double m[6] = {0.6e-4, 1.2e-4, 1.2e-4, 1.2e-4, 0.6e-4, 3e-4};
  const int k[6] = {0, 1, 2, 3, 4, 2};
  MassMoments mm;
  double cz = 0.0, mt = 0.0;
  for (int a = 0; a < 6; ++a) {
    const double p[3] = {-28.03437848 + far[0] + k[a] * d[0], -178.9623802 + far[1] + k[a] * d[1],
                         645.8354382 + far[2] + k[a] * d[2]};
    mm.add_point(m[a], p);
    cz += m[a] * p[2], mt += m[a];
  }
  const auto I = mm.inertia();
  Eigen::Matrix3d Ie;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Ie(i, j) = I[3 * i + j];
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(Ie).eigenvalues();
  // Round-off of the moments about a point of the body: ~1e-16 of the largest (the body's size, 40 mm,
  // not its distance, sets it); the cut-off is 1e-12.
  EXPECT_LT(std::abs(ev.minCoeff()), 1e-14 * ev.maxCoeff());
  EXPECT_NEAR(mm.centre()[2], cz / mt, 1e-9 * std::abs(cz / mt));  // the centre is unchanged
}

TEST(RigidBody, TorqueFreeTopConservesAngularMomentum) {
  // Asymmetric box (I1 < I2 < I3) spinning about a general axis, 1e5 cycles.
  Model m = rigid_box(1, 1, 1, 0.3, 0.2, 0.1, 7800.0);
  spin(m, {0.1, 0.0, 0.0}, {3.0, 20.0, 7.0});
  m.control.dt_init = 2e-5;
  m.control.end_time = 2.0;
  Simulation sim(m);
  const RigidBody& rb = sim.rigid_bodies().body(0);
  const auto L0 = rb.momentum;  // L^{-1/2} = I w0, the reference
  sim.update_kinetic_energy();
  const double e0 = sim.energies().kinetic;
  double max_dl = 0.0, max_de = 0.0;
  for (int c = 0; c < 100000; ++c) {
    sim.step();
    const auto L = angular_momentum(rb, m.control.dt_init);
    max_dl = std::max(max_dl, std::hypot(L[0] - L0[0], L[1] - L0[1], L[2] - L0[2]) / std::hypot(L0[0], L0[1], L0[2]));
    if (c % 1000 == 0) {
      sim.update_kinetic_energy();
      max_de = std::max(max_de, std::abs(sim.energies().kinetic / e0 - 1.0));
    }
  }
  std::printf("torque-free top: max |dL|/|L| %.3g, max |dE|/E %.3g over 1e5 cycles\n", max_dl, max_de);
  // The bound: |L| conserved to 1e-6 over 1e5 cycles. The stored momentum is exact;
  // the one measured from the motion differs from it by the O((w dt)^2) ~ 1e-7 of taking w
  // from the rotation increment.
  EXPECT_LT(max_dl, 1e-6);
  // Energy of a symplectic splitting oscillates at O((w dt)^2) ~ 1e-7 here; 1e-5 leaves room for the
  // product-form kinetic energy evaluation.
  EXPECT_LT(max_de, 1e-5);
  // The centre moves uniformly: x = 0.1 t (exact for zero force).
  EXPECT_NEAR(rb.centre[0], 0.1 * sim.time(), 1e-12);
  // Nodes stay at their body distance from the centre.
  const std::size_t n0 = rb.nodes[0];
  const double* x = &sim.coordinates()[3 * n0];
  const double r = std::hypot(x[0] - rb.centre[0], x[1] - rb.centre[1], x[2] - rb.centre[2]);
  EXPECT_NEAR(r, std::hypot(0.15, 0.1, 0.05), 1e-12);
}

TEST(RigidBody, IntermediateAxisFlips) {
  // Spin about the intermediate axis (y, I2) with a small perturbation: the
  // body flips (the tennis-racket effect): omega_y in body axes changes sign
  // and returns, while L stays fixed.
  Model m = rigid_box(1, 1, 1, 0.3, 0.2, 0.1, 7800.0);  // Ix < Iy < Iz: y is intermediate
  spin(m, {0, 0, 0}, {0.01, 10.0, 0.01});
  m.control.dt_init = 1e-4;
  m.control.end_time = 20.0;
  Simulation sim(m);
  const RigidBody& rb = sim.rigid_bodies().body(0);
  const auto L0 = rb.momentum;  // L^{-1/2} = I w0, the reference
  double min_body_y = 1.0, max_dl = 0.0;
  double flip_time = -1.0;
  while (sim.time() < 6.0) {
    sim.step();
    // Body y axis in space: column 1 of R (initial y axis rotated).
    const double ey_dot_L = (rb.rotation[1] * L0[0] + rb.rotation[4] * L0[1] + rb.rotation[7] * L0[2]) /
                            std::hypot(L0[0], L0[1], L0[2]);
    if (ey_dot_L < min_body_y) min_body_y = ey_dot_L;
    if (flip_time < 0 && ey_dot_L < -0.9) flip_time = sim.time();
    const auto L = angular_momentum(rb, m.control.dt_init);
    max_dl = std::max(max_dl, std::hypot(L[0] - L0[0], L[1] - L0[1], L[2] - L0[2]) / std::hypot(L0[0], L0[1], L0[2]));
  }
  EXPECT_LT(min_body_y, -0.99);  // the intermediate axis turned over (points against L)
  EXPECT_GT(flip_time, 0.0);
  EXPECT_LT(max_dl, 1e-6);
}

TEST(RigidBody, FallsUnderGravityExactly) {
  Model m = rigid_box(2, 1, 1, 1.0, 0.5, 0.5, 1000.0);
  BodyLoad g;
  g.axis = 2;
  g.sf = 9.81;
  m.body_loads.push_back(g);
  m.control.dt_init = 1e-3;
  m.control.end_time = 0.5;
  Simulation sim(m);
  while (!sim.finished()) sim.step();
  const RigidBody& rb = sim.rigid_bodies().body(0);
  // Central differences integrate a constant acceleration exactly (round-off only).
  const double t = sim.time();
  EXPECT_NEAR(rb.centre[2], -0.5 * 9.81 * t * t, 1e-9);
  sim.update_kinetic_energy();
  // Energy balance: kinetic energy equals the work of gravity. The product-form kinetic energy
  // (1/2) m v^{n-1/2} v^{n+1/2} is m g^2 (t^2 - dt^2/4)/2, below (1/2) m (g t)^2 by the relative
  // (dt / 2t)^2 = 1e-6; 2e-6 bounds it.
  EXPECT_NEAR(sim.energies().ratio(), 1.0, 2e-6);
  // Every node dropped by the same amount.
  for (int node : rb.nodes)
    EXPECT_NEAR(sim.coordinates()[3 * node + 2] - sim.initial_coordinates()[3 * node + 2], rb.centre[2], 1e-12);
}

TEST(RigidBody, ConstraintsLeaveOnlyTheFreeRotation) {
  // CMO 1, CON1 7 (no translation), CON2 4 (rotations about x and y held):
  // a force couple about a skew axis turns the body about z only, with
  // angular acceleration Mz / Izz.
  MatRigidParams p = rigid(1000.0);
  p.cmo = 1;
  p.con1 = 7;
  p.con2 = 4;
  Model m = test::box_model(1, 1, 1, 1.0, 1.0, 1.0, p);
  for (double& x : m.coordinates) x -= 0.5;
  m.control.dt_init = 1e-4;
  m.control.end_time = 0.1;
  const int c = test::add_curve(m, {0, 1}, {1, 1});
  // Node 1 (+x, -y, -z) and node 0 (-x, -y, -z): forces +y on node 1 and -y on node 0 make Mz = 1*F, plus an x force
  // on node 6 (+x, +y, +z) that would tip the body about y and z.
  m.nodal_loads.push_back({1, 2, c, 10.0, {}});
  m.nodal_loads.push_back({0, 2, c, -10.0, {}});
  m.nodal_loads.push_back({6, 1, c, 5.0, {}});
  Simulation sim(m);
  while (!sim.finished()) sim.step();
  const RigidBody& rb = sim.rigid_bodies().body(0);
  const double Izz = 1000.0 * (1.0 + 1.0) / 12.0;
  // Mz = 10 * 1 (the couple) - 5 * 0.5 (x force at y = +0.5).
  const double alpha = (10.0 - 2.5) / Izz;
  // omega at t^{n-1/2}: alpha (t - dt/2). The x force keeps its direction while its lever arm
  // turns with the body (angle ~2e-4 rad), changing Mz by ~1e-4 relative: 1e-3 relative.
  EXPECT_NEAR(rb.omega[2], alpha * (sim.time() - 0.5e-4), 1e-3 * alpha * sim.time());
  EXPECT_NEAR(rb.omega[0], 0.0, 1e-12);
  EXPECT_NEAR(rb.omega[1], 0.0, 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(rb.centre[k], 0.0, 1e-15);
}

TEST(RigidBody, PrescribedSeatCarriesADeformableBlock) {
  // A rigid seat (one hex, part 1) driven by a velocity pulse in x carries an
  // elastic block (part 2) sitting on it (shared nodes). After the pulse the
  // block moves with the seat: its mean displacement follows the seat's.
  // ELFORM 2 (fully integrated): a single one-point hex would take a permanent set in its
  // hourglass mode under viscous hourglass control.
  Model m = test::box_model(1, 1, 2, 0.2, 0.2, 0.2, test::elastic(1000.0, 1e9, 0.3), 2);
  // Elements: the lower hex becomes the rigid seat.
  // The seat slides in x only: CON1 5 holds y and z, CON2 7 all rotations.
  MatRigidParams sp = rigid(2000.0);
  sp.cmo = 1;
  sp.con1 = 5;
  sp.con2 = 7;
  const int mr = test::add_material(m, "*MAT_RIGID", sp);
  Part seat = m.parts[0];
  seat.id = 2;
  seat.material_index = mr;
  m.parts.push_back(seat);
  m.solids.part_index[0] = 1;
  const int pulse = test::add_curve(m, {0, 0.01, 0.02, 1}, {0, 5.0, 5.0, 5.0});  // ramp to 5 m/s in 10 ms
  PrescribedMotionRigid pm;
  pm.part_index = 1;
  pm.dof = 1;
  pm.vad = 0;
  pm.curve_index = pulse;
  m.rigid.prescribed.push_back(pm);
  m.control.end_time = 0.05;
  Simulation sim(m);
  ASSERT_EQ(sim.rigid_bodies().size(), 1u);
  while (!sim.finished()) sim.step();
  const RigidBody& rb = sim.rigid_bodies().body(0);
  // Seat displacement: 0.5*0.01*5 + 5*(t - 0.01). The velocity is taken at mid-steps, which
  // integrates a linear curve exactly except over the step containing the kink at 10 ms:
  // error <= slope dt^2 / 8 = 500 (1e-4)^2 / 8 < 1e-6 (dt ~ 0.1 ms here).
  const double t = sim.time();
  EXPECT_NEAR(rb.centre[0] - rb.centre0[0], 0.025 + 5.0 * (t - 0.01), 1e-6);
  // The block's top nodes: their mean x displacement equals the seat's up to the block's shear
  // lag m a / k = 2 kg * 500 m/s^2 / (G A / h = 1.5e8 N/m) = 7 um, doubled by the dynamic
  // overshoot of the ramp: 0.1 mm bounds it.
  const auto top = test::nodes_where(m, [](double, double, double z) { return z > 0.19; });
  double mean = 0;
  for (int n : top) mean += sim.coordinates()[3 * n] - sim.initial_coordinates()[3 * n];
  mean /= top.size();
  EXPECT_NEAR(mean, rb.centre[0] - rb.centre0[0], 1e-4);
  // Nodes of the seat stay rigid: seat top nodes moved exactly like the centre.
  for (int n : rb.nodes)
    EXPECT_NEAR(sim.coordinates()[3 * n] - sim.initial_coordinates()[3 * n], rb.centre[0] - rb.centre0[0], 1e-12);
  sim.update_kinetic_energy();
  // The reaction of the prescribed motion supplies all the energy: balance within 1 % (bulk viscosity
  // and hourglass forces are booked to first order in dt).
  EXPECT_NEAR(sim.energies().ratio(), 1.0, 1e-2);
}

TEST(RigidBody, NodalRigidBodyAndExtraNodesMoveRigidly) {
  Model m;
  m.files = {"<test>"};
  // Four point masses forming a nodal rigid body, spinning; a fifth node free.
  const int a = test::add_node(m, 0, 0, 0), b = test::add_node(m, 1, 0, 0), c = test::add_node(m, 0, 2, 0),
            d = test::add_node(m, 0, 0, 0.5);
  for (int n : {a, b, c, d}) m.nodal_masses.push_back({n + 1, n, 1.0 + n, {}});
  NodalRigidBody nrb;
  nrb.pid = 100;
  nrb.nodes = {a, b, c, d};
  m.rigid.nodal_bodies.push_back(nrb);
  spin(m, {0.5, 0, 0}, {1.0, 2.0, 3.0});
  m.control.dt_init = 1e-3;
  m.control.end_time = 2.0;
  Simulation sim(m);
  while (!sim.finished()) sim.step();
  auto dist = [&](int i, int j, const std::vector<double>& x) {
    return std::hypot(x[3 * i] - x[3 * j], x[3 * i + 1] - x[3 * j + 1], x[3 * i + 2] - x[3 * j + 2]);
  };
  // Rigid: pairwise distances are kept to round-off.
  for (int i : {a, b, c, d})
    for (int j : {a, b, c, d}) EXPECT_NEAR(dist(i, j, sim.coordinates()), dist(i, j, m.coordinates), 1e-12);
  // Linear momentum: total mass 10, centre velocity set by the least-squares fit of the initial field.
  const RigidBody& rb = sim.rigid_bodies().body(0);
  EXPECT_NEAR(rb.mass, 10.0, 1e-12);
  EXPECT_NEAR(rb.velocity[0], 0.5 + (2.0 * rb.centre0[2] - 3.0 * rb.centre0[1]), 1e-9);
}

TEST(RigidBody, PartInertiaGivesMassAndInertia) {
  // *PART_INERTIA overrides the element mass: a force F on a node gives a = F / TM.
  Model m = rigid_box(1, 1, 1, 1.0, 1.0, 1.0, 1000.0);
  PartInertia pi;
  pi.part_index = 0;
  pi.mass = 4.0;
  pi.inertia = {1.0, 0, 0, 2.0, 0, 3.0};
  pi.v = {1.0, 0, 0};
  m.rigid.part_inertias.push_back(pi);
  const int c = test::add_curve(m, {0, 1}, {1, 1});
  m.nodal_loads.push_back({0, 3, c, 8.0, {}});  // at (-0.5, -0.5, -0.5), along z
  m.control.dt_init = 1e-4;
  m.control.end_time = 0.01;
  Simulation sim(m);
  const RigidBody& rb = sim.rigid_bodies().body(0);
  EXPECT_EQ(rb.mass, 4.0);
  while (!sim.finished()) sim.step();
  const double th = sim.time() - 0.5e-4;  // mid-step time of the stored velocity
  EXPECT_NEAR(rb.velocity[2], 2.0 * th, 1e-9);  // a = 8 / 4
  EXPECT_NEAR(rb.velocity[0], 1.0, 1e-12);      // VTX
  // M = r x F = (-0.5,-0.5,-0.5) x (0,0,8) = (-4, 4, 0): alpha_x = -4 / 1, alpha_y = 4 / 2 (small rotations).
  EXPECT_NEAR(rb.omega[0], -4.0 * th, 1e-3 * 4.0 * th);  // 1e-3: gyroscopic coupling at these small rates
  EXPECT_NEAR(rb.omega[1], 2.0 * th, 1e-3 * 2.0 * th);
}

TEST(RigidBody, OscillatesOnASpringAtTheRigidMassFrequency) {
  // A rigid box (mass M = 1000 * 0.2^3 = 8 kg) on a grounded linear spring (S01) at its centre
  // node (an extra node): omega = sqrt(k / M). The spring's step uses the body's mass.
  Model m = rigid_box(1, 1, 1, 0.2, 0.2, 0.2, 1000.0);
  const int centre = test::add_node(m, 0, 0, 0);
  m.rigid.extra_nodes.push_back({0, {centre}, 0, {}});
  m.discrete_sections.push_back(SectionDiscrete{});
  const int sp = test::add_part(m, SectionKind::discrete, 0,
                                test::add_material(m, "*MAT_SPRING_ELASTIC", MatSpringElasticParams{0, 800.0}));
  DiscreteElements& d = m.discretes;
  d.id.push_back(1), d.part_index.push_back(sp), d.nodes.push_back({centre, -1}), d.vid.push_back(0);
  d.scale.push_back(1.0), d.offset.push_back(0.0), d.loc.push_back({});
  spin(m, {1.0, 0, 0}, {0, 0, 0});
  m.control.dt_init = 0.0;
  m.control.tssfac = 0.01;  // period error (omega dt)^2/24 ~ 2e-5, far below the tolerance
  m.control.end_time = 1e30;
  Simulation sim(m);
  const double omega = std::sqrt(800.0 / 8.0);
  // The spring's stable step 2 sqrt(M/k) (1e-12: round-off).
  EXPECT_NEAR(sim.next_dt(), 0.01 * 2.0 / omega, 1e-12);
  const RigidBody& rb = sim.rigid_bodies().body(0);
  double worst = 0.0;
  while (sim.time() < 2 * 2 * M_PI / omega) {
    sim.step();
    worst = std::max(worst, std::abs(rb.centre[0] - std::sin(omega * sim.time()) / omega));
  }
  // The mass-spring tolerance: 0.5 % of the amplitude 1/omega.
  EXPECT_LT(worst * omega, 0.005);
}

TEST(RigidBody, GlobalMassDampingActsOnTheBody) {
  // *DAMPING_GLOBAL d = 10/s on a sliding rigid box: v(t) = exp(-d t).
  Model m = rigid_box(1, 1, 1, 0.2, 0.2, 0.2, 1000.0);
  spin(m, {1.0, 0, 0}, {0, 0, 0});
  MassDamping d;
  d.value = 10.0;
  m.damping.push_back(d);
  m.control.dt_init = 1e-4;
  m.control.end_time = 0.1;
  Simulation sim(m);
  while (!sim.finished()) sim.step();
  const RigidBody& rb = sim.rigid_bodies().body(0);
  // Explicit damping: v^{n+1/2} = (1 - d dt) v^{n-1/2}, i.e. exp(-d t (1 + d dt/2)): 1e-3 relative at d dt = 1e-3.
  EXPECT_NEAR(rb.velocity[0], std::exp(-10.0 * (sim.time() - 0.5e-4)), 1e-3);
  sim.update_kinetic_energy();
  // The dissipated energy is booked: kinetic + damping = initial (1e-3: the first-order booking of damping work).
  EXPECT_NEAR((sim.energies().kinetic + sim.energies().damping) / sim.energies().initial, 1.0, 1e-3);
}

TEST(RigidBody, PrescribedMotionShowsItsAcceleration) {
  // *BOUNDARY_PRESCRIBED_MOTION_RIGID velocity v_x = 2 t (a sled pulse of 2 units): the body's
  // acceleration (and its nodes' in the output) is the prescribed 2, not F / M = 0. Before
  // stop 21 the output showed F / M, so a prescribed sled had no acceleration in /rbdout,
  // /nodout or a belt acceleration sensor.
  Model m = rigid_box(1, 1, 1, 0.2, 0.2, 0.2, 1000.0);
  PrescribedMotionRigid p;
  p.part_index = 0, p.dof = 1, p.vad = 0, p.curve_index = test::add_curve(m, {0.0, 1.0}, {0.0, 2.0});
  m.rigid.prescribed.push_back(p);
  m.control.dt_init = 1e-3;
  m.control.end_time = 0.1;
  Simulation sim(m);
  while (!sim.finished()) sim.step();
  std::vector<double> v, a;
  sim.integer_time_kinematics(v, a);
  // A linear velocity curve sampled at half steps: its difference quotient is 2 to round-off.
  EXPECT_NEAR(sim.rigid_bodies().body(0).accel[0], 2.0, 1e-9);
  EXPECT_NEAR(a[0], 2.0, 1e-9);
  EXPECT_NEAR(a[1], 0.0, 1e-12);
}

TEST(RigidBody, PrescribedNodeShowsItsAcceleration) {
  // The same on a deformable node: *BOUNDARY_PRESCRIBED_MOTION_NODE velocity 3 t along y on a
  // free node (the other DOFs free too): a_y = 3 in the output, a_x = a_z = 0.
  Model m;
  m.files = {"<test>"};
  const int n = test::add_node(m, 0, 0, 0);
  m.nodal_masses.push_back({1, n, 1.0, {}});
  PrescribedMotion pm;
  pm.node = n, pm.dof = 2, pm.curve_index = test::add_curve(m, {0.0, 1.0}, {0.0, 3.0});
  m.prescribed.push_back(pm);
  m.control.dt_init = 1e-3;
  m.control.end_time = 0.05;
  Simulation sim(m);
  while (!sim.finished()) sim.step();
  std::vector<double> v, a;
  sim.integer_time_kinematics(v, a);
  EXPECT_NEAR(a[3 * n + 1], 3.0, 1e-9);  // round-off of the half-step difference quotient
  EXPECT_NEAR(a[3 * n], 0.0, 1e-12);
}

TEST(RigidBody, SpotweldHoldsThenFailsAtItsNormalStrength) {
  // Two 1 kg nodes welded 1 mm apart along x, pulled apart by ramped loads F = 100 t (N):
  // the weld carries F in tension and fails when F reaches SN = 5 N, at t = 0.05 s.
  Model m;
  m.files = {"<test>"};
  const int a = test::add_node(m, 0, 0, 0), b = test::add_node(m, 1e-3, 0, 0);
  m.nodal_masses.push_back({1, a, 1.0, {}});
  m.nodal_masses.push_back({2, b, 1.0, {}});
  Spotweld w;
  w.id = 7;
  w.n1 = a;
  w.n2 = b;
  w.sn = 5.0;
  w.ss = 1.0;
  m.rigid.spotwelds.push_back(w);
  const int ramp = test::add_curve(m, {0, 1}, {0, 100});
  m.nodal_loads.push_back({a, 1, ramp, -1.0, {}});
  m.nodal_loads.push_back({b, 1, ramp, 1.0, {}});
  m.control.dt_init = 1e-4;
  m.control.end_time = 0.08;
  Simulation sim(m);
  double fail_time = -1.0;
  while (!sim.finished()) {
    const double gap = sim.coordinates()[3 * b] - sim.coordinates()[3 * a];
    if (fail_time < 0 && sim.rigid_bodies().body(0).failed) fail_time = sim.time();
    if (fail_time < 0) {
      EXPECT_NEAR(gap, 1e-3, 1e-15);  // rigid while it holds
    }
    sim.step();
  }
  // Failure is checked with f^n at the start of each step: detected within one step of 0.05 s.
  EXPECT_NEAR(fail_time, 0.05, 1.5e-4);
  // Afterwards each node accelerates on its own: gap grows by 2 * (1/6) 100 (t^3 - tf^3) (a = F/m = 100 t).
  const double t = sim.time(), tf = 0.05;
  const double gap = sim.coordinates()[3 * b] - sim.coordinates()[3 * a];
  const double expect = 1e-3 + 2.0 * (100.0 / 6.0 * (t * t * t - tf * tf * tf) - 0.5 * 100.0 * tf * tf * (t - tf));
  // 2 %: the failure step is resolved to dt = 1e-4 of 0.03 s of free motion, and the mid-step sampling of the ramp.
  EXPECT_NEAR(gap, expect, 0.02 * (expect - 1e-3));
}

TEST(RigidBody, InitialRotationAboutAnOffsetAxisIsFittedExactly) {
  // *INITIAL_VELOCITY_GENERATION-style field: rotation w about z through p = (1, 0, 0), plus a
  // translation. The body takes v_c = v + w x (c - p) and w (round-off: 1e-12).
  Model m = rigid_box(2, 2, 1, 0.4, 0.2, 0.1, 1000.0);
  const std::array<double, 3> w{0, 0, 3.0}, p{1.0, 0, 0}, v{0.1, 0.2, 0.3};
  for (std::size_t i = 0; i < m.num_nodes(); ++i) {
    const double r[3] = {m.coordinates[3 * i] - p[0], m.coordinates[3 * i + 1] - p[1], m.coordinates[3 * i + 2] - p[2]};
    m.initial_velocities.push_back(
        {static_cast<int>(i), {v[0] + w[1] * r[2] - w[2] * r[1], v[1] + w[2] * r[0] - w[0] * r[2], v[2] + w[0] * r[1] - w[1] * r[0]}, {}});
  }
  Simulation sim(m);
  const RigidBody& rb = sim.rigid_bodies().body(0);
  EXPECT_NEAR(rb.velocity[0], 0.1, 1e-12);
  EXPECT_NEAR(rb.velocity[1], 0.2 + 3.0 * (0.0 - 1.0), 1e-12);  // w x (c - p) = (0, -3, 0) for c = 0
  EXPECT_NEAR(rb.velocity[2], 0.3, 1e-12);
  EXPECT_NEAR(rb.omega[2], 3.0, 1e-12);
  EXPECT_NEAR(rb.omega[0], 0.0, 1e-12);
  // Angular momentum L = I w: Izz = m (a^2 + b^2)/12.
  const double mass = 1000.0 * 0.4 * 0.2 * 0.1;
  EXPECT_NEAR(rb.momentum[2], mass * (0.16 + 0.04) / 12.0 * 3.0, 1e-12);
}

TEST(RigidBody, NodalConstraintOnARigidNodeIsRejected) {
  Model m = rigid_box(1, 1, 1, 1.0, 1.0, 1.0, 1000.0);
  test::fix(m, {0}, kDofX);
  EXPECT_THROW({ Simulation sim(m); }, SetupError);
}

}  // namespace
}  // namespace hbm
