#pragma once

// The one-writer lock of a study database and the clean-up of a killed start-up (recorder.hpp
// describes both); for the Recorder only.
#include <filesystem>
#include <string>

namespace tandem::sweep::detail {

// Takes the exclusive lock of the database at `path` and returns the lock file's descriptor
// (closing it releases the lock); an InputError naming `key` when another writer holds it.
[[nodiscard]] int lock_database(const std::filesystem::path& path, const std::string& key);

// Removes the temporary files (and their SQLite journals) that a run killed while creating the
// database at `path` left behind; called with the lock held, so none is in use.
void remove_leftovers(const std::filesystem::path& path);

}  // namespace tandem::sweep::detail
