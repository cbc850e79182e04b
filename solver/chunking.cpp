#include "solver/chunking.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <stdexcept>

namespace hbm {

int default_chunk_size(long num_elements) {
  const auto target = static_cast<unsigned long>(std::max(1L, num_elements / 128));
  return static_cast<int>(std::clamp<unsigned long>(std::bit_floor(target), 64, 4096));
}

ChunkSchedule make_chunk_schedule(const std::vector<SolidBlock*>& blocks, int num_nodes, int chunk_size) {
  ChunkSchedule s;
  for (SolidBlock* b : blocks)
    for (int e = 0; e < b->size(); e += chunk_size) s.chunks.push_back({b, e, std::min(b->size(), e + chunk_size)});

  // Greedy colouring with a bit mask of the colours already touching each node.
  std::vector<std::uint64_t> used(static_cast<std::size_t>(num_nodes), 0);
  for (int ci = 0; ci < static_cast<int>(s.chunks.size()); ++ci) {
    const Chunk& c = s.chunks[ci];
    const int nn = c.block->nodes_per_elem();
    std::uint64_t forbidden = 0;
    for (int k = c.begin * nn; k < c.end * nn; ++k) forbidden |= used[c.block->conn[k]];
    if (~forbidden == 0) throw std::runtime_error("element chunk colouring needs more than 64 colours");
    const int color = std::countr_one(forbidden);
    for (int k = c.begin * nn; k < c.end * nn; ++k) used[c.block->conn[k]] |= std::uint64_t{1} << color;
    if (color >= static_cast<int>(s.colors.size())) s.colors.resize(color + 1);
    s.colors[color].push_back(ci);
  }
  return s;
}

}  // namespace hbm
