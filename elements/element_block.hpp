#pragma once
// What every element block shares with the solver: the chunked element pass
// (one virtual call per chunk, never per element), connectivity for the
// chunk colouring, and the nodal arrays and step data the pass works on.

#include <cstdint>
#include <vector>

namespace hbm {

/// Interleaved nodal arrays (x0 y0 z0 x1 ...), owned by the solver.
struct NodeArrays {
  const double* x = nullptr;   ///< current coordinates x^{n+1}
  const double* v = nullptr;   ///< velocities v^{n+1/2}
  const double* x0 = nullptr;  ///< initial coordinates
  double* f = nullptr;         ///< force accumulator (internal forces are subtracted)
  const double* w = nullptr;   ///< angular velocities w^{n+1/2} (global axes); null without rotational DOFs
  double* m = nullptr;         ///< moment accumulator (internal moments are subtracted); null likewise
};

/// What an element pass needs to know about the step.
struct StepContext {
  double dt = 0.0;    ///< dt^{n+1/2}: the increment from x^n to x^{n+1} (0 on the initial pass)
  double time = 0.0;  ///< t^{n+1}
  double q1 = 1.5, q2 = 0.06;  ///< bulk viscosity (quadratic, linear)
};

/// Per-chunk reductions, summed by the solver in chunk order (deterministic).
struct ChunkResult {
  double dt_min = 1e300;        ///< smallest stable element step (before TSSFAC)
  int dt_min_element = -1;      ///< block-local index of that element
  double internal_energy = 0.0; ///< increment over this step (incl. bulk viscosity)
  double hourglass_energy = 0.0;
  double eroded_energy = 0.0;   ///< internal energy of elements deleted this step
  double device_work = 0.0;     ///< external work of devices acting in the pass (a pretensioner shortening a spring)
  int inverted_element = -1;    ///< block-local index of an element with V <= 0 that cannot erode
  int deleted_now = 0;
};

/// A batch of elements of one kind, part and material law.
class ElementBlock {
 public:
  virtual ~ElementBlock() = default;

  /// Element pass over block-local elements [begin, end): internal forces
  /// (and moments) accumulated into nodes, internal energy, stable step.
  virtual void compute(int begin, int end, const StepContext& ctx, const NodeArrays& nodes, ChunkResult& out) = 0;

  int part_index = -1;
  int npe = 8;                     ///< nodes per element in conn
  std::vector<int> element_index;  ///< into the Model's element arrays of this kind, per block-local element
  std::vector<std::int32_t> conn;  ///< npe node indices per element
  std::vector<std::uint8_t> deleted;
  /// Schedule the whole block as one chunk: its connectivity may change at run
  /// time among its own nodes (belt elements passing a slipring), which the
  /// chunk colouring, done once, must not see.
  bool one_chunk = false;

  int size() const { return static_cast<int>(element_index.size()); }
  int nodes_per_elem() const { return npe; }
};

}  // namespace hbm
