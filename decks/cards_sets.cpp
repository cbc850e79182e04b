// *SET_NODE_LIST, *SET_PART_LIST, *SET_BEAM, *SET_DISCRETE, *SET_SOLID (each with _GENERATE and _TITLE) and
// *SET_SEGMENT. Members stay deck ids until resolution.

#include "decks/card.hpp"
#include "decks/registry.hpp"

namespace hbm::deck {
namespace {

constexpr Field kSetHeader[] = {{"sid", 10}, {"da1", 10},    {"da2", 10}, {"da3", 10},
                                {"da4", 10}, {"solver", 10}, {"its", 10}, {"unused", 10}};
constexpr Field kNodeMembers[] = {{"nid1", 10}, {"nid2", 10}, {"nid3", 10}, {"nid4", 10},
                                  {"nid5", 10}, {"nid6", 10}, {"nid7", 10}, {"nid8", 10}};
constexpr Field kPartMembers[] = {{"pid1", 10}, {"pid2", 10}, {"pid3", 10}, {"pid4", 10},
                                  {"pid5", 10}, {"pid6", 10}, {"pid7", 10}, {"pid8", 10}};
constexpr Field kElementMembers[] = {{"e1", 10}, {"e2", 10}, {"e3", 10}, {"e4", 10},
                                     {"e5", 10}, {"e6", 10}, {"e7", 10}, {"e8", 10}};
constexpr Field kRanges[] = {{"b1beg", 10}, {"b1end", 10}, {"b2beg", 10}, {"b2end", 10},
                             {"b3beg", 10}, {"b3end", 10}, {"b4beg", 10}, {"b4end", 10}};

// Title and header card; the set id (0 when missing).
int read_header(Keyword& kw, SetRaw& raw) {
  if (kw.title) kw.read_title();
  const auto l = kw.block.next_card();
  if (!l) {
    kw.missing_card("SID", kw.line);
    return 0;
  }
  const Card c(kw, *l, kSetHeader);
  const int sid = c.id(0, IdKind::set);
  if (sid <= 0) c.error(0, "missing set id");
  raw.ref = kw.ctx.ref(l->number);
  return sid;
}

// Members (list) or ranges (_GENERATE) of a node or part set.
void read_members(Keyword& kw, bool generate, IdKind kind, std::vector<int>& members, SetRaw& raw) {
  const std::span<const Field> layout = generate ? std::span<const Field>(kRanges)
                                                 : kind == IdKind::node ? std::span<const Field>(kNodeMembers)
                                                 : kind == IdKind::part ? std::span<const Field>(kPartMembers)
                                                                        : std::span<const Field>(kElementMembers);
  while (const auto l = kw.block.next_row()) {
    const Card c(kw, *l, layout);
    if (!generate) {
      for (std::size_t i = 0; i < c.size(); ++i) {
        const int id = c.id(i, kind);
        if (id < 0) c.error(i, "member id must be positive");
        if (id <= 0) continue;
        members.push_back(id);
        raw.member_lines.push_back(l->number);
      }
      continue;
    }
    for (std::size_t i = 0; i + 1 < c.size(); i += 2) {
      if (c.blank(i) && c.blank(i + 1)) continue;
      const int first = c.id(i, kind), last = c.id(i + 1, kind);
      if (first <= 0 || last <= 0) {
        c.error(first <= 0 ? i : i + 1, "range bounds must be positive ids");
      } else if (first > last) {
        c.error(i, "range start " + std::to_string(first) + " is after its end " + std::to_string(last));
      } else if (last - first > 100'000'000) {
        c.error(i, "range is larger than 1e8 ids");
      } else {
        raw.ranges.push_back({first, last, l->number});
      }
    }
  }
}

// A node or part set: header, then members or ranges of the given id family.
template <class Set>
void read_set(Keyword& kw, bool generate, IdKind kind, std::vector<int> Set::*members, std::vector<Set>& sets,
              std::vector<SetRaw>& raws) {
  SetRaw raw;
  Set s;
  s.id = read_header(kw, raw);
  s.loc = raw.ref.loc;
  read_members(kw, generate, kind, s.*members, raw);
  sets.push_back(std::move(s));
  raws.push_back(std::move(raw));
}

void read_node_set(Keyword& kw, bool generate) {
  read_set(kw, generate, IdKind::node, &NodeSet::nodes, kw.ctx.model.node_sets, kw.ctx.pending.node_sets);
}

void read_element_set(Keyword& kw, bool generate, bool beam) {
  Context& ctx = kw.ctx;
  read_set(kw, generate, IdKind::element, &ElementSet::elements, beam ? ctx.model.beam_sets : ctx.model.discrete_sets,
           beam ? ctx.pending.beam_sets : ctx.pending.discrete_sets);
}

void read_solid_set(Keyword& kw, bool generate) {
  read_set(kw, generate, IdKind::element, &ElementSet::elements, kw.ctx.model.solid_sets, kw.ctx.pending.solid_sets);
}

void read_part_set(Keyword& kw, bool generate) {
  read_set(kw, generate, IdKind::part, &PartSet::parts, kw.ctx.model.part_sets, kw.ctx.pending.part_sets);
}

constexpr Field kSegment[] = {{"n1", 10}, {"n2", 10}, {"n3", 10}, {"n4", 10},
                              {"a1", 10}, {"a2", 10}, {"a3", 10}, {"a4", 10}};

void read_segment_set(Keyword& kw) {
  SetRaw header;
  SegmentSet s;
  s.id = read_header(kw, header);
  s.loc = header.ref.loc;
  SegmentSetRaw raw;
  raw.ref = header.ref;
  while (const auto l = kw.block.next_row()) {
    const Card c(kw, *l, kSegment);
    std::array<int, 4> n{};
    bool ok = true;
    for (std::size_t k = 0; k < 4; ++k) n[k] = c.id(k, IdKind::node);
    if (n[3] == 0) n[3] = n[2];
    for (std::size_t k = 0; k < 4 && ok; ++k)
      if (n[k] <= 0) {
        c.error(k, "wrong node count: a segment needs 3 or 4 positive node ids");
        ok = false;
      }
    if (!ok) continue;
    s.segments.push_back(n);
    raw.lines.push_back(l->number);
  }
  kw.ctx.model.segment_sets.push_back(std::move(s));
  kw.ctx.pending.segment_sets.push_back(std::move(raw));
}

}  // namespace

void register_set_cards(Registry& r) {
  const auto flags = static_cast<std::uint8_t>(kTitleOption | kLengthFree);
  r.add({"SET_NODE_LIST", [](Keyword& kw) { read_node_set(kw, false); }, flags});
  r.add({"SET_NODE", [](Keyword& kw) { read_node_set(kw, false); }, flags});
  r.add({"SET_NODE_LIST_GENERATE", [](Keyword& kw) { read_node_set(kw, true); }, flags});
  r.add({"SET_PART_LIST", [](Keyword& kw) { read_part_set(kw, false); }, flags});
  r.add({"SET_PART", [](Keyword& kw) { read_part_set(kw, false); }, flags});
  r.add({"SET_PART_LIST_GENERATE", [](Keyword& kw) { read_part_set(kw, true); }, flags});
  r.add({"SET_BEAM", [](Keyword& kw) { read_element_set(kw, false, true); }, flags});
  r.add({"SET_BEAM_GENERATE", [](Keyword& kw) { read_element_set(kw, true, true); }, flags});
  r.add({"SET_DISCRETE", [](Keyword& kw) { read_element_set(kw, false, false); }, flags});
  r.add({"SET_DISCRETE_GENERATE", [](Keyword& kw) { read_element_set(kw, true, false); }, flags});
  r.add({"SET_SEGMENT", read_segment_set, flags});
  r.add({"SET_SOLID", [](Keyword& kw) { read_solid_set(kw, false); }, flags});
  r.add({"SET_SOLID_GENERATE", [](Keyword& kw) { read_solid_set(kw, true); }, flags});
}

}  // namespace hbm::deck
