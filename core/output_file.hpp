#pragma once

// The one rule for every file the engine writes (issue 21, "outputs that destroy inputs"):
//  - an output is never an input of the same run (the config, the study, its base config, the
//    warm start, the database a CSV is exported from), compared by filesystem identity, so a
//    symlink, a hard link or "./x" vs "x" cannot slip through;
//  - it is never empty, never a directory, and its directory exists and is writable;
//  - it is written whole: to a temporary file in the same directory, flushed to disk, then
//    renamed into place, so that a crash, a signal or a full disk leaves the old file or the new
//    one, never a half-written one;
//  - "-" is standard output where the option allows it.
// Every violation is an InputError naming the option, the path and the reason, checked before the
// run starts, so that a bad path costs nothing.
#include <filesystem>
#include <functional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

namespace tandem {

// A file a run reads (or owns, like a study's database), named for messages.
struct RunInput {
  std::string role;  // "the config", "the study file", "the study database", ...
  std::filesystem::path path;
};

// A config and the files of its "extends" chain (the config first) as inputs: the first is
// `role`, each other one "a file that <role> extends".
[[nodiscard]] std::vector<RunInput> config_chain_inputs(std::span<const std::string> files,
                                                        const std::string& role);

enum class StandardOutput { allowed, refused };

// True when `a` and `b` are the same file: by inode when both exist, else by their weakly
// canonical absolute paths (a file that the run is about to create).
[[nodiscard]] bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

// A checked output path. `option` names the option or study key in messages ("-o", "--csv",
// "study.json: /database").
class OutputFile {
 public:
  // Throws InputError(option, ...) when `path` is empty, "-" where standard output is refused,
  // ends in a separator or names a directory, is an existing file that is not writable, lies in a
  // directory that does not exist or is not writable, or is the same file as one of `inputs`.
  OutputFile(std::string option, const std::string& path, std::span<const RunInput> inputs,
             StandardOutput standard_output);

  [[nodiscard]] bool is_standard_output() const { return standard_output_; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] const std::string& option() const { return option_; }
  // The path for messages: the path as given, or "standard output".
  [[nodiscard]] std::string describe() const;

  // Writes the file whole (see above); `content` streams into it. A device, a FIFO, or a path in
  // /dev or /proc (/dev/null, /dev/stdout) is written directly: there is nothing to replace.
  // InputError(option, ...) when writing fails; the temporary file is removed then.
  void write(const std::function<void(std::ostream&)>& content) const;

 private:
  std::string option_;
  std::filesystem::path path_;
  bool standard_output_ = false;
};

// A temporary file next to `target`, for writing it whole: created empty and unique
// (".NAME.tmp-XXXXXX", mode as for a new file), removed on destruction unless commit() renamed
// it into place. A leftover one (after SIGKILL) never blocks a later run: names are unique.
class TemporaryFile {
 public:
  // `option` names the option in messages. Throws InputError when the file cannot be created.
  TemporaryFile(const std::filesystem::path& target, const std::string& option);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  // Flushes the temporary file to disk, renames it onto the target (atomically replacing it)
  // and flushes the directory entry.
  void commit();

  // The prefix of every temporary file made for `target` (".NAME.tmp-"), to find leftovers.
  [[nodiscard]] static std::string prefix_for(const std::filesystem::path& target);

 private:
  std::filesystem::path target_;
  std::filesystem::path path_;
  std::string option_;
  bool committed_ = false;
};

}  // namespace tandem
