#include <cstdio>
#include <cstring>

#include "core/config.hpp"
#include "optimizers/sweep/study_reading.hpp"

namespace tandem::sweep {

namespace {

// The study without free text, for the hash: editing a note or the description does not make
// the recorded cases stale.
nlohmann::json without_notes(const nlohmann::json& json) {
  if (json.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, value] : json.items()) {
      if (is_note_key(key) || key == "description") continue;
      out[key] = without_notes(value);
    }
    return out;
  }
  if (json.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& value : json) out.push_back(without_notes(value));
    return out;
  }
  return json;
}

}  // namespace

namespace detail {

std::uint64_t bits_of(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

std::string study_hash(const nlohmann::json& study, const nlohmann::json& base) {
  nlohmann::json defining = without_notes(study);
  defining.erase("database");
  defining.erase("statistics");  // how the cases are summarised, not which cases
  return hash_text(nlohmann::json{{"study", defining}, {"base", without_notes(base)}}.dump());
}

}  // namespace detail

std::string hash_text(std::string_view text) {
  std::uint64_t hash = 1469598103934665603ULL;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
  return buffer;
}

std::string case_hash(const Study& study, std::uint64_t index, const std::vector<double>& values) {
  std::string text = study.hash_by_index ? "case=" + std::to_string(index) + ";" : "";
  for (std::size_t i = 0; i < study.inputs.size(); ++i) {
    char buffer[17];
    std::snprintf(buffer, sizeof buffer, "%016llx",
                  static_cast<unsigned long long>(detail::bits_of(values[i])));
    for (const auto& name : study.inputs[i].names) text += name + "=" + buffer + ";";
  }
  return hash_text(text);
}

}  // namespace tandem::sweep
