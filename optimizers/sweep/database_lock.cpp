#include "optimizers/sweep/database_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/errors.hpp"
#include "core/output_file.hpp"
#include "optimizers/sweep/recorder.hpp"

namespace tandem::sweep {

namespace detail {

int lock_database(const std::filesystem::path& path, const std::string& key) {
  const auto lock = Recorder::lock_path(path);
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) {
    throw InputError(key, "cannot open the study database " + path.string() +
                              ": cannot create its lock file " + lock.string() + ": " +
                              std::strerror(errno) + " (is the directory there and writable?)");
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    char holder[32] = {};
    const ssize_t length = ::pread(fd, holder, sizeof holder - 1, 0);
    ::close(fd);
    if (error == EWOULDBLOCK) {
      const std::string pid =
          length > 0 ? std::string(holder, static_cast<std::size_t>(length)) : "";
      throw InputError(key, "the study database " + path.string() +
                                " is in use by another tandem sweep" +
                                (pid.empty() ? "" : " (process " + pid + ")") +
                                "; it was left untouched. Wait for that run to finish, or record "
                                "into another database (lock file " +
                                lock.string() + ")");
    }
    throw InputError(key, "cannot lock the study database " + path.string() + " (lock file " +
                              lock.string() + "): " + std::strerror(error));
  }
  const std::string pid = std::to_string(::getpid());
  // The pid is only for the message a second writer gets; the lock is what counts.
  const bool noted = ::ftruncate(fd, 0) == 0 && ::pwrite(fd, pid.data(), pid.size(), 0) >= 0;
  (void)noted;
  return fd;
}

void remove_leftovers(const std::filesystem::path& path) {
  const auto directory = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const std::string prefix = TemporaryFile::prefix_for(path);
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
    if (entry.path().filename().string().starts_with(prefix)) {
      std::filesystem::remove(entry.path(), error);
    }
  }
}

}  // namespace detail

std::filesystem::path Recorder::lock_path(const std::filesystem::path& path) {
  return path.string() + ".lock";
}

}  // namespace tandem::sweep
