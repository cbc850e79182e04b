#pragma once

#include <cstdint>

namespace hbm {

/// Where a card came from: index into Model::files and a 1-based line number.
struct SourceLoc {
  std::int32_t file = -1;
  std::int32_t line = 0;
};

}  // namespace hbm
