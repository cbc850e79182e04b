// Set expansion: explicit members and _GENERATE ranges -> dense indices
// (deduplicated, in deck order); segment node ids -> node indices.

#include "decks/resolve.hpp"

namespace hbm::deck {
namespace {

// Resolves one node or part set in place. `mark` has one slot per entity.
void expand(Resolver& r, std::vector<int>& members, const SetRaw& raw, const IdMap& map, std::vector<char>& mark,
            const char* what, const char* field) {
  std::vector<int> out;
  out.reserve(members.size());
  auto add = [&](int index) {
    if (mark[static_cast<std::size_t>(index)]) return;
    mark[static_cast<std::size_t>(index)] = 1;
    out.push_back(index);
  };
  for (std::size_t i = 0; i < members.size(); ++i) {
    const int k = map.find(members[i]);
    if (k < 0)
      r.ctx.error_at({{raw.ref.loc.file, raw.member_lines[i]}, raw.ref.kw}, field,
                     std::string(what) + " " + std::to_string(members[i]) + " is not defined");
    else
      add(k);
  }
  for (const auto& range : raw.ranges) {
    bool any = false;
    for (long long id = range.first; id <= range.last; ++id) {
      const int k = map.find(static_cast<int>(id));
      if (k >= 0) {
        any = true;
        add(k);
      }
    }
    if (!any)
      r.ctx.error_at({{raw.ref.loc.file, range.line}, raw.ref.kw}, field,
                     "range " + std::to_string(range.first) + "-" + std::to_string(range.last) + " holds no defined " +
                         what);
  }
  for (int k : out) mark[static_cast<std::size_t>(k)] = 0;
  members = std::move(out);
}

}  // namespace

void resolve_sets(Resolver& r) {
  Model& m = r.m;
  Pending& p = r.ctx.pending;
  std::vector<char> node_mark(m.node_sets.empty() ? 0 : m.num_nodes(), 0), part_mark(m.parts.size(), 0);
  for (std::size_t i = 0; i < m.node_sets.size(); ++i)
    expand(r, m.node_sets[i].nodes, p.node_sets[i], r.nodes, node_mark, "node", "nid");
  for (std::size_t i = 0; i < m.part_sets.size(); ++i)
    expand(r, m.part_sets[i].parts, p.part_sets[i], r.parts, part_mark, "part", "pid");
  std::vector<char> beam_mark(m.beams.size(), 0), discrete_mark(m.discretes.size(), 0);
  for (std::size_t i = 0; i < m.beam_sets.size(); ++i)
    expand(r, m.beam_sets[i].elements, p.beam_sets[i], r.beam_elements, beam_mark, "beam element", "e1");
  for (std::size_t i = 0; i < m.discrete_sets.size(); ++i)
    expand(r, m.discrete_sets[i].elements, p.discrete_sets[i], r.discrete_elements, discrete_mark, "discrete element",
           "e1");
  std::vector<char> solid_mark(m.solid_sets.empty() ? 0 : m.solids.size(), 0);
  for (std::size_t i = 0; i < m.solid_sets.size(); ++i)
    expand(r, m.solid_sets[i].elements, p.solid_sets[i], r.elements, solid_mark, "solid element", "k1");
  static constexpr const char* kField[4] = {"n1", "n2", "n3", "n4"};
  for (std::size_t i = 0; i < m.segment_sets.size(); ++i) {
    auto& segs = m.segment_sets[i].segments;
    const SegmentSetRaw& raw = p.segment_sets[i];
    for (std::size_t s = 0; s < segs.size(); ++s) {
      const std::array<int, 4> ids = segs[s];
      for (std::size_t k = 0; k < 4; ++k) {
        if (k == 3 && ids[3] == ids[2]) {  // triangle: reported once as n3
          segs[s][3] = segs[s][2];
          continue;
        }
        segs[s][k] = r.nodes.find(ids[k]);
        if (segs[s][k] < 0)
          r.ctx.error_at({{raw.ref.loc.file, raw.lines[s]}, raw.ref.kw}, kField[k],
                         "node " + std::to_string(ids[k]) + " is not defined");
      }
    }
  }
}

}  // namespace hbm::deck
