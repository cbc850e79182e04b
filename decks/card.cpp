#include "decks/card.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "decks/text.hpp"

namespace hbm::deck {

namespace {
/// True when `spill` (the text after the last field) only continues the
/// decimal number in `field` with zeros, so that cutting it changes nothing.
bool spills_only_trailing_zeros(std::string_view field, std::string_view spill) {
  const std::string_view z = trim(spill);
  if (z.empty() || spill.front() == ' ' || field.find('.') == std::string_view::npos) return false;
  if (field.find_first_of("eEdD") != std::string_view::npos) return false;
  for (char c : z)
    if (c != '0') return false;
  return z.size() == spill.size() || is_blank(spill.substr(z.size()));
}
}  // namespace

Card::Card(const Keyword& kw, const Line& line, std::span<const Field> layout, bool widen)
    : kw_(kw), line_(line), layout_(layout.subspan(0, std::min(layout.size(), kMaxFields))) {
  const std::string_view t = line.text;
  free_ = std::memchr(t.data(), ',', t.size()) != nullptr;
  if (free_) {
    std::size_t field = 0, b = 0;
    while (b <= t.size()) {
      std::size_t e = t.find(',', b);
      if (e == std::string_view::npos) e = t.size();
      const std::string_view tok = trim(t.substr(b, e - b));
      if (field < layout_.size()) {
        text_[field] = tok;
      } else if (!tok.empty()) {
        kw.ctx.error(line.number, layout_.empty() ? "" : layout_.back().name,
                     "too many fields (" + std::to_string(field + 1) + ", the card has " +
                         std::to_string(layout_.size()) + ")");
        break;
      }
      ++field;
      b = e + 1;
    }
    return;
  }
  std::size_t off = 0;
  for (std::size_t i = 0; i < layout_.size(); ++i) {
    std::size_t w = layout_[i].width;
    if (widen && kw.format == Format::long_format) w = 20;
    if (kw.format == Format::i10 && w < 10) w = 10;
    if (off < t.size()) text_[i] = trim(t.substr(off, w));
    off += w;
  }
  if (t.size() > off && !is_blank(t.substr(off))) {
    const std::size_t last = layout_.empty() ? 0 : layout_.size() - 1;
    if (!layout_.empty() && spills_only_trailing_zeros(text_[last], t.substr(off))) {
      // e.g. "0.0003000" ending one column past its field: cutting the zeros
      // (what LS-DYNA does) leaves the value unchanged, so it is read with a note.
      kw.ctx.warn(kw.ctx.ref(line.number), "field '" + std::string(layout_[last].name) +
                                               "' runs past column " + std::to_string(off) +
                                               " by trailing zeros only; read as " + std::string(text_[last]));
      return;
    }
    kw.ctx.error(line.number, layout_.empty() ? "" : layout_[last].name,
                 "text beyond column " + std::to_string(off) + " ('" + std::string(trim(t.substr(off))) +
                     "'): a value is wider than its field or the line has too many fields");
  }
}

bool Card::any() const {
  for (std::size_t i = 0; i < layout_.size(); ++i)
    if (!text_[i].empty()) return true;
  return false;
}

void Card::error(std::size_t i, std::string message) const {
  if (i < 32) {
    if (reported_ & (1u << i)) return;
    reported_ |= 1u << i;
  }
  kw_.ctx.error(line_.number, i < layout_.size() ? layout_[i].name : "", std::move(message));
}

int Card::parameter(std::size_t i, bool integer, double& v) const {
  std::string_view s = text_[i];
  bool negate = false;
  if (s.size() > 1 && s[0] == '-' && s[1] == '&') {
    negate = true;
    s.remove_prefix(1);
  }
  if (s.empty() || s[0] != '&') return 0;
  const std::string_view name = trim(s.substr(1));
  const Parameter* p = kw_.ctx.params.find(name);
  if (!p) {
    error(i, "undefined parameter '" + std::string(name) + "'");
    return -1;
  }
  if (p->type == 'C') {
    error(i, "parameter '" + std::string(name) + "' is a character parameter, the field is numeric");
    return -1;
  }
  v = negate ? -p->number : p->number;
  if (integer && v != std::floor(v)) {
    error(i, "parameter '" + std::string(name) + "' = " + std::to_string(v) + " is not an integer");
    return -1;
  }
  return 1;
}

int Card::integer(std::size_t i, int def) const {
  if (i >= layout_.size() || text_[i].empty()) return def;
  double pv;
  if (const int p = parameter(i, true, pv); p != 0) return p > 0 ? static_cast<int>(pv) : def;
  long long v = 0;
  const NumStatus st = parse_int(text_[i], v);
  if (st == NumStatus::ok && (v > std::numeric_limits<int>::max() || v < std::numeric_limits<int>::min())) {
    error(i, number_message(NumStatus::out_of_range, text_[i], true));
    return def;
  }
  if (st != NumStatus::ok) {
    error(i, number_message(st, text_[i], true));
    return def;
  }
  return static_cast<int>(v);
}

double Card::real(std::size_t i, double def) const {
  if (i >= layout_.size() || text_[i].empty()) return def;
  double v = 0.0;
  if (const int p = parameter(i, false, v); p != 0) return p > 0 ? v : def;
  const NumStatus st = parse_real(text_[i], v);
  if (st != NumStatus::ok) {
    error(i, number_message(st, text_[i], false));
    return def;
  }
  return v;
}

int Card::whole(std::size_t i, int def) const {
  if (i >= layout_.size() || text_[i].empty()) return def;
  const double v = real(i, static_cast<double>(def));
  if (v != std::floor(v) || std::fabs(v) > 2.0e9) {
    error(i, fmt::format("'{}' is not a whole number", text_[i]));
    return def;
  }
  return static_cast<int>(v);
}

int Card::id(std::size_t i, IdKind kind) const {
  const int v = integer(i, 0);
  if (v <= 0) return v;
  const long long r = static_cast<long long>(v) + kw_.ctx.offset(kind);
  if (r > std::numeric_limits<int>::max()) {
    error(i, "id " + std::to_string(v) + " plus include offset exceeds the integer range");
    return 0;
  }
  return static_cast<int>(r);
}

}  // namespace hbm::deck
