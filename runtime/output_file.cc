// OutputFile: temporary file, write, flush, rename.
#include "runtime/output_file.h"

#include <stdlib.h>    // mkstemp
#include <sys/stat.h>  // fchmod, umask
#include <unistd.h>    // close

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace tltl::rt {

StatusOr<OutputFile> OutputFile::Open(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) return Status::Error("output file name is empty");
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    return Status::Error(fmt::format("cannot write {}: is a directory", path));
  }
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    return Status::Error(
        fmt::format("cannot write {}: directory {} does not exist", path, parent.string()));
  }
  std::string pattern = path + ".tmp-XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  const int fd = mkstemp(buffer.data());
  if (fd < 0) {
    return Status::Error(fmt::format("cannot write {}: {}", path, std::strerror(errno)));
  }
  // mkstemp creates the file 0600; give it the mode a plain open() would.
  const mode_t mask = umask(0);
  umask(mask);
  (void)fchmod(fd, 0666 & ~mask);
  close(fd);
  OutputFile file(path, std::string(buffer.data()));
  if (!file.stream_) {
    return Status::Error(fmt::format("cannot write {}: cannot open a temporary file", path));
  }
  return file;
}

OutputFile::OutputFile(std::string path, std::string temp_path)
    : path_(std::move(path)),
      temp_path_(std::move(temp_path)),
      stream_(temp_path_, std::ios::binary | std::ios::trunc) {}

OutputFile::OutputFile(OutputFile&& other) noexcept
    : path_(std::move(other.path_)),
      temp_path_(std::exchange(other.temp_path_, {})),
      stream_(std::move(other.stream_)) {}

OutputFile& OutputFile::operator=(OutputFile&& other) noexcept {
  if (this != &other) {
    Discard();
    path_ = std::move(other.path_);
    temp_path_ = std::exchange(other.temp_path_, {});
    stream_ = std::move(other.stream_);
  }
  return *this;
}

OutputFile::~OutputFile() { Discard(); }

void OutputFile::Discard() {
  if (temp_path_.empty()) return;
  stream_.close();
  std::remove(temp_path_.c_str());
  temp_path_.clear();
}

Status OutputFile::Commit() {
  if (temp_path_.empty()) return Status::Error(fmt::format("{}: already committed", path_));
  stream_.flush();
  const bool written = static_cast<bool>(stream_);
  stream_.close();
  if (!written || stream_.fail()) {
    Discard();
    return Status::Error(fmt::format("cannot write {}: write error", path_));
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    Discard();
    return Status::Error(fmt::format("cannot write {}: {}", path_, reason));
  }
  temp_path_.clear();
  return Status::Ok();
}

Status WriteFileAtomically(const std::string& path, std::string_view content) {
  StatusOr<OutputFile> file = OutputFile::Open(path);
  if (!file.ok()) return file.status();
  file->stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  return file->Commit();
}

}  // namespace tltl::rt
