// CodeWriter: lines of generated C++ with indentation, shared by the header emitters
// (codegen.cc for the exact kernels, codegen_grad.cc for the gradient and smooth ones).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace tltl {

class CodeWriter {
 public:
  /// Appends one line at the current indentation (an empty line stays empty).
  void Line(std::string_view text) {
    if (text.empty()) {
      out_ += '\n';
      return;
    }
    out_.append(static_cast<std::size_t>(indent_) * 2, ' ');
    out_ += text;
    out_ += '\n';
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
  /// Replaces every `from` in the text written since position `pos` (a size()) by `to`.
  void ReplaceSince(std::size_t pos, std::string_view from, std::string_view to) {
    for (std::size_t at = out_.find(from, pos); at != std::string::npos;
         at = out_.find(from, at + to.size())) {
      out_.replace(at, from.size(), to);
    }
  }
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
  std::string out_;
  int indent_ = 0;
};

}  // namespace tltl
