#include <optional>
#include <set>

#include "core/config.hpp"
#include "core/config_detail.hpp"
#include "core/errors.hpp"

namespace tandem::config_detail {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// The pointer for messages; "" (the whole document) is "the top level".
std::string shown_pointer(const std::string& pointer) {
  return pointer.empty() ? std::string("the top level") : pointer;
}

// One extending file merged over its resolved base.
struct Merge {
  const std::string& file;  // the extending file
  const std::string& base;  // its base
  std::map<std::string, std::string>& origins;
};

void erase_origins(std::map<std::string, std::string>& origins, const std::string& pointer) {
  origins.erase(pointer);
  const std::string prefix = pointer + "/";
  for (auto it = origins.lower_bound(prefix);
       it != origins.end() && it->first.compare(0, prefix.size(), prefix) == 0;) {
    it = origins.erase(it);
  }
}

void set_origin(Merge& merge, const std::string& pointer) {
  erase_origins(merge.origins, pointer);
  merge.origins[pointer] = merge.file;
}

// The element at `index` of the array at `pointer` was removed: later elements move up one.
void remove_element_origins(std::map<std::string, std::string>& origins, const std::string& pointer,
                            std::size_t index) {
  erase_origins(origins, pointer + "/" + std::to_string(index));
  const std::string prefix = pointer + "/";
  std::vector<std::pair<std::string, std::string>> moved;
  for (auto it = origins.lower_bound(prefix);
       it != origins.end() && it->first.compare(0, prefix.size(), prefix) == 0;) {
    const std::string rest = it->first.substr(prefix.size());
    const std::string token = rest.substr(0, rest.find('/'));
    const std::size_t element = std::stoul(token);
    if (element > index) {
      moved.emplace_back(prefix + std::to_string(element - 1) + rest.substr(token.size()),
                         it->second);
      it = origins.erase(it);
    } else {
      ++it;
    }
  }
  for (auto& entry : moved) origins.insert(std::move(entry));
}

// An array whose elements are all objects with a string "name", no name twice: its elements can
// be addressed by name.
bool is_named_array(const json& array) {
  if (!array.is_array() || array.empty()) return false;
  std::set<std::string> names;
  for (const auto& element : array) {
    if (!element.is_object()) return false;
    const auto name = element.find("name");
    if (name == element.end() || !name->is_string()) return false;
    if (!names.insert(name->get<std::string>()).second) return false;
  }
  return true;
}

std::optional<std::size_t> find_named(const json& array, const std::string& name) {
  for (std::size_t i = 0; i < array.size(); ++i) {
    if (array[i]["name"] == name) return i;
  }
  return std::nullopt;
}

std::vector<std::string> names_of(const json& array) {
  std::vector<std::string> names;
  for (const auto& element : array) names.push_back(element["name"].get<std::string>());
  return names;
}

std::vector<std::string> keys_of(const json& object) {
  std::vector<std::string> keys;
  for (const auto& [key, value] : object.items()) keys.push_back(key);
  return keys;
}

void merge_object(json& target, const json& patch, const std::string& patch_pointer,
                  const std::string& target_pointer, Merge& merge);

// `patch` (an object) over the named array `array`: each key names an item, whose object is
// merged into the item, or null removes it.
void merge_named(json& array, const json& patch, const std::string& patch_pointer,
                 const std::string& target_pointer, Merge& merge) {
  if (!is_named_array(array)) {
    throw InputError(patch_pointer,
                     merge.file +
                         ": an object merges into an array of the base by item name, "
                         "but " +
                         target_pointer + " of " + merge.base +
                         " is not an array of objects that each have their own \"name\" (give "
                         "an array to replace it whole)");
  }
  for (const auto& [name, item_patch] : patch.items()) {
    if (is_note_key(name)) continue;
    const std::string item_pointer = patch_pointer + "/" + pointer_token(name);
    const auto index = find_named(array, name);
    if (!index) {
      throw InputError(item_pointer, merge.file + ": " + target_pointer + " of " + merge.base +
                                         " has no item named " + quote_text(name) +
                                         did_you_mean(name, names_of(array)));
    }
    if (item_patch.is_null()) {
      array.erase(*index);
      remove_element_origins(merge.origins, target_pointer, *index);
      continue;
    }
    if (!item_patch.is_object()) {
      throw InputError(item_pointer, merge.file + ": expected an object (merged into the item " +
                                         quote_text(name) + ") or null (removes it), got " +
                                         describe_json_type(item_patch));
    }
    merge_object(array[*index], item_patch, item_pointer,
                 target_pointer + "/" + std::to_string(*index), merge);
  }
}

void merge_object(json& target, const json& patch, const std::string& patch_pointer,
                  const std::string& target_pointer, Merge& merge) {
  for (const auto& [key, value] : patch.items()) {
    const std::string from = patch_pointer + "/" + pointer_token(key);
    const std::string to = target_pointer + "/" + pointer_token(key);
    const auto existing = target.find(key);
    if (value.is_null()) {
      if (existing == target.end()) {
        throw InputError(from, merge.file + ": null removes a key of the base, but " +
                                   shown_pointer(target_pointer) + " of " + merge.base +
                                   " has no key " + quote_text(key) +
                                   did_you_mean(key, keys_of(target)));
      }
      target.erase(existing);
      erase_origins(merge.origins, to);
    } else if (value.is_object() && existing != target.end() && existing->is_array()) {
      merge_named(*existing, value, from, to, merge);
    } else if (value.is_object()) {
      if (existing == target.end() || !existing->is_object()) {
        target[key] = json::object();
        set_origin(merge, to);
      }
      merge_object(target[key], value, from, to, merge);
    } else {
      target[key] = value;
      set_origin(merge, to);
    }
  }
}

// The reference tokens of an RFC 6901 pointer; std::nullopt when it is not one.
std::optional<std::vector<std::string>> split_pointer(const std::string& pointer) {
  if (pointer.empty() || pointer[0] != '/') return std::nullopt;
  std::vector<std::string> tokens(1);
  for (std::size_t i = 1; i < pointer.size(); ++i) {
    const char c = pointer[i];
    if (c == '/') {
      tokens.emplace_back();
    } else if (c == '~') {
      if (i + 1 >= pointer.size() || (pointer[i + 1] != '0' && pointer[i + 1] != '1')) {
        return std::nullopt;
      }
      tokens.back() += pointer[++i] == '0' ? '~' : '/';
    } else {
      tokens.back() += c;
    }
  }
  return tokens;
}

// The element of `array` that `token` names: an item's name in a named array, else a decimal
// index.
std::optional<std::size_t> array_element(const json& array, const std::string& token) {
  if (is_named_array(array)) {
    if (const auto index = find_named(array, token)) return index;
  }
  if (token.empty() || token.size() > 9 ||
      token.find_first_not_of("0123456789") != std::string::npos ||
      (token.size() > 1 && token[0] == '0')) {
    return std::nullopt;
  }
  const std::size_t index = std::stoul(token);
  if (index >= array.size()) return std::nullopt;
  return index;
}

void apply_overrides(json& target, const json& overrides, Merge& merge) {
  if (!overrides.is_object()) {
    throw InputError("/overrides", merge.file + ": expected an object {JSON pointer: value}, got " +
                                       describe_json_type(overrides));
  }
  for (const auto& [pointer, value] : overrides.items()) {
    if (is_note_key(pointer)) continue;
    const std::string from = "/overrides/" + pointer_token(pointer);
    const auto tokens = split_pointer(pointer);
    if (!tokens) {
      throw InputError(from, merge.file + ": " + quote_text(pointer) +
                                 " is not a JSON pointer (it starts with \"/\"; \"~\" is written "
                                 "\"~0\" and a \"/\" in a key \"~1\")");
    }
    const auto fail = [&, &pointer = pointer](const std::string& at, const std::string& reason) {
      return InputError(from, merge.file + ": the pointer " + quote_text(pointer) +
                                  " does not resolve in the config it extends (" + merge.base +
                                  "): " + shown_pointer(at) + " " + reason);
    };
    json* node = &target;
    std::string at;
    for (std::size_t i = 0; i < tokens->size(); ++i) {
      const std::string& token = (*tokens)[i];
      const bool last = i + 1 == tokens->size();
      if (node->is_object()) {
        const auto child = node->find(token);
        if (child == node->end() && !(last && !value.is_null())) {
          throw fail(at, "has no key " + quote_text(token) + did_you_mean(token, keys_of(*node)));
        }
        const std::string to = at + "/" + pointer_token(token);
        if (!last) {
          node = &*child;
          at = to;
        } else if (value.is_null()) {
          node->erase(child);
          erase_origins(merge.origins, to);
        } else {
          (*node)[token] = value;
          set_origin(merge, to);
        }
      } else if (node->is_array()) {
        const auto index = array_element(*node, token);
        if (!index) {
          throw fail(at, is_named_array(*node)
                             ? "has no item named " + quote_text(token) +
                                   did_you_mean(token, names_of(*node))
                             : "has no element " + quote_text(token) + " (it has " +
                                   std::to_string(node->size()) + ")");
        }
        const std::string to = at + "/" + std::to_string(*index);
        if (!last) {
          node = &(*node)[*index];
          at = to;
        } else if (value.is_null()) {
          node->erase(*index);
          remove_element_origins(merge.origins, at, *index);
        } else {
          (*node)[*index] = value;
          set_origin(merge, to);
        }
      } else {
        throw fail(at, "is " + describe_json_type(*node) + ", not an object or an array");
      }
    }
  }
}

}  // namespace

std::string file_identity(const fs::path& path) {
  std::error_code error;
  const fs::path canonical = fs::weakly_canonical(path, error);
  return error ? fs::absolute(path, error).lexically_normal().string() : canonical.string();
}

Composed compose(json raw, const std::string& source, std::vector<ChainLink>& chain) {
  Composed out;
  if (!raw.is_object() || !raw.contains("extends")) {
    if (raw.is_object() && raw.contains("overrides")) {
      throw InputError("/overrides", source +
                                         ": \"overrides\" changes the config named by "
                                         "\"extends\", and this file extends none");
    }
    out.document = std::move(raw);
    out.files = {source};
    out.origins[""] = source;
    return out;
  }
  const json& extends = raw["extends"];
  if (!extends.is_string() || extends.get_ref<const std::string&>().empty()) {
    throw InputError("/extends", source +
                                     ": expected the path of the base config (a non-empty "
                                     "string, relative to this file), got " +
                                     describe_json_type(extends) + " " + value_text(extends));
  }
  const fs::path base_path = fs::path(source).parent_path() / extends.get<std::string>();
  const std::string base = base_path.string();
  const std::string identity = file_identity(base_path);
  for (std::size_t i = 0; i < chain.size(); ++i) {
    if (chain[i].identity != identity) continue;
    std::string cycle;
    for (std::size_t j = i; j < chain.size(); ++j) cycle += printable(chain[j].name) + " -> ";
    throw InputError("/extends", source + ": extends cycle: " + cycle + printable(base));
  }
  std::string text;
  try {
    text = read_input_file(base_path, "base config");
  } catch (const InputError& error) {
    throw InputError("/extends", source + ": " + error.what());
  }
  json base_json = parse_strict_json(text, base);
  if (!base_json.is_object()) {
    throw InputError("/extends", source + ": the base config " + printable(base) + " is " +
                                     describe_json_type(base_json) + ", not a JSON object");
  }
  chain.push_back({base, identity});
  out = compose(std::move(base_json), base, chain);
  chain.pop_back();

  json overrides;
  const bool has_overrides = raw.contains("overrides");
  if (has_overrides) overrides = std::move(raw["overrides"]);
  raw.erase("extends");
  raw.erase("overrides");
  Merge merge{source, base, out.origins};
  merge_object(out.document, raw, "", "", merge);
  if (has_overrides) apply_overrides(out.document, overrides, merge);
  out.files.insert(out.files.begin(), source);
  return out;
}

}  // namespace tandem::config_detail
