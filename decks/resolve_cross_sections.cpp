// *DATABASE_CROSS_SECTION_PLANE / _SET: PSID, NSID, BSID, SSID, DSID to indices
// (HSID: hbm reads no solid sets, refused by name). Runs after the sets.

#include <fmt/format.h>

#include <algorithm>

#include "decks/resolve.hpp"

namespace hbm::deck {
namespace {

template <class Set>
const std::vector<int>* find_elements(Resolver& r, const std::vector<Set>& sets, int id, const Ref& ref,
                                      std::string_view field, std::string_view what) {
  const auto s = std::find_if(sets.begin(), sets.end(), [&](const Set& e) { return e.id == id; });
  if (s != sets.end()) return &s->elements;
  r.ctx.error_at(ref, field, fmt::format("{} set {} is not defined", what, id));
  return nullptr;
}

}  // namespace

void resolve_cross_sections(Resolver& r) {
  Model& m = r.m;
  const auto& raws = r.ctx.pending.cross_sections;
  for (std::size_t i = 0; i < raws.size() && i < m.output.cross_sections.size(); ++i) {
    const CrossSectionRaw& raw = raws[i];
    CrossSection& cs = m.output.cross_sections[i];
    for (std::size_t j = 0; j < i; ++j)
      if (m.output.cross_sections[j].id == cs.id)
        r.ctx.error_at(raw.ref, "csid", fmt::format("cross section {} is defined twice", cs.id));
    if (cs.plane) {
      if (raw.psid != 0)
        if (const auto* ps = r.part_set(raw.psid, raw.ref, "psid")) cs.parts = *ps;
      continue;
    }
    if (const auto* ns = r.node_set(raw.nsid, raw.ref, "nsid")) cs.nodes = *ns;
    if (raw.hsid != 0)
      r.ctx.error_at(raw.ref, "hsid",
                     "solid element sets (*SET_SOLID) are not computed in SET sections yet; use a PLANE section for "
                     "solids");
    if (raw.bsid != 0)
      if (const auto* s = find_elements(r, m.beam_sets, raw.bsid, raw.ref, "bsid", "beam")) cs.beams = *s;
    if (raw.ssid != 0)
      if (const auto* s = find_elements(r, m.shell_sets, raw.ssid, raw.ref, "ssid", "shell")) cs.shells = *s;
    if (raw.dsid != 0)
      if (const auto* s = find_elements(r, m.discrete_sets, raw.dsid, raw.ref, "dsid", "discrete")) cs.discretes = *s;
    if (raw.bsid == 0 && raw.ssid == 0 && raw.dsid == 0 && raw.hsid == 0)
      r.ctx.error_at(raw.ref, "bsid", "a SET section needs an element set (BSID, SSID or DSID)");
  }
}

}  // namespace hbm::deck
