#include "decks/text.hpp"

#include <charconv>
#include <cmath>
#include <cstring>

namespace hbm::deck {

std::string to_upper(std::string_view s) {
  std::string r(s);
  for (char& c : r)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return r;
}

namespace {

bool looks_real(std::string_view s) {
  for (char c : s)
    if (c == '.' || c == 'e' || c == 'E' || c == 'd' || c == 'D') return true;
  return false;
}

// Only digits, sign, point and exponent letters may appear in a number;
// this rejects "inf", "nan" and hex forms that from_chars would accept.
bool plain_number_chars(std::string_view s) {
  for (char c : s) {
    const bool ok = (c >= '0' && c <= '9') || c == '.' || c == '+' || c == '-' || c == 'e' || c == 'E' ||
                    c == 'd' || c == 'D';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

NumStatus parse_int(std::string_view s, long long& out) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return NumStatus::malformed;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (ec == std::errc::result_out_of_range) return NumStatus::out_of_range;
  if (ec != std::errc() || p != s.data() + s.size()) {
    double d;
    if (looks_real(s) && parse_real(s, d) == NumStatus::ok) return NumStatus::not_integer;
    return NumStatus::malformed;
  }
  return NumStatus::ok;
}

NumStatus parse_real(std::string_view s, double& out) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty() || !plain_number_chars(s)) return NumStatus::malformed;
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, out, std::chars_format::general);
  if (ec == std::errc() && p == end) return std::isfinite(out) ? NumStatus::ok : NumStatus::out_of_range;
  if (ec == std::errc::result_out_of_range) return NumStatus::out_of_range;
  // Fortran forms: D exponent, or a signed exponent without a letter.
  char buf[72];
  if (s.size() + 2 > sizeof buf) return NumStatus::malformed;
  std::size_t n = 0;
  bool mantissa_digit = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    if (c == 'd' || c == 'D') c = 'e';
    if ((c == '+' || c == '-') && i > 0 && mantissa_digit && s[i - 1] != 'e' && s[i - 1] != 'E' &&
        s[i - 1] != 'd' && s[i - 1] != 'D')
      buf[n++] = 'e';
    if (c >= '0' && c <= '9') mantissa_digit = true;
    buf[n++] = c;
  }
  auto [p2, ec2] = std::from_chars(buf, buf + n, out, std::chars_format::general);
  if (ec2 == std::errc::result_out_of_range) return NumStatus::out_of_range;
  if (ec2 != std::errc() || p2 != buf + n) return NumStatus::malformed;
  return std::isfinite(out) ? NumStatus::ok : NumStatus::out_of_range;
}

std::string number_message(NumStatus st, std::string_view text, bool integer_field) {
  std::string t(text);
  switch (st) {
    case NumStatus::not_integer:
      return "'" + t + "' is not an integer";
    case NumStatus::out_of_range:
      return "'" + t + "' is out of range";
    default:
      return "'" + t + "' is not " + (integer_field ? "an integer" : "a number");
  }
}

}  // namespace hbm::deck
