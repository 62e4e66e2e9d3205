#include "mrmha/world/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>

namespace mrmha::world {
namespace {

namespace fs = std::filesystem;

std::string errno_text(int err) { return std::generic_category().message(err); }

/// OutputError "SHOWN: cannot write: WHAT: ERRNO TEXT" (either part may be missing).
[[noreturn]] void fail(const fs::path& shown, const std::string& what, int err) {
  std::string reason = what;
  if (err != 0) reason += (reason.empty() ? "" : ": ") + errno_text(err);
  throw OutputError(shown.string() + ": cannot write: " + reason);
}

/// write(2) until all of `content` is written; the errno of the failure, 0 on success.
int write_all(int fd, std::string_view content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return EIO;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return 0;
}

/// The directory a new file at `path` goes into ("." for a bare name).
fs::path directory_of(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

/// A device, FIFO or socket that exists: written in place.
void write_in_place(const fs::path& target, const fs::path& shown, std::string_view content) {
  const int fd = ::open(target.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) fail(shown, "", errno);
  const int err = write_all(fd, content);
  if (::close(fd) != 0 && err == 0) fail(shown, "", errno);
  if (err != 0) fail(shown, "", err);
}

}  // namespace

std::optional<std::string> output_path_problem(const fs::path& path) {
  if (path.empty()) return std::string("an empty file name");
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) return std::string("is a directory");
  // An existing regular file is replaced by a rename: its directory must be writable, the file need not be.
  const fs::path dir = directory_of(fs::exists(st) ? fs::canonical(path, ec) : path);
  const fs::file_status dst = fs::status(dir, ec);
  if (!fs::exists(dst)) return "the directory " + dir.string() + " does not exist";
  if (!fs::is_directory(dst)) return dir.string() + " is not a directory";
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    if (::access(path.c_str(), W_OK) != 0) return errno_text(errno);
    return std::nullopt;
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) return "the directory " + dir.string() + ": " + errno_text(errno);
  return std::nullopt;
}

void write_output_file(const fs::path& path, std::string_view content) {
  if (const auto problem = output_path_problem(path)) fail(path, *problem, 0);
  std::error_code ec;
  fs::path target = path;
  if (fs::is_symlink(fs::symlink_status(path, ec))) {
    target = fs::canonical(path, ec);
    if (ec) fail(path, "cannot resolve the symbolic link", ec.value());
  }
  const fs::file_status st = fs::status(target, ec);
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    write_in_place(target, path, content);
    return;
  }
  // A new name per attempt: process id and a counter (O_EXCL refuses an existing one).
  static std::atomic<unsigned> counter{0};
  const fs::path dir = directory_of(target);
  fs::path temp;
  int fd = -1;
  for (int attempt = 0; fd < 0; ++attempt) {
    temp = dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                  std::to_string(counter.fetch_add(1)));
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);  // the umask applies
    if (fd < 0 && (errno != EEXIST || attempt == 100))
      fail(path, "cannot create a temporary file in " + dir.string(), errno);
  }
  const auto abandon = [&](const std::string& what, int err) {
    ::close(fd);
    ::unlink(temp.c_str());
    fail(path, what, err);
  };
  if (int err = write_all(fd, content); err != 0) abandon("", err);
  if (fs::exists(st)) {  // the replaced file keeps its permissions
    struct stat old {};
    if (::stat(target.c_str(), &old) == 0) (void)::fchmod(fd, old.st_mode & 07777);
  }
  if (::fsync(fd) != 0) abandon("", errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    fail(path, "", err);
  }
  if (::rename(temp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    fail(path, "cannot rename the temporary file into place", err);
  }
}

}  // namespace mrmha::world
