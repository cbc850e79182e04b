#pragma once
// Builds the structural element blocks (trusses, discrete springs and
// dampers) of a Model: one block per part, with its law compiled in.

#include <memory>
#include <string>
#include <vector>

#include "elements/structural_block.hpp"
#include "solver/model.hpp"

namespace hbm {

/// Keyword, deck id and card of block-local element e of a structural block.
struct ElementRef {
  const char* keyword;
  int id;
  SourceLoc loc;
};
ElementRef element_ref(const Model& m, const StructuralBlock& b, int e);

/// Throws SetupError naming keyword, id, file:line and field for what cannot
/// be honoured (unsupported formulation, option or material on an element kind).
std::vector<std::unique_ptr<StructuralBlock>> build_structural_blocks(const Model& model, std::vector<std::string>& notes);

}  // namespace hbm
