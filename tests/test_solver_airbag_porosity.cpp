// Control-volume airbags, fabric porosity (*MAT_FABRIC FLC/FAC with WN OPT 1) and
// temperature-dependent heat capacities (CV = 0: A, B, MW, GASC), driven through
// prescribed surface motions (solver/airbags.cpp, docs/theory/airbags.md) and
// checked against closed forms: the orifice equilibrium of a bag whose only
// outflow is the porosity, the leak of a breathing bag against a hand
// calculation of FLC(t) FAC(p) A_part(t), mass conservation, the adiabat of a
// gas with cv = c0 + c1 T. SI units (m, kg, s, Pa, K).

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solver/airbags.hpp"
#include "solver/simulation.hpp"
#include "solver_test_models.hpp"
#include "test_deck_util.hpp"

namespace hbm {
namespace {

constexpr double kCv = 718.0, kCp = 1005.0, kR = kCp - kCv, kGamma = kCp / kCv;  // air
constexpr double kPe = 1.0e5, kRo = 1.2;                                         // ambient

// A Wang-Nefske cube of side L (outward quads: bottom, top, y = 0, x = L, y = L, x = 0)
// fed `mdot` of gas at t_in, without vents. Faces 0-1 (normal z) are porous group 0,
// faces 2-5 group 1, with the coefficients given (0: not porous).
Model porous_cube(double L, double mdot, double t_in, double flc0, double fac0, double flc1, double fac1) {
  Model m;
  const double c[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (const auto& p : c) test::add_node(m, L * p[0], L * p[1], L * p[2]);
  Airbag ab;
  ab.id = 3;
  ab.kind = Airbag::Kind::wang_nefske;
  ab.keyword = "*AIRBAG_WANG_NEFSKE";
  ab.opt = 1;
  ab.cv = kCv, ab.cp = kCp, ab.t_inflator = t_in, ab.pe = kPe, ab.ro = kRo;
  ab.mdot_curve = test::add_curve(m, {0.0, 1e9}, {mdot, mdot});
  ab.segments = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  Airbag::PorousFabric g0, g1;
  g0.flc = flc0, g0.fac = fac0, g1.flc = flc1, g1.fac = fac1;
  ab.porous = {g0, g1};
  ab.segment_porous = {0, 0, 1, 1, 1, 1};
  m.airbags.bags.push_back(ab);
  return m;
}

// The isentropic orifice flux in the exit-density form (OpenRadioss), written
// independently of solver/airbags.cpp: rho_e u.
double flux(double p, double rho, double pe, double g) {
  const double pcrit = p * std::pow(2.0 / (g + 1.0), g / (g - 1.0));
  const double pex = std::max(pe, pcrit);
  const double rho_e = rho * std::pow(pex / p, 1.0 / g);
  const double u = std::sqrt(2.0 * g / (g - 1.0) * p / rho * (1.0 - std::pow(pex / p, (g - 1.0) / g)));
  return p > pe ? rho_e * u : 0.0;
}

// Steady state of a rigid bag: mass in = mass out and enthalpy in = enthalpy out
// give T = T_in, so mdot = cA flux(p, p / (R T_in)); bisection on p.
double equilibrium_pressure(double mdot, double cA, double t_in, double r, double g) {
  double lo = kPe, hi = 100.0 * kPe;
  for (int i = 0; i < 200; ++i) {
    const double p = 0.5 * (lo + hi);
    (cA * flux(p, p / (r * t_in), kPe, g) < mdot ? lo : hi) = p;
  }
  return 0.5 * (lo + hi);
}

// Issue tolerance 3 %, the vented-bag test's (tests/test_solver_airbag.cpp): a
// steady state of the discrete update is the steady state of the continuous
// equations, so what is left after 1 s is the decaying transient (~2e-4). The
// porous bag and a bag with an equivalent vent C A = sum FLC FAC A_part run the
// same law on the same area, so they agree to round-off (1e-12: the products are
// formed in another order; measured ~1e-14 after 1e5 steps).
TEST(AirbagPorosity, PorousBagReachesTheOrificeEquilibriumOfAnEquivalentVent) {
  const double L = 0.4, t_in = 600.0, dt = 1e-5;
  // Group 0 (2 faces, 0.32 m^2) FLC FAC = 2e-3, group 1 (4 faces, 0.64 m^2) 2.25e-3: 2.08e-3 m^2.
  const double flc0 = 0.5, fac0 = 4e-3, flc1 = 0.75, fac1 = 3e-3;
  const double ca = flc0 * fac0 * 2 * L * L + flc1 * fac1 * 4 * L * L;
  for (const double mdot : {0.5, 3.0}) {
    Model porous = porous_cube(L, mdot, t_in, flc0, fac0, flc1, fac1);
    Model vented = porous_cube(L, mdot, t_in, 0.0, 0.0, 0.0, 0.0);
    vented.airbags.bags[0].porous.clear(), vented.airbags.bags[0].segment_porous.clear();
    vented.airbags.bags[0].vent_coef = 1.0, vented.airbags.bags[0].vent_area = ca;
    Airbags bp, bv;
    std::vector<double> x = porous.coordinates, f(x.size(), 0.0);
    bp.setup(porous, x.data());
    bv.setup(vented, x.data());
    EXPECT_NEAR(bp.state(0).porous_area, 6 * L * L, 1e-15);
    double worst_mass = 0.0;
    const double m0 = bp.state(0).gas_mass;
    for (int k = 1; k <= 100000; ++k) {
      bp.update(k * dt, dt, x.data(), f.data());
      bv.update(k * dt, dt, x.data(), f.data());
      const AirbagState& st = bp.state(0);
      worst_mass = std::max(worst_mass, std::abs(st.gas_mass - (m0 + st.mass_in - st.mass_out)) / st.gas_mass);
    }
    const AirbagState& sp = bp.state(0);
    const AirbagState& sv = bv.state(0);
    const double p_eq = equilibrium_pressure(mdot, ca, t_in, kR, kGamma);
    std::printf(
        "porous bag mdot %.2g: p %.8g, equivalent vent p %.8g (ratio - 1 = %.3g), p_eq %.8g (p/p_eq - 1 = "
        "%.3g), leak/mdot %.6g, mass residual %.3g\n",
        mdot, sp.pressure, sv.pressure, sp.pressure / sv.pressure - 1.0, p_eq, sp.pressure / p_eq - 1.0,
        sp.fabric_leak / mdot, worst_mass);
    EXPECT_NEAR(sp.pressure / p_eq, 1.0, 0.03);
    EXPECT_NEAR(sp.temperature / t_in, 1.0, 0.03);
    EXPECT_NEAR(sp.fabric_leak / mdot, 1.0, 0.03);
    EXPECT_NEAR(sp.pressure / sv.pressure, 1.0, 1e-12);
    EXPECT_EQ(sv.fabric_leak, 0.0);
    EXPECT_NEAR(sp.mass_leaked, sp.mass_out, 1e-12 * sp.mass_out);  // the porosity is the only outflow
    EXPECT_LT(worst_mass, 1e-6);  // issue tolerance; round-off ~1e-15 (the update books the same terms)
  }
}

// The bag breathes in x (x-extent L s(t), s = 1 + 0.3 sin): the faces normal to y
// and z grow with s, those normal to x do not. Each step's leak must be the hand
// value FLC(t0) FAC(p0) A_part(t0) flux(p0, rho0) from the state at the start of the
// step (t0 = t - dt), with FLC a curve of time (group 0: 0.5 -> 1.0 over 60 ms) and
// FAC a curve of absolute pressure (group 1: 1e-3 at PE, 4e-3 at 3 PE), both
// interpolated here by hand. Tolerance 1e-12 relative: the same law, formed in
// another order (round-off). Gas mass: issue tolerance 1e-6 relative.
TEST(AirbagPorosity, LeakFollowsTheCurrentAreaAndTheCurves) {
  const double L = 0.4, dt = 1e-5;
  Model m = porous_cube(L, 2.0, 600.0, 0.0, 2e-3, 0.8, 0.0);
  Airbag& ab = m.airbags.bags[0];
  ab.porous[0].flc_curve = test::add_curve(m, {0.0, 0.06, 1.0}, {0.5, 1.0, 1.0});
  ab.porous[1].fac_curve = test::add_curve(m, {0.0, kPe, 3 * kPe, 1e9}, {1e-3, 1e-3, 4e-3, 4e-3});
  const auto flc_hand = [](double t) { return t >= 0.06 ? 1.0 : 0.5 + 0.5 * t / 0.06; };
  const auto fac_hand = [](double p) {
    return p <= kPe ? 1e-3 : p >= 3 * kPe ? 4e-3 : 1e-3 + 3e-3 * (p - kPe) / (2 * kPe);
  };
  Airbags bags;
  std::vector<double> x = m.coordinates, f(x.size(), 0.0);
  bags.setup(m, x.data());
  const double m0 = bags.state(0).gas_mass;
  double worst_leak = 0.0, worst_mass = 0.0, s_prev = 1.0, leak_max = 0.0;
  for (int k = 1; k <= 8000; ++k) {
    const AirbagState before = bags.state(0);
    const double s = 1.0 + 0.3 * std::sin(2.0 * M_PI * k / 4000.0);
    for (int i = 0; i < 8; ++i) x[3 * i] = s * m.coordinates[3 * i];
    bags.update(k * dt, dt, x.data(), f.data());
    const AirbagState& st = bags.state(0);
    // Areas at the start of the step: faces normal to z (group 0) s L^2 each, group 1: two faces
    // normal to y (s L^2) and two normal to x (L^2).
    const double a0 = 2 * s_prev * L * L, a1 = 2 * s_prev * L * L + 2 * L * L;
    const double g = flux(before.pressure, before.density, kPe, kGamma);
    const double hand = (flc_hand((k - 1) * dt) * 2e-3 * a0 + 0.8 * fac_hand(before.pressure) * a1) * g;
    if (hand > 0.0)
      worst_leak = std::max(worst_leak, std::abs(st.fabric_leak / hand - 1.0));
    else
      EXPECT_EQ(st.fabric_leak, 0.0);
    leak_max = std::max(leak_max, hand);
    worst_mass = std::max(worst_mass, std::abs(st.gas_mass - (m0 + st.mass_in - st.mass_out)) / st.gas_mass);
    EXPECT_NEAR(st.porous_area, 2 * s * L * L + 2 * s * L * L + 2 * L * L, 1e-14);
    s_prev = s;
  }
  const AirbagState& st = bags.state(0);
  std::printf(
      "breathing porous bag: worst |leak/hand - 1| %.3g (max leak %.4g kg/s), mass residual %.3g, "
      "leaked %.6g of %.6g in\n",
      worst_leak, leak_max, worst_mass, st.mass_leaked, st.mass_in);
  EXPECT_LT(worst_leak, 1e-12);
  EXPECT_LT(worst_mass, 1e-6);
  EXPECT_GT(st.mass_leaked, 0.1 * st.mass_in);  // the leak took part
  EXPECT_NEAR(st.mass_leaked, st.mass_out, 1e-12 * st.mass_out);
}

// CV = 0: per mole cp = A + B T, cv = cp - GASC (per unit mass / MW). A closed bag
// squeezed reversibly follows the adiabat cv(T) dT / T = -R dV / V, integrated in
// closed form: (A - GASC) ln(T/T0) + B (T - T0) + GASC ln(V/V0) = 0 (solved here by
// Newton). Tolerance 1e-5 as the constant-gamma squeeze: the update is second
// order (trapezoidal p dV), 2000 steps leave ~1e-7; a first-order error would be ~1e-3.
// The pressure is p = m R T / V with the same gas, checked at the half volume.
TEST(AirbagVariableHeats, AdiabaticSqueezeFollowsTheClosedForm) {
  const double L = 0.4, A = 29.0, B = 0.012, MW = 0.029, G = 8.314;
  Model m = porous_cube(L, 0.0, 300.0, 0.0, 0.0, 0.0, 0.0);
  Airbag& ab = m.airbags.bags[0];
  ab.porous.clear(), ab.segment_porous.clear();
  ab.variable_heats = true, ab.cv = 0.0, ab.cp = 0.0, ab.heat_a = A, ab.heat_b = B, ab.mw = MW, ab.gasc = G;
  const double r = G / MW, t0 = kPe / (kRo * r), v0 = L * L * L;
  const auto adiabat = [&](double v) {  // T on the adiabat through (V0, T0)
    double t = t0;
    for (int i = 0; i < 50; ++i) {
      const double fval = (A - G) * std::log(t / t0) + B * (t - t0) + G * std::log(v / v0);
      t -= fval / ((A - G) / t + B);
    }
    return t;
  };
  Airbags bags;
  std::vector<double> x = m.coordinates, f(x.size(), 0.0);
  bags.setup(m, x.data());
  EXPECT_NEAR(bags.state(0).temperature, t0, 1e-12 * t0);
  const int n = 2000;
  const double dt = 1e-5;
  double worst = 0.0;
  for (int k = 1; k <= 2 * n; ++k) {
    const double s = k <= n ? double(k) / n : double(2 * n - k) / n;
    for (int i = 4; i < 8; ++i) x[3 * i + 2] = L * (1.0 - 0.5 * s);
    bags.update(k * dt, dt, x.data(), f.data());
    const AirbagState& st = bags.state(0);
    worst = std::max(worst, std::abs(st.temperature / adiabat(st.volume) - 1.0));
    if (k == n) {
      const double th = adiabat(0.5 * v0);
      const double gamma_const = 1.0 + G / (A - G + B * t0);  // what a constant-gamma gas of cv(T0) would give
      std::printf("variable-heat squeeze: T(V0/2) %.8g, closed form %.8g, constant gamma(T0) %.8g; p %.8g\n",
                  st.temperature, th, t0 * std::pow(2.0, gamma_const - 1.0), st.pressure);
      EXPECT_NEAR(st.pressure / (kRo * v0 * r * th / (0.5 * v0)), 1.0, 1e-5);
      EXPECT_GT(std::abs(th / (t0 * std::pow(2.0, gamma_const - 1.0)) - 1.0), 1e-3);  // the test can tell them apart
    }
  }
  std::printf("variable-heat squeeze: max |T / T_adiabat - 1| = %.3g, final T/T0 - 1 = %.3g\n", worst,
              bags.state(0).temperature / t0 - 1.0);
  EXPECT_LT(worst, 1e-5);
  EXPECT_NEAR(bags.state(0).temperature, t0, 1e-6 * t0);  // reversible: back to the start
  EXPECT_NEAR(bags.state(0).pressure, kPe, 1e-6 * kPe);
}

// CV = 0 with an inflator and the porosity: the steady state is still T = T_in
// (h(T) is monotonic), and the orifice takes gamma(T_in) = cp(T_in)/cv(T_in).
// Tolerance 3 % as the vented-bag test (the transient left after 1 s).
TEST(AirbagVariableHeats, PorousInflationReachesTheEquilibriumAtGammaOfTin) {
  const double L = 0.4, t_in = 800.0, dt = 1e-5, mdot = 2.0, A = 29.0, B = 0.012, MW = 0.029, G = 8.314;
  Model m = porous_cube(L, mdot, t_in, 0.5, 4e-3, 0.75, 3e-3);
  Airbag& ab = m.airbags.bags[0];
  ab.variable_heats = true, ab.cv = 0.0, ab.cp = 0.0, ab.heat_a = A, ab.heat_b = B, ab.mw = MW, ab.gasc = G;
  const double ca = 0.5 * 4e-3 * 2 * L * L + 0.75 * 3e-3 * 4 * L * L;
  Airbags bags;
  std::vector<double> x = m.coordinates, f(x.size(), 0.0);
  bags.setup(m, x.data());
  for (int k = 1; k <= 100000; ++k) bags.update(k * dt, dt, x.data(), f.data());
  const double g_in = (A + B * t_in) / (A - G + B * t_in);
  const double p_eq = equilibrium_pressure(mdot, ca, t_in, G / MW, g_in);
  const AirbagState& st = bags.state(0);
  std::printf("variable-heat porous bag: p %.8g, p_eq %.8g (gamma(T_in) %.5f), T %.6g\n", st.pressure, p_eq, g_in,
              st.temperature);
  EXPECT_NEAR(st.pressure / p_eq, 1.0, 0.03);
  EXPECT_NEAR(st.temperature / t_in, 1.0, 0.03);
}

// Through the reader and the solver: a cube of *MAT_FABRIC membranes (ELFORM 9,
// part set, FLC 0.01 FAC 0.02) in a Wang-Nefske bag with OPT 1 and no vent,
// inflated for 4 ms (mm, ms, kg, GPa). The porosity is the only outflow; the
// porous area is the whole (stretched) surface; mass is conserved (issue tolerance
// 1e-6); the booked external work equals the gas gauge work and the energy ratio
// closes (1 %, the membrane-cube test's bounds and reasons, test_solver_airbag_deck.cpp).
TEST(AirbagPorosity, FabricBagThroughTheSolver) {
  using test::cols;
  const double c[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  std::string s = "*KEYWORD\n*CONTROL_TERMINATION\n" + cols({"10.0"}) + "*NODE\n";
  for (int i = 0; i < 8; ++i) s += test::node_line(i + 1, 100 * c[i][0], 100 * c[i][1], 100 * c[i][2]);
  const char* const faces[6][4] = {{"1", "4", "3", "2"}, {"5", "6", "7", "8"}, {"1", "2", "6", "5"},
                                   {"2", "3", "7", "6"}, {"3", "4", "8", "7"}, {"4", "1", "5", "8"}};
  s += "*ELEMENT_SHELL\n";
  for (int f = 0; f < 6; ++f)
    s += cols({std::to_string(f + 1), "1", faces[f][0], faces[f][1], faces[f][2], faces[f][3]}, 8);
  s += "*PART\nfabric\n" + cols({"1", "1", "1"}) + "*SECTION_SHELL\n" + cols({"1", "9"}) +
       cols({"0.3", "0.3", "0.3", "0.3"}) + "*MAT_FABRIC\n" + cols({"1", "1.0e-6", "0.2", "0.2", "", "0.3"}) +
       cols({"0.08"}) + cols({"0.0", "0.01", "0.02"}) + "*SET_PART_LIST\n" + cols({"5"}) + cols({"1"}) +
       "*DEFINE_CURVE\n" + cols({"3"}) + cols({"0.0", "1.0e-4"}, 20) + cols({"4.0", "1.0e-4"}, 20) +
       cols({"4.001", "0.0"}, 20) + cols({"100.0", "0.0"}, 20) + "*AIRBAG_WANG_NEFSKE\n" + cols({"5", "1"}) +
       cols({"718.0", "1005.0", "600.0", "0", "3"}) + cols({"0.0"}) +
       cols({"1.0e-4", "1.2e-9", "1.0", "", "", "", "1"}) + "*END\n";
  test::TempDir d;
  const Model m = test::read_text(d, s);
  ASSERT_EQ(m.airbags.bags.size(), 1u);
  ASSERT_EQ(m.airbags.bags[0].porous.size(), 1u);
  Simulation sim(m);
  const double v0 = sim.airbags().state(0).volume, pe = 1.0e-4, m0 = sim.airbags().state(0).gas_mass;
  EXPECT_NEAR(sim.airbags().state(0).porous_area, 6.0e4, 1e-9);
  while (!sim.finished()) sim.step();
  sim.update_kinetic_energy();
  const AirbagState& st = sim.airbags().state(0);
  const Energies& e = sim.energies();
  const double gauge_work = st.gas_work - pe * (st.volume - v0);
  const double residual = std::abs(st.gas_mass - (m0 + st.mass_in - st.mass_out)) / st.gas_mass;
  std::printf(
      "fabric bag through the solver: V/V0 %.5g, p %.6g, leaked %.4g of %.4g in, porous area %.6g of %.6g, "
      "work ratio %.6f, energy ratio %.6f, mass residual %.3g\n",
      st.volume / v0, st.pressure, st.mass_leaked, st.mass_in, st.porous_area, st.area, e.external_work / gauge_work,
      e.ratio(), residual);
  EXPECT_GT(st.mass_leaked, 0.05 * st.mass_in);
  EXPECT_NEAR(st.mass_leaked, st.mass_out, 1e-12 * st.mass_out);  // the only outflow
  EXPECT_NEAR(st.porous_area, st.area, 1e-12 * st.area);          // every face is porous fabric
  EXPECT_GT(st.area, 6.0e4);                                      // and it grew
  EXPECT_LT(residual, 1e-6);
  EXPECT_NEAR(e.external_work / gauge_work, 1.0, 0.01);
  EXPECT_NEAR(e.ratio(), 1.0, 0.01);
}

}  // namespace
}  // namespace hbm
