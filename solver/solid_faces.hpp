#pragma once
// Faces of solid elements (LS-DYNA node order, degenerate tets, wedges and
// pyramids) and the outer faces of a list of solids: the faces used by exactly
// one of them, oriented outward (right-hand rule). Header-only, shared by the
// contact surfaces (contact/surface.cpp) and the airbag surfaces of part sets
// (decks/resolve_airbags.cpp).

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "solver/model.hpp"

namespace hbm::solid_faces {

// Faces of a hexahedron in LS-DYNA node order, outward (right-hand rule).
inline constexpr int kHexFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                        {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

// The LS-DYNA tetrahedron n1 n2 n3 n4 n4 n4 n4 n4 as the degenerate hex
// n1 n2 n3 n3 n4 n4 n4 n4, whose hex faces are the four tet faces.
inline std::array<int, 8> canonical_solid(const std::array<int, 8>& n) {
  if (n[3] == n[4] && n[4] == n[5] && n[5] == n[6] && n[6] == n[7] && n[2] != n[3])
    return {n[0], n[1], n[2], n[2], n[3], n[3], n[3], n[3]};
  return n;
}

// Drops repeated nodes in cyclic order; returns the count of distinct ones.
inline int collapse(std::array<int, 4>& f) {
  std::array<int, 4> out{};
  int k = 0;
  for (int i = 0; i < 4; ++i) {
    const int a = f[static_cast<std::size_t>(i)];
    if (k > 0 && out[static_cast<std::size_t>(k - 1)] == a) continue;
    if (i == 3 && k > 0 && out[0] == a) continue;
    out[static_cast<std::size_t>(k++)] = a;
  }
  if (k == 3) out[3] = out[2];
  f = out;
  return k;
}

using FaceKey = std::array<int, 4>;
inline FaceKey face_key(const std::array<int, 4>& f, int count) {
  FaceKey k = f;
  if (count == 3) k[3] = -1;
  std::sort(k.begin(), k.end());
  return k;
}

// Outward orientation of a face of element nodes `en`: the face's area vector
// 1/2 (x3 - x1) x (x4 - x2) must point away from the element centroid.
inline void orient_outward(std::array<int, 4>& f, const std::array<int, 8>& en, const double* x) {
  double c_e[3] = {0, 0, 0}, c_f[3] = {0, 0, 0};
  for (int i = 0; i < 8; ++i)
    for (int k = 0; k < 3; ++k) c_e[k] += x[3 * en[static_cast<std::size_t>(i)] + k] / 8.0;
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) c_f[k] += x[3 * f[static_cast<std::size_t>(i)] + k] / 4.0;
  double d1[3], d2[3], a[3], d[3];
  for (int k = 0; k < 3; ++k) {
    d1[k] = x[3 * f[2] + k] - x[3 * f[0] + k];
    d2[k] = x[3 * f[3] + k] - x[3 * f[1] + k];
    d[k] = c_f[k] - c_e[k];
  }
  a[0] = d1[1] * d2[2] - d1[2] * d2[1];
  a[1] = d1[2] * d2[0] - d1[0] * d2[2];
  a[2] = d1[0] * d2[1] - d1[1] * d2[0];
  if (a[0] * d[0] + a[1] * d[1] + a[2] * d[2] < 0.0) {  // reverse the cycle, keeping n4 = n3 for triangles
    if (f[3] == f[2])
      f = {f[0], f[2], f[1], f[1]};
    else
      f = {f[0], f[3], f[2], f[1]};
  }
}

/// The outer faces of the solids (faces used by exactly one of them), oriented
/// outward, in a deterministic order (element, then face): (nodes, solid index).
inline std::vector<std::pair<std::array<int, 4>, int>> outer_faces(const Model& m, const std::vector<int>& solids) {
  struct Face {
    FaceKey key;
    std::array<int, 4> n;
    int solid;
  };
  std::vector<Face> faces;
  faces.reserve(6 * solids.size());
  for (const int e : solids) {
    const std::array<int, 8> en = canonical_solid(m.solids.nodes[static_cast<std::size_t>(e)]);
    for (const auto& hf : kHexFaces) {
      std::array<int, 4> f{en[hf[0]], en[hf[1]], en[hf[2]], en[hf[3]]};
      const int count = collapse(f);
      if (count < 3) continue;
      orient_outward(f, en, m.coordinates.data());
      faces.push_back({face_key(f, count), f, e});
    }
  }
  // Faces used by exactly one element: sort by key (stable: element order kept).
  std::vector<std::size_t> order(faces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return faces[a].key < faces[b].key; });
  std::vector<std::uint8_t> outer(faces.size(), 0);
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && faces[order[j]].key == faces[order[i]].key) ++j;
    if (j == i + 1) outer[order[i]] = 1;
    i = j;
  }
  std::vector<std::pair<std::array<int, 4>, int>> out;
  for (std::size_t i = 0; i < faces.size(); ++i)
    if (outer[i]) out.emplace_back(faces[i].n, faces[i].solid);
  return out;
}

}  // namespace hbm::solid_faces
