// Seat belt devices (solver/belts.hpp): a slipring's capstan friction
// T_out / T_in = exp(mu theta), a retractor's force vs pull-out, locking by a
// sensor after TDEL and PULL, a pretensioner's pull-in. Units: mm, ms, kg, kN.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "belt_test_models.hpp"
#include "h5_read.hpp"
#include "elements/seatbelt.hpp"
#include "solver/simulation.hpp"

namespace hbm {
namespace {

constexpr double kMpul = 1e-5;  // kg/mm
constexpr double kS = 100.0;    // kN per unit strain

/// Block-local index and block of model belt element e.
std::pair<const SeatbeltBlock*, int> belt_element(const Simulation& sim, int e) {
  for (const auto& b : sim.structural_blocks())
    if (const auto* s = dynamic_cast<const SeatbeltBlock*>(b.get()))
      for (int k = 0; k < s->size(); ++k)
        if (s->element_index[k] == e) return {s, k};
  ADD_FAILURE() << "no belt element " << e;
  return {nullptr, -1};
}
double force(const Simulation& sim, int e) {
  const auto [b, k] = belt_element(sim, e);
  return b->force(k);
}

/// Pulls `node` along the in-plane unit vector d (z held) at v, prescribed
/// velocity components ramped over 5 ms so the belt's undamped modes are not excited.
void pull_along(Model& m, int node, const double d[3], double v) {
  m.spcs.push_back({node, kDofZ, {}});
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      m.spcs.push_back({node, static_cast<std::uint8_t>(k == 0 ? kDofX : kDofY), {}});
      continue;
    }
    PrescribedMotion pm;
    pm.node = node, pm.dof = k + 1, pm.curve_index = test::add_curve(m, {0.0, 5.0, 1e6}, {0.0, v * d[k], v * d[k]});
    m.prescribed.push_back(pm);
  }
}

/// Slipring 1 between belt elements e1, e2 at `ring` with friction mu.
void add_ring(Model& m, int e1, int e2, int ring, double mu) {
  BeltSlipring s;
  s.id = 1, s.element1 = e1, s.element2 = e2, s.node = ring, s.fc = mu;
  m.belts.sliprings.push_back(s);
}

/// A belt over a fixed ring node at the origin: strand 1 of n elements along
/// +x to a held anchor, strand 2 of n elements leaving the ring at `angle`
/// from strand 1's direction reversed... i.e. the wrap angle is `wrap`.
/// Strand 2's end is pulled along its direction at v. Returns the model; the
/// element indices of the anchor element, the two ring elements and the pulled element.
struct RingRig {
  Model m;
  int anchor_el = -1, ring_el1 = -1, ring_el2 = -1, pulled_el = -1;
};
RingRig ring_rig(double wrap, double mu, double v, int n, double h) {
  RingRig r;
  Model& m = r.m;
  m.files = {"<test>"};
  const int part = test::add_belt_part(m, kMpul, {0.0, 1.0}, {0.0, kS}, {}, {}, 0.5 * h);
  const int ring = test::add_node(m, 0, 0, 0);
  test::hold(m, ring);
  // Strand 1 along +x; strand 2 along (cos phi, sin phi) with phi = pi - wrap.
  const double phi = std::numbers::pi - wrap, d2[3] = {std::cos(phi), std::sin(phi), 0.0};
  int prev = ring;
  std::vector<int> s1{ring}, s2{ring};
  for (int i = 1; i <= n; ++i) s1.push_back(test::add_node(m, i * h, 0, 0));
  for (int i = 1; i <= n; ++i) s2.push_back(test::add_node(m, i * h * d2[0], i * h * d2[1], 0));
  // Strand 1 elements run from the anchor to the ring, strand 2 from the ring to the pulled end.
  for (int i = n; i >= 1; --i) {
    const int e = test::add_belt(m, part, s1[i], s1[i - 1]);
    if (i == n) r.anchor_el = e;
    if (i == 1) r.ring_el1 = e;
  }
  prev = ring;
  for (int i = 1; i <= n; ++i) {
    const int e = test::add_belt(m, part, prev, s2[i]);
    if (i == 1) r.ring_el2 = e;
    if (i == n) r.pulled_el = e;
    prev = s2[i];
  }
  test::hold(m, s1[n]);
  for (int i = 1; i < n; ++i) m.spcs.push_back({s1[i], kDofZ, {}}), m.spcs.push_back({s2[i], kDofZ, {}});
  pull_along(m, s2[n], d2, v);
  add_ring(m, r.ring_el1, r.ring_el2, ring, mu);
  return r;
}

TEST(SeatbeltSlipring, CapstanRatioAtNinetyAndOneEightyDegrees) {
  constexpr double mu = 0.3, v = 0.1, h = 10.0;
  constexpr int n = 10;
  for (const double wrap : {0.5 * std::numbers::pi, std::numbers::pi}) {
    RingRig r = ring_rig(wrap, mu, v, n, h);
    r.m.control.end_time = 50.0;  // 5 mm of pull: about 2.5 % strand strain
    Simulation sim(r.m);
    const double H = std::exp(mu * wrap);
    double worst = 0.0;
    int samples = 0;
    while (!sim.finished()) {
      sim.step();
      if (sim.time() < 20.0) continue;  // past the start-up waves (c t = 6e4 mm: many transits)
      const double T_in = force(sim, r.anchor_el), T_out = force(sim, r.pulled_el);
      ASSERT_GT(T_in, 0.0);
      worst = std::max(worst, std::abs(T_out / T_in / H - 1.0));
      ++samples;
    }
    EXPECT_GT(samples, 1000);
    // 2 %: quasi-static pull, v / c = 3e-5; the tension steps of the start-up
    // wave are S v / c = 3 N against 0.5-1.3 kN of tension (0.6 %), and the
    // ratio at the ring is met to the solver's bisection precision.
    EXPECT_LT(worst, 0.02) << "wrap " << wrap;
    EXPECT_GT(sim.belts().slipring_slip(0), 1.0);  // the belt did slide through the ring
    std::printf("[ belts ] wrap %.0f deg: max |T_out/T_in / exp(mu theta) - 1| = %.3g over %d cycles, slip %.4g mm\n",
                wrap * 180.0 / std::numbers::pi, worst, samples, sim.belts().slipring_slip(0));
  }
}

TEST(SeatbeltSlipring, HighFrictionBarelySlides) {
  // With mu = 5 at 180 deg (H = 6.6e6) the belt hardly slides: strand 1 takes
  // T_out / H, strand 2 is a belt held at the ring and stretched by the pull.
  RingRig r = ring_rig(std::numbers::pi, 5.0, 0.1, 4, 10.0);
  r.m.control.end_time = 10.0;
  Simulation sim(r.m);
  while (!sim.finished()) sim.step();
  const double u = 0.1 * (10.0 - 2.5);  // the pulled end's travel with the 5 ms ramp
  EXPECT_LT(sim.belts().slipring_slip(0), 1e-6);
  EXPECT_LT(force(sim, r.anchor_el), 1e-6 * force(sim, r.pulled_el) + 1e-12);
  EXPECT_NEAR(force(sim, r.pulled_el), kS * u / 40.0, 0.01 * kS * u / 40.0);  // 1 %: the ramp's residual ripple
}

/// Elements passing the ring: the belt of ring_rig's layout at a wrap angle,
/// strand 1 (n1 elements) no longer anchored but held taut by a force F1 at
/// its far end, strand 2 (n2 elements) pulled out at v for far longer than one
/// element: LMIN 0.2 h, so a strand-1 element reaches LMIN after 0.8 h of flow
/// and passes to strand 2, and so on.
struct PassRig {
  Model m;
  int loaded_el = -1, pulled_el = -1;
};
PassRig pass_rig(double wrap, double mu, double v, int n1, int n2, double h, double F1) {
  PassRig r;
  Model& m = r.m;
  m.files = {"<test>"};
  const int part = test::add_belt_part(m, kMpul, {0.0, 1.0}, {0.0, kS}, {}, {}, 0.2 * h);
  const int ring = test::add_node(m, 0, 0, 0);
  test::hold(m, ring);
  const double phi = std::numbers::pi - wrap, d2[3] = {std::cos(phi), std::sin(phi), 0.0};
  std::vector<int> s1{ring}, s2{ring};
  for (int i = 1; i <= n1; ++i) s1.push_back(test::add_node(m, i * h, 0, 0));
  for (int i = 1; i <= n2; ++i) s2.push_back(test::add_node(m, i * h * d2[0], i * h * d2[1], 0));
  int ring_el1 = -1, ring_el2 = -1;
  for (int i = n1; i >= 1; --i) {
    const int e = test::add_belt(m, part, s1[i], s1[i - 1]);
    if (i == n1) r.loaded_el = e;
    if (i == 1) ring_el1 = e;
  }
  for (int i = 1; i <= n2; ++i) {
    const int e = test::add_belt(m, part, s2[i - 1], s2[i]);
    if (i == 1) ring_el2 = e;
    if (i == n2) r.pulled_el = e;
  }
  for (int i = 1; i <= n1; ++i) m.spcs.push_back({s1[i], kDofZ, {}});
  for (int i = 1; i < n2; ++i) m.spcs.push_back({s2[i], kDofZ, {}});
  // F1 along +x on strand 1's end, ramped with the pull over 5 ms.
  m.nodal_loads.push_back({s1[n1], 1, test::add_curve(m, {0.0, 5.0, 1e6}, {0.0, F1, F1}), 1.0, {}});
  pull_along(m, s2[n2], d2, v);
  add_ring(m, ring_el1, ring_el2, ring, mu);
  return r;
}

TEST(SeatbeltSlipring, ElementsPassThroughTheRing) {
  // 75 mm pulled through at 0.5 mm/ms (v / c = 1.6e-4) with 10 mm elements,
  // 1 kN on strand 1: without element passing the flow would stop after 8 mm,
  // when strand 1's ring element reaches LMIN.
  constexpr double mu = 0.3, v = 0.5, h = 10.0, F1 = 1.0, pull = 75.0;
  for (const double wrap : {std::numbers::pi, 0.5 * std::numbers::pi}) {
    PassRig r = pass_rig(wrap, mu, v, 12, 4, h, F1);
    r.m.control.end_time = 2.5 + pull / v;  // the 5 ms ramp loses 2.5 ms of travel
    Simulation sim(r.m);
    const auto total_l0 = [&]() {
      double l = 0.0;
      for (int e = 0; e < static_cast<int>(r.m.belts.elements.size()); ++e) {
        const auto [b, k] = belt_element(sim, e);
        l += b->unstretched(k);
      }
      return l;
    };
    const double l0_start = total_l0(), H = std::exp(mu * wrap);
    double worst = 0.0;
    while (!sim.finished()) {
      sim.step();
      if (sim.time() < 15.0) continue;  // past the ramp and its start-up waves
      worst = std::max(worst, std::abs(force(sim, r.pulled_el) / force(sim, r.loaded_el) / H - 1.0));
    }
    const int passes = sim.belts().slipring_passes(0);
    const double slip = sim.belts().slipring_slip(0);
    std::printf("[ belts ] passing, wrap %.0f deg: slip %.4g mm, %d elements passed, max |T_out/T_in / exp(mu theta) "
                "- 1| = %.3g, total l0 %.12g -> %.12g\n",
                wrap * 180.0 / std::numbers::pi, slip, passes, worst, l0_start, total_l0());
    // Strand 2 (40 mm of belt at strain eps2 = H F1 / S) takes the pull: slip (unstretched) =
    // (pull - 40 eps2) / (1 + eps2). 0.2 mm: the ripple of the start-up wave (~1 % of the strain).
    const double eps2 = H * F1 / kS;
    EXPECT_NEAR(slip, (pull - 40.0 * eps2) / (1.0 + eps2), 0.2);
    // Passes: the first after 0.8 h of flow (10 mm down to LMIN 2 mm), then one per h.
    EXPECT_EQ(passes, 1 + static_cast<int>((slip - 0.8 * h) / h));
    // 2 % as the capstan test: the ratio holds across the passes (measured 1.2 %: the start-up wave).
    EXPECT_LT(worst, 0.02);
    // Passing moves material between strands, it never makes or loses belt (round-off: 1e-12 relative).
    EXPECT_NEAR(total_l0(), l0_start, 1e-12 * l0_start);
    EXPECT_TRUE(sim.belts().notes().empty());
  }
}

/// A retractor node (held) at the origin, one belt element to node 1, then n
/// elements along x to the pulled end.
struct RetractorRig {
  Model m;
  int end_node = -1;
  int first_el = -1, last_el = -1;
};
RetractorRig retractor_rig(double v, int n, double h, std::vector<double> px, std::vector<double> py, double ramp) {
  RetractorRig r;
  Model& m = r.m;
  m.files = {"<test>"};
  const int part = test::add_belt_part(m, kMpul, {0.0, 1.0}, {0.0, kS}, {}, {}, 1.0);
  const int rnode = test::add_node(m, 0, 0, 0);
  test::hold(m, rnode);
  int prev = rnode;
  for (int i = 1; i <= n; ++i) {
    const int node = test::add_node(m, i * h, 0, 0);
    const int e = test::add_belt(m, part, prev, node);
    if (i == 1) r.first_el = e;
    r.last_el = e;
    if (i < n) m.spcs.push_back({node, kDofY | kDofZ, {}});
    prev = node;
  }
  r.end_node = prev;
  if (v != 0.0) test::pull(m, prev, 1, v, ramp);
  BeltRetractor rt;
  rt.id = 1, rt.node = rnode, rt.element = r.first_el;
  rt.load_curve = test::add_curve(m, std::move(px), std::move(py));
  m.belts.retractors.push_back(rt);
  return r;
}

constexpr double kF0 = 0.005;  // 5 N: an unlocked retractor's rewind force

// The pay-out curve: 0 mm-0 N, 13 mm-13 N, 54 mm-50 N, 55 mm-1050 N (kN here).
const std::vector<double> kPx = {0.0, 13.0, 54.0, 55.0}, kPy = {0.0, 0.013, 0.050, 1.050};

double lerp(const std::vector<double>& x, const std::vector<double>& y, double t) {
  if (t <= x.front()) return y.front();
  std::size_t i = 1;
  while (i + 1 < x.size() && x[i] <= t) ++i;
  return y[i - 1] + (y[i] - y[i - 1]) * (t - x[i - 1]) / (x[i] - x[i - 1]);
}

TEST(SeatbeltRetractor, QuasiStaticPullFollowsTheLoadingCurve) {
  // Locked from the start (no sensor). The pull-out is measured from the
  // geometry: end displacement minus the belt's stretch T (L0 + p) / S.
  constexpr double v = 0.1, h = 10.0;
  constexpr int n = 10;
  RetractorRig r = retractor_rig(v, n, h, kPx, kPy, 5.0);
  r.m.control.end_time = 56.0 / v;  // to 56 mm of pull-out: into the steep branch
  Simulation sim(r.m);
  const double L0 = n * h;
  double worst = 0.0;
  int samples = 0;
  std::vector<double> seen;
  while (!sim.finished()) {
    sim.step();
    const double u = sim.coordinates()[3 * r.end_node] - L0;
    const double T = force(sim, r.first_el);
    if (T < 0.002) continue;  // below 2 N: the start-up ramp (velocity ramped over 5 ms)
    // belt stretch: T / S per unit unstretched length; unstretched length L0 + p
    const double p = (u - T * L0 / kS) / (1.0 + T / kS);
    const double expected = lerp(kPx, kPy, p);
    worst = std::max(worst, std::abs(T - expected) / expected);
    ++samples;
    for (double mark : {13.0, 30.0, 54.0, 55.0}) 
      if (std::abs(p - mark) < 0.01 * v) seen.push_back(T);
  }
  EXPECT_GT(samples, 1000);
  // 2 %: quasi-static, v / c = 3e-5; the largest departure is the belt's own inertia
  // where the curve stiffens at 54 mm (0.9 -> 1000 N/mm): the moving belt (1e-4 kg)
  // is stopped by the spool and belt in series (0.5 kN/mm), an overshoot of about
  // v sqrt(k m) = 0.7 N on 50 N (1.4 %; 6 % at v = 0.5 mm/ms, measured).
  EXPECT_LT(worst, 0.02);
  EXPECT_GE(seen.size(), 4u);
  std::printf("[ belts ] retractor: max |T - LLCID(p)| / LLCID(p) = %.3g over %d cycles; final T %.4g kN, pull-out %.4g mm\n",
              worst, samples, force(sim, r.first_el), sim.belts().retractor_pullout(0));
}

TEST(SeatbeltRetractor, LocksWhenItsSensorFiresAfterTdelAndPull) {
  // Unlocked the spool pays out at the curve's first point (F0 = 5 N: a rewind spring;
  // with 0 N the paid-out belt would go slack behind its own momentum); a time sensor
  // fires at 5 ms, TDEL 1 ms, then PULL 2 mm of pull-out: with the end pulled at
  // v = 1 after a 1 ms ramp (pull-out t - 0.5) the count starts at 5.5 mm, and
  // the retractor locks at 7.5 mm, t = 8 ms.
  constexpr double v = 1.0, h = 10.0;
  RetractorRig r = retractor_rig(v, 4, h, {0.0, 10.0}, {kF0, kF0 + 1.0}, 1.0);
  BeltSensor s;
  s.id = 1, s.type = BeltSensor::Type::time, s.time = 5.0;
  r.m.belts.sensors.push_back(s);
  r.m.belts.retractors[0].sensors = {0};
  r.m.belts.retractors[0].tdel = 1.0, r.m.belts.retractors[0].pull = 2.0;
  r.m.control.end_time = 12.0;
  Simulation sim(r.m);
  double worst_unlocked = 0.0;
  while (!sim.finished()) {
    sim.step();
    if (sim.time() < 7.9) worst_unlocked = std::max(worst_unlocked, std::abs(force(sim, r.first_el) - kF0));
  }
  EXPECT_TRUE(sim.belts().sensor_fired(0));
  EXPECT_NEAR(sim.belts().sensor_fire_time(0), 5.0, 2.0 * sim.next_dt());
  EXPECT_TRUE(sim.belts().retractor_locked(0));
  // 0.01 ms: a step is 3e-3 ms; the belt's stretch from accelerating its own 4e-4 kg is 1e-6 mm.
  EXPECT_NEAR(sim.belts().retractor_lock_time(0), 8.0, 0.01);
  EXPECT_LT(worst_unlocked, 1e-9 * kF0);  // the unlocked spool holds the first element at the curve's first point
  // After locking the force follows the curve: F0 + 0.1 kN/mm times the pull-out since locking
  // (the lock point lies within v dt = 3e-3 mm of 7.5 mm less the belt's stretch at F0, 2e-3 mm).
  const double p = sim.belts().retractor_pullout(0) - 7.5;
  EXPECT_NEAR(force(sim, r.first_el), kF0 + 0.1 * p, 0.01 * 0.1 * p);  // 1 %: that lock-point uncertainty
  EXPECT_GT(p, 3.7);  // 4 mm of travel less the belt's stretch, T / S = 0.4 % of about 48 mm
}

TEST(SeatbeltPretensioner, PullsInItsLengthByItsTime) {
  // A 1 kg mass on a 100 mm belt (4 elements: the first, 25 mm, takes the
  // pull-in, as elements are not passed into the retractor) from a retractor; a
  // pyrotechnic pretensioner fired at t = 2 ms by a time sensor (+ TIME 1 ms)
  // pulls in 20 mm in 5 ms.
  constexpr double h = 25.0;
  RetractorRig r = retractor_rig(0.0, 4, h, {0.0, 1.0}, {0.0, 1.0}, 0.0);
  Model& m = r.m;
  m.nodal_masses.push_back({1, r.end_node, 1.0, {}});
  m.spcs.push_back({r.end_node, kDofY | kDofZ, {}});
  BeltSensor s;
  s.id = 1, s.type = BeltSensor::Type::time, s.time = 2.0;
  m.belts.sensors.push_back(s);
  m.belts.retractors[0].sensors = {0};
  m.belts.retractors[0].load_curve = test::add_curve(m, {0.0, 1.0}, {0.0, 10.0});
  BeltPretensioner p;
  p.id = 1, p.type = BeltPretensioner::Type::pull_in, p.sensors = {0}, p.retractor = 0, p.time = 1.0;
  p.curve = test::add_curve(m, {0.0, 5.0}, {0.0, 20.0});
  m.belts.pretensioners.push_back(p);
  m.control.end_time = 8.5;
  Simulation sim(m);
  const double dt0 = sim.next_dt();  // the step while the first element is 25 mm long
  double pull_at_8 = 0.0;
  while (!sim.finished()) {
    sim.step();
    if (sim.belts().pretensioner_state(0) == 2 && pull_at_8 == 0.0) {
      pull_at_8 = -sim.belts().retractor_pullout(0);
      // done by its end time: fired at the sensor's 2 ms + TIME 1 ms (a step late at most), stroke 5 ms
      EXPECT_NEAR(sim.time(), 8.0, 2.0 * dt0);
    }
  }
  EXPECT_NEAR(sim.belts().pretensioner_fire_time(0), 3.0, dt0);
  EXPECT_NEAR(pull_at_8, 20.0, 1e-9);
  EXPECT_NEAR(-sim.belts().retractor_pullout(0), 20.0, 1e-9);  // locked afterwards: no reel-in or pay-out at 0 N
  // The mass moved toward the retractor by the pull-in less the belt's stretch T l0 / S
  // (a physical check through the belt and the mass's dynamics).
  const double T = force(sim, r.last_el);
  const double u = 100.0 - sim.coordinates()[3 * r.end_node];
  EXPECT_GT(u, 0.0);
  const double stretch_total = [&] {
    double s_sum = 0.0;
    for (int e = 0; e < 4; ++e) {
      const auto [b, k] = belt_element(sim, e);
      s_sum += b->current_length(k) - b->unstretched(k);
    }
    return s_sum;
  }();
  // consistency of geometry and unstretched lengths (not an independent figure): the mass
  // moved by the pull-in less the belt's stretch (it may overshoot: then the belt is slack)
  EXPECT_NEAR(u, 20.0 - stretch_total, 1e-6);
  EXPECT_GT(u, 15.0);
  std::printf("[ belts ] pretensioner: pulled in %.6g mm by t = 8 ms, mass moved %.6g mm, belt force %.4g kN\n",
              pull_at_8, u, T);
}


// /sbtout in history.h5 (glstat interval): the locking rig with one element (both nodes driven:
// no belt dynamics) run through run_simulation. Before the lock (8 ms) the unlocked spool pays out
// the end's travel u = t - 0.5 (1 ms ramp) at F0: the element is stretched by F0 / S, so the
// pull-out is (10 + u) / (1 + F0 / S) - 10; after it the force is F0 + 0.1 kN/mm of pull-out.
TEST(SeatbeltRetractor, SbtoutHistoryRows) {
  RetractorRig r = retractor_rig(1.0, 1, 10.0, {0.0, 10.0}, {kF0, kF0 + 1.0}, 1.0);
  BeltSensor s;
  s.id = 1, s.type = BeltSensor::Type::time, s.time = 5.0;
  r.m.belts.sensors.push_back(s);
  r.m.belts.retractors[0].sensors = {0};
  r.m.belts.retractors[0].tdel = 1.0, r.m.belts.retractors[0].pull = 2.0;
  r.m.belts.retractors[0].id = 7;
  r.m.control.end_time = 12.0;
  r.m.output.glstat_dt = 0.5;
  hid_t f = test::run_and_open_history(r.m, "belts_sbtout");
  ASSERT_GE(f, 0);
  auto read_ds = [&](const char* name) { return test::read_dataset<double>(f, name); };
  const auto t = read_ds("/sbtout/time"), ids = read_ds("/sbtout/belt_ids"), F = read_ds("/sbtout/belt_force"),
             L = read_ds("/sbtout/belt_length"), rids = read_ds("/sbtout/retractor_ids"),
             p = read_ds("/sbtout/retractor_pullout"), rf = read_ds("/sbtout/retractor_force");
  const bool rings = H5Lexists(f, "/sbtout/slipring_ids", H5P_DEFAULT) > 0;
  H5Fclose(f);
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(ids[0], 1.0);
  ASSERT_GE(t.size(), 20u);
  ASSERT_EQ(F.size(), t.size());
  ASSERT_EQ(L.size(), t.size());
  ASSERT_EQ(rids.size(), 1u);
  EXPECT_EQ(rids[0], 7.0);
  ASSERT_EQ(p.size(), t.size());
  ASSERT_EQ(rf.size(), t.size());
  EXPECT_FALSE(rings);  // no sliprings: no slipring datasets
  const double eps0 = kF0 / kS;
  int unlocked = 0, locked = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double u = t[k] - 0.5;
    if (t[k] >= 1.0 && t[k] <= 7.9) {
      // 1e-5 mm: the solver's integration of the prescribed ramp differs from u by up to a dt^2
      // (1 mm/ms^2 (3e-3 ms)^2 = 1e-5 mm; 3e-8 measured)
      EXPECT_NEAR(p[k], (10.0 + u) / (1.0 + eps0) - 10.0, 1e-5) << t[k];
      EXPECT_NEAR(F[k], kF0, 1e-12) << t[k];
      ++unlocked;
    }
    if (t[k] >= 8.1) {  // locked near p = 7.5 (within v dt): F = F0 + 0.1 (p - p_lock)
      EXPECT_NEAR(rf[k], kF0 + 0.1 * (p[k] - 7.5), 0.1 * 2.0 * 3e-3) << t[k];
      ++locked;
    }
    EXPECT_NEAR(L[k], 10.0 + (t[k] < 1.0 ? 0.5 * t[k] * t[k] : u), 1e-5) << t[k];  // the driven end (same bound)
    EXPECT_EQ(F[k], rf[k]) << t[k];
  }
  EXPECT_GT(unlocked, 10);
  EXPECT_GT(locked, 5);
}

TEST(SeatbeltRetractor, DistanceSensorLocksIt) {
  // Type 4 sensor: retractor node to the pulled end beyond DMX = 45 mm: the end starts at 40 mm and
  // travels t - 0.5 after its 1 ms ramp, so the sensor fires at 5.5 ms; TDEL = PULL = 0: locked then.
  RetractorRig r = retractor_rig(1.0, 4, 10.0, {0.0, 10.0}, {kF0, kF0 + 1.0}, 1.0);
  BeltSensor s;
  s.id = 1, s.type = BeltSensor::Type::distance, s.node1 = 0, s.node2 = r.end_node, s.dmx = 45.0;
  r.m.belts.sensors.push_back(s);
  r.m.belts.retractors[0].sensors = {0};
  r.m.control.end_time = 7.0;
  Simulation sim(r.m);
  while (!sim.finished()) sim.step();
  EXPECT_NEAR(sim.belts().sensor_fire_time(0), 5.5, 0.01);  // a step is 3e-3 ms
  EXPECT_NEAR(sim.belts().retractor_lock_time(0), 5.5, 0.01);
}

TEST(SeatbeltPretensioner, ForceVersusTimeHoldsTheBeltAtItsCurve) {
  // SBPRTY 4 on a belt whose far end is held: fired at 1 ms by a time sensor, the spool
  // holds the belt at F(t - 1) = 0.05 (t - 1) kN; the tension at the held end follows it.
  RetractorRig r = retractor_rig(0.0, 4, 10.0, {0.0, 10.0}, {0.0, 1.0}, 0.0);
  Model& m = r.m;
  test::hold(m, r.end_node);
  BeltSensor s;
  s.id = 1, s.type = BeltSensor::Type::time, s.time = 1.0;
  m.belts.sensors.push_back(s);
  m.belts.retractors[0].sensors = {0};
  BeltPretensioner p;
  p.id = 1, p.type = BeltPretensioner::Type::force, p.sensors = {0}, p.retractor = 0;
  p.curve = test::add_curve(m, {0.0, 10.0}, {0.0, 0.5});
  m.belts.pretensioners.push_back(p);
  m.control.end_time = 10.0;
  Simulation sim(m);
  double worst = 0.0;
  while (!sim.finished()) {
    sim.step();
    if (sim.time() < 3.0) continue;  // past the start of the ramp (its kink rings the belt)
    const double F = 0.05 * (sim.time() - 1.0);
    worst = std::max(worst, std::abs(force(sim, r.last_el) / F - 1.0));
  }
  // 1 %: the ramp's start rings the undamped belt with about dF/dt times the belt's transit
  // time, 0.05 kN/ms x 0.013 ms = 6e-4 kN, 0.6 % of F at 3 ms (0.5 % measured)
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(sim.belts().retractor_pullout(0), -0.1);  // it pulled belt in to build the force
  std::printf("[ belts ] force pretensioner: max |T / F(t) - 1| = %.3g\n", worst);
}


/// A retractor on a 40 mm belt (4 elements of 10 mm) whose far end is held until
/// `release` and then pulled out at `v_out`; a pretensioner of `type` fired at
/// t = 0 (no sensor) with `curve` and its limits.
struct PretensionRun {
  double pulled, tension_end, lock_time, pullout;
  int state;
};
RetractorRig limited_rig(BeltPretensioner::Type type, std::vector<double> cx, std::vector<double> cy, double lmtfrc,
                         double lmtpin, double release, double v_out) {
  // A stiff locked retractor (100 kN/mm): after the stroke it pays out ~0.01 mm at these forces.
  RetractorRig r = retractor_rig(0.0, 4, 10.0, {0.0, 1.0}, {0.0, 100.0}, 0.0);
  Model& m = r.m;
  m.spcs.push_back({r.end_node, kDofY | kDofZ, {}});
  PrescribedMotion pm;  // held (v = 0) until `release`, then v_out along x
  pm.node = r.end_node, pm.dof = 1;
  pm.curve_index = test::add_curve(m, {0.0, release, release + 5.0, 1e6}, {0.0, 0.0, v_out, v_out});
  m.prescribed.push_back(pm);
  BeltSensor s;
  s.id = 1, s.type = BeltSensor::Type::time, s.time = 0.0;
  m.belts.sensors.push_back(s);
  m.belts.retractors[0].sensors = {0};
  BeltPretensioner p;
  p.id = 1, p.type = type, p.sensors = {0}, p.retractor = 0, p.lmtfrc = lmtfrc, p.lmtpin = lmtpin;
  p.curve = test::add_curve(m, std::move(cx), std::move(cy));
  m.belts.pretensioners.push_back(p);
  return r;
}

TEST(SeatbeltPretensioner, Type5StopsAtItsForceLimitThenLimitsTheLoad) {
  // SBPRTY 5: 20 mm of pull-in over 50 ms against a held belt (40 mm, S = 100 kN) with
  // LMTFRC 2 kN: the spool stops where the tension reaches 2 kN, p = 40 F / (S + F) =
  // 0.784 mm (sum of l0 = 40 - p, the length 40); locked afterwards with the 2 kN cap, the
  // belt pulled out from 55 ms (11 mm by 85 ms with the 5 ms ramp) pays out at 2 kN.
  constexpr double F = 2.0;
  RetractorRig r = limited_rig(BeltPretensioner::Type::pull_in_limited, {0.0, 50.0}, {0.0, 20.0}, F, 0.0, 55.0, 0.4);
  r.m.control.end_time = 85.0;
  Simulation sim(r.m);
  double pulled_50 = 0.0, tension_50 = 0.0, spool = 0.0, mean = 0.0;
  int n = 0;
  while (!sim.finished()) {
    sim.step();
    if (pulled_50 == 0.0 && sim.belts().pretensioner_state(0) == 2)
      pulled_50 = -sim.belts().retractor_pullout(0), tension_50 = force(sim, r.last_el);
    if (sim.time() > 62.0) {  // paying out: the spool at its cap, the belt's far end on average
      spool = std::max(spool, std::abs(force(sim, r.first_el) / F - 1.0));
      mean += force(sim, r.last_el), ++n;
    }
  }
  mean /= n;
  const double paid = sim.belts().retractor_pullout(0) + pulled_50;
  std::printf("[ belts ] type 5: pulled %.5g mm (closed form %.5g), tension %.5g kN; paying out: spool |T/F - 1| %.3g, "
              "mean far-end tension %.5g kN, paid out %.4g mm\n",
              pulled_50, 40.0 * F / (kS + F), tension_50, spool, mean, paid);
  // 0.5 %: the pull-in at 0.4 mm/ms rings the belt by S v / c = 0.013 kN (0.6 % of F), mostly
  // in the other elements; the spool itself meets F exactly each cycle.
  EXPECT_NEAR(pulled_50, 40.0 * F / (kS + F), 0.005 * 40.0 * F / (kS + F));
  EXPECT_NEAR(tension_50, F, 0.01 * F);
  // Paying out at the cap: the spool's element at F to the bisection's precision (1e-9); the
  // undamped belt between a constant-force spool and the moving end rings by +-5 % (the lock's
  // 0.02 mm step and the pull's start), so its mean over 23 ms: 1 %.
  EXPECT_LT(spool, 1e-9);
  EXPECT_NEAR(mean, F, 0.01 * F);
  // The 11 mm pulled out went through the spool as belt at strain F / S: 11 / (1 + F / S)
  // (0.1 mm: the ringing's +-5 % of the belt's 1 mm stretch).
  EXPECT_NEAR(paid, 11.0 / (1.0 + F / kS), 0.1);
}

TEST(SeatbeltPretensioner, Type4ForceCurveCappedByLmtfrcThenLimitsTheLoad) {
  // SBPRTY 4 with LMTFRC (LS-DYNA: "optional limiting force for retractor types 4 through 8"):
  // the force curve 0.1 t kN over 50 ms against the held belt; the spool holds the belt at
  // min(F(t), LMTFRC = 2 kN), so the tension follows the curve to 20 ms and stays at 2 kN; after
  // the curve's end the locked retractor pays out at 2 kN when the belt is pulled from 55 ms.
  constexpr double F = 2.0;
  RetractorRig r = limited_rig(BeltPretensioner::Type::force, {0.0, 50.0}, {0.0, 5.0}, F, 0.0, 55.0, 0.4);
  r.m.control.end_time = 85.0;
  Simulation sim(r.m);
  double ramp = 0.0, capped = 0.0, spool = 0.0, mean = 0.0;
  int n = 0;
  while (!sim.finished()) {
    sim.step();
    const double t = sim.time(), T = force(sim, r.last_el);
    if (t > 5.0 && t < 18.0) ramp = std::max(ramp, std::abs(T / (0.1 * t) - 1.0));  // on the curve
    if (t > 25.0 && t < 50.0) capped = std::max(capped, std::abs(T / F - 1.0));     // at the cap
    if (t > 62.0) spool = std::max(spool, std::abs(force(sim, r.first_el) / F - 1.0)), mean += T, ++n;
  }
  mean /= n;
  std::printf("[ belts ] type 4 with LMTFRC: max |T/F(t) - 1| %.3g on the curve, %.3g at the cap; paying out: spool "
              "%.3g, mean far-end tension %.5g kN\n",
              ramp, capped, spool, mean);
  // 1 %: the ramp rings the undamped belt by dF/dt times its transit time (0.1 kN/ms x 0.013 ms,
  // 0.3 % of F at 5 ms), the cap's kink by the same; paying out as for type 5 (1e-9 at the spool,
  // the far end's mean to 1 %).
  EXPECT_LT(ramp, 0.01);
  EXPECT_LT(capped, 0.01);
  EXPECT_LT(spool, 1e-9);
  EXPECT_NEAR(mean, F, 0.01 * F);
}

TEST(SeatbeltPretensioner, Type8PullsInItsEnergy) {
  // SBPRTY 8: E(t) = 0.05 kN mm (0.05 J) over 50 ms against the held 40 mm belt: the
  // work of the tension T(p) = S p / (40 - p) is W(p) = S (40 ln(40 / (40 - p)) - p).
  constexpr double E = 0.05;
  RetractorRig r = limited_rig(BeltPretensioner::Type::energy, {0.0, 50.0}, {0.0, E}, 0.0, 0.0, 1e6, 0.0);
  r.m.control.end_time = 52.0;
  Simulation sim(r.m);
  double p = 0.0, T = 0.0;  // at the end of the stroke
  while (!sim.finished()) {
    sim.step();
    if (p == 0.0 && sim.belts().pretensioner_state(0) == 2) p = -sim.belts().retractor_pullout(0), T = force(sim, r.last_el);
  }
  const auto W = [](double p) { return kS * (40.0 * std::log(40.0 / (40.0 - p)) - p); };
  double lo = 0.0, hi = 10.0;  // W(p) = E by bisection
  for (int i = 0; i < 100; ++i) (W(0.5 * (lo + hi)) < E ? lo : hi) = 0.5 * (lo + hi);
  std::printf("[ belts ] type 8: pulled %.6g mm, closed form %.6g; tension %.5g kN vs %.5g\n", p, lo, T,
              kS * lo / (40.0 - lo));
  // 0.5 %: the spool's trapezoidal work per cycle is exact to second order in the step's
  // pull-in (~1e-5 mm); the belt's ringing moves the tension it works against by < 0.5 %.
  EXPECT_NEAR(p, lo, 0.005 * lo);
  EXPECT_NEAR(T, kS * lo / (40.0 - lo), 0.01 * kS * lo / (40.0 - lo));  // 1 %: the same ringing
}

TEST(SeatbeltPretensioner, LmtpinEndsThePullIn) {
  // SBPRTY 1 with 20 mm over 10 ms and LMTPIN 8 mm on a free belt end: it stops at 8 mm
  // (at 4 ms) and the retractor locks there.
  RetractorRig r = limited_rig(BeltPretensioner::Type::pull_in, {0.0, 10.0}, {0.0, 20.0}, 0.0, 8.0, 0.0, 0.0);
  r.m.prescribed.clear();  // the far end is free
  r.m.control.end_time = 12.0;
  Simulation sim(r.m);
  double done_at = -1.0;
  while (!sim.finished()) {
    sim.step();
    if (done_at < 0.0 && sim.belts().pretensioner_state(0) == 2) done_at = sim.time();
  }
  EXPECT_NEAR(-sim.belts().retractor_pullout(0), 8.0, 1e-9);  // exact: the stroke is clamped at LMTPIN
  EXPECT_NEAR(done_at, 4.0, 0.01);                              // 8 mm of the 2 mm/ms curve (a step late at most)
  EXPECT_TRUE(sim.belts().retractor_locked(0));
}

/// LFED rig: an unlocked retractor (rewind force F0 = 1 kN; its sensor never fires) at the held
/// node R, the belt R - 10 - 20 - 30 mm (3 elements), and (stored) 5 zero-length elements chained
/// from R, all their nodes at R; LFED 10 mm, LMIN 1 mm. The belt starts at F0 (its unstretched
/// lengths h / (1 + F0 / S)); the far end is pulled out 40 mm at 0.5 mm/ms and then back 30 mm.
struct LfedRig {
  Model m;
  int last = -1;
  std::vector<int> stored_nodes;
};
LfedRig lfed_rig(double F0) {
  constexpr double h = 10.0;
  LfedRig r;
  Model& m = r.m;
  m.files = {"<test>"};
  const int part = test::add_belt_part(m, kMpul, {0.0, 1.0}, {0.0, kS}, {}, {}, 1.0);
  const int R = test::add_node(m, 0, 0, 0);
  test::hold(m, R);
  int prev = R, first = -1;
  const double eps0 = F0 / kS;  // pre-tensioned at F0 (a negative slack): the spool starts in equilibrium
  for (int i = 1; i <= 3; ++i) {
    const int node = test::add_node(m, i * h, 0, 0);
    const int e = test::add_belt(m, part, prev, node, -h * eps0 / (1.0 + eps0));
    if (i == 1) first = e;
    r.last = e;
    m.spcs.push_back({node, kDofY | kDofZ, {}});
    prev = node;
  }
  const int end = prev;
  BeltRetractor rt;
  prev = R;
  for (int i = 0; i < 5; ++i) {
    const int node = test::add_node(m, 0, 0, 0);
    rt.stored.push_back(test::add_belt(m, part, prev, node));  // the chain, as the reader resolves it
    m.spcs.push_back({node, kDofY | kDofZ, {}});
    r.stored_nodes.push_back(node);
    prev = node;
  }
  PrescribedMotion pm;  // 0.5 mm/ms out (ramped over 2 ms) until 81 ms, back at 0.5 mm/ms from 83 ms
  pm.node = end, pm.dof = 1;
  pm.curve_index = test::add_curve(m, {0.0, 2.0, 81.0, 83.0, 1e6}, {0.0, 0.5, 0.5, -0.5, -0.5});
  m.prescribed.push_back(pm);
  BeltSensor sn;
  sn.id = 1, sn.type = BeltSensor::Type::time, sn.time = 1e9;
  m.belts.sensors.push_back(sn);
  rt.id = 1, rt.node = R, rt.element = first, rt.sensors = {0}, rt.lfed = 10.0;
  rt.load_curve = test::add_curve(m, {0.0, 1.0}, {F0, F0 + 1.0});
  m.belts.retractors.push_back(rt);
  m.control.end_time = 142.0;  // out until 82 ms, then 30 mm back (0.5 mm/ms over 60 ms after the turn)
  return r;
}

TEST(SeatbeltRetractor, LfedFeedsItsStoredElementsAndWindsThemBack) {
  // The spool feeds an element whenever its element reaches LFED + LMIN (at 1, 11, 21, 31 mm of
  // pull-out: 4; the fifth is the belt's end on the spool) and winds them back at LMIN.
  constexpr double F0 = 1.0;
  LfedRig r = lfed_rig(F0);
  Simulation sim(r.m);
  const auto active_l0 = [&]() {
    double l = 0.0;
    for (int e = 0; e < static_cast<int>(r.m.belts.elements.size()); ++e) {
      const auto [b, k] = belt_element(sim, e);
      if (!b->stored(k)) l += b->unstretched(k);
    }
    return l;
  };
  double p_out = 0.0, l0_out = 0.0, ring_before = 0.0, ring_after = 0.0;
  int fed_out = -1;
  bool ordered = true;
  while (!sim.finished()) {
    sim.step();
    // The far element's ringing about F0 before the first feed (the pull's start) and while
    // paying out with feeds.
    const double q = std::abs(force(sim, r.last) / F0 - 1.0);
    if (sim.time() > 0.5 && sim.belts().retractor_fed(0) == 0) ring_before = std::max(ring_before, q);
    if (sim.time() > 10.0 && sim.time() < 80.0) ring_after = std::max(ring_after, q);
    if (fed_out < 0 && sim.time() >= 82.0) {
      p_out = sim.belts().retractor_pullout(0), fed_out = sim.belts().retractor_fed(0), l0_out = active_l0();
      // Fed nodes lie on the belt in the order they came out, the first fed farthest from R.
      for (int i = 1; i < fed_out; ++i)
        ordered = ordered && sim.coordinates()[3 * r.stored_nodes[i - 1]] > sim.coordinates()[3 * r.stored_nodes[i]];
    }
  }
  const double p_back = sim.belts().retractor_pullout(0);
  const int fed_back = sim.belts().retractor_fed(0);
  std::printf("[ belts ] LFED: out: pull-out %.5g mm, %d fed, active l0 %.9g (l0 at 0 + p = %.9g); back: pull-out %.5g mm, "
              "%d fed, active l0 %.9g; far-end ringing max |T/F0 - 1| %.3g before the first feed, %.3g while feeding\n",
              p_out, fed_out, l0_out, 30.0 / (1.0 + F0 / kS) + p_out, p_back, fed_back, active_l0(), ring_before, ring_after);
  // 40.25 mm of travel by 82 ms (the 2 ms ramps: 0.5 x 80 + 0.25) as belt at F0 / S (0.05: the ringing).
  EXPECT_NEAR(p_out, 40.25 / (1.0 + F0 / kS), 0.05);
  EXPECT_EQ(fed_out, 4);          // at 1, 11, 21, 31 mm; the fifth stays on the spool
  EXPECT_TRUE(ordered);
  // Feeding and winding move belt between the spool and the strand, never make or lose any (round-off).
  const double l0_start = 30.0 / (1.0 + F0 / kS);
  EXPECT_NEAR(l0_out, l0_start + p_out, 1e-9);
  EXPECT_NEAR(active_l0(), l0_start + p_back, 1e-9);
  // Each fed element takes the strain of the element it leaves and its node the strand's velocity:
  // the feeds add at most 0.1 % of F0 to the pull's own ringing (measured 1.4e-4 against 9.9e-5).
  EXPECT_LT(ring_after, ring_before + 1e-3);
  // Back at 10 mm of pull-out: the strand holds 20 + 10 fed + the spool's element in [LMIN, LFED + LMIN].
  EXPECT_NEAR(p_back, 10.5 / (1.0 + F0 / kS), 0.05);  // 40.25 - 0.25 - 0.5 x 59 mm of travel by 142 ms
  EXPECT_EQ(fed_back, 1);
  for (int i = fed_back; i < 5; ++i) EXPECT_EQ(sim.coordinates()[3 * r.stored_nodes[i]], 0.0) << i;  // back on the spool
}

TEST(SeatbeltRetractor, AccelerationSensorLocksIt) {
  // Type 1 sensor on a free 1 kg node loaded with 2 kN along y from t = 1 ms (a = 2 mm/ms^2):
  // ACC 1.5 held for ATIME 0.5 ms fires at 1.5 ms; TDEL = PULL = 0: the retractor locks then.
  // Below ACC (a curve load of 1 kN: 1 mm/ms^2) it never fires.
  for (const double load : {2.0, 1.0}) {
    RetractorRig r = retractor_rig(0.0, 2, 10.0, {0.0, 10.0}, {kF0, kF0 + 1.0}, 0.0);
    Model& m = r.m;
    m.spcs.push_back({r.end_node, kDofX | kDofY | kDofZ, {}});
    const int mass = test::add_node(m, 0, 50, 0);
    m.nodal_masses.push_back({1, mass, 1.0, {}});
    NodalLoad nl;
    nl.node = mass, nl.dof = 2, nl.curve_index = test::add_curve(m, {0.0, 1.0, 1.0, 1e6}, {0.0, 0.0, load, load});
    m.nodal_loads.push_back(nl);
    BeltSensor s;
    s.id = 1, s.type = BeltSensor::Type::acceleration, s.node = mass, s.dof = 2, s.acc = 1.5, s.atime = 0.5;
    m.belts.sensors.push_back(s);
    m.belts.retractors[0].sensors = {0};
    m.control.end_time = 3.0;
    Simulation sim(m);
    while (!sim.finished()) sim.step();
    if (load == 2.0) {
      ASSERT_TRUE(sim.belts().sensor_fired(0));
      // the acceleration is a^n of the step before (one step late at most); a step is 3e-3 ms
      EXPECT_NEAR(sim.belts().sensor_fire_time(0), 1.5, 0.01);
      EXPECT_NEAR(sim.belts().retractor_lock_time(0), 1.5, 0.01);
    } else {
      EXPECT_FALSE(sim.belts().sensor_fired(0));
      EXPECT_FALSE(sim.belts().retractor_locked(0));
    }
  }
}


TEST(SeatbeltSlipring, DirectAndLtimeLockTheRing) {
  // Pulling strand 2 makes the belt slide from 1 to 2: DIRECT 21 (only 2 -> 1) and LTIME 0 forbid it.
  for (int variant = 0; variant < 2; ++variant) {
    RingRig r = ring_rig(std::numbers::pi, 0.3, 0.1, 4, 10.0);
    if (variant == 0) r.m.belts.sliprings[0].direct = 21;
    else r.m.belts.sliprings[0].ltime = 0.0;
    r.m.control.end_time = 10.0;
    Simulation sim(r.m);
    while (!sim.finished()) sim.step();
    EXPECT_EQ(sim.belts().slipring_slip(0), 0.0) << variant;
    EXPECT_EQ(force(sim, r.anchor_el), 0.0) << variant;
  }
}

TEST(SeatbeltRetractor, LockedUnloadsAlongTheShiftedUnloadingCurve) {
  // One element, both nodes driven (no belt dynamics): the end goes out 30 mm and back to 5 mm.
  // Locked spool: LLCID 10 N/mm, ULCID 0.5 kN/mm shifted to meet LLCID at the largest pull-out.
  // The expected force solves S (l - l0) / l0 = G(p), l0 = 10 + p, by bisection written here.
  const double S = kS, L0 = 10.0;
  RetractorRig r = retractor_rig(0.0, 1, L0, {0.0, 100.0}, {0.0, 1.0}, 0.0);
  Model& m = r.m;
  m.belts.retractors[0].unload_curve = test::add_curve(m, {0.0, 1.0}, {0.0, 0.5});
  m.spcs.push_back({r.end_node, kDofY | kDofZ, {}});
  PrescribedMotion pm;
  pm.node = r.end_node, pm.dof = 1, pm.kind = PrescribedMotion::Kind::displacement;
  pm.curve_index = test::add_curve(m, {0.0, 30.0, 55.0}, {0.0, 30.0, 5.0});
  m.prescribed.push_back(pm);
  m.control.end_time = 55.0;
  Simulation sim(m);
  double p_max = 0.0, shift = 0.0;
  int loading = 0, unloading = 0, slack = 0;
  while (!sim.finished()) {
    sim.step();
    const double l = sim.coordinates()[3 * r.end_node];
    auto G = [&](double p) {
      if (p >= p_max) return 0.01 * p;
      return std::max(0.0, std::min(0.5 * (p - shift), 0.01 * p_max));
    };
    auto T = [&](double p) { return std::max(0.0, S * (l - (L0 + p)) / (L0 + p)); };
    // p in [floor, l - L0]: T decreasing, G non-decreasing
    double lo = shift, hi = std::max(l - L0, shift);
    if (T(lo) - G(lo) <= 0.0) hi = lo;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (T(mid) - G(mid) > 0.0 ? lo : hi) = mid;
    }
    const double p = hi;
    if (p > p_max) p_max = p, shift = p - 0.01 * p / 0.5;
    const double expected = T(p);
    (expected == 0.0 ? slack : p >= p_max ? loading : unloading)++;
    ASSERT_NEAR(force(sim, r.first_el), expected, 1e-9) << "t " << sim.time();
    ASSERT_NEAR(sim.belts().retractor_pullout(0), p, 1e-9) << "t " << sim.time();
  }
  EXPECT_GT(loading, 100);
  EXPECT_GT(unloading, 5);
  EXPECT_GT(slack, 100);
}

// --- Friction vs time (FC, FCS < 0), vs normal force (LCNFFD), and the LCFL load limiter.

/// Capstan runs on ring_rig: the worst |T_out / T_in / exp(mu(t) theta) - 1| over the cycles in [t0, t1].
struct Window {
  double t0, t1, worst = 0.0;
  int samples = 0;
};

TEST(SeatbeltSlipring, FrictionCurveVersusTimeSetsTheCapstanRatio) {
  // FC < 0: mu(t) from a curve, 0.4 to 25 ms falling to 0.2 at 35 ms. Falling friction lets the ring
  // slide at once, so the ratio follows exp(mu(t) theta) at 180 deg: 3.51 before, 1.87 after.
  constexpr double wrap = std::numbers::pi;
  RingRig r = ring_rig(wrap, 0.0, 0.1, 10, 10.0);
  const std::vector<double> tx = {0.0, 25.0, 35.0, 1e6}, mu = {0.4, 0.4, 0.2, 0.2};
  r.m.belts.sliprings[0].fc_curve = test::add_curve(r.m, tx, mu);
  r.m.control.end_time = 60.0;
  Simulation sim(r.m);
  Window w[2] = {{20.0, 25.0}, {40.0, 60.0}};
  while (!sim.finished()) {
    sim.step();
    const double t = sim.time(), ratio = force(sim, r.pulled_el) / force(sim, r.anchor_el);
    for (Window& x : w)
      if (t >= x.t0 && t <= x.t1) x.worst = std::max(x.worst, std::abs(ratio / std::exp(lerp(tx, mu, t) * wrap) - 1.0)), ++x.samples;
  }
  std::printf("[ belts ] FC curve: max |T_out/T_in / exp(mu(t) theta) - 1| = %.3g (mu 0.4, %d cycles), %.3g (mu 0.2, %d "
              "cycles), slip %.4g mm\n",
              w[0].worst, w[0].samples, w[1].worst, w[1].samples, sim.belts().slipring_slip(0));
  // 2 %: as the constant-coefficient capstan test (quasi-static pull, start-up wave 0.6 %).
  for (const Window& x : w) {
    EXPECT_GT(x.samples, 1000);
    EXPECT_LT(x.worst, 0.02) << "window " << x.t0;
  }
}

TEST(SeatbeltSlipring, StaticFrictionCurveLocksTheRingWhenItRises) {
  // FCS < 0: the static coefficient 0.3 (= FC) to 30 ms, 5 from 31 ms: exp(5 pi) = 6.6e6, far above
  // any ratio the pull reaches, so from 31 ms on the ring holds (no slip) while the pulled strand's
  // tension keeps rising; before, it slid at exp(0.3 pi).
  RingRig r = ring_rig(std::numbers::pi, 0.3, 0.1, 10, 10.0);
  r.m.belts.sliprings[0].fcs_curve = test::add_curve(r.m, {0.0, 30.0, 31.0, 1e6}, {0.3, 0.3, 5.0, 5.0});
  r.m.control.end_time = 60.0;
  Simulation sim(r.m);
  double slip31 = 0.0, T31 = 0.0, before = 0.0;
  while (!sim.finished()) {
    sim.step();
    const double t = sim.time(), ratio = force(sim, r.pulled_el) / force(sim, r.anchor_el);
    if (t >= 20.0 && t < 30.0) before = std::max(before, std::abs(ratio / std::exp(0.3 * std::numbers::pi) - 1.0));
    if (slip31 == 0.0 && t >= 31.0) slip31 = sim.belts().slipring_slip(0), T31 = force(sim, r.pulled_el);
  }
  const double slip60 = sim.belts().slipring_slip(0), T60 = force(sim, r.pulled_el);
  std::printf("[ belts ] FCS curve: sliding before 30 ms |ratio/exp(0.3 pi) - 1| = %.3g; slip %.6g mm at 31 ms, %.6g "
              "at 60 ms; pulled tension %.4g -> %.4g kN\n",
              before, slip31, slip60, T31, T60);
  EXPECT_LT(before, 0.02);  // 2 %: as the capstan test
  EXPECT_GT(slip31, 0.5);   // it did slide before (about strand 1's stretch, 0.8 mm)
  EXPECT_LT(std::abs(slip60 - slip31), 1e-9);  // held: no slip at all (a ratio of ~4 against 6.6e6)
  EXPECT_GT(T60, 1.5 * T31);  // while the pull went on stretching strand 2
}

TEST(SeatbeltSlipring, NormalForceCurveAddsToTheDynamicCoefficient) {
  // LCNFFD: mu = FC + f(Fn) with FC = 0.2 and f(Fn) = 0.1 Fn (kN), Fn = (T1 + T2) sin(beta / 2)
  // at a 90 deg wrap (the resultant of the two strand tensions on the ring, along the mean of
  // their directions). Quasi-static sliding: T_out / T_in = exp((0.2 + 0.1 (T_in + T_out) sin(pi/4)) pi/2).
  constexpr double wrap = 0.5 * std::numbers::pi;
  RingRig r = ring_rig(wrap, 0.2, 0.1, 10, 10.0);
  r.m.belts.sliprings[0].nffd_curve = test::add_curve(r.m, {0.0, 10.0}, {0.0, 1.0});
  r.m.control.end_time = 50.0;
  Simulation sim(r.m);
  const double sn = std::sin(0.5 * wrap);
  double worst = 0.0, worst_fn = 0.0, effect = 0.0;
  int samples = 0;
  while (!sim.finished()) {
    sim.step();
    if (sim.time() < 20.0) continue;  // past the start-up waves, as the capstan test
    const double T_in = force(sim, r.anchor_el), T_out = force(sim, r.pulled_el);
    const double mu = 0.2 + 0.1 * (T_in + T_out) * sn;
    worst = std::max(worst, std::abs(T_out / T_in / std::exp(mu * wrap) - 1.0));
    const double fn = (force(sim, r.ring_el1) + force(sim, r.ring_el2)) * sn;
    worst_fn = std::max(worst_fn, std::abs(sim.belts().slipring_normal_force(0) / fn - 1.0));
    effect = T_out / T_in / std::exp(0.2 * wrap) - 1.0;
    ++samples;
  }
  std::printf("[ belts ] LCNFFD: max |T_out/T_in / exp((FC + f(Fn)) theta) - 1| = %.3g over %d cycles; Fn vs "
              "(T1 + T2) sin(beta/2): %.3g; ratio over exp(FC theta) at the end: +%.3g; slip %.4g mm\n",
              worst, samples, worst_fn, effect, sim.belts().slipring_slip(0));
  EXPECT_GT(samples, 1000);
  EXPECT_LT(worst, 0.02);  // 2 %: as the capstan test (Fn lags one cycle's slip: 1e-4 of the tension)
  // 1 %: Fn is taken from the tensions before the cycle's slip, the elements' forces after it
  // (one cycle's slip changes them by about S v dt / h = 3e-3 kN on ~1 kN, 0.3 %).
  EXPECT_LT(worst_fn, 0.01);
  EXPECT_GT(effect, 0.1);  // the increment matters: ~0.14 on 0.2 at ~1 kN, +25 % on the ratio
}

TEST(SeatbeltSlipring, NormalForceCurveAddsToTheStaticCoefficient) {
  // LCNFFS: mu_s = FCS + f(Fn) with FC = FCS = 0.3 and f = 0 up to Fn = 3 kN, 5 from 3.01 kN; at
  // 180 deg Fn = T1 + T2. The ring slides at exp(0.3 pi) until the two tensions sum to 3 kN, then
  // holds (exp(5.3 pi) = 1.7e7) while the pull goes on.
  RingRig r = ring_rig(std::numbers::pi, 0.3, 0.1, 10, 10.0);
  r.m.belts.sliprings[0].fcs = 0.3;
  r.m.belts.sliprings[0].nffs_curve = test::add_curve(r.m, {0.0, 3.0, 3.01, 1e6}, {0.0, 0.0, 5.0, 5.0});
  r.m.control.end_time = 60.0;
  Simulation sim(r.m);
  double before = 0.0, slip_stop = -1.0, sum_stop = 0.0, last_slip = 0.0;
  while (!sim.finished()) {
    sim.step();
    const double t = sim.time(), slip = sim.belts().slipring_slip(0);
    const double sum = force(sim, r.ring_el1) + force(sim, r.ring_el2);
    if (t >= 20.0 && sum < 2.9)
      before = std::max(before, std::abs(force(sim, r.pulled_el) / force(sim, r.anchor_el) / std::exp(0.3 * std::numbers::pi) - 1.0));
    if (slip_stop < 0.0 && t > 20.0 && slip == last_slip) slip_stop = slip, sum_stop = sum;
    last_slip = slip;
  }
  const double slip60 = sim.belts().slipring_slip(0);
  std::printf("[ belts ] LCNFFS: sliding |ratio/exp(0.3 pi) - 1| = %.3g; stuck at slip %.6g mm with T1 + T2 = %.5g kN; "
              "slip %.6g mm at 60 ms, T1 + T2 = %.4g kN\n",
              before, slip_stop, sum_stop, slip60, force(sim, r.ring_el1) + force(sim, r.ring_el2));
  EXPECT_LT(before, 0.02);  // 2 %: as the capstan test
  // Sticks where T1 + T2 passes 3 kN: within the curve's 0.01 kN step plus one cycle's rise (1e-3 kN).
  EXPECT_GE(sum_stop, 3.0);
  EXPECT_LT(sum_stop, 3.0 + 0.01 + 0.002);
  EXPECT_LT(std::abs(slip60 - slip_stop), 1e-9);  // and holds to the end
}

/// A locked retractor (no sensor, LLCID 100 kN/mm) on a 100 mm belt pulled at 0.1 mm/ms
/// (5 ms ramp: u = 0.1 (t - 2.5)); a COORD sensor on the pulled end (|x| = 100 + u) and
/// switches 100, 200 firing when u passes u100, u200; LCFL points (100, F100), (200, F200).
struct LimiterRun {
  double spool[2] = {0.0, 0.0}, mean[2] = {0.0, 0.0};  ///< per phase window: max |T_spool / F - 1|, far-end mean
  double limit_at[3] = {0.0, 0.0, 0.0};               ///< the active limit at t = 10, 30, 50 ms
  double spool_tension_at_40 = 0.0;
};
LimiterRun run_limiter(int flopt, double u100, double F100, double u200, double F200, const double F[2],
                       const double win[2][2], double end) {
  RetractorRig r = retractor_rig(0.1, 10, 10.0, {0.0, 1.0}, {0.0, 100.0}, 5.0);
  Model& m = r.m;
  Sensor s;
  s.kind = Sensor::Kind::node, s.value = Sensor::Value::coord, s.node1 = r.end_node, s.node2 = -1;
  m.functions.sensors.push_back(s);
  m.functions.sensor_order = {0};
  for (const auto& [id, u] : {std::pair{100, u100}, std::pair{200, u200}}) {
    SensorSwitch w;
    w.id = id, w.sensor = 0, w.logic = SensorSwitch::Logic::gt, w.value = 100.0 + u;
    m.functions.switches.push_back(w);
  }
  BeltRetractor& rt = m.belts.retractors[0];
  rt.flopt = flopt, rt.limit_switches = {0, 1}, rt.limit_forces = {F100, F200};
  m.control.end_time = end;
  Simulation sim(m);
  LimiterRun out;
  int n[2] = {0, 0};
  const double marks[3] = {10.0, 30.0, 50.0};
  int next = 0;
  while (!sim.finished()) {
    sim.step();
    const double t = sim.time();
    while (next < 3 && t >= marks[next]) out.limit_at[next++] = sim.belts().retractor_load_limit(0);
    if (out.spool_tension_at_40 == 0.0 && t >= 40.0) out.spool_tension_at_40 = force(sim, r.first_el);
    for (int k = 0; k < 2; ++k)
      if (t >= win[k][0] && t <= win[k][1]) {
        out.spool[k] = std::max(out.spool[k], std::abs(force(sim, r.first_el) / F[k] - 1.0));
        out.mean[k] += force(sim, r.last_el), ++n[k];
      }
  }
  for (int k = 0; k < 2; ++k) out.mean[k] /= std::max(n[k], 1);
  std::printf("[ belts ] LCFL FLOPT %d: limits %.3g %.3g %.3g kN at 10 30 50 ms; spool |T/F - 1| %.3g, %.3g; far-end "
              "mean %.5g, %.5g kN (F %.3g, %.3g); spool tension at 40 ms %.5g kN\n",
              flopt, out.limit_at[0], out.limit_at[1], out.limit_at[2], out.spool[0], out.spool[1], out.mean[0],
              out.mean[1], F[0], F[1], out.spool_tension_at_40);
  return out;
}

/// The pay-out checks of one limiter run at the phase limits F: the spool's element at F to the
/// bisection's precision (1e-9), the far end's mean within 1 % (the undamped belt rings after the
/// limit's onset, +-0.5 kN at most, over hundreds of its 0.06 ms periods in each window).
void expect_pays_out_at(const LimiterRun& run, const double F[2]) {
  for (int k = 0; k < 2; ++k) {
    EXPECT_LT(run.spool[k], 1e-9) << "phase " << k;
    EXPECT_NEAR(run.mean[k], F[k], 0.01 * F[k]) << "phase " << k;
  }
}

// The tension reaches 2 kN at u = 2.02 mm (t = 22.7 ms: T = 0.99 u, the belt's 1 kN/mm in series with
// the spool's 100), 2.5 kN at 2.53 mm (27.8 ms); a switch at u = 0.5 fires at 7.5 ms, one at u = 4 at 42.5 ms.
constexpr double kWin[2][2] = {{32.0, 42.0}, {48.0, 70.0}};

TEST(SeatbeltRetractor, LoadLimiterFlopt0TakesTheSwitchesInSequence) {
  // Point 1 (switch 100, 2 kN) fires first, point 2 (switch 200, 2.5 kN) at 42.5 ms: 2 then 2.5 kN.
  const double F[2] = {2.0, 2.5};
  const LimiterRun run = run_limiter(0, 0.5, 2.0, 4.0, 2.5, F, kWin, 70.0);
  EXPECT_EQ(run.limit_at[0], 2.0);
  EXPECT_EQ(run.limit_at[2], 2.5);
  expect_pays_out_at(run, F);
  // Switch 200 first (u = 0.5) and point 1's switch 100 only at 42.5 ms: in sequence, point 2 is not
  // checked before point 1, so there is no limit to 40 ms and the tension follows LLCID past 2 kN.
  const double G[2] = {1.0, 1.0};
  const double none[2][2] = {{1e9, 1e9}, {1e9, 1e9}};
  const LimiterRun order = run_limiter(0, 4.0, 2.5, 0.5, 2.0, G, none, 40.0);
  EXPECT_EQ(order.limit_at[0], 0.0);
  EXPECT_EQ(order.limit_at[1], 0.0);
  EXPECT_NEAR(order.spool_tension_at_40, 0.99 * 0.1 * (40.0 - 2.5), 0.02 * 3.7);  // 2 %: T = 0.99 u, the ramp's ripple
}

TEST(SeatbeltRetractor, LoadLimiterFlopt1TakesTheMostRecentlyFiredSwitch) {
  // Switch 200 (point 2, 2 kN) fires first, switch 100 (point 1, 2.5 kN) at 42.5 ms: the most
  // recently fired sets the limit, whatever the order of the points: 2 then 2.5 kN.
  const double F[2] = {2.0, 2.5};
  const LimiterRun run = run_limiter(1, 4.0, 2.5, 0.5, 2.0, F, kWin, 70.0);
  EXPECT_EQ(run.limit_at[0], 2.0);
  EXPECT_EQ(run.limit_at[2], 2.5);
  expect_pays_out_at(run, F);
}

TEST(SeatbeltRetractor, LoadLimiterFlopt2TakesTheLeastForceOfTheFired) {
  // The FLOPT 1 run: 2 kN fired first, then 2.5 kN: the least stays, 2 kN throughout.
  const double F[2] = {2.0, 2.0};
  const LimiterRun run = run_limiter(2, 4.0, 2.5, 0.5, 2.0, F, kWin, 70.0);
  EXPECT_EQ(run.limit_at[0], 2.0);
  EXPECT_EQ(run.limit_at[2], 2.0);
  expect_pays_out_at(run, F);
  // 2.5 kN first, then 2 kN: the limit drops to the lesser, and the spool pays out at it.
  const double G[2] = {2.5, 2.0};
  const LimiterRun drop = run_limiter(2, 0.5, 2.5, 4.0, 2.0, G, kWin, 70.0);
  EXPECT_EQ(drop.limit_at[0], 2.5);
  EXPECT_EQ(drop.limit_at[2], 2.0);
  expect_pays_out_at(drop, G);
}

}  // namespace
}  // namespace hbm
