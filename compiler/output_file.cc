// Safe output files: device/inode comparison, temporary file + rename, cleanup on signals.
#include "output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdlib>
#include <cstring>

namespace tltl {

namespace {

// The temporary file being written, removed by the signal handler if the process is killed
// (SIGINT, SIGTERM, SIGHUP) before it is renamed.
char g_temp_path[PATH_MAX];
volatile std::sig_atomic_t g_have_temp = 0;

extern "C" void RemoveTempAndDie(int sig) {
  if (g_have_temp) ::unlink(g_temp_path);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void InstallCleanup() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, RemoveTempAndDie);
  // Beyond `ulimit -f` a write fails with EFBIG instead of killing the process, so the
  // temporary file is removed and the old output kept.
  std::signal(SIGXFSZ, SIG_IGN);
}

bool WriteAll(int fd, std::string_view contents) {
  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

// True when the regular file `path` (of `size` bytes) holds exactly `contents`.
bool HoldsContents(const std::string& path, off_t size, std::string_view contents) {
  if (static_cast<std::size_t>(size) != contents.size()) return false;
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  std::string existing(contents.size(), '\0');
  std::size_t got = 0;
  while (got < existing.size()) {
    ssize_t n = ::read(fd, existing.data() + got, existing.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return got == existing.size() && existing == contents;
}

// A pipe, terminal or device: written in place, never read, never renamed over.
bool WriteStream(const std::string& path, std::string_view contents, std::string& error) {
  // Standard output and error are written through their descriptors (which keeps `>>`
  // appending); anything else is opened (O_TRUNC does nothing to pipes and devices).
  int std_fd = path == "/dev/stdout" ? 1 : path == "/dev/stderr" ? 2 : -1;
  if (std_fd >= 0) {
    if (WriteAll(std_fd, contents)) return true;
    error = std::strerror(errno);
    return false;
  }
  int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) {
    error = std::strerror(errno);
    return false;
  }
  bool ok = WriteAll(fd, contents);
  int saved = errno;
  if (::close(fd) != 0 && ok) ok = false, saved = errno;
  if (!ok) error = std::strerror(saved);
  return ok;
}

}  // namespace

bool SameFile(const std::string& a, const std::string& b) {
  struct stat sa, sb;
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

bool WriteOutputFile(const std::string& path, std::string_view contents, std::string& error) {
  struct stat st;
  const bool exists = ::stat(path.c_str(), &st) == 0;  // follows symbolic links
  if (exists && S_ISDIR(st.st_mode)) {
    error = "is a directory";
    return false;
  }
  if (exists && !S_ISREG(st.st_mode)) return WriteStream(path, contents, error);
  // `/dev/stdout` or `/proc/self/fd/1` redirected to a file: write through the descriptor.
  for (const char* prefix : {"/dev/stdout", "/dev/stderr", "/dev/fd/", "/proc/"}) {
    if (path.rfind(prefix, 0) != 0) continue;
    return WriteStream(path, contents, error);
  }
  std::string target = path;
  mode_t mode;
  if (exists) {
    if (HoldsContents(path, st.st_size, contents)) return true;
    // Through a symbolic link, replace the file it names and keep the link.
    if (char* real = ::realpath(path.c_str(), nullptr)) {
      target = real;
      std::free(real);
    }
    mode = st.st_mode & 07777;
  } else {
    mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  std::size_t slash = target.find_last_of('/');
  std::string dir = slash == std::string::npos ? "." : target.substr(0, slash + 1);
  std::string base = slash == std::string::npos ? target : target.substr(slash + 1);
  std::string temp = (slash == std::string::npos ? "" : dir) + "." + base + ".tmp.XXXXXX";
  if (temp.size() >= sizeof g_temp_path) {
    error = "the path is too long";
    return false;
  }
  InstallCleanup();
  std::memcpy(g_temp_path, temp.c_str(), temp.size() + 1);
  int fd = ::mkstemp(g_temp_path);
  if (fd < 0) {
    error = std::string("cannot create a temporary file in ") + dir + ": " + std::strerror(errno);
    return false;
  }
  g_have_temp = 1;
  bool ok = ::fchmod(fd, mode) == 0 && WriteAll(fd, contents);
  int saved = errno;
  if (::close(fd) != 0 && ok) ok = false, saved = errno;
  if (ok && ::rename(g_temp_path, target.c_str()) != 0) ok = false, saved = errno;
  if (!ok) {
    ::unlink(g_temp_path);
    error = std::strerror(saved);
  }
  g_have_temp = 0;
  return ok;
}

}  // namespace tltl
