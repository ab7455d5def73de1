// The trajectory CSV reader. Every failure names the file, the line (row) and the column.
#include "trajectory_csv.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string_view>

#include <fmt/format.h>

namespace tltl {

namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

std::vector<std::string_view> SplitCells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    std::size_t comma = line.find(',', start);
    cells.push_back(
        Trim(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

enum class Cell { kNumber, kNotANumber, kOutOfRange };

// Strict parse of a whole cell: kNumber only when the entire cell is a decimal number;
// kOutOfRange for one too large for a double (underflow reads as 0 or a subnormal).
Cell ParseNumber(std::string_view cell, double& value) {
  if (cell.empty()) return Cell::kNotANumber;
  const char* begin = cell.data();
  const char* end = begin + cell.size();
  if (*begin == '+') {  // from_chars rejects a leading '+'; "+-1" is not a number
    ++begin;
    if (begin == end || *begin == '-' || *begin == '+') return Cell::kNotANumber;
  }
  auto result = std::from_chars(begin, end, value);
  if (result.ptr != end) return Cell::kNotANumber;
  if (result.ec == std::errc::result_out_of_range) {
    std::string copy(begin, end);
    value = std::strtod(copy.c_str(), nullptr);
    return std::isinf(value) ? Cell::kOutOfRange : Cell::kNumber;
  }
  return result.ec == std::errc() ? Cell::kNumber : Cell::kNotANumber;
}

// A first row is a header when it names the components exactly, or when its first cell is
// not a number and does not start like one (`1e999`, `0x1p3` and `1e` are bad numbers, not
// names).
bool LooksLikeName(std::string_view cell) {
  double v;
  if (ParseNumber(cell, v) != Cell::kNotANumber) return false;
  char c = cell.empty() ? '0' : cell.front();
  return !((c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.');
}

std::string Quote(std::string_view cell) {
  std::string out;
  for (char c : cell.substr(0, 40)) {
    unsigned char b = static_cast<unsigned char>(c);
    out += (b >= 0x20 && b < 0x7f) ? std::string(1, c) : fmt::format("\\x{:02x}", b);
  }
  if (cell.size() > 40) out += "...";
  return "\"" + out + "\"";
}

}  // namespace

bool ParseTrajectoryCsv(const std::string& file_name, const std::string& text, const Model& model,
                        Trajectory& out, std::string& error) {
  const std::size_t dim = model.state_dim;
  out = Trajectory{};
  std::string_view all(text);
  if (all.substr(0, 3) == "\xEF\xBB\xBF") all.remove_prefix(3);  // a UTF-8 byte-order mark
  std::size_t line_no = 0;
  std::size_t pos = 0;
  bool first_row = true;
  auto fail = [&](std::string message) {
    error = fmt::format("{}:{}: error: {}", file_name, line_no, message);
    return false;
  };
  auto column_label = [&](std::size_t c) {
    return c < dim ? fmt::format("column {} ({})", c + 1,
                                 model.ComponentName(static_cast<std::uint32_t>(c)))
                   : fmt::format("column {}", c + 1);
  };
  while (pos < all.size()) {
    std::size_t nl = all.find('\n', pos);
    std::string_view line = all.substr(pos, nl == all.npos ? all.npos : nl - pos);
    pos = nl == all.npos ? all.size() : nl + 1;
    ++line_no;
    if (Trim(line).empty()) continue;
    std::vector<std::string_view> cells = SplitCells(line);
    // The first row is a header when it names the components exactly, or when its first cell
    // is not a number (then its names are checked below and must match).
    bool header = false;
    if (first_row && !cells.empty()) {
      bool names = cells.size() == dim;
      for (std::size_t c = 0; names && c < dim; ++c) {
        names = cells[c] == model.ComponentName(static_cast<std::uint32_t>(c));
      }
      header = names || LooksLikeName(cells[0]);
    }
    first_row = false;
    if (cells.size() != dim) {
      return fail(fmt::format("{} has {} column{}, but the state has {} component{} ({} .. {})",
                              header ? "the header" : "the row", cells.size(),
                              cells.size() == 1 ? "" : "s", dim, dim == 1 ? "" : "s",
                              model.ComponentName(0),
                              model.ComponentName(static_cast<std::uint32_t>(dim - 1))));
    }
    if (header) {
      for (std::size_t c = 0; c < dim; ++c) {
        std::string expected = model.ComponentName(static_cast<std::uint32_t>(c));
        if (cells[c] != expected) {
          return fail(fmt::format("header {} is {}, expected \"{}\"", column_label(c),
                                  Quote(cells[c]), expected));
        }
      }
      continue;
    }
    for (std::size_t c = 0; c < dim; ++c) {
      double v;
      Cell kind = ParseNumber(cells[c], v);
      if (kind == Cell::kOutOfRange) {
        return fail(fmt::format("{} is out of range: {}", column_label(c), Quote(cells[c])));
      }
      if (kind == Cell::kNotANumber) {
        if (cells[c].empty()) return fail(fmt::format("{} is empty", column_label(c)));
        return fail(fmt::format("{} is not a number: {}", column_label(c), Quote(cells[c])));
      }
      if (!std::isfinite(v)) {
        return fail(
            fmt::format("{} is {}; states must be finite", column_label(c), Quote(cells[c])));
      }
      out.states.push_back(v);
    }
    ++out.rows;
  }
  if (out.rows == 0) {
    error = fmt::format(
        "{}: error: {}", file_name,
        line_no == 0 || first_row ? "the file is empty: no rows" : "no data rows (only a header)");
    return false;
  }
  return true;
}

}  // namespace tltl
