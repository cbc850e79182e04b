// 2D (shell-meshed) seat belts: *ELEMENT_SEATBELT with N3 N4 and
// *MAT_SEATBELT_2D (docs/theory/seatbelts.md, "2D belts"). A strip pulled
// quasi-statically carries the belt's force curve, split over its edges by
// width; its mass is MPUL per length; a 1D-2D-1D belt joined by nodal rigid
// bodies carries one tension through. mm, ms, kg, kN.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "solver/simulation.hpp"
#include "test_deck_util.hpp"

namespace hbm {
namespace {

using test::cols;

constexpr double kS = 100.0;     // belt stiffness dF/deps, kN (10 kN at 10 %)
constexpr double kMpul = 5e-5;   // kg/mm (50 g/m)
constexpr double kT = 1.2;       // THICK, mm
constexpr int kNx = 10, kNy = 3; // elements along and across
constexpr double kL = 200.0, kW = 48.0;

int strip_node(int i, int j) { return 1 + i * (kNy + 1) + j; }

std::string f(double v) { return fmt::format("{:.9g}", v); }

/// The strip (z = 0, x along the belt) as 2D belt elements N1 (i, j), N2 (i+1, j),
/// N3 (i+1, j+1), N4 (i, j+1) of part 1, plus the belt material and section.
std::string strip(double x0 = 0.0) {
  std::string s = "*NODE\n";
  for (int i = 0; i <= kNx; ++i)
    for (int j = 0; j <= kNy; ++j) s += test::node_line(strip_node(i, j), x0 + kL * i / kNx, kW * j / kNy, 0.0);
  s += "*ELEMENT_SEATBELT\n";
  for (int i = 0; i < kNx; ++i)
    for (int j = 0; j < kNy; ++j) {
      const std::string eid = std::to_string(1 + i * kNy + j), n1 = std::to_string(strip_node(i, j)),
                        n2 = std::to_string(strip_node(i + 1, j)), n3 = std::to_string(strip_node(i + 1, j + 1)),
                        n4 = std::to_string(strip_node(i, j + 1));
      const std::string a = cols({eid, "1", n1, n2, "0"}, 8), b = cols({"0.0"}, 16);
      s += a.substr(0, a.size() - 1) + b.substr(0, b.size() - 1) + cols({n3, n4}, 8);
    }
  s += "*PART\nbelt 2D\n" + cols({"1", "1", "1"}) + "*SECTION_SEATBELT\n" + cols({"1", "0.0", f(kT)});
  s += "*DEFINE_CURVE\n" + cols({"7"}) + cols({"0.0", "0.0"}, 20) + cols({"1.0", f(kS)}, 20);
  s += "*MAT_SEATBELT_2D\n" + cols({"1", f(kMpul), "7"}) + cols({"0.0"}) + cols({"0", "0", "0.0", "0.0", "0.0", "-0.1"}) +
       cols({"0.0"});
  return s;
}

/// Velocity ramp 0 -> v over `ramp`, then constant (curve 20).
std::string pull_curve(double v, double ramp) {
  return "*DEFINE_CURVE\n" + cols({"20"}) + cols({"0.0", "0.0"}, 20) + cols({f(ramp), f(v)}, 20) +
         cols({"1.0e6", f(v)}, 20);
}

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

// The end x = 0 held, the end x = L pulled along x at 1 mm/ms (after a 2 ms
// ramp, 14 wave transits L/c: c = sqrt(S/MPUL) = 1414 mm/ms) to 10 mm (5 %).
// Tolerances: the quasi-static strain of a bar pulled at v deviates from the
// mean by ~v/c = 7e-4 of the transit (1.4 % of 5 % strain for a step in
// velocity; the smooth ramp leaves far less), so 0.5 % on the forces; the
// width shares are exact fractions of the mesh (1e-12).
TEST(Seatbelt2D, QuasiStaticPullCarriesTheBeltCurveSplitByWidth) {
  test::TempDir d;
  std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n" + cols({"12.0"}) + strip() + pull_curve(1.0, 2.0);
  deck += "*BOUNDARY_SPC_NODE\n";
  for (int j = 0; j <= kNy; ++j) deck += cols({std::to_string(strip_node(0, j)), "0", "1", "1", "1"});
  for (int j = 0; j <= kNy; ++j) deck += cols({std::to_string(strip_node(kNx, j)), "0", "0", "1", "1"});
  deck += "*BOUNDARY_PRESCRIBED_MOTION_NODE\n";
  for (int j = 0; j <= kNy; ++j) deck += cols({std::to_string(strip_node(kNx, j)), "1", "0", "20"});
  deck += "*END\n";
  const Model m = test::read_text(d, deck);
  // 30 quads as shells, 2 x 10 x 4 = ... internal edges: (kNy + 1) strands of kNx elements.
  EXPECT_EQ(m.shells.size(), static_cast<std::size_t>(kNx * kNy));
  ASSERT_EQ(m.belts.elements.size(), static_cast<std::size_t>(kNx * (kNy + 1)));
  for (std::size_t e = 0; e < m.belts.elements.size(); ++e) {
    const auto& n = m.belts.elements.nodes[e];
    const int j = (n[0]) % (kNy + 1);  // node index = i (kNy + 1) + j
    const double expected = (j == 0 || j == kNy) ? 1.0 / (2 * kNy) : 1.0 / kNy;  // edge strands: half an element
    EXPECT_NEAR(m.belts.elements.share[e], expected, 1e-12) << "internal element " << m.belts.elements.id[e];
  }
  Simulation sim(m);
  // Mass: MPUL per length over the whole strip (the membrane carries it; the edges none).
  EXPECT_NEAR(sum(sim.nodal_mass()) / (kMpul * kL), 1.0, 1e-12);
  while (!sim.finished()) sim.step();
  const double u = sim.coordinates()[3 * (strip_node(kNx, 0) - 1)] - kL;
  const double eps = u / kL;
  const SbtoutSample s = sim.belts().sample(sim.time());
  double last_row = 0.0;
  for (std::size_t e = 0; e < m.belts.elements.size(); ++e)
    if (m.belts.elements.nodes[e][1] / (kNy + 1) == kNx) last_row += s.belt_force[e];
  std::printf("2D strip: u %.6f mm, eps %.6f, force at the pulled end %.6f kN (S eps %.6f)\n", u, eps, last_row, kS * eps);
  EXPECT_NEAR(eps, 11.0 / kL, 1e-4);  // 1 mm in the ramp + 10 mm at 1 mm/ms; 1e-4: a step of the ramp (v dt / L)
  EXPECT_NEAR(last_row / (kS * eps), 1.0, 5e-3);
  for (std::size_t e = 0; e < m.belts.elements.size(); ++e)
    EXPECT_NEAR(s.belt_force[e] / (m.belts.elements.share[e] * kS * eps), 1.0, 5e-3) << m.belts.elements.id[e];
  // No transverse motion (no Poisson coupling): the strip keeps its width.
  const double* x = sim.coordinates().data();
  EXPECT_NEAR(x[3 * (strip_node(kNx / 2, kNy) - 1) + 1], kW, 1e-9);
  // Energy: the work of the pull is stored in the belt (1 %, the solver's own check).
  sim.update_kinetic_energy();
  EXPECT_NEAR(sim.energies().ratio(), 1.0, 0.01);
}

}  // namespace
}  // namespace hbm
