// Resolution of the seat belt keywords (docs/theory/seatbelts.md): belt parts
// (SECID a *SECTION_SEATBELT, MID a *MAT_SEATBELT), element parts and nodes,
// curves, sliprings, retractors, sensors and pretensioners by id.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <variant>

#include "decks/resolve.hpp"
#include "elements/belt_curve.hpp"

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
  r.error(
      loc, kw, field,
      k < 0 ? fmt::format("curve {} is not defined", id)
            : fmt::format("id {} is not a tabulated *DEFINE_CURVE (tables and curve functions are not used here)", id));
  return -1;
}

/// LCFL: the load limiter's points (abscissa a *SENSOR_SWITCH id, ordinate its force limit).
void load_limiter(Resolver& r, BeltRetractor& rt) {
  const int k = r.curves_tables.find(rt.lcfl);
  if (k >= 0 && static_cast<std::size_t>(k) < r.m.curves.size() && r.m.curves[static_cast<std::size_t>(k)].function >= 0)
    return r.error(rt.loc, kRet, "lcfl",
                   fmt::format("curve {} is a *DEFINE_CURVE_FUNCTION: an LCFL function of switches (SENSORD) is not "
                               "supported; give a *DEFINE_CURVE of (switch id, force limit) points",
                               rt.lcfl));
  const int c = curve(r, rt.lcfl, rt.loc, kRet, "lcfl", false);
  if (c < 0) return;
  const Curve& lc = r.m.curves[static_cast<std::size_t>(c)];
  const auto& sw = r.m.functions.switches;
  for (std::size_t i = 0; i < lc.x.size(); ++i) {
    const long id = std::lround(lc.x[i]);
    if (std::abs(lc.x[i] - static_cast<double>(id)) > 1e-6 * std::max(1.0, std::abs(lc.x[i])))
      return r.error(rt.loc, kRet, "lcfl",
                     fmt::format("curve {} point {}: abscissa {:g} is not a *SENSOR_SWITCH id (an integer)", lc.id,
                                 i + 1, lc.x[i]));
    const int w = index_of(sw, static_cast<int>(id));
    if (w < 0)
      return r.error(rt.loc, kRet, "lcfl",
                     fmt::format("curve {} point {}: *SENSOR_SWITCH {} is not defined", lc.id, i + 1, id));
    if (!(lc.y[i] > 0.0))
      return r.error(rt.loc, kRet, "lcfl",
                     fmt::format("curve {} point {}: the force limit {:g} must be > 0", lc.id, i + 1, lc.y[i]));
    rt.limit_switches.push_back(w), rt.limit_forces.push_back(lc.y[i]);
  }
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
    r.ctx.error_at(
        raw.ref, "mid",
        fmt::format("a seat-belt part (SECID {} is a *SECTION_SEATBELT) needs a *MAT_SEATBELT; material {} is {}",
                    raw.secid, raw.mid, r.materials.find(raw.mid) >= 0 ? "another law" : "not defined"));
  b.parts.emplace_back(i, mat);
  if (mat >= 0 && b.materials[static_cast<std::size_t>(mat)].two_d) {
    // A 2D belt part: its elements are membranes (ELFORM 9) of an internal fabric
    // (transverse and shear stiffness), whose density and moduli resolve_belts sets
    // from the belt's width; the longitudinal force is carried by internal 1D
    // elements along the element edges (docs/theory/seatbelts.md, "2D belts").
    BeltMaterial& bm = b.materials[static_cast<std::size_t>(mat)];
    const BeltSection& bs = b.sections[static_cast<std::size_t>(index_of(b.sections, raw.secid))];
    SectionShell sec;
    sec.id = bs.id, sec.elform = 9, sec.nip = 1, sec.t = {bs.thick, bs.thick, bs.thick, bs.thick}, sec.loc = bs.loc;
    if (!(bs.thick > 0.0))
      r.error(bs.loc, kSec, "thick",
              fmt::format("a 2D belt part ({} uses *MAT_SEATBELT_2D {}) needs THICK > 0", part.id, bm.id));
    r.m.shell_sections.push_back(sec);
    part.section_kind = SectionKind::shell;
    part.section_index = static_cast<int>(r.m.shell_sections.size()) - 1;
    // The fabric material: expand_2d_belts (Model::materials is parallel to the raw materials until then).
  }
  return true;
}

namespace {

/// The 2D belt elements of each 2D belt part as membranes plus internal 1D
/// edge elements: elements sharing a longitudinal edge (N1-N2 or N4-N3, or
/// N2-N3 or N1-N4 when that makes the rows narrower) form one cross-section
/// row of width W = sum of the element widths (the mean of the transverse
/// edges); each element gives half its width
/// share w / W to each of its two longitudinal edges, and each edge becomes one
/// internal 1D element carrying that share of the belt's force curve. The
/// fabric gets the density MPUL / (W t) (W averaged over the rows), no
/// longitudinal stiffness, EB (|EB| E_L when negative, E_L = S / (W t) with S
/// the largest slope of LLCID) and GAB (0: EB / (2 (1 + PRBA))).
void expand_2d_belts(Resolver& r) {
  Model& m = r.m;
  ModelBelts& b = m.belts;
  if (b.shell_elements.empty()) return;
  const double* x = m.coordinates.data();
  auto dist = [&](int a, int c) {
    double s = 0.0;
    for (int k = 0; k < 3; ++k) s += (x[3 * c + k] - x[3 * a + k]) * (x[3 * c + k] - x[3 * a + k]);
    return std::sqrt(s);
  };
  std::set<int> used_ids(b.elements.id.begin(), b.elements.id.end());
  BeltElements& be = b.elements;
  if (be.share.empty()) be.share.assign(be.size(), 1.0), be.internal.assign(be.size(), 0);
  std::map<int, std::vector<int>> by_part;  // part index -> shell indices
  for (const int e : b.shell_elements) {
    const int pi = m.shells.part_index[static_cast<std::size_t>(e)];
    const int mat = pi < 0 ? -1 : b.material_of_part(pi);
    if (mat < 0 || !b.materials[static_cast<std::size_t>(mat)].two_d) {
      if (pi >= 0)
        r.error(m.shells.loc[static_cast<std::size_t>(e)], kElem, "pid",
                fmt::format("element {} has N3/N4 (a 2D belt element): its part {} needs a *MAT_SEATBELT_2D",
                            m.shells.id[static_cast<std::size_t>(e)], m.parts[static_cast<std::size_t>(pi)].id));
      continue;
    }
    by_part[pi].push_back(e);
  }
  for (const auto& [pi, elems] : by_part) {
    BeltMaterial& bm = b.materials[static_cast<std::size_t>(b.material_of_part(pi))];
    // Rows for a belt direction: N1 -> N2 (long edges N1-N2, N4-N3) or N2 -> N3 (long edges
    // N2-N3, N1-N4); union-find over the elements through their long edges.
    const std::size_t n = elems.size();
    auto key = [](int a, int c) { return a < c ? std::make_pair(a, c) : std::make_pair(c, a); };
    struct Rows {
      std::vector<std::size_t> row;     // per element: its row (a root element)
      std::vector<double> width;        // per element: the mean of its transverse edges
      std::map<std::size_t, double> w;  // per row: the belt width
      double mean = 0.0;
    };
    auto rows_for = [&](int dir) {
      Rows R;
      std::vector<std::size_t> root(n);
      for (std::size_t k = 0; k < n; ++k) root[k] = k;
      auto find = [&](std::size_t k) {
        while (root[k] != k) k = root[k] = root[root[k]];
        return k;
      };
      std::map<std::pair<int, int>, std::vector<std::size_t>> edges;  // long edge -> elements
      R.width.resize(n);
      for (std::size_t k = 0; k < n; ++k) {
        const auto& q = m.shells.nodes[static_cast<std::size_t>(elems[k])];
        const int a = dir, c = dir + 1, d = (dir + 2) % 4, f = (dir + 3) % 4;  // long edges a-c, f-d
        R.width[k] = 0.5 * (dist(q[c], q[d]) + dist(q[f], q[a]));
        edges[key(q[a], q[c])].push_back(k);
        edges[key(q[f], q[d])].push_back(k);
      }
      for (const auto& [edge, list] : edges)
        for (std::size_t j = 1; j < list.size(); ++j) root[find(list[j])] = find(list[0]);
      R.row.resize(n);
      for (std::size_t k = 0; k < n; ++k) R.w[R.row[k] = find(k)] += R.width[k];
      for (const auto& [row, w] : R.w) R.mean += w;
      R.mean /= static_cast<double>(R.w.size());
      return R;
    };
    // The belt direction is the one whose rows are narrower (a belt is longer than wide);
    // a tie (one square element) keeps N1 -> N2.
    const Rows a = rows_for(0), c = rows_for(1);
    const int dir = c.mean < a.mean * (1.0 - 1e-9) ? 1 : 0;
    const Rows& R = dir == 0 ? a : c;
    const double w_mean = R.mean;
    // Internal 1D elements, one per long edge, in the order of the deck's elements.
    std::map<std::pair<int, int>, int> made;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t e = static_cast<std::size_t>(elems[k]);
      const auto& q = m.shells.nodes[e];
      const double half = 0.5 * R.width[k] / R.w.at(R.row[k]);
      const int i0 = dir, i1 = dir + 1, i2 = (dir + 2) % 4, i3 = (dir + 3) % 4;
      const std::array<std::array<int, 2>, 2> sides{{{q[i0], q[i1]}, {q[i3], q[i2]}}};
      for (int s = 0; s < 2; ++s) {
        const auto [it, fresh] = made.emplace(key(sides[s][0], sides[s][1]), static_cast<int>(be.size()));
        if (!fresh) {
          be.share[static_cast<std::size_t>(it->second)] += half;
          continue;
        }
        // Edge ids: 10 EID + the number of the edge's first node in the element (N1-N2: 1, N2-N3: 2,
        // N4-N3: 3, N1-N4: 4).
        const int edge = dir == 0 ? (s == 0 ? 1 : 3) : (s == 0 ? 2 : 4);
        const int id = 10 * m.shells.id[e] + edge;
        if (!used_ids.insert(id).second)
          r.error(m.shells.loc[e], kElem, "eid",
                  fmt::format("the internal 1D element {} of 2D belt element {} has the id of another belt element "
                              "(hbm numbers the edges 10 EID + 1 to 4)",
                              id, m.shells.id[e]));
        be.id.push_back(id), be.part_index.push_back(pi), be.nodes.push_back(sides[s]);
        be.sbrid.push_back(0), be.slen.push_back(0.0), be.loc.push_back(m.shells.loc[e]);
        be.share.push_back(half), be.internal.push_back(1);
      }
    }
    // The internal fabric.
    const Part& part = m.parts[static_cast<std::size_t>(pi)];
    const double t = m.shell_sections[static_cast<std::size_t>(part.section_index)].t[0];
    double smax = 0.0;
    if (bm.load_curve >= 0) {
      const Curve& c = m.curves[static_cast<std::size_t>(bm.load_curve)];
      smax = BeltCurve{c.x, c.y}.max_slope();  // the stiffness bound the 1D belt's step uses
    }
    // One fabric per part: its density depends on the part's belt width.
    Material fm;
    fm.id = bm.id, fm.keyword = "*MAT_SEATBELT_2D", fm.title = bm.title, fm.loc = bm.loc;
    fm.params = MatFabricParams{};
    m.materials.push_back(std::move(fm));
    m.parts[static_cast<std::size_t>(pi)].material_index = static_cast<int>(m.materials.size()) - 1;
    if (!(t > 0.0) || !(w_mean > 0.0)) continue;
    auto& fp = std::get<MatFabricParams>(m.materials.back().params);
    const double e_long = smax / (w_mean * t);
    fp.rho = bm.mpul / (w_mean * t);
    fp.ea = 0.0;
    fp.ec = e_long;  // unused by the membrane law: the contact stiffness of the belt (contact/surface.cpp)
    fp.eb = bm.eb < 0.0 ? -bm.eb * e_long : bm.eb;
    fp.prba = 0.0;
    fp.gab = bm.gab > 0.0 ? bm.gab : fp.eb / (2.0 * (1.0 + bm.prba));
    fp.cse = bm.cse;
    fp.beta = dir == 0 ? 0.0 : 90.0;  // the fabric's a-axis along the belt (AOPT 0: from side 1-2)
  }
}

}  // namespace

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
        if (parts[k] >= 0 && static_cast<std::size_t>(parts[k]) < belt.size() &&
            belt[static_cast<std::size_t>(parts[k])]) {
          r.error(locs[k], kw, "pid",
                  fmt::format(
                      "element {}: part {} is a seat-belt part (*SECTION_SEATBELT), which takes *ELEMENT_SEATBELT only",
                      ids[k], m.parts[static_cast<std::size_t>(parts[k])].id));
          return;
        }
    };
    other(m.solids.part_index, m.solids.id, m.solids.loc, "*ELEMENT_SOLID");
    {  // 2D belt elements are stored with the shells: those are not "other" elements
      std::vector<char> two_d(m.shells.size(), 0);
      for (const int e : b.shell_elements) two_d[static_cast<std::size_t>(e)] = 1;
      std::vector<int> parts(m.shells.part_index);
      for (std::size_t e = 0; e < parts.size(); ++e)
        if (two_d[e]) parts[e] = -1;
      other(parts, m.shells.id, m.shells.loc, "*ELEMENT_SHELL");
    }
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
              fmt::format("element {} is defined twice (first at {})", e.id[k],
                          m.where(e.loc[static_cast<std::size_t>(it->second)])));
    const int pid = e.part_index[k];
    const int pi = r.parts.find(pid);
    if (pi < 0) {
      r.error(e.loc[k], kElem, "pid", fmt::format("part {} is not defined", pid));
    } else if (!is_belt_part(pi)) {
      r.error(e.loc[k], kElem, "pid",
              fmt::format("part {} is not a seat-belt part (its SECID must be a *SECTION_SEATBELT)", pid));
    }
    e.part_index[k] = pi;
    e.nodes[k][0] = node(r, e.nodes[k][0], e.loc[k], kElem, "n1");
    e.nodes[k][1] = node(r, e.nodes[k][1], e.loc[k], kElem, "n2");
    if (const int a = e.nodes[k][0], c = e.nodes[k][1]; a >= 0 && c >= 0) {
      const double* x = m.coordinates.data();
      const double dx = x[3 * c] - x[3 * a], dy = x[3 * c + 1] - x[3 * a + 1], dz = x[3 * c + 2] - x[3 * a + 2];
      if (dx * dx + dy * dy + dz * dz == 0.0)
        zero_length.push_back(static_cast<int>(k));  // stored on a spool, checked below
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
    if (index_of(b.sensors, s.id) != static_cast<int>(i))
      r.error(s.loc, kSen, "sbsid", fmt::format("duplicate sensor id {}", s.id));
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
        r.error(loc, kw, fmt::format("{}{}", prefix, k + 1),
                fmt::format("*ELEMENT_SEATBELT_SENSOR {} is not defined", ids[k]));
      else
        out.push_back(s);
    }
    return out;
  };
  // Retractors.
  for (std::size_t i = 0; i < b.retractors.size(); ++i) {
    BeltRetractor& rt = b.retractors[i];
    if (index_of(b.retractors, rt.id) != static_cast<int>(i))
      r.error(rt.loc, kRet, "sbrid", fmt::format("duplicate retractor id {}", rt.id));
    rt.node = node(r, rt.node_id, rt.loc, kRet, "sbrnid");
    rt.element = element(rt.element_id, rt.loc, kRet, "sbid");
    if (rt.element >= 0 && rt.node >= 0 && !has_node(rt.element, rt.node))
      r.error(rt.loc, kRet, "sbid",
              fmt::format("belt element {} does not have the retractor node {}", rt.element_id, rt.node_id));
    for (std::size_t j = 0; j < i; ++j)
      if (rt.element >= 0 && b.retractors[j].element == rt.element)
        r.error(rt.loc, kRet, "sbid",
                fmt::format("belt element {} already has retractor {}", rt.element_id, b.retractors[j].id));
    rt.sensors = sensors(rt.sensor_ids, rt.loc, kRet, "sid");
    rt.load_curve = curve(r, rt.llcid, rt.loc, kRet, "llcid", false);
    rt.unload_curve = curve(r, rt.ulcid, rt.loc, kRet, "ulcid", true);
    check_monotonic(r, rt.load_curve, rt.loc, kRet, "llcid");
    check_monotonic(r, rt.unload_curve, rt.loc, kRet, "ulcid");
    if (rt.lfed > 0.0 && rt.element >= 0 && rt.node >= 0)
      rt.stored = stored_chain(b, r.m.coordinates, rt.node, rt.element);
    if (rt.lcfl > 0) load_limiter(r, rt);
  }
  // A zero-length element must be stored on a retractor's spool (a chain from its node, LFED > 0).
  for (const int k : zero_length) {
    bool stored = false;
    for (const BeltRetractor& rt : b.retractors)
      stored = stored || std::find(rt.stored.begin(), rt.stored.end(), k) != rt.stored.end();
    if (!stored)
      r.error(e.loc[k], kElem, "n2",
              fmt::format("element {} has coincident nodes (zero length) and is not stored on a retractor: a stored "
                          "element is in a chain of zero-length elements from the node of a retractor with LFED > 0",
                          e.id[k]));
  }
  // Sliprings.
  for (std::size_t i = 0; i < b.sliprings.size(); ++i) {
    BeltSlipring& s = b.sliprings[i];
    if (index_of(b.sliprings, s.id) != static_cast<int>(i))
      r.error(s.loc, kRing, "sbsrid", fmt::format("duplicate slipring id {}", s.id));
    s.node = node(r, s.node_id, s.loc, kRing, "sbrnid");
    s.element1 = element(s.element1_id, s.loc, kRing, "sbid1");
    s.element2 = element(s.element2_id, s.loc, kRing, "sbid2");
    if (s.element1 >= 0 && s.node >= 0 && !has_node(s.element1, s.node))
      r.error(s.loc, kRing, "sbid1",
              fmt::format("belt element {} does not have the slipring node {}", s.element1_id, s.node_id));
    if (s.element2 >= 0 && s.node >= 0 && !has_node(s.element2, s.node))
      r.error(s.loc, kRing, "sbid2",
              fmt::format("belt element {} does not have the slipring node {}", s.element2_id, s.node_id));
    if (s.fc_curve_id > 0) s.fc_curve = curve(r, s.fc_curve_id, s.loc, kRing, "fc", false);
    if (s.fcs_curve_id > 0) s.fcs_curve = curve(r, s.fcs_curve_id, s.loc, kRing, "fcs", false);
    s.nffd_curve = curve(r, s.lcnffd, s.loc, kRing, "lcnffd", true);
    s.nffs_curve = curve(r, s.lcnffs, s.loc, kRing, "lcnffs", true);
    for (const auto& [k, field] : {std::pair{s.fc_curve, "fc"}, std::pair{s.fcs_curve, "fcs"}})
      if (k >= 0)
        for (const double y : r.m.curves[static_cast<std::size_t>(k)].y)
          if (y < 0.0) {
            r.error(s.loc, kRing, field,
                    fmt::format("curve {} has a negative friction coefficient", r.m.curves[static_cast<std::size_t>(k)].id));
            break;
          }
  }
  // Pretensioners.
  for (std::size_t i = 0; i < b.pretensioners.size(); ++i) {
    BeltPretensioner& p = b.pretensioners[i];
    if (index_of(b.pretensioners, p.id) != static_cast<int>(i))
      r.error(p.loc, kPre, "sbprid", fmt::format("duplicate pretensioner id {}", p.id));
    p.sensors = sensors(p.sensor_ids, p.loc, kPre, "sbsid");
    if (p.acts_on_spring()) {
      const auto& ids = r.m.discretes.id;
      const auto it = std::find(ids.begin(), ids.end(), p.retractor_id);
      p.discrete = it == ids.end() ? -1 : static_cast<int>(it - ids.begin());
      if (p.discrete < 0)
        r.error(p.loc, kPre, "sbrid",
                fmt::format("*ELEMENT_DISCRETE {} (the spring of SBPRTY 2, 3 and 9) is not defined", p.retractor_id));
      if (!p.switches_spring()) p.curve = curve(r, p.ptlcid, p.loc, kPre, "ptlcid", false);  // 9: energy vs time
      else if (p.ptlcid > 0) p.curve = curve(r, p.ptlcid, p.loc, kPre, "ptlcid", true);  // read, unused by types 2 and 3
    } else {
      p.retractor = index_of(b.retractors, p.retractor_id);
      if (p.retractor < 0) r.error(p.loc, kPre, "sbrid", fmt::format("retractor {} is not defined", p.retractor_id));
      p.curve = curve(r, p.ptlcid, p.loc, kPre, "ptlcid", false);
    }
  }
  expand_2d_belts(r);
}

}  // namespace hbm::deck
