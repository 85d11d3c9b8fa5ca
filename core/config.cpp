#include "core/config.hpp"

#include <algorithm>

#include "core/config_detail.hpp"
#include "core/errors.hpp"

namespace tandem {

namespace fs = std::filesystem;
using config_detail::ChainLink;
using config_detail::compose;
using config_detail::Composed;
using config_detail::file_identity;
using config_detail::quote_text;

ConfigDocument::ConfigDocument(nlohmann::json json, std::string source)
    : json_(std::move(json)), source_(std::move(source)), files_{source_} {}

std::shared_ptr<ConfigDocument> ConfigDocument::from_json(nlohmann::json json, std::string source) {
  if (!json.is_object()) {
    throw InputError(
        "", source + ": the config must be a JSON object, got " + describe_json_type(json));
  }
  return std::shared_ptr<ConfigDocument>(new ConfigDocument(std::move(json), std::move(source)));
}

std::shared_ptr<ConfigDocument> ConfigDocument::parse(std::string_view text, std::string source) {
  std::vector<ChainLink> chain{{source, file_identity(source)}};
  Composed composed = compose(parse_strict_json(text, source), source, chain);
  auto document = from_json(std::move(composed.document), std::move(source));
  document->files_ = std::move(composed.files);
  document->origins_ = std::move(composed.origins);
  return document;
}

std::shared_ptr<ConfigDocument> ConfigDocument::load(const fs::path& path, std::string_view what,
                                                     const std::string& pointer) {
  return parse(read_input_file(path, what, pointer), path.string());
}

std::string ConfigDocument::origin(const std::string& pointer) const {
  for (std::string at = pointer;;) {
    if (const auto it = origins_.find(at); it != origins_.end()) return it->second;
    if (at.empty()) break;
    at.erase(at.rfind('/'));
  }
  return files_.empty() ? source_ : files_.back();
}

void ConfigDocument::mark_read(const std::string& pointer) const { read_.insert(pointer); }

void ConfigDocument::mark_asked(const std::string& object_pointer, const std::string& key) const {
  asked_[object_pointer].insert(key);
}

void ConfigDocument::check_unknown_keys(const std::vector<std::string>& skip) const {
  check_object(json_, "", skip);
}

void ConfigDocument::check_object(const nlohmann::json& object, const std::string& pointer,
                                  const std::vector<std::string>& skip) const {
  const auto asked = asked_.find(pointer);
  for (const auto& [key, value] : object.items()) {
    const std::string child = pointer + "/" + pointer_token(key);
    if (is_note_key(key) || read_.count(child) > 0) continue;
    if (pointer.empty() && std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
    const bool entered = asked_.count(child) > 0;
    if (entered && value.is_object()) {
      check_object(value, child, skip);
      continue;
    }
    if (entered && value.is_array()) {
      for (std::size_t i = 0; i < value.size(); ++i) {
        const std::string element = child + "/" + std::to_string(i);
        if (value[i].is_object() && read_.count(element) == 0)
          check_object(value[i], element, skip);
      }
      continue;
    }
    std::vector<std::string> known;
    if (asked != asked_.end()) known.assign(asked->second.begin(), asked->second.end());
    // In a composed config, say which file of the chain holds the key.
    const std::string file = files_.size() > 1 ? " (in " + origin(child) + ")" : std::string();
    throw InputError(child, "unknown key " + quote_text(key) + file + did_you_mean(key, known));
  }
}

}  // namespace tandem
