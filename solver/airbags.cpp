#include "solver/airbags.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "solver/segment_geometry.hpp"

namespace hbm {

namespace {

/// Mass flux per unit effective area of an isentropic orifice from the bag
/// (p, rho) to the ambient pe, choked at the critical pressure ratio
/// (Wang & Nefske 1988; OpenRadioss airbag2.F): Q = max(pe/p, Qc),
/// G = Q^(1/g) sqrt(2 gc p rho g/(g-1) (1 - Q^((g-1)/g))). Zero for p <= pe (no backflow).
double orifice_flux(double p, double rho, double pe, double g, double gc) {
  if (!(p > pe) || !(rho > 0.0)) return 0.0;
  const double q_crit = std::pow(2.0 / (g + 1.0), g / (g - 1.0));
  const double q = std::max(pe / p, q_crit);
  return std::pow(q, 1.0 / g) * std::sqrt(2.0 * gc * p * rho * g / (g - 1.0) * (1.0 - std::pow(q, (g - 1.0) / g)));
}

/// Volume and area of the bag surface on x; `porous` receives the area of each
/// porous fabric group (Airbag::segment_porous), summed in the same fixed order.
double bag_volume(const Airbag& d, const double* x, double& area, std::vector<double>& porous) {
  std::fill(porous.begin(), porous.end(), 0.0);
  const bool leaky = !d.segment_porous.empty();
  double v = 0.0, a = 0.0;
  for (std::size_t k = 0; k < d.segments.size(); ++k) {  // fixed order: the same sum for any thread count
    const auto& s = d.segments[k];
    double n[3];
    segment_area_vector(x, s, n);
    v += segment_volume(x, s, n);
    const double ak = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    a += ak;
    if (leaky && d.segment_porous[k] >= 0) porous[static_cast<std::size_t>(d.segment_porous[k])] += ak;
  }
  area = a;
  return v;
}

}  // namespace

void Airbags::setup(const Model& model, const double* x0) {
  model_ = &model;
  bags_.clear();
  for (const Airbag& def : model.airbags.bags) {
    Bag b;
    b.def = &def;
    const std::string where = fmt::format("{}: {} {}", model.where(def.loc), def.keyword, def.id);
    if (def.variable_heats) {  // per mole cp = A + B T, cv = cp - GASC; per unit mass / MW
      if (!(def.mw > 0.0) || !(def.gasc > 0.0) || !(def.heat_a > def.gasc) || def.heat_b < 0.0)
        throw std::invalid_argument(fmt::format("{}: CV = 0 needs MW > 0, GASC > 0, A > GASC, B >= 0", where));
      b.gas = {(def.heat_a - def.gasc) / def.mw, def.heat_b / def.mw, def.gasc / def.mw};
    } else {
      if (!(def.cv > 0.0) || !(def.cp > def.cv))
        throw std::invalid_argument(fmt::format("{}: CP {} must exceed CV {} > 0", where, def.cp, def.cv));
      b.gas = {def.cv, 0.0, def.cp - def.cv};
    }
    b.porous_area.assign(def.porous.size(), 0.0);
    b.porous_next.assign(def.porous.size(), 0.0);
    AirbagState& s = b.s;
    s.volume = bag_volume(def, x0, s.area, b.porous_area);
    if (!(s.volume > 0.0))
      throw std::invalid_argument(fmt::format("{}: the surface encloses no volume ({:.6g})", where, s.volume));
    for (const double a : b.porous_area) s.porous_area += a;
    // The bag starts full of ambient gas: m = RO V0, T = PE / (RO R), E = m e(T).
    s.gas_mass = def.ro * s.volume;
    s.pressure = def.pe;
    s.density = def.ro;
    s.temperature = def.pe / (def.ro * b.gas.r);
    s.energy = s.gas_mass * b.gas.e(s.temperature);
    s.vents_open = !(def.ppop > 0.0) && !def.pop_time;
    bags_.push_back(b);
  }
}

std::vector<int> Airbags::ids() const {
  std::vector<int> out;
  for (const Bag& b : bags_) out.push_back(b.def->id);
  return out;
}

double Airbags::gas_work() const {
  double w = 0.0;
  for (const Bag& b : bags_) w += b.s.gas_work;
  return w;
}

// Mass flow rate out of the bag in its state at the start of the step (time t0):
// vents (when open), CP23/AP23 leakage, the *MAT_FABRIC porosity FLC(t0) FAC(p) A_part
// of each porous group, and the LOU/LCEFR curve of gauge pressure.
double Airbags::outflow_rate(const Bag& b, double t0, double& fabric) const {
  const Airbag& d = *b.def;
  const AirbagState& s = b.s;
  const auto curve = [&](int k, double x) { return model_->curves[static_cast<std::size_t>(k)](x); };
  const double g = orifice_flux(s.pressure, s.density, d.pe, b.gas.gamma(s.temperature), d.gc);
  double mdot = 0.0;
  if (s.vents_open) {  // latched at PPOP or TDP by update
    const double coef = d.vent_coef_curve >= 0 ? curve(d.vent_coef_curve, s.pressure) : d.vent_coef;
    const double area = d.vent_area_curve >= 0 ? curve(d.vent_area_curve, s.pressure) : d.vent_area;
    mdot += std::max(0.0, coef * area) * g;
  }
  if (d.leak_coef > 0.0 && d.leak_area > 0.0) mdot += d.leak_coef * d.leak_area * g;
  fabric = 0.0;
  for (std::size_t k = 0; k < d.porous.size(); ++k) {
    const Airbag::PorousFabric& f = d.porous[k];
    const double flc = f.flc_curve >= 0 ? curve(f.flc_curve, t0) : f.flc;
    const double fac = f.fac_curve >= 0 ? curve(f.fac_curve, s.pressure) : f.fac;
    fabric += std::max(0.0, flc * fac) * b.porous_area[k] * g;
  }
  mdot += fabric;
  if (d.outflow_curve >= 0) mdot += std::max(0.0, curve(d.outflow_curve, s.pressure - d.pe));
  return mdot;
}

void Airbags::update(double t, double dt, const double* x, double* fext) {
  for (Bag& b : bags_) {
    const Airbag& d = *b.def;
    AirbagState& s = b.s;
    double area = 0.0;
    const double v_new = bag_volume(d, x, area, b.porous_next);
    if (!(v_new > 0.0))
      throw std::runtime_error(fmt::format("{}: {} {}: the bag volume became {:.6g} at t = {:.6g}",
                                           model_->where(d.loc), d.keyword, d.id, v_new, t));
    if (dt > 0.0) {
      // Vents latch open at PPOP (gauge, state at the start of the step) or TDP.
      if (!s.vents_open && ((d.ppop > 0.0 && s.pressure - d.pe >= d.ppop) || (d.pop_time && t - dt >= d.tdp)))
        s.vents_open = true;
      // Inflator at the middle of the step (midpoint rule); mass and enthalpy
      // leave with the state at the start of the step (explicit).
      const double tm = t - 0.5 * dt;
      const double in = std::max(0.0, model_->curves[static_cast<std::size_t>(d.mdot_curve)](tm));
      const double t_in = d.t_curve >= 0 ? model_->curves[static_cast<std::size_t>(d.t_curve)](tm) : d.t_inflator;
      double fabric = 0.0;
      double out = outflow_rate(b, t - dt, fabric);
      // One step may not take more than half of the gas (keeps m > 0 for any step).
      if (const double cap = 0.5 * (s.gas_mass + in * dt) / dt; out > cap) fabric *= cap / out, out = cap;
      const Gas& gas = b.gas;
      const double h_in = in * dt * gas.h(t_in);
      const double h_out = out * dt * gas.h(s.temperature);
      const double dv = v_new - s.volume;
      const double m_new = s.gas_mass + (in - out) * dt;
      // E^{n+1} = E^n + H_in - H_out - (p^n + p^{n+1})/2 dV with E = m e(T), p = m R T / V:
      // m (c0 T + c1 T^2/2) + m R T dV / (2 V^{n+1}) = rhs, a quadratic in T^{n+1} (linear for
      // constant heats), solved in closed form (the positive root in its cancellation-free form).
      const double rhs = s.energy + h_in - h_out - 0.5 * s.pressure * dv;
      const double qa = 0.5 * gas.c1 * m_new, qb = m_new * (gas.c0 + 0.5 * gas.r * dv / v_new);
      const double t_new = 2.0 * rhs / (qb + std::sqrt(qb * qb + 4.0 * qa * rhs));
      if (!(t_new > 0.0) || !std::isfinite(t_new))
        throw std::runtime_error(fmt::format("{}: {} {}: the gas temperature became {:.6g} at t = {:.6g}",
                                             model_->where(d.loc), d.keyword, d.id, t_new, t));
      const double p_new = m_new * gas.r * t_new / v_new;
      s.gas_work += 0.5 * (s.pressure + p_new) * dv;
      s.gas_mass = m_new;
      s.mass_in += in * dt;
      s.mass_out += out * dt;
      s.mass_leaked += fabric * dt;
      s.enthalpy_in += h_in;
      s.enthalpy_out += h_out;
      s.inflow = in;
      s.outflow = out;
      s.fabric_leak = fabric;
      s.energy = m_new * gas.e(t_new);
      s.pressure = p_new;
      s.temperature = t_new;
    } else {  // geometry only (set-up): the gas keeps its mass and temperature
      s.pressure = s.gas_mass * b.gas.r * s.temperature / v_new;
    }
    s.volume = v_new;
    s.area = area;
    std::swap(b.porous_area, b.porous_next);
    s.porous_area = 0.0;
    for (const double a : b.porous_area) s.porous_area += a;
    s.density = s.gas_mass / v_new;
    const double gauge = s.pressure - d.pe;
    if (gauge != 0.0)
      for (const auto& seg : d.segments) add_segment_normal_load(x, seg, gauge, fext);
  }
}

}  // namespace hbm
