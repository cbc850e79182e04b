#include "contact/surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <type_traits>

namespace hbm {

namespace {

// Faces of a hexahedron in LS-DYNA node order, outward (right-hand rule).
constexpr int kHexFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

// The LS-DYNA tetrahedron n1 n2 n3 n4 n4 n4 n4 n4 as the degenerate hex
// n1 n2 n3 n3 n4 n4 n4 n4, whose hex faces are the four tet faces.
std::array<int, 8> canonical_solid(const std::array<int, 8>& n) {
  if (n[3] == n[4] && n[4] == n[5] && n[5] == n[6] && n[6] == n[7] && n[2] != n[3])
    return {n[0], n[1], n[2], n[2], n[3], n[3], n[3], n[3]};
  return n;
}

// Drops repeated nodes in cyclic order; returns the count of distinct ones.
int collapse(std::array<int, 4>& f) {
  std::array<int, 4> out{};
  int k = 0;
  for (int i = 0; i < 4; ++i) {
    const int a = f[i];
    if (k > 0 && out[k - 1] == a) continue;
    if (i == 3 && k > 0 && out[0] == a) continue;
    out[k++] = a;
  }
  if (k == 3) out[3] = out[2];
  f = out;
  return k;
}

using FaceKey = std::array<int, 4>;
FaceKey face_key(const std::array<int, 4>& f, int count) {
  FaceKey k = f;
  if (count == 3) k[3] = -1;
  std::sort(k.begin(), k.end());
  return k;
}

void sub(const double* a, const double* b, double* r) {
  for (int k = 0; k < 3; ++k) r[k] = a[k] - b[k];
}
void cross(const double* a, const double* b, double* r) {
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}
double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Area vector 1/2 (x3 - x1) x (x4 - x2) (triangles: x4 = x3).
void area_vector(const std::array<int, 4>& n, const double* x, double* a) {
  double d1[3], d2[3];
  sub(&x[3 * n[2]], &x[3 * n[0]], d1);
  sub(&x[3 * n[3]], &x[3 * n[1]], d2);
  cross(d1, d2, a);
  for (int k = 0; k < 3; ++k) a[k] *= 0.5;
}

// Outward orientation of a face of element nodes `en` (count distinct nodes).
void orient_outward(std::array<int, 4>& f, const std::array<int, 8>& en, const double* x) {
  double c_e[3] = {0, 0, 0}, c_f[3] = {0, 0, 0}, a[3];
  for (int i = 0; i < 8; ++i)
    for (int k = 0; k < 3; ++k) c_e[k] += x[3 * en[i] + k] / 8.0;
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) c_f[k] += x[3 * f[i] + k] / 4.0;
  area_vector(f, x, a);
  double d[3];
  sub(c_f, c_e, d);
  if (dot(a, d) < 0.0) {  // reverse the cycle, keeping n4 = n3 for triangles
    if (f[3] == f[2]) f = {f[0], f[2], f[1], f[1]};  // triangle a b c -> a c b (n4 = n3)
    else f = {f[0], f[3], f[2], f[1]};
  }
}

std::vector<int> part_solids(const Model& m, const std::vector<int>& parts_sorted) {
  std::vector<int> out;
  for (std::size_t e = 0; e < m.solids.size(); ++e)
    if (parts_sorted.empty() || std::binary_search(parts_sorted.begin(), parts_sorted.end(), m.solids.part_index[e]))
      out.push_back(static_cast<int>(e));
  return out;
}

std::vector<int> part_shells(const Model& m, const std::vector<int>& parts_sorted) {
  std::vector<int> out;
  for (std::size_t e = 0; e < m.shells.size(); ++e)
    if (parts_sorted.empty() || std::binary_search(parts_sorted.begin(), parts_sorted.end(), m.shells.part_index[e]))
      out.push_back(static_cast<int>(e));
  return out;
}

RawSegment shell_segment(const Model& m, int e) {
  RawSegment s;
  s.n = m.shells.nodes[e];
  collapse(s.n);
  s.shell = e;
  return s;
}

}  // namespace

std::vector<RawSegment> outer_solid_faces(const Model& m, const std::vector<int>& solids) {
  struct Face {
    FaceKey key;
    RawSegment seg;
  };
  std::vector<Face> faces;
  faces.reserve(6 * solids.size());
  for (const int e : solids) {
    const std::array<int, 8> en = canonical_solid(m.solids.nodes[e]);
    for (const auto& hf : kHexFaces) {
      std::array<int, 4> f{en[hf[0]], en[hf[1]], en[hf[2]], en[hf[3]]};
      const int count = collapse(f);
      if (count < 3) continue;
      orient_outward(f, en, m.coordinates.data());
      faces.push_back({face_key(f, count), {f, e, -1}});
    }
  }
  // Faces used by exactly one element: sort by key (stable: element order kept).
  std::vector<std::size_t> order(faces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return faces[a].key < faces[b].key; });
  std::vector<std::uint8_t> outer(faces.size(), 0);
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && faces[order[j]].key == faces[order[i]].key) ++j;
    if (j == i + 1) outer[order[i]] = 1;
    i = j;
  }
  std::vector<RawSegment> out;
  for (std::size_t i = 0; i < faces.size(); ++i)
    if (outer[i]) out.push_back(faces[i].seg);
  return out;
}

std::vector<RawSegment> side_segments(const Model& m, const ContactSide& side) {
  std::vector<int> parts;
  switch (side.type) {
    case ContactSetType::node_set:
    case ContactSetType::none: return {};
    case ContactSetType::shell_set: {
      std::vector<RawSegment> out;
      for (const int e : m.shell_sets.at(side.index).elements) out.push_back(shell_segment(m, e));
      return out;
    }
    case ContactSetType::segment_set: {
      // Each segment is matched to the solid face or shell it lies on (stiffness, outward normal).
      std::map<FaceKey, RawSegment> faces;
      std::vector<int> all_solids(m.solids.size());
      for (std::size_t e = 0; e < all_solids.size(); ++e) all_solids[e] = static_cast<int>(e);
      for (const RawSegment& f : outer_solid_faces(m, all_solids))
        faces.emplace(face_key(f.n, f.n[3] == f.n[2] ? 3 : 4), f);
      for (std::size_t e = 0; e < m.shells.size(); ++e) {
        const RawSegment s = shell_segment(m, static_cast<int>(e));
        faces.emplace(face_key(s.n, s.n[3] == s.n[2] ? 3 : 4), s);
      }
      const SegmentSet& set = m.segment_sets.at(side.index);
      std::vector<RawSegment> out;
      for (std::array<int, 4> n : set.segments) {
        const int count = collapse(n);
        const auto it = count >= 3 ? faces.find(face_key(n, count)) : faces.end();
        if (it == faces.end())
          throw std::invalid_argument(fmt::format(
              "*SET_SEGMENT {}: segment {} {} {} {} is not an outer face of a solid element or a shell", set.id,
              m.node_ids[n[0]], m.node_ids[n[1]], m.node_ids[n[2]], m.node_ids[n[3]]));
        RawSegment s = it->second;
        if (s.shell >= 0) s.n = n;  // a shell segment keeps the set's orientation
        out.push_back(s);
      }
      return out;
    }
    case ContactSetType::part: parts = {side.index}; break;
    case ContactSetType::part_set: parts = m.part_sets.at(side.index).parts; break;
    case ContactSetType::all: break;
  }
  std::sort(parts.begin(), parts.end());
  if (side.type != ContactSetType::all && parts.empty()) return {};
  std::vector<RawSegment> out = outer_solid_faces(m, part_solids(m, parts));
  for (const int e : part_shells(m, parts)) out.push_back(shell_segment(m, e));
  return out;
}

std::vector<int> side_nodes(const Model& m, const ContactSide& side, const std::vector<RawSegment>& segments) {
  std::vector<int> out;
  if (side.type == ContactSetType::node_set) {
    out = m.node_sets.at(side.index).nodes;
  } else {
    for (const RawSegment& s : segments) out.insert(out.end(), s.n.begin(), s.n.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {
template <class P>
double bulk_of(const P& p) {
  if constexpr (requires { p.E; p.nu; }) {
    return p.E > 0.0 && p.nu < 0.5 ? p.E / (3.0 * (1.0 - 2.0 * p.nu)) : 0.0;
  } else if constexpr (requires { p.e; p.pr; }) {
    return p.e > 0.0 && p.pr < 0.5 ? p.e / (3.0 * (1.0 - 2.0 * p.pr)) : 0.0;
  } else if constexpr (requires { p.K; }) {
    return p.K;
  } else if constexpr (requires { p.ea; p.prba; }) {
    // EA 0: a 2D belt's internal fabric, whose edges carry the longitudinal modulus, kept in EC
    // (decks/resolve_belts.cpp); EB if it has none.
    const double e = p.ea > 0.0 ? p.ea : p.ec > 0.0 ? p.ec : p.eb;
    return e > 0.0 && p.prba < 0.5 ? e / (3.0 * (1.0 - 2.0 * p.prba)) : 0.0;
  } else {
    return 0.0;
  }
}
}  // namespace

double contact_bulk_modulus(const Material& mat) {
  return std::visit([](const auto& p) { return bulk_of(p); }, mat.params);
}

double solid_volume(const std::array<int, 8>& n, const double* x) {
  static constexpr double kSign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                         {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const double g = 1.0 / std::sqrt(3.0);
  double vol = 0.0;
  for (int q = 0; q < 8; ++q) {
    const double xi[3] = {kSign[q][0] * g, kSign[q][1] * g, kSign[q][2] * g};
    double J[3][3] = {};
    for (int a = 0; a < 8; ++a) {
      double dN[3];
      for (int d = 0; d < 3; ++d) {
        dN[d] = 0.125 * kSign[a][d];
        for (int o = 0; o < 3; ++o)
          if (o != d) dN[d] *= 1.0 + kSign[a][o] * xi[o];
      }
      for (int d = 0; d < 3; ++d)
        for (int k = 0; k < 3; ++k) J[d][k] += dN[d] * x[3 * n[a] + k];
    }
    vol += J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) - J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
           J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
  }
  return vol;  // Gauss weights are 1
}

double segment_area(const std::array<int, 4>& n, const double* x) {
  double a[3];
  area_vector(n, x, a);
  return std::sqrt(dot(a, a));
}

}  // namespace hbm
