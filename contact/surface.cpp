#include "contact/surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <type_traits>

#include "solver/solid_faces.hpp"

namespace hbm {

namespace {

// Solid faces: solver/solid_faces.hpp (shared with the airbag surfaces).
using solid_faces::collapse;
using solid_faces::face_key;
using solid_faces::FaceKey;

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
  std::vector<RawSegment> out;
  for (const auto& [n, e] : solid_faces::outer_faces(m, solids)) out.push_back({n, e, -1});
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
