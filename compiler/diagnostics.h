// Source files and diagnostics: locations, `file:line:col: error: ...` messages with the
// source line and a caret, and an engine that collects them up to a limit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace tltl {

/// A spec's text and its name as shown in messages (the path given on the command line).
class SourceFile {
 public:
  /// A leading UTF-8 byte-order mark is dropped from `text` (offsets count from after it).
  SourceFile(std::string name, std::string text);

  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }

  /// 1-based line and column of a byte offset (offsets past the end map to the end).
  std::pair<int, int> LineColumn(std::size_t offset) const;
  /// The text of the 1-based line `line`, without its newline.
  std::string_view Line(int line) const;

 private:
  std::string name_;
  std::string text_;
  std::vector<std::size_t> line_starts_;
};

/// A half-open byte range [begin, end) in the source.
struct SourceRange {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
};

/// `text` with every control byte except tab (NUL, ESC, BEL, CR, DEL, ...) written as
/// `\xNN`, so that a message never cuts off at a NUL or drives the terminal.
std::string EscapeControlBytes(std::string_view text);

enum class Severity { kError, kWarning, kNote };

struct Diagnostic {
  Severity severity;
  SourceRange range;
  std::string message;
};

/// Collects diagnostics for one source file. After `kMaxErrors` errors further errors and
/// warnings are dropped, and Render ends with "too many errors" instead of a count.
class Diagnostics {
 public:
  static constexpr int kMaxErrors = 20;

  explicit Diagnostics(const SourceFile& file) : file_(file) {}

  void Error(SourceRange range, std::string message);
  void Warning(SourceRange range, std::string message);
  /// A note attached to the previous error or warning (dropped if that one was dropped).
  void Note(SourceRange range, std::string message);

  const SourceFile& file() const { return file_; }
  int error_count() const { return error_count_; }
  bool has_errors() const { return error_count_ > 0; }
  /// True once the error limit is reached; callers may stop early.
  bool at_limit() const { return error_count_ >= kMaxErrors; }
  const std::vector<Diagnostic>& all() const { return diags_; }

  /// Every diagnostic rendered as `file:line:col: severity: message`, the source line and a
  /// caret line, followed by a count line when there were errors.
  std::string Render() const;

 private:
  const SourceFile& file_;
  std::vector<Diagnostic> diags_;
  int error_count_ = 0;
  bool dropped_last_ = false;
};

}  // namespace tltl
