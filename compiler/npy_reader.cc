// The `.npy` reader (npy_reader.h): the header as a tiny Python-literal parser (strings,
// True/False, tuples of whole numbers), then the data converted row by row to doubles.
#include "npy_reader.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "diagnostics.h"

namespace tltl {

namespace {

constexpr std::string_view kMagic = "\x93NUMPY";

// One value of the header dict.
struct Value {
  enum Kind { kString, kBool, kTuple } kind = kString;
  std::string text;                  // kString
  bool flag = false;                 // kBool
  std::vector<std::uint64_t> items;  // kTuple
};

// A cursor over the header text; every Parse* returns false with `error` set.
class HeaderParser {
 public:
  explicit HeaderParser(std::string_view text) : text_(text) {}

  // header = "{" (key ":" value ",")* (key ":" value)? "}" whitespace*
  bool ParseDict(std::vector<std::pair<std::string, Value>>& items, std::string& error) {
    SkipSpace();
    if (!Eat('{'))
      return Fail("the header is not a Python dict (it does not start with `{`)", error);
    while (true) {
      SkipSpace();
      if (Eat('}')) break;
      std::string key;
      if (!ParseString(key, error)) return false;
      SkipSpace();
      if (!Eat(':')) return Fail(fmt::format("expected `:` after the key '{}'", key), error);
      Value v;
      if (!ParseValue(v, error)) return false;
      items.emplace_back(std::move(key), std::move(v));
      SkipSpace();
      if (Eat(',')) continue;
      if (Eat('}')) break;
      return Fail("expected `,` or `}` after a value", error);
    }
    SkipSpace();
    if (pos_ != text_.size()) return Fail("text after the dict's closing `}`", error);
    return true;
  }

 private:
  bool Fail(const std::string& what, std::string& error) {
    error = fmt::format("malformed header at byte {} of it: {}", pos_, what);
    return false;
  }
  void SkipSpace() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                   text_[pos_] == '\n' || text_[pos_] == '\r')) {
      ++pos_;
    }
  }
  bool Eat(char c) {
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  bool StartsWith(std::string_view word) const { return text_.substr(pos_, word.size()) == word; }

  // string = "'" chars "'" | '"' chars '"'   (no escapes: numpy writes none)
  bool ParseString(std::string& out, std::string& error) {
    if (pos_ >= text_.size() || (text_[pos_] != '\'' && text_[pos_] != '"')) {
      return Fail("expected a quoted key or string", error);
    }
    const char quote = text_[pos_++];
    const std::size_t end = text_.find(quote, pos_);
    if (end == std::string_view::npos) return Fail("a string is not closed", error);
    out = std::string(text_.substr(pos_, end - pos_));
    pos_ = end + 1;
    return true;
  }

  // value = string | "True" | "False" | "(" (int ("," int)* ","?)? ")"
  bool ParseValue(Value& v, std::string& error) {
    SkipSpace();
    if (StartsWith("True") || StartsWith("False")) {
      v.kind = Value::kBool;
      v.flag = StartsWith("True");
      pos_ += v.flag ? 4 : 5;
      return true;
    }
    if (Eat('(')) {
      v.kind = Value::kTuple;
      while (true) {
        SkipSpace();
        if (Eat(')')) return true;
        std::uint64_t n = 0;
        const std::size_t start = pos_;
        while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') {
          const auto digit = static_cast<std::uint64_t>(text_[pos_] - '0');
          if (n > (std::numeric_limits<std::uint64_t>::max() - digit) / 10) {
            return Fail("a shape dimension is too large", error);
          }
          n = n * 10 + digit;
          ++pos_;
        }
        if (pos_ == start) return Fail("expected a whole number in the shape tuple", error);
        v.items.push_back(n);
        SkipSpace();
        if (Eat(',')) continue;
        if (Eat(')')) return true;
        return Fail("expected `,` or `)` in the shape tuple", error);
      }
    }
    v.kind = Value::kString;
    return ParseString(v.text, error);
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

std::string ShapeText(const std::vector<std::uint64_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) s += fmt::format("{}{}", i ? ", " : "", shape[i]);
  if (shape.size() == 1) s += ",";
  return s + ")";
}

std::uint64_t LittleEndian(std::string_view bytes) {
  std::uint64_t v = 0;
  for (std::size_t i = bytes.size(); i-- > 0;) v = (v << 8) | static_cast<unsigned char>(bytes[i]);
  return v;
}

// Element `bytes` (4 or 8 bytes, in the file's byte order) as a double.
double Element(const char* p, std::size_t size, bool big_endian) {
  unsigned char b[8];
  std::memcpy(b, p, size);
  // The host is little-endian (checked in ParseNpy); reverse a big-endian element.
  if (big_endian) {
    for (std::size_t i = 0; i < size / 2; ++i) std::swap(b[i], b[size - 1 - i]);
  }
  if (size == 8) {
    double d;
    std::memcpy(&d, b, 8);
    return d;
  }
  float f;
  std::memcpy(&f, b, 4);
  return static_cast<double>(f);
}

bool HostIsLittleEndian() {
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

}  // namespace

bool LooksLikeNpy(std::string_view bytes) { return bytes.substr(0, kMagic.size()) == kMagic; }

bool ParseNpy(const std::string& file_name, std::string_view bytes, const Model& model,
              Trajectory& out, std::string& error) {
  out = Trajectory{};
  auto fail = [&](const std::string& message) {
    error = fmt::format("{}: error: {}", file_name, message);
    return false;
  };
  if (!LooksLikeNpy(bytes)) {
    return fail(
        "not a NumPy .npy file: it does not start with the magic bytes \\x93NUMPY (for a CSV, "
        "use another extension than .npy)");
  }
  if (bytes.size() < 8) return fail("the file ends inside the .npy preamble (magic, version)");
  const int major = static_cast<unsigned char>(bytes[6]);
  const int minor = static_cast<unsigned char>(bytes[7]);
  if ((major != 1 && major != 2 && major != 3) || minor != 0) {
    return fail(fmt::format(".npy format version {}.{} is not supported (1.0, 2.0 and 3.0 are)",
                            major, minor));
  }
  const std::size_t length_bytes = major == 1 ? 2 : 4;
  if (bytes.size() < 8 + length_bytes) return fail("the file ends inside the header's length");
  const std::uint64_t header_len = LittleEndian(bytes.substr(8, length_bytes));
  const std::size_t header_start = 8 + length_bytes;
  if (header_len > bytes.size() - header_start) {
    return fail(fmt::format("the header's length is {} bytes, but only {} follow it", header_len,
                            bytes.size() - header_start));
  }
  const std::string_view header = bytes.substr(header_start, header_len);
  std::vector<std::pair<std::string, Value>> items;
  std::string parse_error;
  if (!HeaderParser(header).ParseDict(items, parse_error)) return fail(parse_error);

  std::optional<Value> descr, fortran, shape_value;
  for (auto& [key, value] : items) {
    std::optional<Value>* slot = key == "descr"           ? &descr
                                 : key == "fortran_order" ? &fortran
                                 : key == "shape"         ? &shape_value
                                                          : nullptr;
    if (!slot) {
      return fail(fmt::format(
          "unexpected key '{}' in the header (expected 'descr', 'fortran_order', 'shape')",
          EscapeControlBytes(key)));
    }
    if (slot->has_value()) {
      return fail(fmt::format("the key '{}' appears twice in the header", key));
    }
    *slot = std::move(value);
  }
  for (auto [slot, key] : {std::pair{&descr, "descr"}, std::pair{&fortran, "fortran_order"},
                           std::pair{&shape_value, "shape"}}) {
    if (!slot->has_value()) return fail(fmt::format("the header has no '{}'", key));
  }
  if (descr->kind != Value::kString) return fail("the header's 'descr' is not a string");
  if (fortran->kind != Value::kBool) return fail("the header's 'fortran_order' is not True/False");
  if (shape_value->kind != Value::kTuple) return fail("the header's 'shape' is not a tuple");

  const std::string& d = descr->text;
  if (d.size() != 3 || (d[0] != '<' && d[0] != '>') || d[1] != 'f' ||
      (d[2] != '8' && d[2] != '4')) {
    return fail(fmt::format(
        "dtype '{}' is not supported: only float64 and float32 ('<f8', '<f4', '>f8', '>f4'); "
        "convert with arr.astype(numpy.float64)",
        EscapeControlBytes(d)));
  }
  if (!HostIsLittleEndian()) return fail("reading .npy files needs a little-endian host");
  const bool big_endian = d[0] == '>';
  const std::size_t item = d[2] == '8' ? 8 : 4;

  const std::vector<std::uint64_t>& shape = shape_value->items;
  const std::size_t dim = model.state_dim;
  if (dim == 0) return fail("the spec declares no state to read");
  if (shape.size() != 2) {
    return fail(
        fmt::format("the array's shape {} is {}-D; a trajectory is 2-D: (steps, {}) for this state",
                    ShapeText(shape), shape.size(), dim));
  }
  if (shape[1] != dim) {
    return fail(fmt::format(
        "the array's shape {} has {} column{}, but the state has {} "
        "component{} ({} .. {})",
        ShapeText(shape), shape[1], shape[1] == 1 ? "" : "s", dim, dim == 1 ? "" : "s",
        model.ComponentName(0), model.ComponentName(static_cast<std::uint32_t>(dim - 1))));
  }
  if (shape[0] == 0) return fail(fmt::format("the array's shape {} has no rows", ShapeText(shape)));
  // The shape against the file's size, before allocating: rows * dim * item bytes must be
  // exactly what follows the header (dim is small, so only rows can overflow).
  const std::size_t data_start = header_start + header_len;
  const std::uint64_t available = bytes.size() - data_start;
  const std::uint64_t row_bytes = static_cast<std::uint64_t>(dim) * item;
  if (shape[0] > available / row_bytes) {
    return fail(fmt::format(
        "the data is cut short: the shape {} of {} needs {} bytes after the header, the file "
        "has {}",
        ShapeText(shape), item == 8 ? "float64" : "float32",
        shape[0] <= std::numeric_limits<std::uint64_t>::max() / row_bytes
            ? fmt::format("{}", shape[0] * row_bytes)
            : std::string("more than 2^64"),
        available));
  }
  const std::uint64_t rows = shape[0];
  if (available != rows * row_bytes) {
    return fail(fmt::format("{} bytes follow the data of shape {} (a .npy file has none)",
                            available - rows * row_bytes, ShapeText(shape)));
  }

  const char* data = bytes.data() + data_start;
  out.rows = static_cast<std::size_t>(rows);
  out.states.resize(out.rows * dim);
  for (std::size_t i = 0; i < out.rows; ++i) {
    for (std::size_t j = 0; j < dim; ++j) {
      // C order: element [i, j] at i * dim + j; Fortran order: at j * rows + i.
      const std::size_t index = fortran->flag ? j * out.rows + i : i * dim + j;
      const double v = Element(data + index * item, item, big_endian);
      if (!std::isfinite(v)) {
        return fail(
            fmt::format("row {}, column {} ({}) is {} (element [{}, {}]); states must "
                        "be finite",
                        i + 1, j + 1, model.ComponentName(static_cast<std::uint32_t>(j)),
                        std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf"), i, j));
      }
      if (model.IsBoolean(static_cast<std::uint32_t>(j)) && v != 0 && v != 1) {
        return fail(
            fmt::format("row {}, column {} ({}) is {} (element [{}, {}]); a Boolean "
                        "field is 0 or 1",
                        i + 1, j + 1, model.ComponentName(static_cast<std::uint32_t>(j)), v, i, j));
      }
      out.states[i * dim + j] = v;
    }
  }
  return true;
}

}  // namespace tltl
