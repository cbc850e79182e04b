#pragma once
// Kinematic constraints on the half-step velocity: single-point constraints
// (*BOUNDARY_SPC, *NODE TC) and prescribed motion (velocity, acceleration,
// displacement curves with birth and death).

#include <cstdint>
#include <utility>
#include <vector>

#include "solver/model.hpp"

namespace hbm {

class Constraints {
 public:
  void setup(const Model& model, std::size_t num_nodes);

  /// Enforces constraints on v^{n+1/2} after the unconstrained update.
  /// On entry v holds the unconstrained v^{n+1/2} and x the unconstrained
  /// x^{n+1} = x^n + dt_next v; both are corrected for constrained DOFs.
  /// t_n is the time of x^n. fext holds the applied external forces f^n of
  /// the DOFs that were held before this call (the nodal update books the
  /// work of the others): their work over the constrained motion is added
  /// (none for SPC DOFs, which do not move) and they are cleared. Returns the
  /// work done by the reactions and those forces. accel holds the unconstrained
  /// a^n = f/m on entry; constrained DOFs get the acceleration of their motion
  /// (0 for an SPC, (v^{n+1/2} - v^{n-1/2}) / dt for a prescribed one).
  double apply(double t_n, double dt_center, double dt_prev, double dt_next, const double* x0, const double* mass,
               double* accel, double* x, double* v, double* fext);

  /// Per node, the held DOF bits (null when nothing is constrained); valid
  /// until the next apply.
  const std::uint8_t* held_mask() const { return empty() ? nullptr : held_.data(); }

  /// Holds the angular velocities (3 per node) of rotational SPC DOFs at zero.
  void hold_rotations(double* w) const;

  /// DOFs (bit i = direction i) held by a constraint at time t, per node (for output).
  std::uint8_t held(std::size_t node) const { return held_[node]; }
  bool empty() const { return spc_nodes_.empty() && motion_.empty(); }

 private:
  std::vector<std::uint8_t> spc_;   ///< DofBits per node (translations)
  std::vector<int> spc_nodes_;      ///< nodes with any translational SPC
  std::vector<double> spc_x_;       ///< x^n of spc_nodes_ (3 each), from x0 at the first apply
  std::vector<std::pair<int, std::uint8_t>> rot_spc_;  ///< nodes with rotational SPC, kDofRx.. bits
  std::vector<std::uint8_t> held_;  ///< spc_ | active prescribed DOFs
  std::vector<PrescribedMotion> motion_;
  std::vector<std::uint8_t> motion_was_held_;  ///< per motion_ entry: its DOF was held before this apply
  const Model* model_ = nullptr;
};

}  // namespace hbm
