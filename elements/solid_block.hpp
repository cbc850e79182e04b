#pragma once
// A batch of solid elements of one part: one element formulation, one
// material law. The solver calls compute() over contiguous element ranges
// (chunks); one virtual call per chunk, never per element.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "elements/element_block.hpp"
#include "solver/tensor.hpp"

namespace hbm {

/// Element formulations of *SECTION_SOLID that hbm implements.
enum class SolidFormulation {
  hex8_uniform,    ///< ELFORM 1: one-point, Flanagan-Belytschko hourglass control
  hex8_selective,  ///< ELFORM 2: 2x2x2 Gauss, mean dilatation (selectively reduced)
  tet4,            ///< ELFORM 10 (and degenerate ELFORM 1/2 tets): constant strain
  tet4_nodal,      ///< ELFORM 13: constant strain tet, volumetric strain averaged over the nodes (Bonet-Burton)
};

/// Number of nodes an element of the formulation uses.
constexpr int nodes_per_element(SolidFormulation f) {
  return f == SolidFormulation::tet4 || f == SolidFormulation::tet4_nodal ? 4 : 8;
}

/// Hourglass control of a one-point hex block (resolved *HOURGLASS / *CONTROL_HOURGLASS).
struct HourglassControl {
  int ihq = 1;      ///< 1..5
  double qm = 0.1;  ///< coefficient QM (QH)
};

class SolidBlock : public ElementBlock {
 public:
  /// Stores the reference geometry (after conn is set) and returns the
  /// initial element volumes (for lumped mass and the inverted-element check).
  virtual void initialize(const double* x0, std::vector<double>& volume) = 0;

  /// Stable steps of the undeformed elements at rest, as the element pass computes them
  /// (free-surface factor, linear bulk viscosity Q2, hourglass damping; no mass scaling).
  virtual void initial_steps(const double* x0, double q2, std::vector<double>& dt) const = 0;

  /// Sets the free-surface factors F_e of the step (step_scale) from the
  /// assembled nodal masses; hexahedra only (elements/hex8_step.hpp).
  virtual void set_step_scales(const double* /*x0*/, const double* /*mass*/) {}

  /// Element-average Cauchy stress (E*6), plastic strain (E) and history (E*H) for output.
  virtual void output(std::vector<double>& stress, std::vector<double>& plastic_strain,
                      std::vector<double>& history) const = 0;
  virtual std::vector<std::string> history_names() const = 0;

  /// Integration points per element (history.h5 /elout).
  virtual int points() const = 0;
  /// Cauchy stress (6 per point: xx yy zz xy yz zx, global axes) and effective plastic
  /// strain (1 per point) of block-local element e, into stress[6 points()] and
  /// plastic[points()]. Output times only (solver/element_output.cpp), never in the element pass.
  virtual void point_values(int e, double* stress, double* plastic) const = 0;

  /// Reference density of the block's material.
  virtual double density() const = 0;
  /// rho*c^2 of the undeformed material, for the initial step estimate.
  virtual double initial_wave_modulus() const = 0;
  /// Whether the material can fail (then inverted elements erode instead of stopping the run).
  virtual bool erodes() const = 0;

  /// Optional pre-pass before the element pass of a cycle (ELFORM 13: element
  /// volumes, then nodal volume ratios). prepass_phases() phases run one after
  /// another, each over work items [0, prepass_size(phase)) split into ranges
  /// that may run in parallel; prepass() for a range writes only the block's
  /// own per-item slots, so results do not depend on the thread count. The
  /// solver runs it on the coordinates x^{n+1} the following compute() sees.
  virtual int prepass_phases() const { return 0; }
  virtual int prepass_size(int /*phase*/) const { return 0; }
  virtual void prepass(int /*phase*/, int /*begin*/, int /*end*/, const NodeArrays& /*nodes*/) {}

  /// Bytes of per-element state owned by the block.
  virtual std::size_t bytes() const = 0;

  SolidFormulation formulation = SolidFormulation::hex8_uniform;
  std::vector<double> mass_scale;  ///< per element (rho_scaled/rho); empty: no mass scaling
  std::vector<double> step_scale;  ///< per element free-surface factor F_e <= 1 of the step; empty: 1
};

}  // namespace hbm
