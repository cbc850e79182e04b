#include "solver/belts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/sensor_switches.hpp"
#include "solver/simulation.hpp"

namespace hbm {

namespace {

/// inf { d in [lo, hi] : h(d) <= 0 } for a non-increasing h, by bisection
/// (a slipring or retractor equilibrium; 80 halvings reach double precision).
template <class H>
double root_down(H&& h, double lo, double hi) {
  if (!(hi > lo) || h(lo) <= 0.0) return lo;
  if (h(hi) > 0.0) return hi;
  for (int it = 0; it < 80 && hi - lo > 1e-15 * (std::abs(lo) + std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    (h(mid) > 0.0 ? lo : hi) = mid;
  }
  return hi;
}

BeltCurve belt_curve(const Model& m, int k) {
  BeltCurve c;
  if (k >= 0) c.x = m.curves[static_cast<std::size_t>(k)].x, c.y = m.curves[static_cast<std::size_t>(k)].y;
  return c;
}

double distance(const double* x, int a, int b) {
  const double* p = x + 3 * static_cast<std::size_t>(a);
  const double* q = x + 3 * static_cast<std::size_t>(b);
  return std::sqrt((q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) + (q[2] - p[2]) * (q[2] - p[2]));
}

}  // namespace

void Belts::setup(const Model& m, const std::vector<std::unique_ptr<StructuralBlock>>& blocks,
                  const std::vector<const ElementBlock*>& solids, const std::uint8_t* rigid, const double* mass) {
  const ModelBelts& mb = m.belts;
  elements_.assign(mb.elements.size(), {nullptr, -1});
  for (const auto& b : blocks)
    if (b->kind == StructuralKind::seatbelt)
      for (int e = 0; e < b->size(); ++e) elements_[b->element_index[e]] = {static_cast<SeatbeltBlock*>(b.get()), e};
  belt_ids_ = mb.elements.id;
  nodes_ = mb.elements.nodes;
  const auto ref = [&](int el, int node) { return ref_of(el, node); };
  const auto curve_or_none = [&](int k) { return k >= 0 ? m.curves[static_cast<std::size_t>(k)] : Curve{}; };
  for (const BeltSensor& s : mb.sensors) sensors_.push_back({s});
  for (const BeltSlipring& s : mb.sliprings) {
    Ring ring;
    ring.def = s, ring.a = ref(s.element1, s.node), ring.b = ref(s.element2, s.node);
    ring.fc = curve_or_none(s.fc_curve), ring.fcs = curve_or_none(s.fcs_curve);
    ring.nffd = curve_or_none(s.nffd_curve), ring.nffs = curve_or_none(s.nffs_curve);
    rings_.push_back(std::move(ring));
    slipring_ids_.push_back(s.id);
  }
  for (const BeltRetractor& r : mb.retractors) {
    Retractor rt;
    rt.def = r, rt.el = ref(r.element, r.node);
    rt.load = belt_curve(m, r.load_curve), rt.unload = belt_curve(m, r.unload_curve);
    rt.stored = r.stored;
    rt.lcfl_taken.assign(r.limit_switches.size(), -1.0);
    // No sensor: locked from the start (the force follows LLCID from t = 0).
    if (r.sensors.empty()) rt.locked = true, rt.lock_time = 0.0;
    retractors_.push_back(std::move(rt));
    retractor_ids_.push_back(r.id);
  }
  for (const BeltPretensioner& p : mb.pretensioners) {
    Pretensioner pt{p, curve_or_none(p.curve)};
    if (p.acts_on_spring()) {
      for (const auto& b : blocks)
        if (b->kind == StructuralKind::discrete)
          for (int e = 0; e < b->size(); ++e)
            if (b->element_index[e] == p.discrete) pt.spring = b.get(), pt.spring_local = e;
      // SBPRTY 2: the pre-loaded spring is off until firing; 3: the lock spring is on until firing.
      if (p.switches_spring() &&
          (!pt.spring || !pt.spring->set_active(pt.spring_local, p.type == BeltPretensioner::Type::spring_off)))
        throw SetupError(fmt::format("{}: *ELEMENT_SEATBELT_PRETENSIONER {}: SBRID {} is not a translational "
                                     "*ELEMENT_DISCRETE spring (SBPRTY {} switches one {})",
                                     m.where(p.loc), p.id, p.retractor_id, static_cast<int>(p.type),
                                     p.type == BeltPretensioner::Type::spring_on ? "on" : "off"));
      // SBPRTY 9: the spring (the buckle or anchor cable) shortens its free length.
      if (!p.switches_spring() && (!pt.spring || !pt.spring->can_shorten(pt.spring_local)))
        throw SetupError(fmt::format("{}: *ELEMENT_SEATBELT_PRETENSIONER {}: SBRID {} is not a translational "
                                     "*ELEMENT_DISCRETE spring with stiffness (SBPRTY 9 shortens its free length: "
                                     "not a damper nor a torsional spring)",
                                     m.where(p.loc), p.id, p.retractor_id));
    }
    pretensioners_.push_back(std::move(pt));
    pretensioner_ids_.push_back(p.id);
  }
  // Which belt nodes may pass a slipring: a node of two belt elements and nothing else.
  mass_ = mass;
  for (std::size_t e = 0; e < nodes_.size(); ++e)
    for (const int n : nodes_[e]) node_elements_[n].push_back(static_cast<int>(e));
  const auto pin = [&](int n) {
    if (node_elements_.count(n)) pinned_[n] = true;
  };
  for (const auto& b : blocks)
    if (b->kind != StructuralKind::seatbelt)
      for (const int n : b->conn) pin(n);
  for (const ElementBlock* b : solids)
    for (const int n : b->conn) pin(n);
  for (const Spc& c : m.spcs)
    if (node_elements_.count(c.node)) spc_[c.node] |= c.dofs;
  for (const PrescribedMotion& c : m.prescribed) pin(c.node);
  for (const auto& [n, els] : node_elements_)
    if ((rigid && rigid[n]) || els.size() != 2) pinned_[n] = true;
  for (const BeltSlipring& r : mb.sliprings) pin(r.node);
  for (const BeltRetractor& r : mb.retractors) pin(r.node);
  for (const BeltSensor& d : mb.sensors) pin(d.node), pin(d.node1), pin(d.node2);
}

Belts::Ref Belts::ref_of(int e, int node) const {
  Ref r;
  r.block = elements_[e].first, r.local = elements_[e].second;
  r.ring_end = nodes_[e][1] == node ? 1 : 0;
  return r;
}

int Belts::other_element(int n, int e) const {
  const auto it = node_elements_.find(n);
  if (it == node_elements_.end() || it->second.size() != 2) return -1;
  return it->second[0] == e ? it->second[1] : it->second[0];
}

double Belts::length(const Ref& r, const double* x) const {
  const int e = r.block->element_index[r.local];
  return distance(x, nodes_[e][0], nodes_[e][1]);
}

double Belts::fired_at(const std::vector<int>& sensors) const {
  double t = 1e300;
  for (int s : sensors)
    if (sensors_[s].fired) t = std::min(t, sensors_[s].fire_time);
  return t;
}

void Belts::update(double time, double dt, double* x, double* v, const double* accel) {
  if (empty()) return;
  update_sensors(time, x, accel);
  update_pretensioners(time);
  for (Retractor& r : retractors_) update_retractor(r, time, dt, x, v);
  for (Ring& s : rings_) update_ring(s, time, dt, x, v);
}

void Belts::update_sensors(double time, const double* x, const double* accel) {
  for (Sensor& s : sensors_) {
    if (s.fired) continue;
    const BeltSensor& d = s.def;
    bool over = false;
    double hold = 0.0;
    switch (d.type) {
      case BeltSensor::Type::time: over = time >= d.time; break;
      case BeltSensor::Type::acceleration: {
        if (!accel) break;
        const double* a = accel + 3 * static_cast<std::size_t>(d.node);
        const double v = d.dof == 4 ? std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) : std::abs(a[d.dof - 1]);
        over = v >= d.acc, hold = d.atime;
        break;
      }
      case BeltSensor::Type::pull_rate:
        over = retractors_[d.retractor].rate >= d.pulrat, hold = d.pultim;
        break;
      case BeltSensor::Type::distance: {
        const double l = distance(x, d.node1, d.node2);
        over = (d.dmx > 0.0 && l >= d.dmx) || (d.dmn > 0.0 && l <= d.dmn);
        break;
      }
      case BeltSensor::Type::pullout: {
        const double p = retractors_[d.retractor].pullout;
        over = p >= d.pulmx || p <= d.pulmn;
        break;
      }
    }
    if (!over) {
      s.since = -1.0;
      continue;
    }
    if (s.since < 0.0) s.since = time;
    if (time - s.since >= hold) s.fired = true, s.fire_time = time;
  }
}

void Belts::update_pretensioners(double time) {
  for (std::size_t i = 0; i < pretensioners_.size(); ++i) {
    Pretensioner& p = pretensioners_[i];
    if (p.state == 0) {
      const double t0 = p.def.sensors.empty() ? 0.0 : fired_at(p.def.sensors);
      if (t0 >= 1e300 || time < t0 + p.def.time) continue;
      p.state = 1, p.fire_time = t0 + p.def.time;
      if (p.def.switches_spring()) {  // SBPRTY 2, 3: the spring switches at the firing time, and that is all
        p.spring->set_active(p.spring_local, p.def.type == BeltPretensioner::Type::spring_on);
        p.state = 2;
        continue;
      }
      if (!p.spring) retractors_[p.def.retractor].pretensioner = static_cast<int>(i);  // the retractor types act there
    }
    if (p.state == 1 && p.spring) shorten_spring(p, time);  // SBPRTY 9, from its firing cycle on
  }
}

void Belts::shorten_spring(Pretensioner& p, double time) {
  // SBPRTY 9 (docs/theory/seatbelts.md "Pretensioners"): the spring's free length shortens by s >= 0
  // such that the work of its force, 1/2 (T(0) + T(s)) s, makes up E(t - t_fire) less the work booked
  // so far (the element pass books 1/2 (F^{n-1} + F^n) s of each shortening, which this counts);
  // LMTPIN bounds the net shortening. A slack spring (T = 0) takes no work: it shortens until taut.
  StructuralBlock& b = *p.spring;
  const int e = p.spring_local;
  if (b.deleted[e]) {  // failed (FD): nothing left to shorten
    p.state = 2;
    return;
  }
  const double tau = time - p.fire_time;
  const double dE = p.curve(tau) - b.shortening_work(e);
  const double room = p.def.lmtpin > 0.0 ? std::max(0.0, p.def.lmtpin - p.pulled) : 1e300;
  double s = 0.0;
  if (dE > 0.0 && room > 0.0) {
    const double T0 = b.shortened_force(e, 0.0);
    const auto h = [&](double q) { return dE - 0.5 * (T0 + b.shortened_force(e, q)) * q; };
    // A bracket: dE / T0 for a taut spring (W(q) >= T0 q while T grows); doubled while the spring is slack.
    double hi = std::min(room, T0 > 0.0 ? dE / T0 : 1e-9);
    for (int k = 0; k < 200 && hi < room && h(hi) > 0.0; ++k) hi = std::min(room, 2.0 * hi);
    s = root_down(h, 0.0, hi);
  }
  if (s > 0.0) b.shorten(e, s), p.pulled += s;
  const bool pin_reached = p.def.lmtpin > 0.0 && p.pulled >= p.def.lmtpin * (1.0 - 1e-12);
  // The stroke is done: the spring keeps its shortened free length (locked).
  if (tau >= p.curve.x.back() || pin_reached) p.state = 2;
}

void Belts::update_retractor(Retractor& r, double time, double dt, double* x, double* v) {
  // LCFL: the active load limit from the switches of its points (docs/theory/seatbelts.md, "Load limiter").
  const std::vector<int>& sw = r.def.limit_switches;
  if (!sw.empty() && switches_) {
    const std::vector<double>& F = r.def.limit_forces;
    const auto fired = [&](std::size_t i) { return switches_->fired(sw[i]); };
    if (r.def.flopt == 0) {
      // In the points' order: each point's switch is checked once the one before it has set the limit.
      while (r.lcfl_next < sw.size() && fired(r.lcfl_next)) r.lcfl_limit = F[r.lcfl_next++];
    } else {
      double latest = -1.0;
      for (std::size_t i = 0; i < sw.size(); ++i) {
        if (r.lcfl_taken[i] < 0.0 && fired(i)) r.lcfl_taken[i] = switches_->fire_time(sw[i]);
        if (r.lcfl_taken[i] < 0.0) continue;
        if (r.def.flopt == 2)  // the least force of the fired switches
          r.lcfl_limit = r.lcfl_limit > 0.0 ? std::min(r.lcfl_limit, F[i]) : F[i];
        else if (r.lcfl_taken[i] > latest || (r.lcfl_taken[i] == latest && F[i] < r.lcfl_limit))
          latest = r.lcfl_taken[i], r.lcfl_limit = F[i];  // FLOPT 1: the most recently fired (a tie: the lesser force)
      }
    }
  }
  // The belt force cap of the cycle: LMTFRC after a type 5/8 pretensioner, the LCFL limit; the lesser of those set.
  const auto cap_of = [](double a, double b) { return a > 0.0 && b > 0.0 ? std::min(a, b) : std::max(a, b); };
  SeatbeltBlock& b = *r.el.block;
  const int e = r.el.local;
  const double l = length(r.el, x), l0 = b.unstretched(e);
  const double lmin = std::max(b.lmin(), 1e-6 * l0);  // the first element never vanishes
  const auto T = [&](double d) { return b.trial_force(e, l, l0 + d); };
  double d = 0.0;
  bool solved = false;  // the pretensioner or the unlocked spool set d
  if (r.pretensioner >= 0) {
    solved = true;
    Pretensioner& p = pretensioners_[static_cast<std::size_t>(r.pretensioner)];
    using Type = BeltPretensioner::Type;
    const Type ty = p.def.type;
    const double tau = time - p.fire_time;
    // The spool never winds the first element below LMIN, nor past LMTPIN of net pull-in.
    const double lo = std::max(lmin - l0, p.def.lmtpin > 0.0 ? -(p.def.lmtpin - p.pulled) : -1e300);
    const double hi = std::max(l - l0, lo);
    if (ty == Type::pull_in || ty == Type::pull_in_limited) {
      // Pull-in vs time: the spool winds in the curve's length, whatever the belt force.
      d = -(p.curve(tau) - p.pulled);
    } else if (ty == Type::force) {
      // Force vs time: the spool keeps the belt at the curve's force.
      const double F = p.curve(tau);
      d = root_down([&](double q) { return T(q) - F; }, lo, hi);
    } else {
      // Energy vs time: pull in s >= 0 with the work of the belt force 1/2 (T(0) + T(-s)) s = E(t) - work done.
      const double dE = p.curve(tau) - p.work, T0 = T(0.0);
      d = dE > 0.0 ? -root_down([&](double q) { return dE - 0.5 * (T0 + T(-q)) * q; }, 0.0, std::max(0.0, -lo)) : 0.0;
    }
    if (const double cap = cap_of(p.def.lmtfrc, r.lcfl_limit); cap > 0.0)  // LMTFRC (4, 5, 8), LCFL: the spool cannot
      d = std::max(d, root_down([&](double q) { return T(q) - cap; }, lo, hi));  // pull the belt above its cap
    d = std::max(d, lo);
    if (ty == Type::energy) p.work += 0.5 * (T(0.0) + T(d)) * -d;
    p.pulled -= d;
    const bool pin_reached = p.def.lmtpin > 0.0 && p.pulled >= p.def.lmtpin * (1.0 - 1e-12);
    if (p.curve.x.empty() || tau >= p.curve.x.back() || pin_reached) {
      // The pretensioner has done its stroke: the retractor locks where it is (a type 5/8 with its force cap).
      p.state = 2, r.pretensioner = -1;
      r.locked = true, r.lock_time = time;
      r.lock_pullout = r.pullout + d, r.p_max = 0.0, r.shift = 0.0;
      r.force_limit = p.def.lmtfrc;
    }
  } else if (!r.locked) {
    // Sensors, then TDEL, then PULL of pull-out: lock.
    const double ts = fired_at(r.def.sensors);
    if (ts < 1e300 && time >= ts + r.def.tdel) {
      if (!r.counting) r.counting = true, r.count_from = r.pullout;
      if (r.pullout - r.count_from >= r.def.pull)
        r.locked = true, r.lock_time = time, r.lock_pullout = r.pullout, r.p_max = 0.0, r.shift = 0.0;
    }
    if (!r.locked) {
      solved = true;
      // Unlocked: pay out or reel in at the force of the loading curve's first point.
      const double cap = r.lcfl_limit;  // an LCFL limit below the rewind force holds it
      const double F0 = std::min(r.load.y.empty() ? 0.0 : std::max(r.load.y.front(), 0.0), cap > 0.0 ? cap : 1e300);
      d = root_down([&](double s) { return T(s) - F0; }, lmin - l0, std::max(l - l0, lmin - l0));
    }
  }
  if (!solved) {
    // Locked: force vs pull-out since locking; unloading along ULCID shifted to meet LLCID at the largest pull-out.
    const double p0 = r.pullout - r.lock_pullout;
    const double cap = cap_of(r.force_limit, r.lcfl_limit);
    const auto G = [&](double s) {
      const double p = p0 + s;
      const double g = r.unload.empty() || p >= r.p_max ? r.load(p) : std::min(r.unload(p - r.shift), r.load(r.p_max));
      return cap > 0.0 ? std::min(g, cap) : g;  // LMTFRC after pretensioning, LCFL: load limiters
    };
    const double floor = r.unload.empty() ? 0.0 : r.shift + std::max(0.0, r.unload.x.front());
    const double lo = std::max(lmin - l0, floor - p0);
    d = root_down([&](double s) { return T(s) - G(s); }, lo, std::max(l - l0, lo));
    const double p = p0 + d;
    if (p > r.p_max) {
      r.p_max = p;
      if (!r.unload.empty()) r.shift = p - r.unload.inverse(r.load(p));
    }
  }
  b.set_unstretched(e, l0 + d);
  r.pullout += d;
  r.rate = dt > 0.0 ? d / dt : 0.0;
  r.force = T(d);
  // LFED: the spool feeds its stored elements one at a time and winds them back.
  if (r.def.lfed > 0.0) {
    if (l0 + d >= r.def.lfed + lmin) feed(r, x, v);
    else if (l0 + d <= lmin * (1.0 + 1e-12) && !r.fed.empty()) wind_in(r, x, v);
  }
}

bool Belts::may_move(int n, const double* xn, const double* vn, const double* x, const double* v, double scale) const {
  const auto it = spc_.find(n);
  if (it == spc_.end()) return true;
  for (int k = 0; k < 3; ++k) {
    const std::size_t j = 3 * static_cast<std::size_t>(n) + k;
    if ((it->second >> k & 1u) && (std::abs(xn[k] - x[j]) > 1e-9 * scale || vn[k] != v[j])) return false;
  }
  return true;
}

void Belts::renode(int e, int from, int to) {
  for (int& n : nodes_[e]) n = n == from ? to : n;
  auto& a = node_elements_[from];
  a.erase(std::remove(a.begin(), a.end(), e), a.end());
  node_elements_[to].push_back(e);
}

bool Belts::feed(Retractor& r, double* x, double* v) {
  // A = (P, R) outside, stored E1 = (R, N1), E2 = (N1, N2): N1 comes out onto A at A's strain;
  // A = (P, N1) keeps LFED, E1 = (N1, R) takes the rest and is the retractor's element, E2 = (R, N2).
  if (r.stored.size() < 2) return false;  // the last stored element is the belt's end on the spool
  const int R = r.def.node, eA = r.el.block->element_index[r.el.local], e1 = r.stored[0], e2 = r.stored[1];
  const int P = nodes_[eA][1 - r.el.ring_end], N1 = nodes_[e1][0] == R ? nodes_[e1][1] : nodes_[e1][0];
  if (pinned_.count(N1)) return false;
  SeatbeltBlock &bA = *elements_[eA].first, &b1 = *elements_[e1].first;
  const int kA = elements_[eA].second, k1 = elements_[e1].second;
  const double l0A = bA.unstretched(kA), lA = distance(x, P, R);
  if (!(lA > 0.0)) return false;
  const double s = (l0A - r.def.lfed) / l0A;  // the fraction of A from R that becomes E1
  double* xn = x + 3 * static_cast<std::size_t>(N1);
  double* vn = v + 3 * static_cast<std::size_t>(N1);
  const double *xr = x + 3 * static_cast<std::size_t>(R), *xp = x + 3 * static_cast<std::size_t>(P);
  const double* vp = v + 3 * static_cast<std::size_t>(P);
  double xf[3], vf[3];
  // N1 is belt that has left the spool: it moves with the strand, as P does (not with the
  // geometric point at its place on A, whose velocity would be s v_P).
  for (int k = 0; k < 3; ++k) xf[k] = xr[k] + s * (xp[k] - xr[k]), vf[k] = vp[k];
  if (!may_move(N1, xf, vf, x, v, lA)) return false;
  for (int k = 0; k < 3; ++k) xn[k] = xf[k], vn[k] = vf[k];
  renode(eA, R, N1);
  renode(e2, N1, R);
  b1.set_stored_state(k1, false);
  bA.set_unstretched(kA, r.def.lfed);
  b1.set_unstretched(k1, l0A - r.def.lfed);
  for (const int e : {eA, e1, e2}) elements_[e].first->reconnect(elements_[e].second, nodes_[e][0], nodes_[e][1], x, mass_);
  r.stored.erase(r.stored.begin());
  r.fed.push_back(eA);
  r.el = ref_of(e1, R);
  return true;
}

bool Belts::wind_in(Retractor& r, double* x, double* v) {
  // The reverse of feed: E1 = (N1, R) at LMIN goes back onto the spool with N1 at R; A = (P, N1)
  // becomes (P, R) with E1's length added, the stored E2 = (R, N2) becomes (N1, N2) again.
  const int R = r.def.node, e1 = r.el.block->element_index[r.el.local], eA = r.fed.back();
  const int N1 = nodes_[e1][1 - r.el.ring_end];
  SeatbeltBlock &bA = *elements_[eA].first, &b1 = *elements_[e1].first;
  const int kA = elements_[eA].second, k1 = elements_[e1].second;
  if (!r.stored.empty()) renode(r.stored[0], R, N1);
  renode(eA, N1, R);
  bA.set_unstretched(kA, bA.unstretched(kA) + b1.unstretched(k1));
  b1.set_unstretched(k1, r.def.lfed);
  b1.set_stored_state(k1, true);
  for (int k = 0; k < 3; ++k)
    x[3 * static_cast<std::size_t>(N1) + k] = x[3 * static_cast<std::size_t>(R) + k],
    v[3 * static_cast<std::size_t>(N1) + k] = v[3 * static_cast<std::size_t>(R) + k];
  elements_[eA].first->reconnect(kA, nodes_[eA][0], nodes_[eA][1], x, mass_);
  if (!r.stored.empty()) {
    const int e2 = r.stored[0];
    elements_[e2].first->reconnect(elements_[e2].second, nodes_[e2][0], nodes_[e2][1], x, mass_);
  }
  r.stored.insert(r.stored.begin(), e1);
  r.fed.pop_back();
  r.el = ref_of(eA, R);
  return true;
}

void Belts::update_ring(Ring& s, double time, double dt, double* x, double* v) {
  const BeltSlipring& d = s.def;
  const double rate = s.rate;  // the slip rate of the last cycle (static-to-dynamic decay)
  s.rate = 0.0;
  if (s.a.block == nullptr || s.b.block == nullptr || time >= d.ltime) return;  // LTIME: locked
  SeatbeltBlock &b1 = *s.a.block, &b2 = *s.b.block;
  const int e1 = s.a.local, e2 = s.b.local;
  const double l1 = length(s.a, x), l2 = length(s.b, x);
  const double l01 = b1.unstretched(e1), l02 = b2.unstretched(e2);
  const double T1 = b1.trial_force(e1, l1, l01), T2 = b2.trial_force(e2, l2, l02);
  // Wrap angle from the two strands leaving the ring: beta = pi - acos(e1 . e2).
  const int m1 = s.a.block->element_index[e1], m2 = s.b.block->element_index[e2];
  const int ring = d.node, o1 = nodes_[m1][1 - s.a.ring_end], o2 = nodes_[m2][1 - s.b.ring_end];
  double u[3], w[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = x[3 * static_cast<std::size_t>(o1) + k] - x[3 * static_cast<std::size_t>(ring) + k];
    w[k] = x[3 * static_cast<std::size_t>(o2) + k] - x[3 * static_cast<std::size_t>(ring) + k];
  }
  const double nu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]), nw = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  if (!(nu > 0.0) || !(nw > 0.0)) return;
  const double c = std::clamp((u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) / (nu * nw), -1.0, 1.0);
  const double beta = std::numbers::pi - std::acos(c);
  // LCNFFD, LCNFFS: the normal force on the ring, Fn = T1 u1.n + T2 u2.n with n = (u1 + u2) / |u1 + u2|
  // the mean of the unit vectors along the two elements from the ring (= (T1 + T2) sin(beta / 2)); from the
  // tensions before this cycle's slip.
  double Fn = 0.0;
  if (!s.nffd.x.empty() || !s.nffs.x.empty()) {
    double n[3];
    for (int k = 0; k < 3; ++k) n[k] = u[k] / nu + w[k] / nw;
    const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (nn > 1e-12) {
      const double c1 = (u[0] * n[0] + u[1] * n[1] + u[2] * n[2]) / (nu * nn);
      const double c2 = (w[0] * n[0] + w[1] * n[1] + w[2] * n[2]) / (nw * nn);
      Fn = T1 * c1 + T2 * c2;
    }
  }
  // The coefficients of the cycle: FC (or its curve at t) + f_LCNFFD(Fn); FCS (or its curve) + f_LCNFFS(Fn),
  // where no static coefficient is given (FCS 0) the dynamic one, with f_LCNFFS(Fn) in place of f_LCNFFD(Fn)
  // if LCNFFS is given. Never below 0.
  const double f_d = s.nffd.x.empty() ? 0.0 : s.nffd(Fn), f_s = s.nffs.x.empty() ? 0.0 : s.nffs(Fn);
  const double fc = s.fc.x.empty() ? d.fc : s.fc(time), fcs = s.fcs.x.empty() ? d.fcs : s.fcs(time);
  const bool has_static = !s.fcs.x.empty() || d.fcs > 0.0;
  const double mu_d0 = std::max(0.0, fc + f_d);
  const double mu_s = std::max(0.0, has_static ? fcs + f_s : fc + (s.nffs.x.empty() ? f_d : f_s));
  // DC: the dynamic coefficient decays from the static one with the slip rate.
  const double mu_d = d.dc > 0.0 ? mu_d0 + (mu_s - mu_d0) * std::exp(-d.dc * std::abs(rate)) : mu_d0;
  s.mu_d = mu_d, s.mu_s = mu_s, s.normal = Fn;
  // Coulomb (capstan) friction, Euler-Eytelwein: slipping needs T_tight >= exp(mu beta) T_slack.
  const double Hs = std::exp(mu_s * beta), Hd = std::exp(mu_d * beta);
  const double lmin1 = std::max(b1.lmin(), 1e-6 * l01), lmin2 = std::max(b2.lmin(), 1e-6 * l02);
  double delta = 0.0;  // unstretched length from strand 1 to strand 2
  int emptied = -1;    // the strand whose ring element reached LMIN
  if (T2 > Hs * T1 && d.direct != 21) {
    const double hi = std::max(l01 - lmin1, 0.0);
    delta = root_down([&](double t) { return b2.trial_force(e2, l2, l02 + t) - Hd * b1.trial_force(e1, l1, l01 - t); }, 0.0, hi);
    if (delta >= hi) emptied = 0;
  } else if (T1 > Hs * T2 && d.direct != 12) {
    const double hi = std::max(l02 - lmin2, 0.0);
    delta = -root_down([&](double t) { return b1.trial_force(e1, l1, l01 + t) - Hd * b2.trial_force(e2, l2, l02 - t); }, 0.0, hi);
    if (-delta >= hi) emptied = 1;
  }
  if (delta != 0.0) {
    b1.set_unstretched(e1, l01 - delta);
    b2.set_unstretched(e2, l02 + delta);
    s.slip += delta;
    s.rate = dt > 0.0 ? delta / dt : 0.0;
  }
  // A strand's ring element at LMIN passes through the ring, so the flow goes on.
  if (emptied >= 0 && !pass_element(s, emptied, x, v) && !s.noted) {
    s.noted = true;
    notes_.push_back(fmt::format("*ELEMENT_SEATBELT_SLIPRING {}: strand {} reached its minimum length and its next node "
                                 "cannot pass the ring (a belt end, or a node held, on a rigid body, on other elements "
                                 "or a device): the flow stops there",
                                 d.id, emptied + 1));
  }
}

bool Belts::pass_element(Ring& s, int from, double* x, double* v) {
  Ref& near = from == 0 ? s.a : s.b;  // the emptied strand's ring element A = (P, R)
  Ref& far = from == 0 ? s.b : s.a;   // the other strand's ring element B = (R, Q)
  const int eA = near.block->element_index[near.local], eB = far.block->element_index[far.local];
  const int R = s.def.node, P = nodes_[eA][1 - near.ring_end], Q = nodes_[eB][1 - far.ring_end];
  const int eC = other_element(P, eA);  // A's neighbour C = (P', P) on the emptied strand
  if (pinned_.count(P) || eC < 0 || eC == eB || Q == P) return false;
  SeatbeltBlock &bA = *elements_[eA].first, &bB = *elements_[eB].first, &bC = *elements_[eC].first;
  const int kA = elements_[eA].second, kB = elements_[eB].second, kC = elements_[eC].second;
  const double l0A = bA.unstretched(kA), l0B = bB.unstretched(kB), l0C = bC.unstretched(kC);
  if (!(l0B - l0A > std::max(bB.lmin(), 1e-6 * l0B))) return false;  // B keeps more than LMIN after giving A its length
  double* xp = x + 3 * static_cast<std::size_t>(P);
  double* vp = v + 3 * static_cast<std::size_t>(P);
  const double* xr = x + 3 * static_cast<std::size_t>(R);
  const double* xq = x + 3 * static_cast<std::size_t>(Q);
  double u1[3], u2[3], lA = 0.0, lRQ = 0.0;  // u1: along A into the ring, u2: along B out of it
  for (int k = 0; k < 3; ++k) u1[k] = xr[k] - xp[k], u2[k] = xq[k] - xr[k], lA += u1[k] * u1[k], lRQ += u2[k] * u2[k];
  lA = std::sqrt(lA), lRQ = std::sqrt(lRQ);
  if (!(lA > 0.0) || !(lRQ > lA)) return false;
  // P moves through the ring onto strand B, A's material at B's strain (so that neither A nor B
  // changes its tension: l_A = l0_A l_B / l0_B); its speed along the belt into the ring becomes the
  // same speed out of it (the transverse part is kept).
  const double la = l0A * lRQ / l0B;
  const double vin = (vp[0] * u1[0] + vp[1] * u1[1] + vp[2] * u1[2]) / lA;
  double xn[3], vn[3];
  for (int k = 0; k < 3; ++k) {
    u1[k] /= lA, u2[k] /= lRQ;
    xn[k] = xr[k] + la * u2[k];
    vn[k] = vp[k] + vin * (u2[k] - u1[k]);
  }
  if (!may_move(P, xn, vn, x, v, la)) return false;  // a planar belt with z held passes
  for (int k = 0; k < 3; ++k) xp[k] = xn[k], vp[k] = vn[k];
  // C = (P', R) takes A's material; A = (R, P) now starts strand B; B = (P, Q) gives A its length.
  renode(eC, P, R);
  renode(eB, R, P);
  bC.set_unstretched(kC, l0C + l0A);
  bB.set_unstretched(kB, l0B - l0A);
  for (const int e : {eC, eA, eB}) elements_[e].first->reconnect(elements_[e].second, nodes_[e][0], nodes_[e][1], x, mass_);
  near = ref_of(eC, R), far = ref_of(eA, R);
  ++s.passes;
  return true;
}

SbtoutSample Belts::sample(double time) const {
  SbtoutSample s;
  s.time = time;
  for (const auto& [b, e] : elements_) {
    s.belt_force.push_back(b ? b->force(e) : 0.0);
    s.belt_length.push_back(b ? b->current_length(e) : 0.0);
  }
  for (const Retractor& r : retractors_) s.retractor_pullout.push_back(r.pullout), s.retractor_force.push_back(r.force);
  for (const Ring& r : rings_) s.slipring_slip.push_back(r.slip);
  for (const Pretensioner& p : pretensioners_) s.pretensioner_state.push_back(p.state);
  return s;
}

}  // namespace hbm
