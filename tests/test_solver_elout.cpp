// Element time histories, history.h5 /elout (solver/element_output.hpp): stress,
// strain and plastic strain of a stretched hex bar and shell strip at rest against
// uniaxial-stress closed forms, the plastic strain of a bilinear hardening law,
// the file layout, unchanged other outputs, and 1 vs 2 threads.
//
// Units SI (m, s, kg, Pa). Each case ramps a prescribed stretch slowly on the
// end face and holds it with mass damping near critical for the axial mode, so at
// the end the body is at rest in uniaxial stress: sigma_xx = E ln(lambda) for the
// hypoelastic laws (integrated rate of deformation, log strain for this coaxial
// path), the lateral Hencky strain -nu ln(lambda), plastic strain from the hardening law.

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "h5_read.hpp"
#include "elements/beam_hl.hpp"
#include "solver/element_output.hpp"
#include "solver/run.hpp"
#include "solver/simulation.hpp"
#include "solver_test_models.hpp"

namespace hbm {
namespace {

using test::nodes_where;

constexpr double kL = 1.0, kW = 0.5;          // bar length (x) and width (y, z), m
constexpr double kRho = 1000.0, kE = 1e6, kNu = 0.3;
constexpr double kStretch = 0.01;             // end displacement / L
// Axial mode of the fixed-free bar: omega = pi c / (2 L), c = sqrt(E / rho) = 31.6 m/s -> 49.7 rad/s.
// Mass damping d = 20 /s (0.2 of critical for that mode): the explicit velocity update needs d dt
// well below 1 (steps here are at most 0.0136 s; at 2 omega = 99 /s the shell strip's update
// diverged, measured). After the hold the free motion is below e^(-d kHold / 2) = 2e-9 of its
// amplitude. During the ramp the damping force d m v departs from uniaxial stress by about
// d rho v W / sigma_y ~ 5e-4 (v = 0.5 mm/s at the end face), which is what path-dependent results
// (plastic strain) keep: the slow ramp (160 axial periods) keeps it there.
constexpr double kDamping = 20.0;
constexpr double kRamp = 20.0, kHold = 2.0;  // s

// Symmetry planes x = 0, y = 0, z = 0 (the lateral faces are free), the x = L face pulled to
// (1 + stretch) L along a linear ramp, then held; mass damping kDamping.
void stretch(Model& m, double stretch_ratio, bool shell = false) {
  const double eps = 1e-9;
  for (int n : nodes_where(m, [&](double x, double, double) { return x < eps; })) m.spcs.push_back({n, kDofX, {}});
  for (int n : nodes_where(m, [&](double, double y, double) { return y < eps; })) m.spcs.push_back({n, kDofY, {}});
  if (shell) {  // flat strip: out-of-plane motion and rotations held everywhere
    for (std::size_t n = 0; n < m.num_nodes(); ++n)
      m.spcs.push_back({static_cast<int>(n), static_cast<std::uint8_t>(kDofZ | kDofRx | kDofRy | kDofRz), {}});
  } else {
    for (int n : nodes_where(m, [&](double, double, double z) { return z < eps; })) m.spcs.push_back({n, kDofZ, {}});
  }
  const int c = test::add_curve(m, {0.0, kRamp, 1e9}, {0.0, 1.0, 1.0});
  for (int n : nodes_where(m, [&](double x, double, double) { return x > kL - eps; })) {
    PrescribedMotion pm;
    pm.node = n, pm.dof = 1, pm.kind = PrescribedMotion::Kind::displacement, pm.curve_index = c;
    pm.sf = stretch_ratio * kL;
    m.prescribed.push_back(pm);
  }
  MassDamping d;
  d.value = kDamping;
  m.damping.push_back(d);
  m.control.end_time = kRamp + kHold;
}

void run(Simulation& sim) {
  while (!sim.finished()) sim.step();
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// Hex bar, ELFORM 2 (8 Gauss points) and ELFORM 1 (1 point), *MAT_ELASTIC.
TEST(Elout, HexBarUniaxialStretchElastic) {
  for (int elform : {2, 1}) {
    Model m = test::box_model(2, 1, 1, kL, kW, kW, test::elastic(kRho, kE, kNu), elform);
    stretch(m, kStretch);
    m.output.history_solids = {1, 0};  // deck order kept
    Simulation sim(m);
    run(sim);
    ElementOutput out(sim);
    ASSERT_EQ(out.ids(EloutKind::solid), (std::vector<int>{2, 1}));
    const int P = elform == 2 ? 8 : 1;
    ASSERT_EQ(out.points(EloutKind::solid), (std::vector<int>{P, P}));
    const EloutSample s = out.sample(EloutKind::solid);
    const double ln = std::log1p(kStretch);
    double worst_s = 0, worst_e = 0, worst_lat = 0, worst_off = 0;
    for (int e = 0; e < 2; ++e)
      for (int p = 0; p < P; ++p) {
        const double* sg = &s.stress[(e * P + p) * 6];
        const double* ep = &s.strain[(e * P + p) * 6];
        worst_s = std::max(worst_s, rel(sg[0], kE * ln));
        worst_e = std::max(worst_e, rel(ep[0], ln));
        worst_lat = std::max({worst_lat, rel(ep[1], -kNu * ln), rel(ep[2], -kNu * ln)});
        for (int k : {1, 2, 3, 4, 5}) worst_off = std::max(worst_off, std::abs(sg[k]) / (kE * ln));
        for (int k : {3, 4, 5}) worst_off = std::max(worst_off, std::abs(ep[k]) / ln);
        EXPECT_EQ(s.plastic_strain[e * P + p], 0.0);  // elastic law
      }
    std::printf("ELFORM %d: sigma_xx vs E ln(lambda) %.3g, eps_xx vs ln(lambda) %.3g, eps_yy/zz vs -nu ln %.3g, "
                "other components / value %.3g\n",
                elform, worst_s, worst_e, worst_lat, worst_off);
    // The residual motion after the hold is below 2e-9 (kDamping); what is left is the
    // midpoint integration of D over ~100 steps of 1e-4 strain (second order, ~1e-8) and round-off
    // of the hypoelastic sums: 1e-6 is far above both and far below a wrong measure
    // (engineering strain would be off by lambda - 1 - ln(lambda) ~ 5e-3 relative).
    EXPECT_LT(worst_s, 1e-6);
    // The strain is from the geometry; the interior nodes stop where the integrated stresses of
    // their two elements balance, so the same integration error bounds it.
    EXPECT_LT(worst_e, 1e-6);
    EXPECT_LT(worst_lat, 1e-6);
    EXPECT_LT(worst_off, 1e-6);
  }
}

// Shell strip 2 x 1 (BT, ELFORM 2, 3 points) under membrane stretch: at every point sigma_xx =
// E ln(lambda) in the element frame (e1 along side 1-2 = x), membrane strain xx = ln(lambda),
// yy = -nu ln(lambda), zz = 0 (constant thickness).
TEST(Elout, ShellStripMembraneStretch) {
  for (int elform : {2, 16}) {
    Model m = test::shell_grid(2, 1, kL, kW, 0.01, elform, 3, test::elastic(kRho, kE, kNu), "*MAT_ELASTIC");
    stretch(m, kStretch, true);
    m.output.history_shells = {0, 1};
    Simulation sim(m);
    run(sim);
    ElementOutput out(sim);
    const int P = elform == 2 ? 3 : 12;  // ELFORM 16: 4 in-plane points x 3
    ASSERT_EQ(out.points(EloutKind::shell), (std::vector<int>{P, P}));
    const EloutSample s = out.sample(EloutKind::shell);
    const double ln = std::log1p(kStretch);
    double worst_s = 0, worst_e = 0, worst_off = 0;
    for (int e = 0; e < 2; ++e) {
      for (int p = 0; p < P; ++p) {
        const double* sg = &s.stress[(e * P + p) * 6];
        worst_s = std::max(worst_s, rel(sg[0], kE * ln));
        for (int k : {1, 2, 3, 4, 5}) worst_off = std::max(worst_off, std::abs(sg[k]) / (kE * ln));
      }
      // Inner, mid, outer surface: the rotations are held (no bending), so each is the membrane strain.
      for (int sf = 0; sf < 3; ++sf) {
        const double* ep = &s.strain[(e * 3 + sf) * 6];
        worst_e = std::max({worst_e, rel(ep[0], ln), rel(ep[1], -kNu * ln)});
        for (int k : {2, 3, 4, 5}) worst_off = std::max(worst_off, std::abs(ep[k]) / ln);
      }
    }
    std::printf("shell ELFORM %d: sigma_xx vs E ln(lambda) %.3g, membrane strain vs closed form %.3g, others %.3g\n",
                elform, worst_s, worst_e, worst_off);
    // As the hex bar, plus the ramp's lag: the largest "other" (an in-plane shear strain of the
    // one-point ELFORM 2, 5e-7 of ln(lambda)) halves when the ramp takes twice as long (measured),
    // so it is the quasi-static departure, not the output; far below a wrong measure's 5e-3.
    EXPECT_LT(worst_s, 1e-6);
    EXPECT_LT(worst_e, 1e-6);
    EXPECT_LT(worst_off, 1e-6);
  }
}

// *MAT_PIECEWISE_LINEAR_PLASTICITY with linear hardening (SIGY, ETAN): uniaxial stress at
// rest, ln(lambda) = sigma / E + eps_p with sigma = SIGY + H eps_p, H = E ETAN / (E - ETAN), so
// eps_p = (E ln(lambda) - SIGY) / (E + H).
TEST(Elout, HexBarPlasticStrainFromHardening) {
  MatPiecewiseLinearPlasticityParams p;
  p.rho = kRho, p.E = kE, p.nu = kNu, p.sigy = 5e3, p.etan = 1e5;  // yield strain 0.005
  const double stretch_ratio = 0.02;
  Model m = test::box_model(1, 1, 1, kL, kW, kW, p, 2);
  m.materials[0].keyword = "*MAT_PIECEWISE_LINEAR_PLASTICITY";
  stretch(m, stretch_ratio);
  m.output.history_solids = {0};
  Simulation sim(m);
  run(sim);
  ElementOutput out(sim);
  const EloutSample s = out.sample(EloutKind::solid);
  const double ln = std::log1p(stretch_ratio);
  const double H = p.E * p.etan / (p.E - p.etan);
  const double ep = (p.E * ln - p.sigy) / (p.E + H), sigma = p.sigy + H * ep;
  double worst_p = 0, worst_s = 0;
  for (int q = 0; q < 8; ++q) {
    worst_p = std::max(worst_p, rel(s.plastic_strain[q], ep));
    worst_s = std::max(worst_s, rel(s.stress[6 * q], sigma));
  }
  std::printf("plastic strain vs (E ln - SIGY)/(E + H) = %.6g: %.3g; sigma_xx vs SIGY + H eps_p: %.3g\n", ep, worst_p,
              worst_s);
  // The return map follows the uniaxial path only as closely as the faces keep up with the ramp
  // (the mass damping force d m v, see kDamping, ~5e-4 of SIGY while yielding); measured 1.4e-4
  // (eps_p) and 2.8e-4 (sigma), both halving when the ramp takes twice as long. 1e-3 bounds that
  // departure; a wrong measure (engineering strain, 5e-3) or a plastic strain off by the elastic
  // part (SIGY / E over eps_p, 0.4) would fail it.
  EXPECT_LT(worst_p, 1e-3);
  EXPECT_LT(worst_s, 1e-3);
}

// Pure bending by kinematics: a flat a x b element (quad and triangle) laid on a cylinder of radius R
// about an axis along y (centre of curvature on the +z side), each node turned with the surface
// (rotation -X/R about y), then everything turned by an arbitrary rigid rotation Q. Closed form in
// the element frame (e1 along the chord): membrane xx = ln(c / a), c = 2 R sin(a / 2R) the chord,
// yy = xy = zz = 0; curvature -1/R exactly (the fibre tilt differs by 2 sin(a / 2R) over the chord),
// so xx(z) = ln(c / a) - z / R: inner (z = -t/2) + t / 2R, outer - t / 2R.
TEST(Elout, ShellSurfaceStrainsOfABentElement) {
  const double a = 0.1, b = 0.05, R = 0.5, t = 0.01;
  const Mat3 Q = rotation_of({0.3, -1.1, 0.7});
  const Mat3 I3{1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (bool tri : {false, true}) {
    for (bool turned : {false, true}) {
      const double px[4] = {0, a, a, tri ? a : 0}, py[4] = {0, 0, b, b};
      double X0[4], Y0[4], Z0[4], X[4], Y[4], Z[4];
      Mat3 Rn[4];
      for (int n = 0; n < 4; ++n) {
        X0[n] = px[n], Y0[n] = py[n], Z0[n] = 0;
        const double phi = px[n] / R;
        Vec3 x{R * std::sin(phi), py[n], R * (1 - std::cos(phi))};
        Rn[n] = rotation_of({0, -phi, 0});
        if (turned) x = mul(Q, x), Rn[n] = matmul(Q, Rn[n]);
        X[n] = x[0], Y[n] = x[1], Z[n] = x[2];
      }
      double eps[18];
      ASSERT_TRUE(shell_surface_strains(X0, Y0, Z0, X, Y, Z, Rn, t, t, eps));
      const double em = std::log(2 * R * std::sin(a / (2 * R)) / a);
      double worst = 0;
      for (int sf = 0; sf < 3; ++sf) {
        const double want[6] = {em - (sf - 1) * 0.5 * t / R, 0, 0, 0, 0, 0};
        for (int k = 0; k < 6; ++k) worst = std::max(worst, std::abs(eps[6 * sf + k] - want[k]));
      }
      std::printf("%s%s on R = %g: outer - inner %.15g (-t/R %.15g), worst component error %.3g\n",
                  tri ? "triangle" : "quad", turned ? " turned" : "", R, eps[12] - eps[0], -t / R, worst);
      // Round-off: components of order 1e-2 from a few dozen double operations (1e-16 relative);
      // a first-order curvature (the tilt angle instead of its sine, or the arc instead of the chord)
      // would be off by (a / R)^2 / 24 ~ 2e-3 relative of t / 2R = 1e-2, i.e. 2e-5.
      EXPECT_LT(worst, 1e-13);
      // Unturned fibres on the bent geometry: the mid surface does not depend on the fibres.
      Mat3 I[4] = {I3, I3, I3, I3};
      if (!turned) {
        ASSERT_TRUE(shell_surface_strains(X0, Y0, Z0, X, Y, Z, I, t, t, eps));
        EXPECT_NEAR(eps[6], em, 1e-15);  // round-off of a value of 4e-4
      }
    }
  }
}

// A clamped strip (10 x 2 BT shells, nu = 0) under a settled tip load P: the surface strains are the
// beam's, M(x) c / (E I) with M = P (L - x), c = t / 2, I = b t^3 / 12: outer (top, z = +t/2, the
// concave side) -6 P (L - x_c) / (E b t^2), inner the opposite; the mid surface carries the axial
// strain of the load's component along the turned strip only. ElementOutput runs alongside, advance()
// after each step integrating the nodal rotations.
TEST(Elout, ShellCantileverSurfaceStrainsMatchBeamBending) {
  const double L = 100.0, b = 10.0, t = 1.0, E = 210.0, rho = 7.85e-6, P = 1e-4;  // mm, ms, kg, kN, GPa
  Model m = test::shell_grid(10, 2, L, b, t, 2, 2, test::elastic(rho, E, 0.0), "*MAT_ELASTIC");
  m.control.ihq = 4;
  test::fix(m, nodes_where(m, [](double x, double, double) { return x == 0.0; }),
            kDofX | kDofY | kDofZ | kDofRx | kDofRy | kDofRz);
  const int c = test::add_curve(m, {0.0, 1e9}, {1.0, 1.0});
  const std::vector<int> tip = nodes_where(m, [&](double x, double, double) { return x == L; });
  for (int n : tip) m.nodal_loads.push_back({n, 3, c, P / tip.size(), {}});
  // As tests/test_solver_shell.cpp: mass damping twice the first bending frequency, 12 periods.
  const double I = b * t * t * t / 12.0;
  const double w1 = 1.875104 * 1.875104 * std::sqrt(E * I / (rho * b * t * L * L * L * L));
  MassDamping d;
  d.value = 2.0 * w1;
  m.damping.push_back(d);
  m.control.end_time = 12 * 2 * M_PI / w1;
  for (int e = 0; e < 20; ++e) m.output.history_shells.push_back(e);
  Simulation sim(m);
  ElementOutput out(sim);
  ElementOutput missed(sim);  // never advanced
  while (!sim.finished()) {
    sim.step();
    out.advance();
  }
  EXPECT_THROW(missed.sample(EloutKind::shell), std::logic_error);
  const EloutSample s = out.sample(EloutKind::shell);
  const StructuralBlock& blk = *sim.structural_blocks()[0];
  std::vector<std::vector<double>> res;
  blk.outputs(res);  // res[4]: M_xx per unit width
  const double root = 6 * P * L / (E * b * t * t);
  double worst = 0, worst_m = 0, worst_mid = 0;
  for (int e = 0; e < 20; ++e) {
    double xc = 0;
    for (int a = 0; a < 4; ++a) xc += 0.25 * sim.initial_coordinates()[3 * blk.conn[4 * e + a]];
    const double* inner = &s.strain[(e * 3 + 0) * 6];
    const double* mid = &s.strain[(e * 3 + 1) * 6];
    const double* outer = &s.strain[(e * 3 + 2) * 6];
    const double bend = 0.5 * (outer[0] - inner[0]);
    worst = std::max(worst, std::abs(bend + 6 * P * (L - xc) / (E * b * t * t)) / root);
    // The same curvature from the element's own stresses: M_xx = E t^3 / 12 kappa (nu = 0), so the
    // outer bending strain is t/2 * 12 M_xx / (E t^3).
    worst_m = std::max(worst_m, std::abs(bend - 6 * res[4][e] / (E * t * t)) / root);
    worst_mid = std::max(worst_mid, std::abs(mid[0]) / root);
  }
  std::printf("cantilever: outer bending strain vs -6P(L-x)/(Ebt^2) %.3g of the root value %.4g; vs the "
              "element's M_xx %.3g; mid-surface xx / root %.3g\n",
              worst, root, worst_m, worst_mid);
  // 1 % of the root value, the tolerance of the resultants of this settled cantilever
  // (tests/test_solver_shell.cpp: the one-point centre moment is exact for the linear moment field,
  // residual vibration < 1e-4, lever-arm change of order (w/L)^2).
  EXPECT_LT(worst, 0.01);
  // Against the element's own moment: both from the same nodal rotations to first order (the
  // kernel integrates curvature rates in the turning frame, advance() the total rotations); they part
  // by the rotation squared, theta_tip^2 = 8e-6 of the value (measured 1.2e-8).
  EXPECT_LT(worst_m, 1e-5);
  // Mid surface: the tip load's component P sin(theta) along the strip, theta <= 0.003, gives
  // P theta / (E b t) = 1.4e-10, 5e-6 of the root bending strain: bound 1e-4.
  EXPECT_LT(worst_mid, 1e-4);
}

// ---------------------------------------------------------------- beams (/elout/beam)
std::filesystem::path run_to(const Model& m, const char* name, int threads);  // below

// Units mm, ms, kg, kN, GPa (steel). n elements of part 1 along x from 0 to L; section `sec`.
constexpr double kBE = 210.0, kBRho = 7.85e-6;
Model beam_line(int n, double L, const SectionBeam& sec) {
  Model m;
  m.files = {"<test>"};
  for (int i = 0; i <= n; ++i) test::add_node(m, L * i / n, 0, 0);
  m.materials.push_back({1, "*MAT_ELASTIC", "", test::elastic(kBRho, kBE, 0.3), {0, 3}});
  m.beam_sections.push_back(sec);
  test::add_part(m, SectionKind::beam, 0, 0);
  for (int i = 0; i < n; ++i) {
    m.beams.id.push_back(101 + i);
    m.beams.part_index.push_back(0);
    m.beams.nodes.push_back({i, i + 1, -1});
    m.beams.loc.push_back({});
  }
  for (int i = 0; i < n; ++i) m.output.history_beams.push_back(i);
  return m;
}

// A Hughes-Liu (ELFORM 1, 4 x 2 rectangle, 2 x 2 Gauss points) and a Belytschko-Schwer (ELFORM 2, the
// same A and I) cantilever, clamped at x = 0, settled under a tip load P along z (default
// orientation: s = global y, t = global z). Statics at each element centre x_c: |M_s| = P (L - x_c),
// |Q_t| = P, N = Q_s = M_t = torque = 0; the root moment (the centre moments extrapolated to x = 0)
// is P L; Hughes-Liu section point k at t_k: axial stress M_s t_k / I, |.| = P (L - x_c) |t_k| / I
// with I = TS TT^3 / 12, no plastic strain (*MAT_ELASTIC).
TEST(Elout, BeamCantileverResultantsAndSectionStresses) {
  const double L = 100.0, P = 1e-3, ts = 4.0, tt = 2.0, I = ts * tt * tt * tt / 12.0, A = ts * tt;
  const int n = 10;
  for (int elform : {1, 2}) {
    SectionBeam sec;
    sec.id = 1, sec.elform = elform, sec.cst = 0, sec.qr = 2;
    sec.ts1 = sec.ts2 = ts, sec.tt1 = sec.tt2 = tt;
    if (elform == 2) sec.a = A, sec.iss = I, sec.itt = tt * ts * ts * ts / 12.0, sec.j = 2 * I, sec.sa = A;
    Model m = beam_line(n, L, sec);
    test::fix(m, {0}, kDofX | kDofY | kDofZ | kDofRx | kDofRy | kDofRz);
    const int c = test::add_curve(m, {0.0, 1e9}, {1.0, 1.0});
    m.nodal_loads.push_back({n, 3, c, P, {}});
    const double w1 = 1.8751040687119611 * 1.8751040687119611 * std::sqrt(kBE * I / (kBRho * A * L * L * L * L));
    MassDamping d;
    d.value = 2.0 * w1;  // as tests/test_solver_beam.cpp: near critical for the first mode, 12 periods
    m.damping.push_back(d);
    m.control.end_time = 12 * 2 * M_PI / w1;
    Simulation sim(m);
    ElementOutput out(sim);
    ASSERT_EQ(out.beam_ids().size(), static_cast<std::size_t>(n));
    EXPECT_EQ(out.beam_ids()[0], 101);
    const int np = elform == 1 ? 4 : 0;
    EXPECT_EQ(out.beam_points(), std::vector<int>(n, np));
    while (!sim.finished()) {
      sim.step();
      out.advance();
    }
    const EloutBeamSample s = out.sample_beams();
    double worst_m = 0, worst_q = 0, worst_n = 0, worst_other = 0, worst_sig = 0;
    const beam::Section rule = beam::rectangular_section(ts, tt, 2);
    for (int e = 0; e < n; ++e) {
      const double xc = L * (e + 0.5) / n;
      const double* r = &s.resultants[6 * e];
      // The +z load curves the strip up: the +t fibres shorten, M_s = int t sigma_rr dA = -P (L - x_c).
      worst_m = std::max(worst_m, std::abs(r[3] + P * (L - xc)) / (P * L));
      worst_q = std::max(worst_q, std::abs(std::abs(r[2]) - P) / P);
      worst_n = std::max(worst_n, std::abs(r[0]) / P);
      worst_other = std::max(worst_other, std::abs(r[1]) / P);
      for (int k : {4, 5}) worst_other = std::max(worst_other, std::abs(r[k]) / (P * L));
      for (int k = 0; k < 4 && elform == 1; ++k) {
        const double sig = s.axial_stress[4 * e + k], want = r[3] * rule.z[k] / I;
        worst_sig = std::max(worst_sig, std::abs(std::abs(sig) - P * (L - xc) * std::abs(rule.z[k]) / I) /
                                            (P * L * tt / 2 / I));
        EXPECT_EQ(sig < 0, want < 0) << "element " << e << " point " << k;  // M_s = int t sigma dA
        EXPECT_EQ(s.plastic_strain[4 * e + k], 0.0);
      }
      if (elform == 2) {
        EXPECT_TRUE(std::isnan(s.axial_stress[e]));  // P = 1 NaN column
      }
    }
    const double root = std::abs(1.5 * s.resultants[3] - 0.5 * s.resultants[6 + 3]);
    const double theta_tip = P * L * L / (2 * kBE * I);
    std::printf("beam ELFORM %d: M_s vs -P(L-x_c) %.3g of PL; |Q_t| vs P %.3g; N / P %.3g (theta_tip %.3g); Q_s / P, "
                "M_t, torque / PL %.3g; root moment %.6g vs PL %.6g; section stress %.3g of the root fibre stress\n",
                elform, worst_m, worst_q, worst_n, theta_tip, worst_other, root, P * L, worst_sig);
    // 1 % of the root moment / of P: the tolerances of tests/test_solver_beam.cpp's resultants of this
    // settled cantilever (the one-point centre moment is exact for the linear moment field; residual
    // vibration < 1e-4; lever-arm change of order (w/L)^2).
    EXPECT_LT(worst_m, 0.01);
    EXPECT_LT(worst_q, 0.01);
    EXPECT_LT(worst_other, 0.01);
    // N: the dead load's component P sin(theta_e) along the turned element, theta_e below the tip
    // rotation P L^2 / (2 E I) = 8.9e-3.
    EXPECT_LT(worst_n, theta_tip);
    EXPECT_NEAR(root, P * L, 0.01 * P * L);
    // The section stresses make that moment with the exact rule (2 x 2 Gauss integrates t^2 exactly).
    EXPECT_LT(worst_sig, 0.01);
  }
}

// Trusses (ELFORM 3, A = 2) pulled 1 % and held at rest: N = E A ln(lambda) in every element (the
// truss integrates E d(ln l) on the initial area), no shear, moment or torque; no section points.
// Axial mode omega = pi c / 2L = 81 /ms; mass damping 16 /ms (0.2 of critical), ramp 8 ms (100
// periods), hold 2 ms: the residual motion is below e^-16 of its amplitude.
TEST(Elout, TrussBarAxialForce) {
  const double L = 100.0, A = 2.0, stretch = 0.01;
  SectionBeam sec;
  sec.id = 1, sec.elform = 3, sec.a = A;
  Model m = beam_line(4, L, sec);
  test::fix(m, {0}, kDofX);
  for (int i = 0; i <= 4; ++i) test::fix(m, {i}, kDofY | kDofZ);
  const int c = test::add_curve(m, {0.0, 8.0, 1e9}, {0.0, 1.0, 1.0});
  PrescribedMotion pm;
  pm.node = 4, pm.dof = 1, pm.kind = PrescribedMotion::Kind::displacement, pm.curve_index = c, pm.sf = stretch * L;
  m.prescribed.push_back(pm);
  MassDamping d;
  d.value = 16.0;
  m.damping.push_back(d);
  m.control.end_time = 10.0;
  Simulation sim(m);
  ElementOutput out(sim);
  EXPECT_EQ(out.beam_points(), std::vector<int>(4, 0));
  while (!sim.finished()) sim.step(), out.advance();
  const EloutBeamSample s = out.sample_beams();
  const double N = kBE * A * std::log1p(stretch);
  double worst = 0;
  for (int e = 0; e < 4; ++e) {
    worst = std::max(worst, std::abs(s.resultants[6 * e] - N) / N);
    for (int k = 1; k < 6; ++k) EXPECT_EQ(s.resultants[6 * e + k], 0.0);
    EXPECT_TRUE(std::isnan(s.axial_stress[e]));
  }
  std::printf("truss: N vs E A ln(lambda) = %.6g: %.3g\n", N, worst);
  // At rest after the hold (residual < 1e-7); log increments sum to ln(lambda) exactly up to round-off.
  EXPECT_LT(worst, 1e-6);
}

// The run loop writes /elout/beam: ids, points, resultants T x E x 6, axial_stress and plastic_strain
// T x E x 1 (NaN: trusses have no section points); the last row's N as sample_beams gave it above.
TEST(Elout, BeamHistoryFileLayout) {
  SectionBeam sec;
  sec.id = 1, sec.elform = 3, sec.a = 2.0;
  Model m = beam_line(2, 100.0, sec);
  test::fix(m, {0}, kDofX);
  for (int i = 0; i <= 2; ++i) test::fix(m, {i}, kDofY | kDofZ);
  const int c = test::add_curve(m, {0.0, 1.0, 1e9}, {0.0, 1.0, 1.0});
  PrescribedMotion pm;
  pm.node = 2, pm.dof = 1, pm.kind = PrescribedMotion::Kind::displacement, pm.curve_index = c, pm.sf = 1.0;
  m.prescribed.push_back(pm);
  m.control.end_time = 1.0;
  m.output.elout_dt = 0.25;
  const auto file = run_to(m, "elout_beam_layout", 1);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(test::read_dataset<int>(f, "/elout/beam/ids"), (std::vector<int>{101, 102}));
  EXPECT_EQ(test::read_dataset<int>(f, "/elout/beam/points"), (std::vector<int>{0, 0}));
  const auto t = test::read_dataset<double>(f, "/elout/beam/time");
  const auto r = test::read_dataset<double>(f, "/elout/beam/resultants");
  const auto a = test::read_dataset<double>(f, "/elout/beam/axial_stress");
  H5Fclose(f);
  ASSERT_EQ(t.size(), 5u);  // 0, 0.25, 0.5, 0.75, the end
  ASSERT_EQ(r.size(), t.size() * 2 * 6);
  ASSERT_EQ(a.size(), t.size() * 2);
  EXPECT_EQ(r[0], 0.0);                  // t = 0: unloaded
  EXPECT_GT(r[(4 * 2 + 1) * 6], 0.0);    // the end: element 102 in tension
  for (double v : a) EXPECT_TRUE(std::isnan(v));
}

// A hex bar and a shell strip in one model, run by hbm's run loop. `big`: 48 x 9 x 9 hexes (3888
// elements, 4900 nodes), past the sizes where the element pass (2048 elements) and the node
// update (4096 nodes) go parallel (solver/simulation.cpp), for the thread test.
Model both(bool elout, bool big = false) {
  Model m = big ? test::box_model(48, 9, 9, kL, kW, kW, test::elastic(kRho, kE, kNu), 1)
                : test::box_model(4, 2, 2, kL, kW, kW, test::elastic(kRho, kE, kNu), 1);
  stretch(m, kStretch);
  m.control.end_time = 0.5;
  m.output.nodout_dt = 0.05;
  m.output.history_nodes = {static_cast<int>(m.num_nodes()) - 1};
  // The strip beside the bar, its own nodes (z = 2 m), ELFORM 2, 2 points, pulled by the same curve.
  const Model s = test::shell_grid(4, 1, kL, kW, 0.01, 2, 2, test::elastic(kRho, kE, kNu), "*MAT_ELASTIC");
  const int base = static_cast<int>(m.num_nodes());
  for (std::size_t n = 0; n < s.num_nodes(); ++n) {
    const int k = test::add_node(m, s.coordinates[3 * n], s.coordinates[3 * n + 1], 2.0);
    m.spcs.push_back({k, static_cast<std::uint8_t>(kDofZ | kDofRx | kDofRy | kDofRz), {}});
    if (s.coordinates[3 * n] < 1e-9) m.spcs.push_back({k, kDofX, {}});
    if (s.coordinates[3 * n + 1] < 1e-9) m.spcs.push_back({k, kDofY, {}});
    if (s.coordinates[3 * n] > kL - 1e-9) {
      PrescribedMotion pm = m.prescribed.front();
      pm.node = k;
      m.prescribed.push_back(pm);
    }
  }
  m.shell_sections = s.shell_sections;
  m.materials.push_back(s.materials[0]);
  const int part = test::add_part(m, SectionKind::shell, 0, static_cast<int>(m.materials.size()) - 1);
  for (std::size_t e = 0; e < s.shells.size(); ++e) {
    m.shells.id.push_back(100 + static_cast<int>(e));
    m.shells.part_index.push_back(part);
    auto n = s.shells.nodes[e];
    for (int& k : n) k += base;
    m.shells.nodes.push_back(n);
    m.shells.thickness.push_back({0, 0, 0, 0});
    m.shells.loc.push_back({});
  }
  if (big) m.control.end_time = 0.04;  // ~90 cycles of 3888 hexes
  if (elout) {
    m.output.history_solids = {5, 0};
    m.output.history_shells = {3};
    m.output.elout_dt = big ? 0.01 : 0.1;
  }
  return m;
}

std::filesystem::path run_to(const Model& m, const char* name, int threads) {
  const auto out = std::filesystem::path(HBM_BINARY_DIR) / "test_out" / name;
  std::filesystem::remove_all(out);
  RunOptions o;
  o.out_dir = out;
  o.progress = false;
  o.threads = threads;
  run_simulation(m, o);
  omp_set_num_threads(1);  // the tests' default (CTest runs them with OMP_NUM_THREADS=1)
  return out / "history.h5";
}

std::vector<double> dataset(const std::filesystem::path& file, const char* name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << file;
  auto v = test::read_dataset<double>(f, name);
  H5Fclose(f);
  return v;
}

// history.h5 /elout/solid and /elout/shell: ids, points, time (t = 0, every DT, the end),
// stress T x E x P x 6, strain (solids T x E x P x 6, shells T x E x 3 x 6), plastic_strain T x E x P.
TEST(Elout, HistoryFileLayout) {
  const auto file = run_to(both(true), "elout_layout", 1);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(test::read_dataset<int>(f, "/elout/solid/ids"), (std::vector<int>{6, 1}));
  EXPECT_EQ(test::read_dataset<int>(f, "/elout/solid/points"), (std::vector<int>{1, 1}));
  EXPECT_EQ(test::read_dataset<int>(f, "/elout/shell/ids"), (std::vector<int>{103}));
  EXPECT_EQ(test::read_dataset<int>(f, "/elout/shell/points"), (std::vector<int>{2}));
  const auto t = test::read_dataset<double>(f, "/elout/solid/time");
  ASSERT_EQ(t.size(), 6u);  // 0, 0.1, ..., 0.5 (the last at the end)
  EXPECT_EQ(t[0], 0.0);
  EXPECT_NEAR(t.back(), 0.5, 0.01);  // the step that reaches the end time (steps of 0.007 s)
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_NEAR(t[i], 0.1 * i, 0.02) << i;  // first cycle past each DT
  EXPECT_EQ(test::read_dataset<double>(f, "/elout/shell/time"), t);
  auto dims = [&](const char* name) {
    const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    const hid_t s = H5Dget_space(d);
    std::vector<hsize_t> v(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)));
    H5Sget_simple_extent_dims(s, v.data(), nullptr);
    H5Sclose(s);
    H5Dclose(d);
    return v;
  };
  EXPECT_EQ(dims("/elout/solid/stress"), (std::vector<hsize_t>{6, 2, 1, 6}));
  EXPECT_EQ(dims("/elout/solid/strain"), (std::vector<hsize_t>{6, 2, 1, 6}));
  EXPECT_EQ(dims("/elout/solid/plastic_strain"), (std::vector<hsize_t>{6, 2, 1}));
  EXPECT_EQ(dims("/elout/shell/stress"), (std::vector<hsize_t>{6, 1, 2, 6}));
  EXPECT_EQ(dims("/elout/shell/strain"), (std::vector<hsize_t>{6, 1, 3, 6}));
  EXPECT_EQ(dims("/elout/shell/plastic_strain"), (std::vector<hsize_t>{6, 1, 2}));
  const auto strain = test::read_dataset<double>(f, "/elout/shell/strain");
  H5Fclose(f);
  // t = 0: undeformed; the end of the ramp's first quarter: strain xx = ln(1 + stretch t / ramp).
  for (int k = 0; k < 18; ++k) EXPECT_EQ(strain[k], 0.0);
  for (int sf = 0; sf < 3; ++sf) EXPECT_GT(strain[(5 * 3 + sf) * 6], 0.0);
}

// /elout only reads: every other output of the run is bitwise the same with and without it.
TEST(Elout, OtherOutputsBitwiseUnchanged) {
  const auto a = run_to(both(false), "elout_without", 1);
  const auto b = run_to(both(true), "elout_with", 1);
  for (const char* name : {"/glstat/time", "/glstat/internal_energy", "/glstat/kinetic_energy", "/glstat/total_energy",
                           "/glstat/time_step", "/nodout/time", "/nodout/coordinates", "/nodout/velocity",
                           "/nodout/acceleration"}) {
    const auto x = dataset(a, name), y = dataset(b, name);
    EXPECT_FALSE(x.empty()) << name;
    EXPECT_EQ(x, y) << name;
  }
  const hid_t f = H5Fopen(a.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_LE(H5Lexists(f, "/elout", H5P_DEFAULT), 0);  // no group without history elements
  H5Fclose(f);
}

// /elout (and the run) are the same, bit for bit, with 1 and 2 threads.
TEST(Elout, OneAndTwoThreadsBitwiseEqual) {
  const auto a = run_to(both(true, true), "elout_1thread", 1);
  const auto b = run_to(both(true, true), "elout_2threads", 2);
  for (const char* name : {"/elout/solid/time", "/elout/solid/stress", "/elout/solid/strain",
                           "/elout/solid/plastic_strain", "/elout/shell/stress", "/elout/shell/strain",
                           "/elout/shell/plastic_strain", "/glstat/internal_energy"}) {
    const auto x = dataset(a, name), y = dataset(b, name);
    EXPECT_FALSE(x.empty()) << name;
    EXPECT_EQ(x, y) << name;
  }
}

}  // namespace
}  // namespace hbm
