#pragma once
// *ELEMENT_DISCRETE with *SECTION_DISCRETE DRO 0: a translational spring or
// damper acting along the line n1-n2 (LS-DYNA Theory Manual, discrete
// elements). With coincident nodes (or a grounded element, n2 = 0, attached to
// the initial position of n1) the force acts along the current separation, so
// a zero-length linear spring is an isotropic 3D spring.
// DRO 1: a torsional spring/damper, moment M = law(theta) about the current
// axis n1-n2 from the relative twist theta += dt n.(w2 - w1).
// *SECTION_DISCRETE KD/V0: F = (1 + KD |v2 - v1| / V0) F_static (|d theta/dt|
// for DRO 1); CL: compression only, F = min(law(dl + CL), 0) once dl <= -CL;
// CDL/TDL: a stiff penalty past the deflection limits.
// VID (*DEFINE_SD_ORIENTATION, DiscreteAxis): along / about an orientation
// vector, or along n1-n2 projected on the plane normal to it.
// LS-DYNA Keyword User's Manual Vol. I, *SECTION_DISCRETE.

#include <algorithm>
#include <cmath>
#include <vector>

#include "elements/discrete_laws.hpp"
#include "elements/structural_block.hpp"

namespace hbm {

/// *SECTION_DISCRETE options of a block.
struct DiscreteOptions {
  bool torsional = false;          ///< DRO 1
  double kd = 0.0, v0 = 0.0;       ///< dynamic magnification factor, test velocity
  double cl = 0.0;                 ///< clearance (compression only when > 0)
  double fd = 0.0;                 ///< failure deflection (twist), 0: none
  double cdl = 0.0, tdl = 0.0;     ///< deflection limits |CDL| (compression), |TDL| (tension); 0: none
};

/// Penalty stiffness of the deflection limits CDL/TDL relative to the law's
/// stiffness bound (docs/theory/structural.md).
inline constexpr double kDeflectionLimitFactor = 10.0;

/// Orientation of a discrete element (*ELEMENT_DISCRETE VID,
/// *DEFINE_SD_ORIENTATION IOP + 1): 0 along n1-n2; 1 along the fixed unit
/// vector v; 2 along n1-n2 projected on the plane normal to v; 3 along the
/// current unit vector from node a to node b; 4 along n1-n2 projected on the
/// plane normal to it.
struct DiscreteAxis {
  std::uint8_t mode = 0;
  double v[3] = {0, 0, 0};
  std::int32_t a = -1, b = -1;
  double d0[3] = {0, 0, 0};  ///< initial separation n2 - n1 (mode 1)
};

/// Per-element state of a law with history (Law::Point), none otherwise.
template <class Law>
struct LawPoint {
  struct type {};
};
template <class Law>
  requires requires { typename Law::Point; }
struct LawPoint<Law> {
  using type = typename Law::Point;
};

template <class Law>
class DiscreteBlock final : public StructuralBlock {
 public:
  /// `grounded[e]`: n2 is the fixed initial position of n1 (conn repeats n1).
  /// `axis`: one per element, or empty (all along n1-n2).
  DiscreteBlock(Law law, std::vector<double> scale, std::vector<double> offset, std::vector<std::uint8_t> grounded,
                DiscreteOptions options, std::vector<DiscreteAxis> axis = {})
      : law_(std::move(law)), scale_(std::move(scale)), offset_(std::move(offset)), grounded_(std::move(grounded)),
        opt_(options), fd_(options.fd), axis_(std::move(axis)) {
    kind = StructuralKind::discrete;
    npe = 2;
    const std::size_t n = scale_.size();
    l0_.assign(n, 0.0);
    force_.assign(n, 0.0);
    dl_.assign(n, 0.0);
    deleted.assign(n, 0);
    if constexpr (kHistory) point_.assign(n, law_.initial());
  }

  void add_mass(const double*, double*, double*) const override {}  // springs carry no mass

  /// A pretensioner spring switched on or off (translational springs only).
  /// Switched on, its first pass books no work: the pre-load's energy was never
  /// work done on the spring. Switched off it still bounds the step (as when on),
  /// so that switching it on finds a step that suits it.
  bool set_active(int e, bool on) override {
    if (opt_.torsional) return false;
    if (fresh_.empty()) fresh_.assign(static_cast<std::size_t>(size()), 0), dormant_.assign(static_cast<std::size_t>(size()), 0);
    deleted[e] = on ? 0 : 1;
    fresh_[e] = on ? 1 : 0, dormant_[e] = on ? 0 : 1;
    if (!on) force_[e] = 0.0;
    return true;
  }

  /// SBPRTY 9 (docs/theory/seatbelts.md "Pretensioners"): a translational spring with stiffness
  /// shortens its free length; the static force of a trial shortening q at the last pass's
  /// deflection (no rate effects, the law's history unchanged).
  bool can_shorten(int) const override { return !opt_.torsional && law_.stiffness() > 0.0; }
  double shortened_force(int e, double q) const override { return static_force(e, dl_[e] + q); }
  void shorten(int e, double s) override {
    if (pending_.empty()) pending_.assign(static_cast<std::size_t>(size()), 0.0), work_.assign(static_cast<std::size_t>(size()), 0.0);
    pending_[e] += s;
  }
  double shortening_work(int e) const override { return work_.empty() ? 0.0 : work_[e]; }

  bool rotational() const override { return opt_.torsional; }

  void initial_steps(const double*, const double* mass, const double* inertia, std::vector<double>& dt) override {
    dt.assign(size(), 1e300);
    // DRO 1: the rotational inertias play the part of the masses.
    if (opt_.torsional) mass = inertia;
    for (int e = 0; e < size(); ++e) {
      if (!mass) break;
      const double m1 = mass[conn[2 * e]], m2 = mass[conn[2 * e + 1]];
      // Effective mass of the relative motion; a massless end (a fixed node) leaves the other.
      const double m = grounded_[e] ? m1 : (m1 > 0 && m2 > 0 ? m1 * m2 / (m1 + m2) : std::max(m1, m2));
      const double k = std::abs(scale_[e]) * law_.stiffness(), c = std::abs(scale_[e]) * law_.damping();
      // Mass-spring: dt = 2 / omega = 2 sqrt(m / k); mass-damper (rate lagged
      // half a step): stable while c dt / m <= 2.
      if (k > 0) dt[e] = std::min(dt[e], 2.0 * std::sqrt(m / k));
      if (c > 0) dt[e] = std::min(dt[e], 2.0 * m / c);
    }
    dt_ = dt;
  }

  void compute(int begin, int end, const StepContext& ctx, const NodeArrays& nodes, ChunkResult& out) override {
    if (opt_.torsional) return compute_torsional(begin, end, ctx, nodes, out);
    for (int e = begin; e < end; ++e) {
      if (deleted[e]) {
        if (!dormant_.empty() && dormant_[e] && step(e, false) < out.dt_min) out.dt_min = step(e, false), out.dt_min_element = e;
        continue;
      }
      // SBPRTY 9: the free length shortened by s since the last pass raises the deflection by s.
      double s = 0.0;
      if (!pending_.empty() && pending_[e] != 0.0) s = pending_[e], pending_[e] = 0.0, offset_[e] += s;
      const std::int32_t n1 = conn[2 * e], n2 = conn[2 * e + 1];
      const double* x1 = nodes.x + 3 * static_cast<std::size_t>(n1);
      const double* x2 = grounded_[e] ? nodes.x0 + 3 * static_cast<std::size_t>(n1) : nodes.x + 3 * static_cast<std::size_t>(n2);
      const double* v1 = nodes.v + 3 * static_cast<std::size_t>(n1);
      const double zero[3] = {0, 0, 0};
      const double* v2 = grounded_[e] ? zero : nodes.v + 3 * static_cast<std::size_t>(n2);
      double d[3] = {x2[0] - x1[0], x2[1] - x1[1], x2[2] - x1[2]};
      const int mode = axis_.empty() ? 0 : axis_[e].mode;
      double a[3] = {0, 0, 0};
      if (mode != 0) direction(e, nodes.x, a);
      double n[3] = {0, 0, 0}, dl = 0.0, rate = 0.0;
      if (mode == 1 || mode == 3) {
        // Along a vector: deflection = relative displacement projected on it
        // (total for a fixed vector, incremental for one moving with nodes).
        n[0] = a[0], n[1] = a[1], n[2] = a[2];
        rate = dot(n, v2) - dot(n, v1);
        const double* d0 = axis_[e].d0;
        dl = mode == 1 ? dot(n, d) - dot(n, d0) + offset_[e] : dl_[e] + ctx.dt * rate + s;
      } else {
        if (mode != 0) {  // the axis n1-n2 projected on the plane normal to a
          const double da = dot(d, a);
          for (int k = 0; k < 3; ++k) d[k] -= da * a[k];
        }
        const double l = std::sqrt(dot(d, d));
        if (l > 0) n[0] = d[0] / l, n[1] = d[1] / l, n[2] = d[2] / l;
        rate = n[0] * (v2[0] - v1[0]) + n[1] * (v2[1] - v1[1]) + n[2] * (v2[2] - v1[2]);
        dl = l - l0_[e] + offset_[e];
      }
      const double dv[3] = {v2[0] - v1[0], v2[1] - v1[1], v2[2] - v1[2]};
      const double speed = std::sqrt(dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]);
      bool limited = false;
      const double F = section_force(e, dl, rate, speed) + limit_force(e, dl, limited);
      // Trapezoidal work of the axial force over the deflection increment.
      const bool fresh = !fresh_.empty() && fresh_[e];
      if (fresh) fresh_[e] = 0;
      const double de = fresh ? 0.0 : 0.5 * (F + force_[e]) * (dl - dl_[e]);
      out.internal_energy += de;
      if (s != 0.0) {  // the pretensioner's share of de: its work over the shortening (external work)
        const double w = 0.5 * (F + force_[e]) * s;
        out.device_work += w, work_[e] += w;
      }
      force_[e] = F, dl_[e] = dl;
      if (fd_ > 0 && std::abs(dl) > fd_) {  // failure deflection FD
        deleted[e] = 1;
        ++out.deleted_now;
        force_[e] = 0;
        continue;
      }
      // Tension pulls n1 toward n2: f1 += F n, f2 -= F n (internal forces subtracted).
      double* f1 = nodes.f + 3 * static_cast<std::size_t>(n1);
      for (int k = 0; k < 3; ++k) f1[k] += F * n[k];
      if (!grounded_[e]) {
        double* f2 = nodes.f + 3 * static_cast<std::size_t>(n2);
        for (int k = 0; k < 3; ++k) f2[k] -= F * n[k];
      }
      // KD scales stiffness and damping by amp >= 1: dt / amp bounds both steps.
      const double dte = step(e, limited) / magnification(speed);
      if (dte < out.dt_min) out.dt_min = dte, out.dt_min_element = e;
    }
  }

  void output(std::vector<double>& value) const override { value = force_; }
  double output_value(int e) const override { return force_[e]; }
  const char* output_name() const override { return opt_.torsional ? "torsional_moment" : "axial_force"; }
  std::size_t bytes() const override {
    return size() * (2 * sizeof(std::int32_t) + sizeof(int) + 1 + 1 + 5 * sizeof(double) +
                     (kHistory ? sizeof(Point) : 0) + (axis_.empty() ? 0 : sizeof(DiscreteAxis)));
  }

  /// Axial force of block-local element e (tension positive).
  double force(int e) const { return force_[e]; }

  void initialize(const double* x0) override {
    for (int e = 0; e < size(); ++e) {
      dl_[e] = offset_[e];
      force_[e] = opt_.torsional ? section_force(e, dl_[e], 0.0, 0.0) : 0.0;
      if (grounded_[e]) continue;
      const double* a = x0 + 3 * static_cast<std::size_t>(conn[2 * e]);
      const double* b = x0 + 3 * static_cast<std::size_t>(conn[2 * e + 1]);
      double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const int mode = axis_.empty() ? 0 : axis_[e].mode;
      if (mode == 1)
        for (int k = 0; k < 3; ++k) axis_[e].d0[k] = d[k];
      if (mode == 2 || mode == 4) {
        double u[3];
        direction(e, x0, u);
        const double du = dot(d, u);
        for (int k = 0; k < 3; ++k) d[k] -= du * u[k];
      }
      l0_[e] = std::sqrt(dot(d, d));
    }
  }

 private:
  /// S * law with the section's clearance and dynamic magnification.
  /// Called once per element and step: a law with history updates its state.
  double section_force(int e, double dl, double rate, double speed) {
    return scale_[e] * through_clearance(dl, [&](double u) { return law_value(e, u, rate); }) * magnification(speed);
  }
  /// The section's force at deflection dl without rate effects, the law's history unchanged.
  double static_force(int e, double dl) const {
    const double F = through_clearance(dl, [&](double u) {
      if constexpr (kHistory) {
        Point p = point_[e];
        return law_.force(p, u);
      } else {
        return law_.force(u, 0.0);
      }
    });
    bool limited = false;
    return scale_[e] * F + limit_force(e, dl, limited);
  }
  /// The law `value` seen through the section's clearance CL: with CL > 0 only a compression beyond CL
  /// acts, shifted by it.
  template <class Value>
  double through_clearance(double dl, Value&& value) const {
    if (opt_.cl > 0.0) return dl <= -opt_.cl ? std::min(value(dl + opt_.cl), 0.0) : 0.0;
    return value(dl);
  }
  /// CDL/TDL: past a limit a penalty spring of kDeflectionLimitFactor times the
  /// element's stiffness bound resists the excess deflection.
  double limit_force(int e, double dl, bool& limited) const {
    const double kp = kDeflectionLimitFactor * std::abs(scale_[e]) * law_.stiffness();
    double excess = 0.0;
    if (opt_.tdl > 0.0 && dl > opt_.tdl) excess = dl - opt_.tdl;
    if (opt_.cdl > 0.0 && dl < -opt_.cdl) excess = dl + opt_.cdl;
    limited = excess != 0.0;
    return kp * excess;
  }
  /// Stable step of element e; with the limit penalty active the stiffness is
  /// (1 + factor) times the law's, so the spring step shrinks by sqrt(1 + factor).
  double step(int e, bool limited) const {
    return limited ? dt_[e] / std::sqrt(1.0 + kDeflectionLimitFactor) : dt_[e];
  }
  static double dot(const double* p, const double* q) { return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]; }
  /// Unit orientation vector of element e (modes 1-4) at positions x.
  void direction(int e, const double* x, double* a) const {
    const DiscreteAxis& o = axis_[e];
    if (o.mode <= 2) {
      a[0] = o.v[0], a[1] = o.v[1], a[2] = o.v[2];
      return;
    }
    const double* p = x + 3 * static_cast<std::size_t>(o.a);
    const double* q = x + 3 * static_cast<std::size_t>(o.b);
    const double d[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
    const double l = std::sqrt(dot(d, d));
    for (int k = 0; k < 3; ++k) a[k] = l > 0.0 ? d[k] / l : 0.0;
  }
  double law_value(int e, double dl, double rate) {
    if constexpr (kHistory)
      return law_.force(point_[e], dl);
    else
      return law_.force(dl, rate);
  }
  double magnification(double speed) const { return opt_.kd > 0.0 ? 1.0 + opt_.kd * speed / opt_.v0 : 1.0; }

  // DRO 1: twist about the current axis n1-n2 (non-zero length, both nodes free).
  void compute_torsional(int begin, int end, const StepContext& ctx, const NodeArrays& nodes, ChunkResult& out) {
    for (int e = begin; e < end; ++e) {
      if (deleted[e]) continue;
      const std::size_t i1 = 3 * static_cast<std::size_t>(conn[2 * e]), i2 = 3 * static_cast<std::size_t>(conn[2 * e + 1]);
      double n[3];
      if (!axis_.empty() && axis_[e].mode != 0) {
        direction(e, nodes.x, n);  // VID: about the orientation vector (IOP 0 or 2)
      } else {
        const double d[3] = {nodes.x[i2] - nodes.x[i1], nodes.x[i2 + 1] - nodes.x[i1 + 1], nodes.x[i2 + 2] - nodes.x[i1 + 2]};
        const double l = std::sqrt(dot(d, d));
        if (!(l > 0.0)) continue;
        for (int k = 0; k < 3; ++k) n[k] = d[k] / l;
      }
      const double zero[3] = {0, 0, 0};
      const double* w1 = nodes.w + i1;
      const double* w2 = grounded_[e] ? zero : nodes.w + i2;
      const double rate = n[0] * (w2[0] - w1[0]) + n[1] * (w2[1] - w1[1]) + n[2] * (w2[2] - w1[2]);
      const double th = dl_[e] + ctx.dt * rate;  // twist (with the initial OFFSET)
      bool limited = false;
      const double M = section_force(e, th, rate, std::abs(rate)) + limit_force(e, th, limited);
      out.internal_energy += 0.5 * (M + force_[e]) * (th - dl_[e]);  // trapezoidal work
      force_[e] = M, dl_[e] = th;
      if (fd_ > 0 && std::abs(th) > fd_) {  // failure twist FD
        deleted[e] = 1;
        ++out.deleted_now;
        force_[e] = 0;
        continue;
      }
      // A positive twist of n2 relative to n1 is resisted: +M n on n1, -M n on n2.
      for (int k = 0; k < 3; ++k) {
        nodes.m[i1 + k] += M * n[k];
        if (!grounded_[e]) nodes.m[i2 + k] -= M * n[k];
      }
      const double dte = step(e, limited) / magnification(std::abs(rate));
      if (dte < out.dt_min) out.dt_min = dte, out.dt_min_element = e;
    }
  }

  using Point = typename LawPoint<Law>::type;
  static constexpr bool kHistory = requires { typename Law::Point; };
  Law law_;
  std::vector<Point> point_;  // law history per element (empty without one)
  std::vector<double> scale_, offset_;
  std::vector<std::uint8_t> grounded_;
  DiscreteOptions opt_;
  double fd_ = 0;
  std::vector<DiscreteAxis> axis_;
  std::vector<double> l0_, force_, dl_, dt_;
  std::vector<std::uint8_t> fresh_, dormant_;  // switched on this step / switched off (set_active); empty until used
  std::vector<double> pending_, work_;  // SBPRTY 9: shortening for the next pass, work booked over shortenings; empty until used
};

}  // namespace hbm
