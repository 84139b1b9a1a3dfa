// tvplan io — reading and printing numbers the same way everywhere, independent of the locale.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tvplan::io_detail {

enum class NumberStatus { Ok, NotANumber, NotFinite };

/// Parses one decimal number: optional sign, digits with an optional fraction, optional
/// exponent (the lexical form of the schema's `number` type: xs:double without INF/NaN).
/// Surrounding XML white space is ignored. "inf", "nan" and values that overflow a double are
/// NotFinite; values that underflow become 0.
NumberStatus parse_number(std::string_view text, double& value);

/// Splits on XML white space (space, tab, CR, LF), dropping empty pieces.
std::vector<std::string_view> split_whitespace(std::string_view text);

/// Strips XML white space at both ends.
std::string_view trim(std::string_view text);

/// The shortest decimal form that reads back to exactly `value` (std::to_chars), e.g. "0.1".
std::string format_exact(double value);

/// A short form for messages (like %g: six significant digits, but locale-independent).
std::string format_short(double value);

}  // namespace tvplan::io_detail
