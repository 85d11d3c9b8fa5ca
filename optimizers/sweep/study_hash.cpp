#include <cstring>
#include <string>
#include <string_view>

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

namespace {

// FNV-1a 64-bit, fed piece by piece: the hash of the concatenated pieces.
class Fnv1a {
 public:
  void add(std::string_view text) {
    for (const char c : text) add(c);
  }
  void add(char c) {
    hash_ ^= static_cast<unsigned char>(c);
    hash_ *= 1099511628211ULL;
  }
  // The 16 lower-case hex digits of `bits`, as "%016llx" prints them.
  void add_hex(std::uint64_t bits) {
    for (int shift = 60; shift >= 0; shift -= 4) add(kHexDigits[(bits >> shift) & 0xFU]);
  }
  [[nodiscard]] std::uint64_t value() const { return hash_; }

  static constexpr std::string_view kHexDigits = "0123456789abcdef";

 private:
  std::uint64_t hash_ = 1469598103934665603ULL;
};

// 16 lower-case hex digits of `bits`.
std::string hex_text(std::uint64_t bits) {
  std::string text(16, '0');
  for (std::size_t i = 0; i < text.size(); ++i) {
    text[i] = Fnv1a::kHexDigits[(bits >> (60 - 4 * i)) & 0xFU];
  }
  return text;
}

}  // namespace

std::string hash_text(std::string_view text) {
  Fnv1a hash;
  hash.add(text);
  return hex_text(hash.value());
}

// The hash of the text "case=INDEX;" (uncertainty studies only) followed by "NAME=BITS;" for each
// name of each input, BITS the value's 16 hex digits: computed without building the text or
// formatting a number (the runner hashes every case, twice when it resumes).
std::string case_hash(const Study& study, std::uint64_t index, const std::vector<double>& values) {
  Fnv1a hash;
  if (study.hash_by_index) {
    hash.add("case=");
    hash.add(std::to_string(index));
    hash.add(';');
  }
  for (std::size_t i = 0; i < study.inputs.size(); ++i) {
    const std::uint64_t bits = detail::bits_of(values[i]);
    for (const auto& name : study.inputs[i].names) {
      hash.add(name);
      hash.add('=');
      hash.add_hex(bits);
      hash.add(';');
    }
  }
  return hex_text(hash.value());
}

}  // namespace tandem::sweep
