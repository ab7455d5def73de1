// OutputFile: a file written through a temporary in the same directory and renamed over its
// path only when complete, so a failed or cut-short run never leaves a half-written file.
#ifndef TLTL_RUNTIME_OUTPUT_FILE_H_
#define TLTL_RUNTIME_OUTPUT_FILE_H_

#include <fstream>
#include <string>
#include <string_view>

#include "runtime/status.h"

namespace tltl::rt {

/// An output file under construction. Open() creates `PATH.tmp-XXXXXX` next to PATH; write
/// through stream(); Commit() flushes, closes and renames it to PATH. Destroying an
/// uncommitted OutputFile removes the temporary and leaves PATH as it was.
class OutputFile {
 public:
  /// Creates the temporary for `path`. Fails, naming the path, when `path` is empty or a
  /// directory, or its directory does not exist or is not writable.
  static StatusOr<OutputFile> Open(const std::string& path);

  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&& other) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  /// Returns the stream to write to (the temporary).
  std::ostream& stream() { return stream_; }
  /// Returns the final path.
  const std::string& path() const { return path_; }
  /// Flushes and closes the temporary and renames it over path(). Fails, naming the path, on
  /// a write error (e.g. a full disk) or a failed rename; the temporary is then removed.
  /// Must be called at most once.
  Status Commit();

 private:
  OutputFile(std::string path, std::string temp_path);
  void Discard();

  std::string path_;
  std::string temp_path_;
  std::ofstream stream_;
};

/// Writes `content` to `path` through an OutputFile (temporary, then rename).
Status WriteFileAtomically(const std::string& path, std::string_view content);

}  // namespace tltl::rt

#endif  // TLTL_RUNTIME_OUTPUT_FILE_H_
