#include "solver/chunking.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <stdexcept>
#include <utility>

namespace hbm {

int default_chunk_size(long num_elements) {
  const auto target = static_cast<unsigned long>(std::max(1L, num_elements / 128));
  return static_cast<int>(std::clamp<unsigned long>(std::bit_floor(target), 64, 4096));
}

ChunkSchedule make_chunk_schedule(const std::vector<ElementBlock*>& blocks, int num_nodes, int chunk_size) {
  ChunkSchedule s;
  for (ElementBlock* b : blocks) {
    const int size = b->one_chunk ? std::max(b->size(), 1) : chunk_size;
    for (int e = 0; e < b->size(); e += size) s.chunks.push_back({b, e, std::min(b->size(), e + size)});
  }

  // Greedy colouring with a bit mask of the colours already touching each
  // 64-byte line of the interleaved force array: chunks of one colour then
  // share no node and no cache line (no false sharing between threads).
  // Node n occupies doubles 3n..3n+2, i.e. lines 3n/8 and (3n+2)/8.
  std::vector<std::uint64_t> used((3 * static_cast<std::size_t>(num_nodes) + 7) / 8 + 1, 0);
  auto lines = [](std::int32_t n) { return std::pair<std::size_t, std::size_t>{3 * std::size_t(n) / 8, (3 * std::size_t(n) + 2) / 8}; };
  for (int ci = 0; ci < static_cast<int>(s.chunks.size()); ++ci) {
    const Chunk& c = s.chunks[ci];
    const int nn = c.block->nodes_per_elem();
    std::uint64_t forbidden = 0;
    for (int k = c.begin * nn; k < c.end * nn; ++k) {
      const auto [a, b] = lines(c.block->conn[k]);
      forbidden |= used[a] | used[b];
    }
    if (~forbidden == 0) throw std::runtime_error("element chunk colouring needs more than 64 colours");
    const int color = std::countr_one(forbidden);
    for (int k = c.begin * nn; k < c.end * nn; ++k) {
      const auto [a, b] = lines(c.block->conn[k]);
      used[a] |= std::uint64_t{1} << color;
      used[b] |= std::uint64_t{1} << color;
    }
    if (color >= static_cast<int>(s.colors.size())) s.colors.resize(color + 1);
    s.colors[color].push_back(ci);
  }
  return s;
}

}  // namespace hbm
