#include "io/numbers.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

namespace tvplan::io_detail {
namespace {

bool is_xml_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

/// Checks the grammar [+-]?(D+(.D*)?|.D+)([eE][+-]?D+)? and reports where the exponent starts.
bool matches_number_grammar(std::string_view s, bool& negative_exponent) {
  std::size_t i = 0, n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < n && is_digit(s[i])) ++i, ++digits;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && is_digit(s[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  negative_exponent = false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) negative_exponent = s[i++] == '-';
    std::size_t exponent_digits = 0;
    while (i < n && is_digit(s[i])) ++i, ++exponent_digits;
    if (exponent_digits == 0) return false;
  }
  return i == n;
}

}  // namespace

std::string_view trim(std::string_view text) {
  while (!text.empty() && is_xml_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_xml_space(text.back())) text.remove_suffix(1);
  return text;
}

std::vector<std::string_view> split_whitespace(std::string_view text) {
  std::vector<std::string_view> pieces;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && is_xml_space(text[i])) ++i;
    std::size_t start = i;
    while (i < text.size() && !is_xml_space(text[i])) ++i;
    if (i > start) pieces.push_back(text.substr(start, i - start));
  }
  return pieces;
}

NumberStatus parse_number(std::string_view text, double& value) {
  std::string_view s = trim(text);
  std::string_view unsigned_part = s;
  if (!unsigned_part.empty() && (unsigned_part.front() == '+' || unsigned_part.front() == '-')) unsigned_part.remove_prefix(1);
  if (equals_ignoring_case(unsigned_part, "inf") || equals_ignoring_case(unsigned_part, "infinity") ||
      equals_ignoring_case(unsigned_part, "nan"))
    return NumberStatus::NotFinite;
  bool negative_exponent = false;
  if (!matches_number_grammar(s, negative_exponent)) return NumberStatus::NotANumber;
  // from_chars does not take a leading '+'.
  std::string_view digits = s.front() == '+' ? s.substr(1) : s;
  double v = 0;
  auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec == std::errc::result_out_of_range) {
    if (!negative_exponent) return NumberStatus::NotFinite;  // overflow, e.g. 1e999
    v = 0;                                                   // underflow, e.g. 1e-999
  } else if (ec != std::errc() || end != digits.data() + digits.size()) {
    return NumberStatus::NotANumber;
  }
  if (!std::isfinite(v)) return NumberStatus::NotFinite;
  value = v;
  return NumberStatus::Ok;
}

std::string format_exact(double value) {
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  (void)ec;  // 64 characters always suffice for the shortest form of a double
  return std::string(buffer, end);
}

std::string format_short(double value) {
  // to_chars rather than printf: the same text whatever the C locale's decimal point.
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 6);
  (void)ec;
  return std::string(buffer, end);
}

}  // namespace tvplan::io_detail
