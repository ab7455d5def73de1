// CodeWriter: lines of generated C++ with indentation, shared by the header emitters
// (codegen.cc for the exact kernels, codegen_grad.cc for the gradient and smooth ones).
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace tltl {

class CodeWriter {
 public:
  /// Appends one line at the current indentation (an empty line stays empty). A line that
  /// would pass kColumns is broken: a comment at a space (continued as a comment), code after
  /// `, `, `{ ` or `= ` or before ` ? `, ` : `, `&&`, `||` outside string literals (4 spaces
  /// further in), a trailing comment moved above its code.
  void Line(std::string_view text) {
    if (text.empty()) {
      out_ += '\n';
      return;
    }
    if (text[0] == '#') {  // a preprocessor line: in the first column, never broken
      Put(0, text);
      return;
    }
    const std::size_t margin = static_cast<std::size_t>(indent_) * 2;
    if (margin + text.size() <= kColumns) {
      Put(margin, text);
      return;
    }
    if (text.rfind("//", 0) == 0) {
      WrapComment(margin, text);
      return;
    }
    const std::size_t comment = TrailingComment(text);
    if (comment != std::string_view::npos) {
      std::string_view code = text.substr(0, comment);
      while (!code.empty() && code.back() == ' ') code.remove_suffix(1);
      Line(text.substr(comment));
      Line(code);
      return;
    }
    std::string_view rest = text;
    std::size_t at = margin;
    while (at + rest.size() > kColumns) {
      const std::size_t cut = Break(rest, kColumns - at);
      if (cut == std::string_view::npos) break;
      std::string_view head = rest.substr(0, cut);
      while (!head.empty() && head.back() == ' ') head.remove_suffix(1);
      Put(at, head);
      rest = rest.substr(cut);
      while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
      at = margin + 4;
    }
    Put(at, rest);
  }
  template <typename... Args>
  void Linef(fmt::format_string<Args...> format, Args&&... args) {
    Line(fmt::format(format, std::forward<Args>(args)...));
  }
  /// A line that opens a block: the lines after it are indented one more level.
  void Open(std::string_view text) {
    Line(text);
    ++indent_;
  }
  /// A line that closes a block.
  void Close(std::string_view text = "}") {
    --indent_;
    Line(text);
  }
  /// A line between two blocks, such as `} else {`.
  void Middle(std::string_view text) {
    --indent_;
    Line(text);
    ++indent_;
  }
  /// Appends lines, each at the current indentation.
  void Append(const std::vector<std::string>& lines) {
    for (const std::string& l : lines) Line(l);
  }
  /// Opens a block with `head(params...) tail`, on one line when it fits in kColumns, else
  /// with the parameters wrapped onto continuation lines (4 more spaces).
  void OpenCall(std::string_view head, const std::vector<std::string>& params,
                std::string_view tail) {
    std::string one = std::string(head) + "(";
    for (std::size_t k = 0; k < params.size(); ++k) one += (k ? ", " : "") + params[k];
    one += ")" + std::string(tail);
    const std::size_t margin = static_cast<std::size_t>(indent_) * 2;
    if (margin + one.size() <= kColumns) {
      Open(one);
      return;
    }
    std::string line = std::string(head) + "(";
    bool fresh = true;  // nothing after the opening parenthesis yet
    for (std::size_t k = 0; k < params.size(); ++k) {
      const bool last = k + 1 == params.size();
      const std::string piece = params[k] + (last ? ")" + std::string(tail) : ",");
      if (!fresh && margin + line.size() + 1 + piece.size() > kColumns) {
        Line(line);
        line = "    " + piece;
      } else {
        line += (fresh ? "" : " ") + piece;
      }
      fresh = false;
    }
    Line(line);
    ++indent_;
  }
  /// The width generated lines keep to.
  static constexpr std::size_t kColumns = 100;
  const std::string& str() const { return out_; }
  std::size_t size() const { return out_.size(); }
  /// The text as lines, without their line ends.
  std::vector<std::string> lines() const {
    std::vector<std::string> result;
    std::size_t start = 0;
    for (std::size_t nl = out_.find('\n'); nl != std::string::npos; nl = out_.find('\n', start)) {
      result.emplace_back(out_, start, nl - start);
      start = nl + 1;
    }
    return result;
  }

 private:
  void Put(std::size_t margin, std::string_view text) {
    out_.append(margin, ' ');
    out_ += text;
    out_ += '\n';
  }

  // `// a b c` broken at spaces into lines of kColumns, continued as `//   ` (`/// ` for doc
  // comments).
  void WrapComment(std::size_t margin, std::string_view text) {
    const std::string lead = text.rfind("///", 0) == 0 ? "/// " : "//   ";
    std::string_view rest = text;
    bool first = true;
    while (!rest.empty()) {
      const std::size_t room = kColumns - margin - (first ? 0 : lead.size());
      std::size_t cut = rest.size();
      if (rest.size() > room) {
        cut = rest.rfind(' ', room);
        if (cut == std::string_view::npos || cut <= 3) cut = std::min(room, rest.size());
      }
      std::string_view piece = rest.substr(0, cut);
      if (first) {
        Put(margin, piece);
      } else {
        Put(margin, lead + std::string(piece));
      }
      rest = rest.substr(cut);
      while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
      first = false;
    }
  }

  // Where a `//` comment starts in a code line (outside string literals), or npos.
  static std::size_t TrailingComment(std::string_view text) {
    bool in_string = false;
    for (std::size_t k = 0; k + 1 < text.size(); ++k) {
      const char c = text[k];
      if (in_string) {
        if (c == '\\')
          ++k;
        else if (c == '"')
          in_string = false;
      } else if (c == '"') {
        in_string = true;
      } else if (c == '/' && text[k + 1] == '/') {
        return k;
      }
    }
    return std::string_view::npos;
  }

  // The last place at most `room` bytes in where code may be broken: after `, `, `{ ` or `= `, or
  // before ` ? `, ` : `, ` && `, ` || `, ` | ` (outside string literals); npos if none.
  static std::size_t Break(std::string_view text, std::size_t room) {
    std::size_t best = std::string_view::npos;
    bool in_string = false;
    for (std::size_t k = 0; k + 1 < text.size() && k <= room; ++k) {
      const char c = text[k];
      if (in_string) {
        if (c == '\\')
          ++k;
        else if (c == '"')
          in_string = false;
        continue;
      }
      if (c == '"') {
        in_string = true;
        continue;
      }
      const char next = text[k + 1];
      const bool after = (c == ',' || c == '{' || (c == '=' && k > 0 && text[k - 1] == ' ')) &&
                         next == ' ' && k + 2 <= room;
      const bool before = c == ' ' && k > 0 && k + 2 < text.size() &&
                          (((next == '?' || next == ':' || next == '|') && text[k + 2] == ' ') ||
                           ((next == '&' || next == '|') && text[k + 2] == next));
      if (after) {
        best = k + 2;
      } else if (before) {
        best = k + 1;
      }
    }
    return best;
  }

  std::string out_;
  int indent_ = 0;
};

}  // namespace tltl
