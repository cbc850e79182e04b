#include "solver/constraints.hpp"

#include "solver/loads.hpp"

namespace hbm {

void Constraints::setup(const Model& model, std::size_t num_nodes) {
  model_ = &model;
  spc_.assign(num_nodes, 0);
  std::vector<std::uint8_t> rot(num_nodes, 0);
  for (const Spc& s : model.spcs) {
    spc_[s.node] |= s.dofs & (kDofX | kDofY | kDofZ);
    rot[s.node] |= s.dofs & (kDofRx | kDofRy | kDofRz);
  }
  for (std::size_t i = 0; i < num_nodes; ++i)
    if (rot[i]) rot_spc_.emplace_back(static_cast<int>(i), rot[i]);
  for (std::size_t i = 0; i < num_nodes; ++i)
    if (spc_[i]) spc_nodes_.push_back(static_cast<int>(i));
  held_ = spc_;
  motion_ = model.prescribed;
}

void Constraints::hold_rotations(double* w) const {
  for (const auto& [node, bits] : rot_spc_)
    for (int k = 0; k < 3; ++k)
      if (bits & (kDofRx << k)) w[3 * static_cast<std::size_t>(node) + k] = 0.0;
}

double Constraints::apply(double t_n, double dt_center, double dt_prev, double dt_next, const double* x0,
                          const double* mass, double* accel, double* x, double* v, double* fext) {
  // SPC DOFs go back to their stored x^n exactly (x - dt v would differ from
  // it by round-off, and a fixed node would creep).
  if (spc_x_.empty()) {
    spc_x_.resize(3 * spc_nodes_.size());
    for (std::size_t s = 0; s < spc_nodes_.size(); ++s)
      for (int i = 0; i < 3; ++i) spc_x_[3 * s + i] = x0[3 * static_cast<std::size_t>(spc_nodes_[s]) + i];
  }
  for (std::size_t s = 0; s < spc_nodes_.size(); ++s) {
    const int n = spc_nodes_[s];
    for (int i = 0; i < 3; ++i) {
      if (!(spc_[n] & (1u << i))) continue;
      const std::size_t k = 3 * static_cast<std::size_t>(n) + i;
      x[k] = spc_x_[3 * s + i];
      v[k] = 0.0;
      accel[k] = 0.0;
      fext[k] = 0.0;  // a load on a fixed DOF does no work
    }
  }
  double work = 0.0;
  const double t_half = t_n + 0.5 * dt_next;
  motion_was_held_.resize(motion_.size());
  for (std::size_t i = 0; i < motion_.size(); ++i)
    motion_was_held_[i] = (held_[motion_[i].node] >> (motion_[i].dof - 1)) & 1u;
  for (std::size_t i = 0; i < motion_.size(); ++i) {
    const PrescribedMotion& p = motion_[i];
    const std::size_t k = 3 * static_cast<std::size_t>(p.node) + (p.dof - 1);
    const bool active = t_n >= p.birth && t_n <= p.death;
    const std::uint8_t bit = static_cast<std::uint8_t>(1u << (p.dof - 1));
    held_[p.node] = active ? (held_[p.node] | bit) : static_cast<std::uint8_t>((held_[p.node] & ~bit) | spc_[p.node]);
    const double v_free = v[k];
    const double v_old = v_free - dt_center * accel[k];
    // A load on a DOF held during the nodal update works over the motion the DOF finally makes.
    auto book_load = [&](double v_final) {
      if (!motion_was_held_[i]) return;
      work += fext[k] * 0.5 * (dt_prev * v_old + dt_next * v_final);
      fext[k] = 0.0;
    };
    if (!active) {
      book_load(v_free);
      continue;
    }
    const double xn = x[k] - dt_next * v_free;
    double v_new = v_free;
    switch (p.kind) {
      case PrescribedMotion::Kind::velocity:
        v_new = scaled_curve(*model_, p.curve_index, p.sf, t_half);
        break;
      case PrescribedMotion::Kind::acceleration:
        v_new = (v_free - dt_center * accel[k]) + dt_center * scaled_curve(*model_, p.curve_index, p.sf, t_n);
        break;
      case PrescribedMotion::Kind::displacement: {
        const double target = x0[k] + scaled_curve(*model_, p.curve_index, p.sf, t_n + dt_next);
        v_new = dt_next > 0.0 ? (target - xn) / dt_next : 0.0;
        break;
      }
    }
    // Reaction impulse m (v_new - v_free): its work with the mean of the old
    // and new velocity, for equal steps the work of the reaction force over
    // the centred interval, and exact for a velocity jump at the start
    // (where the centred interval is half a step).
    work += mass[p.node] * (v_new - v_free) * 0.5 * (v_old + v_new);
    book_load(v_new);
    v[k] = v_new;
    x[k] = xn + dt_next * v_new;
    if (dt_center > 0.0) accel[k] = (v_new - v_old) / dt_center;  // the motion's a^n (sensors and output see it)
  }
  // A prescribed motion may move an SPC DOF; it stays where it was left.
  if (!motion_.empty())
    for (std::size_t s = 0; s < spc_nodes_.size(); ++s)
      for (int i = 0; i < 3; ++i) spc_x_[3 * s + i] = x[3 * static_cast<std::size_t>(spc_nodes_[s]) + i];
  return work;
}

}  // namespace hbm
