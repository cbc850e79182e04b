#pragma once
// One data card split into fields: fixed columns (standard, long or I10
// widths) or, when the line holds a comma, free format. Typed accessors
// apply blank-field defaults, &name parameters and include id offsets, and
// report malformed fields with file, line, keyword and field name.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "decks/block.hpp"
#include "decks/context.hpp"

namespace hbm::deck {

/// A field of a card layout: its name (as in the LS-DYNA manual, lower case) and standard width.
struct Field {
  std::string_view name;
  std::uint8_t width;
};

/// A data line split by a layout.
class Card {
 public:
  static constexpr std::size_t kMaxFields = 16;
  /// Splits `line`. `widen` = false keeps the widths in long format (curve points).
  Card(const Keyword& kw, const Line& line, std::span<const Field> layout, bool widen = true);

  std::size_t size() const { return layout_.size(); }
  int line() const { return line_.number; }
  bool free_format() const { return free_; }
  /// True when field i is empty.
  bool blank(std::size_t i) const { return text_[i].empty(); }
  /// Trimmed text of field i.
  std::string_view text(std::size_t i) const { return text_[i]; }
  /// Name of field i.
  std::string_view name(std::size_t i) const { return layout_[i].name; }
  /// True when any field is non-blank.
  bool any() const;

  /// Integer field; `def` when blank; errors on reals and garbage.
  int integer(std::size_t i, int def = 0) const;
  /// Real field; `def` when blank.
  double real(std::size_t i, double def = 0.0) const;
  /// Whole number in a field LS-DYNA reads as real (e.g. *SECTION_SHELL NIP, *MAT_FABRIC FORM):
  /// "2" and "2." are 2, a fraction is an error; `def` when blank.
  int whole(std::size_t i, int def = 0) const;
  /// Id field: integer plus the include offset of `kind` when positive (0 when blank).
  int id(std::size_t i, IdKind kind) const;
  /// Error naming field i of this card (only the first error per field is kept).
  void error(std::size_t i, std::string message) const;

 private:
  // 0: not a parameter, 1: value set, -1: error reported.
  int parameter(std::size_t i, bool integer, double& v) const;

  const Keyword& kw_;
  Line line_;  // copied: the Block reuses its line buffer
  std::span<const Field> layout_;
  std::array<std::string_view, kMaxFields> text_{};
  bool free_ = false;
  mutable std::uint32_t reported_ = 0;  // fields that already have an error
};

}  // namespace hbm::deck
