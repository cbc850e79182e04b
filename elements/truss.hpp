#pragma once
// *SECTION_BEAM ELFORM 3: two-node truss (axial force only), constant
// cross-section A, logarithmic strain increment from the lengths at t^n and
// t^{n+1}, hypoelastic sigma += E d(eps) (LS-DYNA Theory Manual, truss element).

#include <cmath>
#include <vector>

#include "elements/structural_block.hpp"

namespace hbm {

class TrussBlock final : public StructuralBlock {
 public:
  TrussBlock(double rho, double E, double area, int n) : rho_(rho), E_(E), area_(area) {
    kind = StructuralKind::truss;
    npe = 2;
    stress_.assign(n, 0.0);
    l0_.assign(n, 0.0);
    deleted.assign(n, 0);
  }

  void initialize(const double* x0) override {
    for (int e = 0; e < size(); ++e) l0_[e] = length(x0, e);
  }

  void add_mass(const double*, double* mass, double*) const override {
    for (int e = 0; e < size(); ++e) {
      const double half = 0.5 * rho_ * area_ * l0_[e];
      mass[conn[2 * e]] += half;
      mass[conn[2 * e + 1]] += half;
    }
  }

  void initial_steps(const double*, const double*, const double*, std::vector<double>& dt) override {
    const double c = std::sqrt(E_ / rho_);
    dt.resize(size());
    for (int e = 0; e < size(); ++e) dt[e] = l0_[e] / c;
  }

  void compute(int begin, int end, const StepContext& ctx, const NodeArrays& nodes, ChunkResult& out) override {
    const double c = std::sqrt(E_ / rho_);
    for (int e = begin; e < end; ++e) {
      const std::size_t a = 3 * static_cast<std::size_t>(conn[2 * e]), b = 3 * static_cast<std::size_t>(conn[2 * e + 1]);
      double d1[3], d0[3];  // n1 -> n2 at t^{n+1} and t^n = x - dt v
      for (int k = 0; k < 3; ++k) {
        d1[k] = nodes.x[b + k] - nodes.x[a + k];
        d0[k] = d1[k] - ctx.dt * (nodes.v[b + k] - nodes.v[a + k]);
      }
      const double l1 = std::sqrt(d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2]);
      const double l0 = std::sqrt(d0[0] * d0[0] + d0[1] * d0[1] + d0[2] * d0[2]);
      if (!(l1 > 0.0) || !(l0 > 0.0)) {
        if (out.inverted_element < 0) out.inverted_element = e;
        continue;
      }
      const double deps = std::log(l1 / l0);
      const double s_old = stress_[e];
      const double s = s_old + E_ * deps;
      stress_[e] = s;
      const double F = s * area_;
      // Work of the axial force, trapezoidal in the length increment.
      out.internal_energy += 0.5 * (s_old + s) * area_ * (l1 - l0);
      for (int k = 0; k < 3; ++k) {
        const double fk = F * d1[k] / l1;
        nodes.f[a + k] += fk;
        nodes.f[b + k] -= fk;
      }
      const double dt = l1 / c;
      if (dt < out.dt_min) out.dt_min = dt, out.dt_min_element = e;
    }
  }

  void output(std::vector<double>& value) const override {
    value.resize(size());
    for (int e = 0; e < size(); ++e) value[e] = stress_[e] * area_;
  }
  const char* output_name() const override { return "axial_force"; }
  std::size_t bytes() const override { return size() * (2 * sizeof(std::int32_t) + sizeof(int) + 1 + 2 * sizeof(double)); }

  double axial_stress(int e) const { return stress_[e]; }

 private:
  double length(const double* x, int e) const {
    const double* p = x + 3 * static_cast<std::size_t>(conn[2 * e]);
    const double* q = x + 3 * static_cast<std::size_t>(conn[2 * e + 1]);
    return std::sqrt((q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) + (q[2] - p[2]) * (q[2] - p[2]));
  }

  double rho_, E_, area_;
  std::vector<double> stress_, l0_;
};

}  // namespace hbm
