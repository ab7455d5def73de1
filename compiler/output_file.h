// Writing a generated file without ever losing one: never the input itself, never half a
// file (a temporary file next to the target is renamed over it), and never reading a pipe or
// a device that was given as the output.
#pragma once

#include <string>
#include <string_view>

namespace tltl {

/// True when `a` and `b` both exist and are the same file (same device and inode), whatever
/// the paths: `s.tltl` and `./s.tltl`, a symbolic link or a hard link to it.
bool SameFile(const std::string& a, const std::string& b);

/// Writes `contents` to `path`. A regular file (or one that does not exist yet) is replaced
/// atomically: the text goes to a temporary file in the same directory, which is renamed
/// over `path` once completely written; on any error (a full disk, a file size limit) or an
/// interrupting signal it is removed and `path` keeps its old contents. A regular file that
/// already holds `contents` is left untouched (its time stamp too). Anything else (a pipe,
/// a terminal, `/dev/stdout`, a device) is opened and written as it is, never read. A
/// directory is an error. Returns false with `error` set (a message without the path).
bool WriteOutputFile(const std::string& path, std::string_view contents, std::string& error);

}  // namespace tltl
