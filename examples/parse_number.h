// ParseNumber: the strict number parsing of the example programs' flags (the whole text must
// be one number of the type, as std::from_chars reads it).
#ifndef TLTL_EXAMPLES_PARSE_NUMBER_H_
#define TLTL_EXAMPLES_PARSE_NUMBER_H_

#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>

namespace tltl::examples {

/// Parses all of `text` into `*out`; false on any other text or on overflow.
template <class T>
bool ParseNumber(std::string_view text, T* out) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return error == std::errc() && end == text.data() + text.size();
}

/// As ParseNumber, and the value must be finite.
inline bool ParseFinite(std::string_view text, double* out) {
  return ParseNumber(text, out) && std::isfinite(*out);
}

}  // namespace tltl::examples

#endif  // TLTL_EXAMPLES_PARSE_NUMBER_H_
