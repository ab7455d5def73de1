// The trajectory CSV reader: the header mapped to the state's components by name, episodes
// by their label. Every failure names the file, the line (row) and the column.
#include "trajectory_csv.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string_view>
#include <unordered_map>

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

// Where a file's values are: the header's names (empty without a header), the column of
// each state component, and the `episode` column.
struct Columns {
  bool header = false;
  // The plain layout: no header, or one naming exactly the components in order.
  bool plain = true;
  std::vector<std::string> names;           // the header's cells
  std::vector<std::size_t> of_component;    // column of state component c
  std::size_t episode = std::string::npos;  // the `episode` column, if any
  std::vector<std::size_t> ignored;         // columns that are neither
};

// Maps the header's cells to the state's components. Returns "" or what is wrong.
std::string MapHeader(const std::vector<std::string_view>& cells, const Model& model,
                      Columns& cols) {
  const std::size_t dim = model.state_dim;
  cols.header = true;
  for (std::string_view c : cells) cols.names.emplace_back(c);
  cols.plain = cells.size() == dim;
  for (std::size_t c = 0; cols.plain && c < dim; ++c) {
    cols.plain = cells[c] == model.ComponentName(static_cast<std::uint32_t>(c));
  }
  cols.of_component.assign(dim, std::string::npos);
  if (cols.plain) {
    for (std::size_t c = 0; c < dim; ++c) cols.of_component[c] = c;
    return "";
  }
  std::unordered_map<std::string, std::uint32_t> component;
  for (std::uint32_t c = 0; c < dim; ++c) component.emplace(model.ComponentName(c), c);
  std::unordered_map<std::string_view, std::size_t> seen;
  for (std::size_t j = 0; j < cells.size(); ++j) {
    auto [it, inserted] = seen.emplace(cells[j], j);
    auto comp = component.find(std::string(cells[j]));
    if (!inserted && (comp != component.end() || cells[j] == "episode")) {
      return fmt::format("header columns {} and {} are both {}", it->second + 1, j + 1,
                         Quote(cells[j]));
    }
    if (comp != component.end()) {
      cols.of_component[comp->second] = j;
    } else if (cells[j] == "episode") {
      cols.episode = j;
    } else {
      cols.ignored.push_back(j);
    }
  }
  for (std::size_t c = 0; c < dim; ++c) {
    if (cols.of_component[c] != std::string::npos) continue;
    const std::string name = model.ComponentName(static_cast<std::uint32_t>(c));
    // As many cells as components, one of them misspelt: name the cell in its place.
    if (cells.size() == dim && cols.episode == std::string::npos &&
        component.find(std::string(cells[c])) == component.end()) {
      return fmt::format("header column {} ({}) is {}, expected \"{}\"", c + 1, name,
                         Quote(cells[c]), name);
    }
    return fmt::format("the header has no column \"{}\" (state component {} of {})", name, c + 1,
                       dim);
  }
  return "";
}

}  // namespace

bool ParseTrajectoryCsv(const std::string& file_name, const std::string& text, const Model& model,
                        Trajectory& out, std::string& error, std::string* note) {
  const std::size_t dim = model.state_dim;
  out = Trajectory{};
  if (note) note->clear();
  std::string_view all(text);
  if (all.substr(0, 3) == "\xEF\xBB\xBF") all.remove_prefix(3);  // a UTF-8 byte-order mark
  std::size_t line_no = 0;
  std::size_t pos = 0;
  bool first_row = true;
  Columns cols;
  std::unordered_map<std::string, std::size_t> episode_line;  // label -> its first line
  auto fail = [&](std::string message) {
    error = fmt::format("{}:{}: error: {}", file_name, line_no, message);
    return false;
  };
  auto column_label = [&](std::size_t j) {
    if (cols.header) return fmt::format("column {} ({})", j + 1, cols.names[j]);
    return j < dim ? fmt::format("column {} ({})", j + 1,
                                 model.ComponentName(static_cast<std::uint32_t>(j)))
                   : fmt::format("column {}", j + 1);
  };
  while (pos < all.size()) {
    std::size_t nl = all.find('\n', pos);
    std::string_view line = all.substr(pos, nl == all.npos ? all.npos : nl - pos);
    pos = nl == all.npos ? all.size() : nl + 1;
    ++line_no;
    if (Trim(line).empty()) continue;
    std::vector<std::string_view> cells = SplitCells(line);
    // The first row is a header when it names the components exactly, or when its first cell
    // is not a number (then its names are mapped to the components below).
    bool header = false;
    if (first_row && !cells.empty()) {
      bool names = cells.size() == dim;
      for (std::size_t c = 0; names && c < dim; ++c) {
        names = cells[c] == model.ComponentName(static_cast<std::uint32_t>(c));
      }
      header = names || LooksLikeName(cells[0]);
    }
    first_row = false;
    if (header) {
      std::string problem = MapHeader(cells, model, cols);
      if (!problem.empty()) return fail(problem);
      if (note && !cols.ignored.empty()) {
        std::string names;
        for (std::size_t j : cols.ignored) {
          names += fmt::format("{}{} (column {})", names.empty() ? "" : ", ", Quote(cols.names[j]),
                               j + 1);
        }
        const bool one = cols.ignored.size() == 1;
        *note = fmt::format("{}:{}: note: ignoring {} column{} that {}: {}", file_name, line_no,
                            cols.ignored.size(), one ? "" : "s",
                            one ? "is not a state component" : "are not state components", names);
      }
      continue;
    }
    if (cols.plain && cells.size() != dim) {
      return fail(fmt::format(
          "the row has {} column{}, but the state has {} component{} ({} .. {})", cells.size(),
          cells.size() == 1 ? "" : "s", dim, dim == 1 ? "" : "s", model.ComponentName(0),
          model.ComponentName(static_cast<std::uint32_t>(dim - 1))));
    }
    if (!cols.plain && cells.size() != cols.names.size()) {
      return fail(fmt::format("the row has {} column{}, but the header has {}", cells.size(),
                              cells.size() == 1 ? "" : "s", cols.names.size()));
    }
    if (cols.episode != std::string::npos) {
      const std::string label(cells[cols.episode]);
      if (label.empty()) return fail(fmt::format("{} is empty", column_label(cols.episode)));
      if (out.episodes.empty() || out.episodes.back().label != label) {
        auto [it, inserted] = episode_line.emplace(label, line_no);
        if (!inserted) {
          return fail(
              fmt::format("episode {} appears again; its rows (from line {}) must be contiguous",
                          Quote(label), it->second));
        }
        out.episodes.push_back(Episode{label, out.rows, 0, line_no});
      }
    }
    for (std::size_t c = 0; c < dim; ++c) {
      const std::size_t j = cols.header ? cols.of_component[c] : c;
      double v;
      Cell kind = ParseNumber(cells[j], v);
      if (kind == Cell::kOutOfRange) {
        return fail(fmt::format("{} is out of range: {}", column_label(j), Quote(cells[j])));
      }
      if (kind == Cell::kNotANumber) {
        if (cells[j].empty()) return fail(fmt::format("{} is empty", column_label(j)));
        return fail(fmt::format("{} is not a number: {}", column_label(j), Quote(cells[j])));
      }
      if (!std::isfinite(v)) {
        return fail(
            fmt::format("{} is {}; states must be finite", column_label(j), Quote(cells[j])));
      }
      if (model.IsBoolean(static_cast<std::uint32_t>(c)) && v != 0 && v != 1) {
        return fail(
            fmt::format("{} is {}; a Boolean field is 0 or 1", column_label(j), Quote(cells[j])));
      }
      out.states.push_back(v);
    }
    ++out.rows;
    if (!out.episodes.empty()) ++out.episodes.back().rows;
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
