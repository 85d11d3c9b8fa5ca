#include "core/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>

#include "core/errors.hpp"

namespace tandem {

namespace fs = std::filesystem;

namespace {

// Where a write to `path` lands: through a symlink to its target, so that the rename replaces the
// file the link points at, not the link.
fs::path resolved(const fs::path& path) {
  std::error_code error;
  if (!fs::is_symlink(fs::symlink_status(path, error))) return path;
  const fs::path target = fs::weakly_canonical(path, error);
  return error ? path : target;
}

// A device, a FIFO, or a file reached through /dev or /proc (/dev/stdout, /dev/fd/3) is written
// where it is: a rename would replace the device node, or the file a shell opened for us.
bool written_in_place(const fs::path& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);  // the kernel follows /proc's links
  if (fs::exists(status) && !fs::is_regular_file(status) && !fs::is_directory(status)) return true;
  const std::string absolute = fs::absolute(path, error).lexically_normal().string();
  return absolute.starts_with("/dev/") || absolute.starts_with("/proc/");
}

fs::path directory_of(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

// Flushes a file, or a directory entry, to disk; best effort (a filesystem may refuse it).
void sync_path(const fs::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

std::string error_text() { return std::strerror(errno); }

}  // namespace

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code error;
  const bool a_exists = fs::exists(a, error);
  const bool b_exists = fs::exists(b, error);
  if (a_exists && b_exists) {
    const bool equivalent = fs::equivalent(a, b, error);
    return !error && equivalent;
  }
  if (a_exists || b_exists) return false;
  // Neither exists yet (an output and the database the run is about to create).
  const auto normal = [](const fs::path& p) {
    std::error_code e;
    const fs::path canonical = fs::weakly_canonical(fs::absolute(p, e), e);
    return e ? fs::absolute(p).lexically_normal() : canonical;
  };
  return normal(a) == normal(b);
}

std::vector<RunInput> config_chain_inputs(std::span<const std::string> files,
                                          const std::string& role) {
  std::vector<RunInput> inputs;
  for (std::size_t i = 0; i < files.size(); ++i) {
    inputs.push_back({i == 0 ? role : "a file that " + role + " extends", files[i]});
  }
  return inputs;
}

OutputFile::OutputFile(std::string option, const std::string& path,
                       std::span<const RunInput> inputs, StandardOutput standard_output)
    : option_(std::move(option)), path_(path) {
  if (path.empty()) {
    throw InputError(
        option_,
        std::string("the output path is empty; give a file path") +
            (standard_output == StandardOutput::allowed ? " (or - for standard output)" : ""));
  }
  if (path == "-") {
    if (standard_output == StandardOutput::allowed) {
      standard_output_ = true;
      return;
    }
    throw InputError(option_, "\"-\" (standard output) cannot be used here; give a file path");
  }
  std::error_code error;
  const fs::file_status status = fs::status(path_, error);
  if (fs::is_directory(status) || !path_.has_filename()) {
    throw InputError(option_, path + " is a directory; give the path of a file");
  }
  for (const RunInput& input : inputs) {
    if (same_file(path_, input.path)) {
      const std::string same = input.path.lexically_normal() == path_.lexically_normal()
                                   ? ""
                                   : " (the same file as " + input.path.string() + ")";
      throw InputError(option_, path + " is " + input.role + same +
                                    ", an input of this run; writing there would destroy it. "
                                    "Choose another path");
    }
  }
  if (fs::exists(status) && ::access(path_.c_str(), W_OK) != 0) {
    throw InputError(option_, path + " cannot be written: it exists and is not writable");
  }
  if (written_in_place(path_)) return;
  const fs::path directory = directory_of(resolved(path_));
  if (!fs::is_directory(directory, error) || ::access(directory.c_str(), W_OK | X_OK) != 0) {
    throw InputError(option_, path + " cannot be written: the directory " + directory.string() +
                                  " does not exist or is not writable");
  }
}

std::string OutputFile::describe() const {
  return standard_output_ ? "standard output" : path_.string();
}

void OutputFile::write(const std::function<void(std::ostream&)>& content) const {
  if (standard_output_) {
    content(std::cout);
    std::cout.flush();
    if (!std::cout) throw InputError(option_, "writing to standard output failed");
    return;
  }
  if (written_in_place(path_)) {
    std::ofstream file(path_);
    if (!file) throw InputError(option_, "cannot write " + path_.string());
    content(file);
    file.flush();
    if (!file) throw InputError(option_, "writing " + path_.string() + " failed");
    return;
  }
  TemporaryFile temporary(path_, option_);
  {
    std::ofstream file(temporary.path(), std::ios::binary | std::ios::trunc);
    if (!file) throw InputError(option_, "cannot write " + temporary.path().string());
    content(file);
    file.flush();
    if (!file) {
      throw InputError(option_, "writing " + path_.string() +
                                    " failed (is the disk full?); the previous file, if any, is "
                                    "unchanged");
    }
  }
  temporary.commit();
}

std::string TemporaryFile::prefix_for(const fs::path& target) {
  return "." + target.filename().string() + ".tmp-";
}

TemporaryFile::TemporaryFile(const fs::path& target, const std::string& option)
    : target_(resolved(target)), option_(option) {
  static std::atomic<unsigned> counter{0};
  std::random_device random;
  const fs::path directory = directory_of(target_);
  // A file that replaces another keeps its permissions; a new one gets 0666 less the umask (as
  // an ordinary open would give it).
  struct stat existing {};
  const bool replaces = ::stat(target_.c_str(), &existing) == 0 && S_ISREG(existing.st_mode);
  for (int attempt = 0;; ++attempt) {
    const fs::path candidate =
        directory / (prefix_for(target_) + std::to_string(::getpid()) + "-" +
                     std::to_string(counter++) + "-" + std::to_string(random() % 1'000'000));
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      if (replaces) (void)::fchmod(fd, existing.st_mode & 07777);
      ::close(fd);
      path_ = candidate;
      return;
    }
    if (errno != EEXIST || attempt > 100) {
      throw InputError(option_, "cannot create a temporary file in " + directory.string() +
                                    " to write " + target.string() + ": " + error_text());
    }
  }
}

TemporaryFile::~TemporaryFile() {
  if (!committed_ && !path_.empty()) (void)::unlink(path_.c_str());
}

void TemporaryFile::commit() {
  sync_path(path_, O_RDONLY);
  if (::rename(path_.c_str(), target_.c_str()) != 0) {
    throw InputError(option_, "cannot move " + path_.string() + " into place as " +
                                  target_.string() + ": " + error_text());
  }
  committed_ = true;
  sync_path(directory_of(target_), O_RDONLY | O_DIRECTORY);
}

}  // namespace tandem
