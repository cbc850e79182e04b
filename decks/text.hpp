#pragma once
// Small text helpers for the keyword reader: trimming, case folding and
// Fortran-compatible number parsing (std::from_chars underneath).

#include <cstdint>
#include <string>
#include <string_view>

namespace hbm::deck {

/// The view without leading and trailing blanks (spaces, CR).
inline std::string_view trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\r')) --e;
  return s.substr(b, e - b);
}

/// True when the view holds only blanks.
inline bool is_blank(std::string_view s) {
  for (char c : s)
    if (c != ' ' && c != '\r') return false;
  return true;
}

/// ASCII upper-case copy.
std::string to_upper(std::string_view s);

/// True when s starts with prefix (case-sensitive).
inline bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

/// Outcome of a number conversion.
enum class NumStatus : std::uint8_t { ok, malformed, not_integer, out_of_range };

/// Parses a trimmed, non-empty integer field ("12", "+5", "-3"). A real
/// literal ("1.5", "1.", "1e3") gives not_integer.
NumStatus parse_int(std::string_view s, long long& out);

/// Parses a trimmed, non-empty real field: "1.0e-3", "1.e3", "-.5", "+5",
/// Fortran forms "1d3", "1.0D-3" and "1.0-3" (exponent letter omitted).
NumStatus parse_real(std::string_view s, double& out);

/// Human-readable "'text' is not a number" style message for a status.
std::string number_message(NumStatus st, std::string_view text, bool integer_field);

}  // namespace hbm::deck
