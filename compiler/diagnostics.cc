// Renders diagnostics in the chibicc/clang shape: location, message, source line, caret.
#include "diagnostics.h"

#include <algorithm>

#include <fmt/format.h>

namespace tltl {

SourceFile::SourceFile(std::string name, std::string text)
    : name_(std::move(name)), text_(std::move(text)) {
  if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) text_.erase(0, 3);
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  }
}

std::pair<int, int> SourceFile::LineColumn(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  std::size_t line = static_cast<std::size_t>(it - line_starts_.begin());  // 1-based
  std::size_t column = offset - line_starts_[line - 1] + 1;
  return {static_cast<int>(line), static_cast<int>(column)};
}

std::string_view SourceFile::Line(int line) const {
  if (line < 1 || static_cast<std::size_t>(line) > line_starts_.size()) return {};
  std::size_t begin = line_starts_[static_cast<std::size_t>(line) - 1];
  std::size_t end = text_.find('\n', begin);
  if (end == std::string::npos) end = text_.size();
  std::string_view view(text_);
  view = view.substr(begin, end - begin);
  if (!view.empty() && view.back() == '\r') view.remove_suffix(1);
  return view;
}

void Diagnostics::Error(SourceRange range, std::string message) {
  if (error_count_ >= kMaxErrors) {
    dropped_last_ = true;
    return;
  }
  ++error_count_;
  dropped_last_ = false;
  diags_.push_back({Severity::kError, range, std::move(message)});
}

void Diagnostics::Warning(SourceRange range, std::string message) {
  if (at_limit()) {
    dropped_last_ = true;
    return;
  }
  dropped_last_ = false;
  diags_.push_back({Severity::kWarning, range, std::move(message)});
}

void Diagnostics::Note(SourceRange range, std::string message) {
  if (dropped_last_) return;
  diags_.push_back({Severity::kNote, range, std::move(message)});
}

namespace {

bool IsControl(char c) {
  unsigned char b = static_cast<unsigned char>(c);
  return (b < 0x20 && c != '\t') || b == 0x7f;
}

}  // namespace

std::string EscapeControlBytes(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (IsControl(c)) {
      out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    } else {
      out += c;
    }
  }
  return out;
}

namespace {

const char* SeverityName(Severity severity) {
  switch (severity) {
    case Severity::kError:
      return "error";
    case Severity::kWarning:
      return "warning";
    case Severity::kNote:
      return "note";
  }
  return "error";
}

// The source line with tabs kept, and a caret line that underlines [begin, end) on it. A
// line longer than kMaxShown is cut to a window around the caret, marked with "...".
constexpr std::size_t kMaxShown = 120;

std::string RenderSnippet(const SourceFile& file, SourceRange range) {
  auto [line, column] = file.LineColumn(range.begin);
  std::string_view text = file.Line(line);
  std::size_t start = static_cast<std::size_t>(column - 1);
  std::size_t length = range.end > range.begin ? range.end - range.begin : 1;
  std::string prefix, suffix;
  if (text.size() > kMaxShown) {
    std::size_t from = start > kMaxShown / 2 ? start - kMaxShown / 2 : 0;
    std::size_t to = std::min(text.size(), from + kMaxShown);
    if (from > 0) prefix = "...";
    if (to < text.size()) suffix = "...";
    text = text.substr(from, to - from);
    start -= from;
  }
  // Control bytes are shown escaped (`\x1b`), and the caret line is as wide as what is shown.
  auto width = [](char c) -> std::size_t { return IsControl(c) ? 4 : 1; };
  std::string caret(prefix.size(), ' ');
  for (std::size_t i = 0; i < start && i < text.size(); ++i) {
    if (text[i] == '\t') {
      caret += '\t';
    } else {
      caret.append(width(text[i]), ' ');
    }
  }
  caret += '^';
  if (start < text.size()) caret.append(width(text[start]) - 1, '~');
  for (std::size_t i = 1; i < length && start + i < text.size(); ++i) {
    caret.append(width(text[start + i]), '~');
  }
  return fmt::format("    {}{}{}\n    {}\n", prefix, EscapeControlBytes(text), suffix, caret);
}

}  // namespace

std::string Diagnostics::Render() const {
  // Each error or warning with the notes that follow it, in source order.
  struct Group {
    std::size_t first, count;
    std::uint32_t begin;
  };
  std::vector<Group> groups;
  for (std::size_t i = 0; i < diags_.size(); ++i) {
    if (diags_[i].severity == Severity::kNote && !groups.empty()) {
      ++groups.back().count;
      continue;
    }
    groups.push_back({i, 1, diags_[i].range.begin});
  }
  std::stable_sort(groups.begin(), groups.end(),
                   [](const Group& a, const Group& b) { return a.begin < b.begin; });
  std::string out;
  for (const Group& g : groups) {
    for (std::size_t i = g.first; i < g.first + g.count; ++i) {
      const Diagnostic& d = diags_[i];
      auto [line, column] = file_.LineColumn(d.range.begin);
      out += fmt::format("{}:{}:{}: {}: {}\n", EscapeControlBytes(file_.name()), line, column,
                         SeverityName(d.severity), EscapeControlBytes(d.message));
      out += RenderSnippet(file_, d.range);
    }
  }
  if (at_limit()) {
    out += fmt::format("{}: error: too many errors ({}), stopping now\n",
                       EscapeControlBytes(file_.name()), kMaxErrors);
  } else if (error_count_ > 0) {
    out += fmt::format("{} error{} generated.\n", error_count_, error_count_ == 1 ? "" : "s");
  }
  return out;
}

}  // namespace tltl
