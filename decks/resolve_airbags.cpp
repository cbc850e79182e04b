// Resolution of the control-volume airbags (docs/theory/airbags.md): ids, the
// curves, the surface (segment set, or the shells and the solids' outer faces of
// a part set) checked to be closed and consistently oriented, and turned outward
// when its volume comes out negative.

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <utility>
#include <variant>

#include "decks/resolve.hpp"
#include "solver/segment_geometry.hpp"
#include "solver/solid_faces.hpp"

namespace hbm::deck {
namespace {

/// The corners of a segment (3 or 4).
int corners(const std::array<int, 4>& s) { return s[3] == s[2] ? 3 : 4; }

/// Reverses a segment's orientation (n1 n4 n3 n2, triangles n1 n3 n2).
std::array<int, 4> reversed(const std::array<int, 4>& s) {
  return corners(s) == 3 ? std::array<int, 4>{s[0], s[2], s[1], s[1]} : std::array<int, 4>{s[0], s[3], s[2], s[1]};
}

/// Checks that the segments form a closed, consistently oriented surface:
/// every edge belongs to exactly two segments that run along it in opposite
/// directions. Returns "" or the first problem found.
std::string surface_problem(const Model& m, const std::vector<std::array<int, 4>>& segs) {
  std::map<std::pair<int, int>, std::pair<int, int>> edges;  // (low, high) -> (count along low->high, count against)
  for (const auto& s : segs) {
    const int n = corners(s);
    for (int k = 0; k < n; ++k) {
      const int a = s[static_cast<std::size_t>(k)], b = s[static_cast<std::size_t>((k + 1) % n)];
      if (a == b) return fmt::format("a segment repeats node {}", m.node_ids[static_cast<std::size_t>(a)]);
      auto& e = edges[{std::min(a, b), std::max(a, b)}];
      (a < b ? e.first : e.second) += 1;
    }
  }
  for (const auto& [key, c] : edges) {
    const int na = m.node_ids[static_cast<std::size_t>(key.first)], nb = m.node_ids[static_cast<std::size_t>(key.second)];
    if (c.first + c.second == 1)
      return fmt::format("the surface is open: the edge between nodes {} and {} belongs to one segment only", na, nb);
    if (c.first + c.second > 2)
      return fmt::format("the edge between nodes {} and {} belongs to {} segments (a closed surface has 2)", na, nb,
                         c.first + c.second);
    if (c.first != 1)
      return fmt::format("the segments on both sides of the edge between nodes {} and {} are oriented alike "
                         "(inconsistent normals)",
                         na, nb);
  }
  return {};
}

/// A segment's corner nodes sorted (to match a segment to a shell element).
std::array<int, 4> sorted_nodes(std::array<int, 4> s) {
  std::sort(s.begin(), s.end());
  return s;
}

/// The *MAT_FABRIC of a part with FLC or FAC given (a constant or a curve), else null.
const MatFabricParams* leaky_fabric(const Model& m, int part) {
  if (part < 0) return nullptr;
  const int k = m.parts[static_cast<std::size_t>(part)].material_index;
  if (k < 0) return nullptr;
  const auto* f = std::get_if<MatFabricParams>(&m.materials[static_cast<std::size_t>(k)].params);
  if (!f) return nullptr;
  const bool flc = f->flc != 0.0 || f->flc_curve_id != 0, fac = f->fac != 0.0 || f->fac_curve_id != 0;
  return flc || fac ? f : nullptr;
}

/// Fabric porosity of a bag (docs/theory/airbags.md "Outflow"): with WN OPT 1 each
/// *MAT_FABRIC of the surface's parts with FLC and FAC becomes a porous group;
/// otherwise FLC/FAC on the bag's parts are reported as unused.
/// `segment_part` holds each segment's part index (-1: not a shell's).
void resolve_porosity(Resolver& r, Airbag& ab, int kw, const std::vector<int>& segment_part) {
  const Model& m = r.m;
  ab.porous.clear();
  ab.segment_porous.assign(ab.segments.size(), -1);
  const bool active = ab.kind == Airbag::Kind::wang_nefske && ab.opt == 1;
  std::vector<int> group_of_material(m.materials.size(), -2);  // -2: not seen yet, -1: not porous
  bool unused_warned = false;
  for (std::size_t s = 0; s < ab.segments.size(); ++s) {
    const MatFabricParams* f = leaky_fabric(m, segment_part[s]);
    if (!f) continue;
    const int k = m.parts[static_cast<std::size_t>(segment_part[s])].material_index;
    const Material& mat = m.materials[static_cast<std::size_t>(k)];
    if (!active) {
      if (!unused_warned)
        r.ctx.warn(Ref{ab.loc, kw},
                   fmt::format("airbag {}: FLC/FAC of *MAT_FABRIC {} not used: the fabric porosity applies to "
                               "*AIRBAG_WANG_NEFSKE with OPT 1",
                               ab.id, mat.id));
      unused_warned = true;
      continue;
    }
    int& g = group_of_material[static_cast<std::size_t>(k)];
    if (g == -2) {
      g = -1;
      const auto mk = r.ctx.keyword_index.find(mat.keyword);
      const Ref ref{f->card3_loc, mk == r.ctx.keyword_index.end() ? -1 : mk->second};
      const int fvopt = static_cast<int>(f->fvopt);
      if (fvopt != 0 && fvopt != 1) {
        r.error(f->card3_loc, mat.keyword, "fvopt",
                fmt::format("FVOPT {} is not supported for the porosity of airbag {} (0 or 1: Wang-Nefske orifice "
                            "without blockage)",
                            fvopt, ab.id));
        continue;
      }
      const bool has_flc = f->flc != 0.0 || f->flc_curve_id != 0, has_fac = f->fac != 0.0 || f->fac_curve_id != 0;
      if (!has_flc || !has_fac) {
        r.ctx.warn(ref, fmt::format("*MAT_FABRIC {}: {} is 0, so its fabric does not leak (leak area FLC FAC A)",
                                    mat.id, has_flc ? "FAC" : "FLC"));
        continue;
      }
      Airbag::PorousFabric pf;
      pf.material = k;
      pf.flc = f->flc, pf.fac = f->fac;
      pf.flc_curve = r.curve(f->flc_curve_id, ref, "flc", true);
      pf.fac_curve = r.curve(f->fac_curve_id, ref, "fac", true);
      g = static_cast<int>(ab.porous.size());
      ab.porous.push_back(pf);
    }
    ab.segment_porous[s] = g;
  }
  if (ab.porous.empty()) ab.segment_porous.clear();
}

/// The number of edge-connected pieces of a surface (union-find over shared edges).
int surface_components(const std::vector<std::array<int, 4>>& segs) {
  std::vector<int> up(segs.size());
  for (std::size_t i = 0; i < up.size(); ++i) up[i] = static_cast<int>(i);
  const auto parent = [&](int i) -> int& { return up[static_cast<std::size_t>(i)]; };
  const auto root = [&](int i) {
    while (parent(i) != i) i = parent(i) = parent(parent(i));  // path halving
    return i;
  };
  std::map<std::pair<int, int>, int> first;  // edge -> a segment on it
  for (std::size_t s = 0; s < segs.size(); ++s) {
    const int n = corners(segs[s]);
    for (int k = 0; k < n; ++k) {
      const int a = segs[s][static_cast<std::size_t>(k)], b = segs[s][static_cast<std::size_t>((k + 1) % n)];
      const auto [it, fresh] = first.emplace(std::make_pair(std::min(a, b), std::max(a, b)), static_cast<int>(s));
      if (!fresh) parent(root(static_cast<int>(s))) = root(it->second);
    }
  }
  int count = 0;
  for (std::size_t i = 0; i < up.size(); ++i) count += root(static_cast<int>(i)) == static_cast<int>(i);
  return count;
}

}  // namespace

void resolve_airbags(Resolver& r) {
  std::vector<Airbag>& bags = r.m.airbags.bags;
  std::map<int, std::size_t> by_id;
  for (std::size_t i = 0; i < bags.size(); ++i) {
    Airbag& ab = bags[i];
    if (ab.id == 0) ab.id = static_cast<int>(i) + 1;
    if (const auto [it, fresh] = by_id.emplace(ab.id, i); !fresh)
      r.error(ab.loc, ab.keyword, "id",
              fmt::format("airbag {} is defined twice (first at {})", ab.id, r.m.where(bags[it->second].loc)));
    const auto kw_it = r.ctx.keyword_index.find(ab.keyword);
    const int kw = kw_it == r.ctx.keyword_index.end() ? -1 : kw_it->second;
    const Ref gas{ab.gas_loc, kw}, vent{ab.vent_loc, kw}, ambient{ab.ambient_loc, kw};
    const bool simple = ab.kind == Airbag::Kind::simple;
    ab.mdot_curve = r.curve(ab.mdot_curve_id, gas, simple ? "lcid" : "lcmt");
    ab.t_curve = r.curve(ab.t_curve_id, gas, "lct", true);
    ab.vent_coef_curve = r.curve(ab.vent_coef_curve_id, vent, "mu", true);
    ab.vent_area_curve = r.curve(ab.vent_area_curve_id, vent, "a", true);
    // LOU is on SIMPLE card 3 (after the vent card), LCEFR on WN card 4.
    ab.outflow_curve = r.curve(ab.outflow_curve_id, simple ? Ref{{ab.vent_loc.file, ab.vent_loc.line + 1}, kw} : ambient,
                               simple ? "lou" : "lcefr", true);

    // The surface.
    ab.segments.clear();
    std::vector<int> segment_part;  // each segment's shell part (-1: none)
    if (ab.sidtyp == 0) {
      ab.set_index = r.segment_sets.find(ab.sid);
      if (ab.set_index < 0) {
        r.error(ab.loc, ab.keyword, "sid", fmt::format("segment set {} is not defined", ab.sid));
        continue;
      }
      ab.segments = r.m.segment_sets[static_cast<std::size_t>(ab.set_index)].segments;
      segment_part.assign(ab.segments.size(), -1);
      if (ab.kind == Airbag::Kind::wang_nefske) {  // a segment on a shell takes its part (for the porosity)
        std::map<std::array<int, 4>, int> part_of;
        for (std::size_t e = 0; e < r.m.shells.size(); ++e)
          if (leaky_fabric(r.m, r.m.shells.part_index[e]))
            part_of[sorted_nodes(r.m.shells.nodes[e])] = r.m.shells.part_index[e];
        if (!part_of.empty())
          for (std::size_t s = 0; s < ab.segments.size(); ++s)
            if (const auto it = part_of.find(sorted_nodes(ab.segments[s])); it != part_of.end())
              segment_part[s] = it->second;
      }
    } else {
      ab.set_index = r.part_sets.find(ab.sid);
      if (ab.set_index < 0) {
        r.error(ab.loc, ab.keyword, "sid", fmt::format("part set {} is not defined", ab.sid));
        continue;
      }
      const std::vector<int>& parts = r.m.part_sets[static_cast<std::size_t>(ab.set_index)].parts;
      for (std::size_t e = 0; e < r.m.shells.size(); ++e)
        if (std::find(parts.begin(), parts.end(), r.m.shells.part_index[e]) != parts.end()) {
          ab.segments.push_back(r.m.shells.nodes[e]);
          segment_part.push_back(r.m.shells.part_index[e]);
        }
      // Solid parts: the outer faces of their elements (faces used by one solid of the set), outward.
      std::vector<int> solids;
      for (std::size_t e = 0; e < r.m.solids.size(); ++e)
        if (std::find(parts.begin(), parts.end(), r.m.solids.part_index[e]) != parts.end())
          solids.push_back(static_cast<int>(e));
      if (!solids.empty()) {
        // A shell of the set lying on a solid's outer face (a skin) is that face once.
        // It takes the face's outward node order.
        std::map<std::array<int, 4>, std::size_t> skin;
        for (std::size_t k = 0; k < ab.segments.size(); ++k) skin.emplace(sorted_nodes(ab.segments[k]), k);
        for (const auto& [n, e] : solid_faces::outer_faces(r.m, solids)) {
          if (const auto it = skin.find(sorted_nodes(n)); it != skin.end()) {
            ab.segments[it->second] = n;
            continue;
          }
          ab.segments.push_back(n);
          segment_part.push_back(r.m.solids.part_index[static_cast<std::size_t>(e)]);
        }
        if (const int k = surface_components(ab.segments); k > 1) {
          r.error(ab.loc, ab.keyword, "sid",
                  fmt::format("airbag {}: the outer faces of part set {} form {} separate closed surfaces (a bag "
                              "wall meshed with solids has an outside and a cavity); hbm takes one closed surface: "
                              "give the cavity as a *SET_SEGMENT (SIDTYP 0)",
                              ab.id, ab.sid, k));
          continue;
        }
      }
    }
    if (ab.segments.empty()) {
      r.error(ab.loc, ab.keyword, "sid",
              fmt::format("{} {} holds no segments (the bag surface)", ab.sidtyp == 0 ? "segment set" : "part set",
                          ab.sid));
      continue;
    }
    if (const std::string p = surface_problem(r.m, ab.segments); !p.empty()) {
      r.error(ab.loc, ab.keyword, "sid", fmt::format("airbag {}: {}", ab.id, p));
      continue;
    }
    double v = 0.0;
    for (const auto& s : ab.segments) v += segment_volume(r.m.coordinates.data(), s);
    if (v < 0.0) {  // consistent but inward: turn every segment outward
      for (auto& s : ab.segments) s = reversed(s);
      ab.flipped = true;
      r.ctx.warn(Ref{ab.loc, kw}, fmt::format("airbag {}: the segment normals point into the bag; hbm reverses them "
                                              "(enclosed volume {:.6g})",
                                              ab.id, -v));
    } else if (!(v > 0.0)) {
      r.error(ab.loc, ab.keyword, "sid", fmt::format("airbag {}: the surface encloses no volume", ab.id));
    }
    resolve_porosity(r, ab, kw, segment_part);
  }
}

}  // namespace hbm::deck
