// Resolution of the seat belt keywords (docs/theory/seatbelts.md): belt parts
// (SECID a *SECTION_SEATBELT, MID a *MAT_SEATBELT), element parts and nodes,
// curves, sliprings, retractors, sensors and pretensioners by id.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "decks/resolve.hpp"

namespace hbm::deck {
namespace {

constexpr const char* kMat = "*MAT_SEATBELT";
constexpr const char* kSec = "*SECTION_SEATBELT";
constexpr const char* kElem = "*ELEMENT_SEATBELT";
constexpr const char* kRing = "*ELEMENT_SEATBELT_SLIPRING";
constexpr const char* kRet = "*ELEMENT_SEATBELT_RETRACTOR";
constexpr const char* kSen = "*ELEMENT_SEATBELT_SENSOR";
constexpr const char* kPre = "*ELEMENT_SEATBELT_PRETENSIONER";

template <class T>
int index_of(const std::vector<T>& v, int id) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i].id == id) return static_cast<int>(i);
  return -1;
}

/// The belt elements stored on a retractor's spool: starting at the retractor
/// node, each next zero-length element (both nodes at one place, no slack)
/// that continues the chain away from the retractor's element `outside`.
std::vector<int> stored_chain(const ModelBelts& b, const std::vector<double>& x, int node, int outside) {
  const BeltElements& be = b.elements;
  const auto zero = [&](std::size_t e) {
    const auto& n = be.nodes[e];
    for (int k = 0; k < 3; ++k)
      if (x[3 * static_cast<std::size_t>(n[0]) + k] != x[3 * static_cast<std::size_t>(n[1]) + k]) return false;
    return be.slen[e] == 0.0 && n[0] != n[1];
  };
  std::vector<int> chain;
  int prev = outside;
  for (;;) {
    int next = -1;
    for (std::size_t e = 0; e < be.size() && next < 0; ++e)
      if (static_cast<int>(e) != prev && (be.nodes[e][0] == node || be.nodes[e][1] == node) && zero(e) &&
          std::find(chain.begin(), chain.end(), static_cast<int>(e)) == chain.end())
        next = static_cast<int>(e);
    if (next < 0) return chain;
    chain.push_back(next);
    node = be.nodes[next][0] == node ? be.nodes[next][1] : be.nodes[next][0];
    prev = next;
  }
}

/// A tabulated curve index, -1 with an error (0 allowed when optional).
int curve(Resolver& r, int id, SourceLoc loc, const char* kw, const char* field, bool optional) {
  if (id == 0 && optional) return -1;
  const int k = r.curves_tables.find(id);
  if (k >= 0 && static_cast<std::size_t>(k) < r.m.curves.size() && r.m.curves[static_cast<std::size_t>(k)].function < 0)
    return k;
  r.error(loc, kw, field,
          k < 0 ? fmt::format("curve {} is not defined", id)
                : fmt::format("id {} is not a tabulated *DEFINE_CURVE (tables and curve functions are not used here)", id));
  return -1;
}

/// Checks a force curve: it starts at abscissa <= 0 and its force never decreases (the
/// slipring and retractor solves need a monotonic characteristic).
void check_monotonic(Resolver& r, int k, SourceLoc loc, const char* kw, const char* field) {
  if (k < 0) return;
  const Curve& c = r.m.curves[static_cast<std::size_t>(k)];
  for (std::size_t i = 1; i < c.y.size(); ++i)
    if (c.y[i] < c.y[i - 1]) {
      r.error(loc, kw, field,
              fmt::format("curve {} decreases between x = {:g} and {:g}; a belt force curve must not decrease", c.id,
                          c.x[i - 1], c.x[i]));
      return;
    }
  if (!c.y.empty() && c.y.front() < 0.0)
    r.error(loc, kw, field, fmt::format("curve {} has a negative force; belts carry tension only", c.id));
}

int node(Resolver& r, int id, SourceLoc loc, const char* kw, const char* field) {
  const int n = r.nodes.find(id);
  if (n < 0) r.error(loc, kw, field, fmt::format("node {} is not defined", id));
  return n;
}

}  // namespace

bool belt_part(Resolver& r, int i, const PartRaw& raw) {
  ModelBelts& b = r.m.belts;
  if (raw.secid <= 0 || index_of(b.sections, raw.secid) < 0) return false;
  Part& part = r.m.parts[static_cast<std::size_t>(i)];
  part.section_index = -1, part.material_index = -1;
  const int mat = index_of(b.materials, raw.mid);
  if (mat < 0)
    r.ctx.error_at(raw.ref, "mid",
                   fmt::format("a seat-belt part (SECID {} is a *SECTION_SEATBELT) needs a *MAT_SEATBELT; material {} is {}",
                               raw.secid, raw.mid, r.materials.find(raw.mid) >= 0 ? "another law" : "not defined"));
  b.parts.emplace_back(i, mat);
  return true;
}

void resolve_belts(Resolver& r) {
  Model& m = r.m;
  ModelBelts& b = m.belts;
  // Ids: a belt material or section shares its id space with the other materials and sections.
  for (std::size_t i = 0; i < b.materials.size(); ++i) {
    BeltMaterial& bm = b.materials[i];
    if (r.materials.find(bm.id) >= 0 || index_of(b.materials, bm.id) != static_cast<int>(i))
      r.error(bm.loc, kMat, "mid", fmt::format("duplicate material id {}", bm.id));
    bm.load_curve = curve(r, bm.llcid, bm.loc, kMat, "llcid", false);
    bm.unload_curve = curve(r, bm.ulcid, bm.loc, kMat, "ulcid", true);
    check_monotonic(r, bm.load_curve, bm.loc, kMat, "llcid");
    check_monotonic(r, bm.unload_curve, bm.loc, kMat, "ulcid");
    if (bm.load_curve >= 0) {
      const Curve& c = m.curves[static_cast<std::size_t>(bm.load_curve)];
      if (c.y.size() < 2 || !(c.y.back() > 0.0))
        r.error(bm.loc, kMat, "llcid", fmt::format("curve {} carries no tension (its force must rise above 0)", c.id));
    }
  }
  for (std::size_t i = 0; i < b.sections.size(); ++i) {
    const BeltSection& s = b.sections[i];
    if (r.sections.find(s.id) >= 0 || index_of(b.sections, s.id) != static_cast<int>(i))
      r.error(s.loc, kSec, "secid", fmt::format("duplicate section id {}", s.id));
  }
  // Belt parts carry belt elements only.
  {
    std::vector<char> belt(m.parts.size(), 0);
    for (const auto& bp : b.parts) belt[static_cast<std::size_t>(bp.first)] = 1;
    auto other = [&](const std::vector<int>& parts, const std::vector<int>& ids, const std::vector<SourceLoc>& locs,
                     const char* kw) {
      for (std::size_t k = 0; k < parts.size(); ++k)
        if (parts[k] >= 0 && static_cast<std::size_t>(parts[k]) < belt.size() && belt[static_cast<std::size_t>(parts[k])]) {
          r.error(locs[k], kw, "pid",
                  fmt::format("element {}: part {} is a seat-belt part (*SECTION_SEATBELT), which takes *ELEMENT_SEATBELT only",
                              ids[k], m.parts[static_cast<std::size_t>(parts[k])].id));
          return;
        }
    };
    other(m.solids.part_index, m.solids.id, m.solids.loc, "*ELEMENT_SOLID");
    other(m.shells.part_index, m.shells.id, m.shells.loc, "*ELEMENT_SHELL");
    other(m.beams.part_index, m.beams.id, m.beams.loc, "*ELEMENT_BEAM");
    other(m.discretes.part_index, m.discretes.id, m.discretes.loc, "*ELEMENT_DISCRETE");
  }
  // Elements.
  BeltElements& e = b.elements;
  std::vector<int> zero_length;  // elements with coincident nodes: allowed only on a retractor's spool
  std::map<int, int> by_id;
  auto is_belt_part = [&](int pi) {
    for (const auto& bp : b.parts)
      if (bp.first == pi) return true;
    return false;
  };
  for (std::size_t k = 0; k < e.size(); ++k) {
    if (const auto [it, fresh] = by_id.emplace(e.id[k], static_cast<int>(k)); !fresh)
      r.error(e.loc[k], kElem, "eid",
              fmt::format("element {} is defined twice (first at {})", e.id[k], m.where(e.loc[static_cast<std::size_t>(it->second)])));
    const int pid = e.part_index[k];
    const int pi = r.parts.find(pid);
    if (pi < 0) {
      r.error(e.loc[k], kElem, "pid", fmt::format("part {} is not defined", pid));
    } else if (!is_belt_part(pi)) {
      r.error(e.loc[k], kElem, "pid", fmt::format("part {} is not a seat-belt part (its SECID must be a *SECTION_SEATBELT)", pid));
    }
    e.part_index[k] = pi;
    e.nodes[k][0] = node(r, e.nodes[k][0], e.loc[k], kElem, "n1");
    e.nodes[k][1] = node(r, e.nodes[k][1], e.loc[k], kElem, "n2");
    if (const int a = e.nodes[k][0], c = e.nodes[k][1]; a >= 0 && c >= 0) {
      const double* x = m.coordinates.data();
      const double dx = x[3 * c] - x[3 * a], dy = x[3 * c + 1] - x[3 * a + 1], dz = x[3 * c + 2] - x[3 * a + 2];
      if (dx * dx + dy * dy + dz * dz == 0.0) zero_length.push_back(static_cast<int>(k));  // stored on a spool, checked below
    }
    if (e.sbrid[k] != 0 && index_of(b.retractors, e.sbrid[k]) < 0)
      r.error(e.loc[k], kElem, "sbrid", fmt::format("retractor {} is not defined", e.sbrid[k]));
  }
  auto element = [&](int id, SourceLoc loc, const char* kw, const char* field) {
    const auto it = by_id.find(id);
    if (it == by_id.end()) {
      r.error(loc, kw, field, fmt::format("seat-belt element {} is not defined", id));
      return -1;
    }
    return it->second;
  };
  auto has_node = [&](int el, int n) { return el >= 0 && n >= 0 && (e.nodes[el][0] == n || e.nodes[el][1] == n); };
  // Sensors.
  for (std::size_t i = 0; i < b.sensors.size(); ++i) {
    BeltSensor& s = b.sensors[i];
    if (index_of(b.sensors, s.id) != static_cast<int>(i)) r.error(s.loc, kSen, "sbsid", fmt::format("duplicate sensor id {}", s.id));
    if (s.node_id > 0) s.node = node(r, s.node_id, s.loc, kSen, "nid");
    if (s.node1_id > 0) s.node1 = node(r, s.node1_id, s.loc, kSen, "nid1");
    if (s.node2_id > 0) s.node2 = node(r, s.node2_id, s.loc, kSen, "nid2");
    if (s.retractor_id > 0) {
      s.retractor = index_of(b.retractors, s.retractor_id);
      if (s.retractor < 0) r.error(s.loc, kSen, "sbrid", fmt::format("retractor {} is not defined", s.retractor_id));
    }
  }
  auto sensors = [&](const std::array<int, 4>& ids, SourceLoc loc, const char* kw, const char* prefix) {
    std::vector<int> out;
    for (int k = 0; k < 4; ++k) {
      if (ids[k] == 0) continue;
      const int s = index_of(b.sensors, ids[k]);
      if (s < 0)
        r.error(loc, kw, fmt::format("{}{}", prefix, k + 1), fmt::format("*ELEMENT_SEATBELT_SENSOR {} is not defined", ids[k]));
      else
        out.push_back(s);
    }
    return out;
  };
  // Retractors.
  for (std::size_t i = 0; i < b.retractors.size(); ++i) {
    BeltRetractor& rt = b.retractors[i];
    if (index_of(b.retractors, rt.id) != static_cast<int>(i)) r.error(rt.loc, kRet, "sbrid", fmt::format("duplicate retractor id {}", rt.id));
    rt.node = node(r, rt.node_id, rt.loc, kRet, "sbrnid");
    rt.element = element(rt.element_id, rt.loc, kRet, "sbid");
    if (rt.element >= 0 && rt.node >= 0 && !has_node(rt.element, rt.node))
      r.error(rt.loc, kRet, "sbid", fmt::format("belt element {} does not have the retractor node {}", rt.element_id, rt.node_id));
    for (std::size_t j = 0; j < i; ++j)
      if (rt.element >= 0 && b.retractors[j].element == rt.element)
        r.error(rt.loc, kRet, "sbid", fmt::format("belt element {} already has retractor {}", rt.element_id, b.retractors[j].id));
    rt.sensors = sensors(rt.sensor_ids, rt.loc, kRet, "sid");
    rt.load_curve = curve(r, rt.llcid, rt.loc, kRet, "llcid", false);
    rt.unload_curve = curve(r, rt.ulcid, rt.loc, kRet, "ulcid", true);
    check_monotonic(r, rt.load_curve, rt.loc, kRet, "llcid");
    check_monotonic(r, rt.unload_curve, rt.loc, kRet, "ulcid");
    if (rt.lfed > 0.0 && rt.element >= 0 && rt.node >= 0) rt.stored = stored_chain(b, r.m.coordinates, rt.node, rt.element);
  }
  // A zero-length element must be stored on a retractor's spool (a chain from its node, LFED > 0).
  for (const int k : zero_length) {
    bool stored = false;
    for (const BeltRetractor& rt : b.retractors) stored = stored || std::find(rt.stored.begin(), rt.stored.end(), k) != rt.stored.end();
    if (!stored)
      r.error(e.loc[k], kElem, "n2",
              fmt::format("element {} has coincident nodes (zero length) and is not stored on a retractor: a stored "
                          "element is in a chain of zero-length elements from the node of a retractor with LFED > 0",
                          e.id[k]));
  }
  // Sliprings.
  for (std::size_t i = 0; i < b.sliprings.size(); ++i) {
    BeltSlipring& s = b.sliprings[i];
    if (index_of(b.sliprings, s.id) != static_cast<int>(i)) r.error(s.loc, kRing, "sbsrid", fmt::format("duplicate slipring id {}", s.id));
    s.node = node(r, s.node_id, s.loc, kRing, "sbrnid");
    s.element1 = element(s.element1_id, s.loc, kRing, "sbid1");
    s.element2 = element(s.element2_id, s.loc, kRing, "sbid2");
    if (s.element1 >= 0 && s.node >= 0 && !has_node(s.element1, s.node))
      r.error(s.loc, kRing, "sbid1", fmt::format("belt element {} does not have the slipring node {}", s.element1_id, s.node_id));
    if (s.element2 >= 0 && s.node >= 0 && !has_node(s.element2, s.node))
      r.error(s.loc, kRing, "sbid2", fmt::format("belt element {} does not have the slipring node {}", s.element2_id, s.node_id));
  }
  // Pretensioners.
  for (std::size_t i = 0; i < b.pretensioners.size(); ++i) {
    BeltPretensioner& p = b.pretensioners[i];
    if (index_of(b.pretensioners, p.id) != static_cast<int>(i)) r.error(p.loc, kPre, "sbprid", fmt::format("duplicate pretensioner id {}", p.id));
    p.sensors = sensors(p.sensor_ids, p.loc, kPre, "sbsid");
    if (p.acts_on_spring()) {
      const auto& ids = r.m.discretes.id;
      const auto it = std::find(ids.begin(), ids.end(), p.retractor_id);
      p.discrete = it == ids.end() ? -1 : static_cast<int>(it - ids.begin());
      if (p.discrete < 0)
        r.error(p.loc, kPre, "sbrid", fmt::format("*ELEMENT_DISCRETE {} (the spring of SBPRTY 2 and 3) is not defined", p.retractor_id));
      if (p.ptlcid > 0) p.curve = curve(r, p.ptlcid, p.loc, kPre, "ptlcid", true);  // read, unused by types 2 and 3
    } else {
      p.retractor = index_of(b.retractors, p.retractor_id);
      if (p.retractor < 0) r.error(p.loc, kPre, "sbrid", fmt::format("retractor {} is not defined", p.retractor_id));
      p.curve = curve(r, p.ptlcid, p.loc, kPre, "ptlcid", false);
    }
  }
}

}  // namespace hbm::deck
