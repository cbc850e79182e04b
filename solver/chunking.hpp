#pragma once
// Deterministic parallel assembly: element chunks are coloured so that no two
// chunks of one colour share a node. Colours run one after another, chunks of
// a colour in parallel; each node then receives its contributions in the same
// order for any thread count (cf. OpenRadioss /PARITH/ON).

#include <vector>

#include "elements/element_block.hpp"

namespace hbm {

/// A contiguous range of block-local elements.
struct Chunk {
  ElementBlock* block = nullptr;
  int begin = 0, end = 0;
};

/// Chunks of all blocks, grouped by colour.
struct ChunkSchedule {
  std::vector<Chunk> chunks;              ///< in block order
  std::vector<std::vector<int>> colors;   ///< chunk indices per colour, ascending
};

/// Chunk size for a model of `num_elements`: about num_elements / 128 rounded
/// down to a power of two, within [64, 4096]. Small chunks keep a small model
/// parallel; large ones cut the number of colours (barriers) and per-chunk
/// overhead in a large one. It depends on the model only, never on the thread
/// count, so results stay bitwise identical for any number of threads.
int default_chunk_size(long num_elements);

/// Splits blocks into chunks of at most chunk_size elements and colours them greedily.
ChunkSchedule make_chunk_schedule(const std::vector<ElementBlock*>& blocks, int num_nodes, int chunk_size);

}  // namespace hbm
