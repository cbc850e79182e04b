#pragma once
// *DATABASE_CROSS_SECTION_PLANE / _SET: the force and moment transmitted
// through a section (history.h5 /secforc; docs/theory/cross-sections.md).
//
// A section is a set of elements and a set of nodes ("section nodes"); its
// force is minus the sum of the forces those elements exert on those nodes,
// F = -sum_e sum_{a in N} f_e^a, which for a PLANE section (N = the nodes of
// the cut elements on the positive side) is the force the positive side
// exerts on the negative side, and in statics the resultant of the loads on
// the positive side. M = -sum (x_a - c) x f_e^a + m_e^a about the centroid c
// of the section nodes (current coordinates).
//
// The forces are the element pass's own: at capture cycles the solver runs
// the section elements one at a time into a scratch array and adds that to
// the nodal forces in the same order (bitwise the same run); no element is
// evaluated twice and no element state changes.

#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "elements/element_block.hpp"
#include "solver/chunking.hpp"
#include "solver/model.hpp"

namespace hbm {

class SolidBlock;
class StructuralBlock;

class CrossSections {
 public:
  CrossSections() = default;
  /// Finds the section elements in the blocks and the section nodes (plane
  /// sections: at the initial coordinates x0); throws std::invalid_argument
  /// naming the section when it holds no computed element.
  CrossSections(const Model& m, const double* x0, const std::vector<const ElementBlock*>& solid_blocks,
                const std::vector<const ElementBlock*>& structural_blocks, std::size_t num_nodes, bool rotations);

  bool empty() const { return sections_.empty(); }
  std::size_t size() const { return sections_.size(); }
  const std::vector<int>& ids() const { return ids_; }

  /// Marks the chunks of the schedule that hold section elements.
  void attach(const ChunkSchedule& schedule);
  /// Whether chunk k holds section elements (attach() first).
  bool in_chunk(std::size_t k) const { return !chunk_elements_.empty() && !chunk_elements_[k].empty(); }
  /// The element pass of chunk k with its section elements one at a time:
  /// their nodal forces (and moments) are recorded, then added to nodes.f (nodes.m).
  void compute_chunk(std::size_t k, const Chunk& c, const StepContext& ctx, const NodeArrays& nodes,
                     ChunkResult& out);
  /// After the pass: resultants about the centroids at coordinates x (S*3 each).
  void update(double time, const double* x);

  double time() const { return time_; }  ///< of the last update (-1: none)
  const std::vector<double>& force() const { return force_; }
  const std::vector<double>& moment() const { return moment_; }
  const std::vector<double>& centroid() const { return centroid_; }
  /// Section s: its elements (slots) and nodes, for tests.
  std::size_t num_elements(std::size_t s) const { return sections_[s].elements; }
  const std::vector<int>& nodes(std::size_t s) const { return sections_[s].nodes; }

 private:
  struct Slot {  ///< one section element: where it is and its last nodal forces
    const ElementBlock* block = nullptr;
    int local = 0;
    std::vector<double> f, m;  ///< npe*3 each
  };
  struct Term {  ///< element slot, node position a in it
    int slot = 0;
    int a = 0;
  };
  struct Section {
    std::vector<int> nodes;   ///< section nodes (model indices), sorted
    std::vector<Term> terms;  ///< (slot, node position) pairs whose node is a section node
    std::size_t elements = 0;  ///< section elements
  };
  int slot_of(const ElementBlock* b, int local);

  std::vector<int> ids_;
  std::vector<Section> sections_;
  std::vector<Slot> slots_;
  std::map<std::pair<const ElementBlock*, int>, int> slot_index_;  ///< set-up only
  std::vector<std::vector<std::pair<int, int>>> chunk_elements_;  ///< per chunk: (local element, slot), ascending
  std::vector<double> scratch_f_, scratch_m_;
  bool rotations_ = false;
  double time_ = -1.0;
  std::vector<double> force_, moment_, centroid_;
};

}  // namespace hbm
