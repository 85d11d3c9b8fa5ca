#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

#include "core/config.hpp"
#include "core/config_detail.hpp"
#include "core/errors.hpp"

namespace tandem {

namespace {

namespace fs = std::filesystem;

std::string shown_path(const fs::path& path) {
  return path.empty() ? std::string("\"\"") : config_detail::printable(path.string());
}

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

std::string errno_text(int error) { return std::generic_category().message(error); }

// "" for a regular file, else why it is not one.
std::string not_a_regular_file(const struct stat& status) {
  if (S_ISREG(status.st_mode)) return "";
  if (S_ISDIR(status.st_mode)) return "it is a directory, not a file";
  if (S_ISCHR(status.st_mode)) return "it is a character device, not a regular file";
  if (S_ISBLK(status.st_mode)) return "it is a block device, not a regular file";
  if (S_ISFIFO(status.st_mode)) return "it is a FIFO (named pipe), not a regular file";
  if (S_ISSOCK(status.st_mode)) return "it is a socket, not a regular file";
  return "it is not a regular file";
}

std::string too_large(std::uintmax_t bytes) {
  return "it is " + std::to_string(bytes) + " bytes, more than the " +
         std::to_string(kMaxInputFileBytes >> 20) + " MiB limit for an input file";
}

}  // namespace

std::string read_input_file(const fs::path& path, std::string_view what,
                            const std::string& pointer) {
  const auto fail = [&](const std::string& reason) {
    return InputError(pointer,
                      "cannot open " + std::string(what) + " " + shown_path(path) + ": " + reason);
  };
  if (path.empty()) throw fail("the path is empty");
  // stat first, so that a FIFO or a device is never opened; fstat again after opening, in case
  // the path changed in between.
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) throw fail(errno_text(errno));
  if (const std::string reason = not_a_regular_file(status); !reason.empty()) throw fail(reason);
  const FileDescriptor file(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (file.get() < 0) throw fail(errno_text(errno));
  if (::fstat(file.get(), &status) != 0) throw fail(errno_text(errno));
  if (const std::string reason = not_a_regular_file(status); !reason.empty()) throw fail(reason);
  const auto size = static_cast<std::uintmax_t>(status.st_size);
  if (size > kMaxInputFileBytes) throw fail(too_large(size));
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t count = ::read(file.get(), buffer, sizeof buffer);
    if (count < 0) {
      if (errno == EINTR) continue;
      throw fail(errno_text(errno));
    }
    if (count == 0) break;
    text.append(buffer, static_cast<std::size_t>(count));
    if (text.size() > kMaxInputFileBytes) throw fail(too_large(text.size()) + " (it grew)");
  }
  return text;
}

nlohmann::json read_json_file(const fs::path& path, std::string_view what,
                              const std::string& pointer) {
  return parse_strict_json(read_input_file(path, what, pointer), path.string());
}

}  // namespace tandem
