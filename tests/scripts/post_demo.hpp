#pragma once
// A synthetic 2-block mesh and deterministic state values for the result-file
// tests (GoogleTest, h5py, ParaView, SIGKILL) and the write benchmark.
//
// Nodes: a (nx+1)(ny+1)(nz+1) grid of unit cells (length unit: deck units).
// Block "hex_part1": hex8 cells of the layers k < nz-1 (part 1), two history
// variables. Block "tet_part2": the top layer k = nz-1, each cell split into
// 6 tet4 (part 2), no history variables. Values of state s are closed-form
// functions of (s, index) so readers can check them without the writer.

#include <cmath>
#include <cstdint>
#include <vector>

#include "post/results.hpp"

namespace hbm::demo {

/// Time of state s.
inline double state_time(int s) { return 0.5e-3 * s; }
/// Displacement component c of node i at state s.
inline double displacement(int s, long i, int c) { return 1e-3 * s * (c + 1) + 1e-7 * static_cast<double>(i % 1000); }
/// Velocity component c of node i at state s.
inline double velocity(int s, long i, int c) { return s + 0.25 * c - 1e-6 * static_cast<double>(i % 777); }
/// Stress component c (xx yy zz xy yz zx) of element e of block b at state s.
inline double stress(int s, int b, long e, int c) { return 100.0 * b + 10.0 * c + s + 1e-6 * static_cast<double>(e); }
/// Effective plastic strain of element e of block b at state s.
inline double plastic_strain(int s, int b, long e) { return 1e-3 * s * (1 + b) + 1e-5 * static_cast<double>(e % 100); }
/// History column h of element e of block b at state s.
inline double history(int s, int b, long e, int h) { return -s - 0.5 * h - b + 1e-6 * static_cast<double>(e % 50); }
/// Erosion flag of element e at state s.
inline std::uint8_t deleted(int s, long e) { return (e % 97) < s ? 1 : 0; }

/// The demo mesh with nx*ny*nz cells (nz >= 2).
inline ResultMesh make_mesh(int nx, int ny, int nz) {
  ResultMesh m;
  auto node = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        m.node_ids.push_back(1000 + node(i, j, k));
        m.initial_coordinates.insert(m.initial_coordinates.end(), {double(i), double(j), double(k)});
      }
  ResultMesh::Block hex{"hex_part1", "hex8", 8, {}, {}, {}, {"damage", "triaxiality"}, true, {}};
  ResultMesh::Block tet{"tet_part2", "tet4", 4, {}, {}, {}, {}, true, {}};
  // Kuhn split of a cube (corner index = di + 2 dj + 4 dk) into 6 tets sharing diagonal 0-7.
  const int kuhn[6][4] = {{0, 1, 3, 7}, {0, 1, 7, 5}, {0, 2, 7, 3}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 7, 6}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        int c[8];
        for (int q = 0; q < 8; ++q) c[q] = node(i + (q & 1), j + ((q >> 1) & 1), k + ((q >> 2) & 1));
        if (k < nz - 1) {
          hex.element_ids.push_back(static_cast<int>(hex.element_ids.size()) + 1);
          hex.part_ids.push_back(1);
          // LS-DYNA / VTK hexahedron order: bottom face counter-clockwise, then top face.
          hex.connectivity.insert(hex.connectivity.end(), {c[0], c[1], c[3], c[2], c[4], c[5], c[7], c[6]});
        } else {
          for (const auto& t : kuhn) {
            tet.element_ids.push_back(500000 + static_cast<int>(tet.element_ids.size()));
            tet.part_ids.push_back(2);
            tet.connectivity.insert(tet.connectivity.end(), {c[t[0]], c[t[1]], c[t[2]], c[t[3]]});
          }
        }
      }
  m.blocks = {std::move(hex), std::move(tet)};
  return m;
}

/// Owns the arrays of one state of the demo mesh and hands out a StateView.
struct StateData {
  std::vector<double> coordinates, displacement, velocity;
  struct Block {
    std::vector<double> stress, plastic_strain, history;
    std::vector<std::uint8_t> deleted;
  };
  std::vector<Block> blocks;

  /// Fills the arrays of state s.
  void fill(const ResultMesh& m, int s) {
    const long n = static_cast<long>(m.node_ids.size());
    coordinates.resize(3 * n);
    displacement.resize(3 * n);
    velocity.resize(3 * n);
    for (long i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) {
        displacement[3 * i + c] = demo::displacement(s, i, c);
        coordinates[3 * i + c] = m.initial_coordinates[3 * i + c] + displacement[3 * i + c];
        velocity[3 * i + c] = demo::velocity(s, i, c);
      }
    blocks.resize(m.blocks.size());
    for (std::size_t b = 0; b < m.blocks.size(); ++b) {
      const long e = static_cast<long>(m.blocks[b].element_ids.size());
      const int h = static_cast<int>(m.blocks[b].history_names.size());
      auto& d = blocks[b];
      d.stress.resize(6 * e);
      d.plastic_strain.resize(e);
      d.history.resize(e * h);
      d.deleted.resize(e);
      for (long k = 0; k < e; ++k) {
        for (int c = 0; c < 6; ++c) d.stress[6 * k + c] = demo::stress(s, int(b), k, c);
        d.plastic_strain[k] = demo::plastic_strain(s, int(b), k);
        for (int q = 0; q < h; ++q) d.history[h * k + q] = demo::history(s, int(b), k, q);
        d.deleted[k] = demo::deleted(s, k);
      }
    }
  }

  /// A view of the arrays at the given time.
  StateView view(double time) const {
    StateView v;
    v.time = time;
    v.coordinates = coordinates.data();
    v.displacement = displacement.data();
    v.velocity = velocity.data();
    for (const auto& b : blocks)
      v.blocks.push_back({b.stress.data(), b.plastic_strain.data(), b.history.empty() ? nullptr : b.history.data(),
                          b.deleted.data(), {}});
    return v;
  }
};

/// Glstat row r (energies in deck units).
inline GlstatSample glstat(int r) {
  GlstatSample g;
  g.time = 1e-5 * r;
  g.kinetic_energy = 1.0 + r;
  g.internal_energy = 2.0 + 0.5 * r;
  g.hourglass_energy = 0.01 * r;
  g.damping_energy = 0.001 * r;
  g.external_work = 3.0 + 1.5 * r;
  g.eroded_energy = 0.0001 * r;
  g.total_energy = g.kinetic_energy + g.internal_energy + g.hourglass_energy + g.damping_energy;
  g.energy_ratio = g.total_energy / (3.0 + 1.5 * r);
  g.time_step = 1e-6 * (1.0 + 0.001 * r);
  g.added_mass = 1e-4 * r;
  return g;
}

/// Nodout value of quantity q (0 coordinates .. 3 acceleration), row r, tracked node n, component c.
inline double nodout(int q, int r, long n, int c) { return 1000.0 * q + r + 0.1 * static_cast<double>(n) + 0.01 * c; }

}  // namespace hbm::demo
