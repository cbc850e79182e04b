// *DATABASE_BINARY_D3PLOT, *DATABASE_GLSTAT, *DATABASE_NODOUT,
// *DATABASE_JNTFORC, *DATABASE_RBDOUT, *DATABASE_ELOUT,
// *DATABASE_HISTORY_NODE(_ID/_SET), *DATABASE_HISTORY_BEAM / _DISCRETE /
// _SOLID / _SHELL (_ID/_SET), and the output-only keywords that are read and
// ignored.

#include <fmt/format.h>

#include <algorithm>

#include "decks/card.hpp"
#include "decks/registry.hpp"
#include "decks/text.hpp"

namespace hbm::deck {
namespace {

constexpr Field kD3plot[] = {{"dt", 10}, {"lcdt", 10}, {"beam", 10}, {"npltc", 10}, {"psetid", 10}};

void read_d3plot(Keyword& kw) {
  const auto l = kw.block.next_card();
  if (!l) return;
  const Card c(kw, *l, kD3plot);
  kw.ctx.model.output.d3plot_dt = c.real(0);
  kw.ctx.pending.d3plot_lcdt = c.id(1, IdKind::curve);
  kw.ctx.pending.d3plot_npltc = c.integer(3);
  kw.ctx.pending.d3plot_ref = kw.ref(l->number);
  if (kw.ctx.model.output.d3plot_dt < 0.0) c.error(0, "DT must be >= 0");
  if (kw.ctx.pending.d3plot_npltc < 0) c.error(3, "NPLTC must be >= 0");
  if (c.integer(4) != 0) kw.ctx.warn(kw.ref(l->number), "PSETID ignored: states hold every part");
  kw.block.next_card();  // optional IOOPT card: output format only
}

constexpr Field kAscii[] = {{"dt", 10}, {"binary", 10}, {"lcur", 10}, {"ioopt", 10}, {"option1", 10}, {"option2", 10}};

void read_ascii_into(Keyword& kw, double& dt) {
  const auto l = kw.block.next_card();
  if (!l) return;
  const Card c(kw, *l, kAscii);
  dt = c.real(0);
  if (c.real(0) < 0.0) c.error(0, "DT must be >= 0");
  if (c.integer(2) != 0) kw.ctx.warn(kw.ref(l->number), "LCUR ignored: output every DT");
}

void read_ascii(Keyword& kw, double OutputControl::*dt) { read_ascii_into(kw, kw.ctx.model.output.*dt); }

constexpr Field kHistory[] = {{"id1", 10}, {"id2", 10}, {"id3", 10}, {"id4", 10},
                              {"id5", 10}, {"id6", 10}, {"id7", 10}, {"id8", 10}};
constexpr Field kHistoryId[] = {{"id", 10}};

// *DATABASE_ELOUT: DT BINARY LCUR IOOPT OPTION1-4. BINARY and IOOPT choose file
// formats (history.h5 holds /elout); OPTION1-4 (extra history variables per
// point) are not written.
constexpr Field kElout[] = {{"dt", 10},      {"binary", 10},  {"lcur", 10},    {"ioopt", 10},
                            {"option1", 10}, {"option2", 10}, {"option3", 10}, {"option4", 10}};

void read_elout(Keyword& kw) {
  const auto l = kw.block.next_card();
  if (!l) return;
  const Card c(kw, *l, kElout);
  kw.ctx.model.output.elout_dt = c.real(0);
  if (c.real(0) < 0.0) c.error(0, "DT must be >= 0");
  if (c.integer(2) != 0) kw.ctx.warn(kw.ref(l->number), "LCUR ignored: /elout every DT");
  static constexpr const char* kOption[4] = {"OPTION1", "OPTION2", "OPTION3", "OPTION4"};
  for (std::size_t k = 4; k < 8; ++k)
    if (c.integer(k) != 0)
      kw.ctx.warn(kw.ref(l->number), fmt::format("{} ignored: /elout holds no extra history variables", kOption[k - 4]));
}

using HistoryKind = ElementHistoryRaw::Kind;

// *DATABASE_HISTORY_BEAM / _DISCRETE / _SOLID / _SHELL (_SET): ID1-ID8 per row
// (element or set ids); _ID: one element id and a heading (not kept) per row.
void read_history_elements(Keyword& kw, HistoryKind kind, bool set) {
  while (const auto l = kw.block.next_row()) {
    if (kw.id) {  // a comma only counts inside the id field (the heading may hold commas)
      const std::string_view t = l->text;
      const std::size_t comma = t.find(',');
      const std::size_t split = comma < 10 ? comma : std::min<std::size_t>(10, t.size());
      const Line id_part{t.substr(0, split), l->number};
      const Card c(kw, id_part, kHistoryId);
      const int id = c.id(0, IdKind::element);
      if (id <= 0) c.error(0, "missing element id");
      else kw.ctx.pending.element_history.push_back({kind, false, id, kw.ref(l->number), 0});
      continue;
    }
    const Card c(kw, *l, kHistory);
    for (std::size_t i = 0; i < c.size(); ++i) {
      const int id = c.id(i, set ? IdKind::set : IdKind::element);
      if (id < 0) c.error(i, "id must be positive");
      if (id > 0) kw.ctx.pending.element_history.push_back({kind, set, id, kw.ref(l->number), static_cast<int>(i)});
    }
  }
}

void read_history_node(Keyword& kw, bool set) {
  while (const auto l = kw.block.next_row()) {
    if (kw.id) {  // one node and its heading per line; a comma only counts inside the id field
      const std::string_view t = l->text;
      const std::size_t comma = t.find(',');
      const std::size_t split = comma < 10 ? comma : std::min<std::size_t>(10, t.size());
      const Line id_part{t.substr(0, split), l->number};
      const Card c(kw, id_part, kHistoryId);
      const std::string_view rest = t.size() > split ? t.substr(split + (comma < 10 ? 1 : 0)) : std::string_view{};
      HistoryRaw r{false, c.id(0, IdKind::node), std::string(trim(rest.substr(0, 70))), kw.ref(l->number)};
      if (r.id <= 0)
        c.error(0, "missing node id");
      else
        kw.ctx.pending.history.push_back(std::move(r));
      continue;
    }
    const Card c(kw, *l, kHistory);
    for (std::size_t i = 0; i < c.size(); ++i) {
      const int id = c.id(i, set ? IdKind::set : IdKind::node);
      if (id < 0) c.error(i, "id must be positive");
      if (id > 0) kw.ctx.pending.history.push_back({set, id, {}, kw.ref(l->number)});
    }
  }
}

// Output-only keywords: counted, data skipped, one warning per keyword name.
constexpr std::string_view kOutputOnly[] = {
    "DATABASE_EXTENT_BINARY",  "DATABASE_BINARY_D3THDT", "DATABASE_BINARY_D3DUMP", "DATABASE_BINARY_RUNRSF",
    "DATABASE_BINARY_INTFOR",  "DATABASE_BINARY_D3DRLF", "DATABASE_MATSUM",        "DATABASE_RCFORC",
    "DATABASE_SLEOUT",         "DATABASE_SBTOUT",        "DATABASE_ABSTAT",        "DATABASE_DEFORC",
    "DATABASE_SPCFORC",        "DATABASE_BNDOUT",        "DATABASE_RWFORC",        "DATABASE_NCFORC",
    "DATABASE_GCEOUT",         "DATABASE_SWFORC",        "DATABASE_DEMASSFLOW",    "DATABASE_FORMAT",
    "DATABASE_HISTORY_TSHELL", "DATABASE_HISTORY_TSHELL_SET",
};

}  // namespace

void register_output_cards(Registry& r) {
  r.add({"DATABASE_BINARY_D3PLOT", read_d3plot, kLengthFree});
  r.add({"DATABASE_GLSTAT", [](Keyword& kw) { read_ascii(kw, &OutputControl::glstat_dt); }, kLengthFree});
  r.add({"DATABASE_NODOUT", [](Keyword& kw) { read_ascii(kw, &OutputControl::nodout_dt); }, kLengthFree});
  // history.h5 /jntforc and /rbdout (Model::rigid)
  r.add({"DATABASE_JNTFORC", [](Keyword& kw) { read_ascii_into(kw, kw.ctx.model.rigid.jntforc_dt); }, kLengthFree});
  r.add({"DATABASE_RBDOUT", [](Keyword& kw) { read_ascii_into(kw, kw.ctx.model.rigid.rbdout_dt); }, kLengthFree});
  r.add({"DATABASE_HISTORY_NODE", [](Keyword& kw) { read_history_node(kw, false); }, kIdOption | kLengthFree});
  r.add({"DATABASE_HISTORY_NODE_SET", [](Keyword& kw) { read_history_node(kw, true); }, kLengthFree});
  r.add({"DATABASE_ELOUT", read_elout, kLengthFree});
  // history.h5 /elout (solids, shells); beams and discretes: /muscles (solver/muscle_output.hpp).
  constexpr auto kId = static_cast<std::uint8_t>(kIdOption | kLengthFree);
  r.add({"DATABASE_HISTORY_BEAM", [](Keyword& kw) { read_history_elements(kw, HistoryKind::beam, false); }, kId});
  r.add({"DATABASE_HISTORY_BEAM_SET", [](Keyword& kw) { read_history_elements(kw, HistoryKind::beam, true); },
         kLengthFree});
  r.add({"DATABASE_HISTORY_DISCRETE", [](Keyword& kw) { read_history_elements(kw, HistoryKind::discrete, false); },
         kLengthFree});
  r.add({"DATABASE_HISTORY_DISCRETE_SET",
         [](Keyword& kw) { read_history_elements(kw, HistoryKind::discrete, true); }, kLengthFree});
  r.add({"DATABASE_HISTORY_SOLID", [](Keyword& kw) { read_history_elements(kw, HistoryKind::solid, false); }, kId});
  r.add({"DATABASE_HISTORY_SOLID_SET", [](Keyword& kw) { read_history_elements(kw, HistoryKind::solid, true); },
         kLengthFree});
  r.add({"DATABASE_HISTORY_SHELL", [](Keyword& kw) { read_history_elements(kw, HistoryKind::shell, false); }, kId});
  r.add({"DATABASE_HISTORY_SHELL_SET", [](Keyword& kw) { read_history_elements(kw, HistoryKind::shell, true); },
         kLengthFree});
  for (std::string_view name : kOutputOnly) r.add({name, nullptr, kIgnored | kLengthFree});
}

}  // namespace hbm::deck
