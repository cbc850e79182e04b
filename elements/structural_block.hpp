#pragma once
// Element blocks other than solids: trusses, discrete springs and dampers,
// and (through the same interface) shells and beams. Unlike a solid block
// such a block computes its own nodal masses and rotational inertias, and its
// stable step may depend on the nodal masses (springs have no mass).

#include <string>
#include <vector>

#include "elements/element_block.hpp"

namespace hbm {

/// What kind of structural element a block holds (for messages and output).
enum class StructuralKind { truss, discrete, shell, membrane, beam, shell_tri, seatbelt };

class StructuralBlock : public ElementBlock {
 public:
  /// Stores the reference geometry (after conn is set).
  virtual void initialize(const double* x0) = 0;

  /// Adds the block's lumped nodal masses (and rotational inertias when
  /// `inertia` is not null) at the reference geometry.
  virtual void add_mass(const double* x0, double* mass, double* inertia) const = 0;

  /// Stable steps at the reference geometry given the final nodal masses
  /// (and inertias, null without rotational DOFs), per block-local element.
  /// A block whose step depends on the masses keeps what it needs.
  virtual void initial_steps(const double* x0, const double* mass, const double* inertia, std::vector<double>& dt) = 0;

  /// Whether the elements act on rotational DOFs (moments, angular velocity).
  virtual bool rotational() const { return false; }

  /// Per element: the scalar result written to states.h5 (axial force for
  /// trusses and springs), E values.
  virtual void output(std::vector<double>& value) const = 0;
  /// That result of block-local element e alone (sensors read one element
  /// per cycle); blocks that keep it per element override the full copy.
  virtual double output_value(int e) const {
    std::vector<double> v;
    output(v);
    return v[static_cast<std::size_t>(e)];
  }
  /// The name of that result ("axial_force").
  virtual const char* output_name() const = 0;

  /// All per-element results written to states.h5, the first being
  /// output_name(); blocks with more (shell resultants) override both.
  virtual std::vector<std::string> output_names() const { return {output_name()}; }
  /// One E-vector per entry of output_names().
  virtual void outputs(std::vector<std::vector<double>>& values) const {
    values.resize(1);
    output(values[0]);
  }

  /// Stress points per element of history.h5 /elout (shells: in-plane points x
  /// through-thickness points); 0: the block's elements have no element output.
  virtual int points() const { return 0; }
  /// Stress (6 per point: xx yy zz xy yz zx; shells in the element's co-rotational
  /// frame, zz = 0) and effective plastic strain (1 per point, 0 for laws without)
  /// of block-local element e. Output times only (solver/element_output.cpp).
  virtual void point_values(int /*e*/, double* /*stress*/, double* /*plastic*/) const {}

  /// Bytes of per-element state owned by the block.
  virtual std::size_t bytes() const = 0;

  /// Switches element e on or off between element passes (the springs of
  /// *ELEMENT_SEATBELT_PRETENSIONER SBPRTY 2 and 3); false: not supported.
  virtual bool set_active(int, bool) { return false; }

  /// *ELEMENT_SEATBELT_PRETENSIONER SBPRTY 9 (docs/theory/seatbelts.md): whether element e's free
  /// length can be shortened (a translational spring with stiffness).
  virtual bool can_shorten(int) const { return false; }
  /// Element e's static force (tension positive) at its last pass's deflection with the free length
  /// shortened by q more.
  virtual double shortened_force(int, double) const { return 0.0; }
  /// Shortens element e's free length by s >= 0 from the next pass on; that pass books the work of
  /// its force over s (trapezoidal) in ChunkResult::device_work and in shortening_work(e).
  virtual void shorten(int, double) {}
  /// The work booked so far over element e's shortenings.
  virtual double shortening_work(int) const { return 0.0; }

  StructuralKind kind = StructuralKind::truss;
};

}  // namespace hbm
