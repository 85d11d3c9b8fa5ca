#include "core/config.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "core/errors.hpp"
#include "core/text.hpp"

namespace tandem {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

bool is_note(const std::string& key) { return key == "note" || key.rfind("note_", 0) == 0; }

// `text` with control characters as JSON escapes, and with `escape_non_ascii` every byte above
// 0x7f as \xNN (the parser's "last read" token can hold invalid UTF-8).
std::string printable(std::string_view text, bool escape_non_ascii = false) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    char buffer[8];
    if (byte < 0x20 || byte == 0x7f) {
      std::snprintf(buffer, sizeof buffer, "\\u%04x", byte);
      out += buffer;
    } else if (escape_non_ascii && byte > 0x7f) {
      std::snprintf(buffer, sizeof buffer, "\\x%02x", byte);
      out += buffer;
    } else {
      out += c;
    }
  }
  return out;
}

std::string quote_text(std::string_view text) { return "\"" + printable(text) + "\""; }

std::string shown_path(const fs::path& path) {
  return path.empty() ? std::string("\"\"") : printable(path.string());
}

// The pointer for messages; "" (the whole document) is "the top level".
std::string shown_pointer(const std::string& pointer) {
  return pointer.empty() ? std::string("the top level") : pointer;
}

std::string line_and_column(std::string_view text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < std::min(byte, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  // nlohmann reports the byte after the offending token; step back one column when possible.
  if (column > 1) --column;
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::string value_text(const json& value) {
  std::string text = value.dump(-1, ' ', false, json::error_handler_t::replace);
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

std::string unit_text(std::string_view unit) {
  return unit.empty() || unit == "-" ? std::string() : " " + std::string(unit);
}

std::string suggestion_text(const std::string& key, const std::vector<std::string>& known) {
  const std::string suggestion = closest_match(key, known);
  return suggestion.empty() ? std::string() : "; did you mean " + quote_text(suggestion) + "?";
}

// ---- Reading files --------------------------------------------------------------------------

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

// ---- Strict JSON ----------------------------------------------------------------------------

// A SAX handler that builds the document like nlohmann's own DOM parser, and knows the JSON
// pointer of the value it is at, so that every refusal names it.
class StrictJsonBuilder {
 public:
  StrictJsonBuilder(std::string_view text, const std::string& source)
      : text_(text), source_(source) {}

  json parse() {
    json::sax_parse(text_.begin(), text_.end(), this);
    return std::move(root_);
  }

  bool null() { return place(nullptr); }
  bool boolean(bool value) { return place(value); }
  bool number_integer(json::number_integer_t value) { return place(value); }
  bool number_unsigned(json::number_unsigned_t value) { return place(value); }
  bool number_float(json::number_float_t value, const json::string_t& /*text*/) {
    return place(value);
  }
  bool string(json::string_t& value) { return place(std::move(value)); }
  bool binary(json::binary_t& value) { return place(json::binary(std::move(value))); }
  bool start_object(std::size_t /*size*/) { return open(json::object()); }
  bool end_object() { return close(); }
  bool start_array(std::size_t /*size*/) { return open(json::array()); }
  bool end_array() { return close(); }

  bool key(json::string_t& key) {
    json& object = *stack_.back();
    tokens_.back() = pointer_token(key);
    if (object.contains(key)) {
      throw InputError(pointer(), source_ + ": the key " + quote_text(key) +
                                      " appears twice in one object (JSON keys must be unique)");
    }
    element_ = &object[key];
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const json::exception& error) {
    if (!stack_.empty() && stack_.back()->is_array()) {
      tokens_.back() = std::to_string(stack_.back()->size());
    }
    if (error.id == 406) {  // out_of_range: number overflow; the line and column of its start
      const std::string where =
          line_and_column(text_, position - std::min(position, last_token.size()) + 1);
      std::string number = printable(last_token, true);
      if (number.size() > 40) {
        number =
            number.substr(0, 20) + "... (" + std::to_string(last_token.size()) + " characters)";
      }
      throw InputError(pointer(), source_ + ": the number " + number + " at " + where +
                                      " is beyond the range of a double (about 1.8e308)");
    }
    std::string reason = error.what();
    const auto colon = reason.find(": ", reason.find("parse error"));
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
    throw InputError(pointer(), source_ + ": malformed JSON at " +
                                    line_and_column(text_, position) + ": " +
                                    printable(reason, true));
  }

 private:
  std::string pointer() const {
    std::string out;
    for (const auto& token : tokens_) out += "/" + token;
    return out;
  }

  json* insert(json&& value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    json& container = *stack_.back();
    if (container.is_array()) {
      tokens_.back() = std::to_string(container.size());
      container.push_back(std::move(value));
      return &container.back();
    }
    *element_ = std::move(value);
    return element_;
  }

  bool place(json&& value) {
    (void)insert(std::move(value));
    return true;
  }

  bool open(json&& container) {
    if (stack_.size() >= kMaxJsonDepth) {
      if (!stack_.empty() && stack_.back()->is_array()) {
        tokens_.back() = std::to_string(stack_.back()->size());
      }
      throw InputError(pointer(), source_ + ": JSON nested deeper than " +
                                      std::to_string(kMaxJsonDepth) + " levels");
    }
    stack_.push_back(insert(std::move(container)));
    tokens_.emplace_back();
    return true;
  }

  bool close() {
    stack_.pop_back();
    tokens_.pop_back();
    return true;
  }

  std::string_view text_;
  const std::string& source_;
  json root_;
  std::vector<json*> stack_;         // the open containers
  std::vector<std::string> tokens_;  // per open container: the token of its current element
  json* element_ = nullptr;          // the value slot of the last key
};

// ---- Composition ----------------------------------------------------------------------------

struct Composed {
  json document;
  std::vector<std::string> files;  // this file first
  std::map<std::string, std::string> origins;
};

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
    if (is_note(name)) continue;
    const std::string item_pointer = patch_pointer + "/" + pointer_token(name);
    const auto index = find_named(array, name);
    if (!index) {
      throw InputError(item_pointer, merge.file + ": " + target_pointer + " of " + merge.base +
                                         " has no item named " + quote_text(name) +
                                         suggestion_text(name, names_of(array)));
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
                                   suggestion_text(key, keys_of(target)));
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
    if (is_note(pointer)) continue;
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
          throw fail(at,
                     "has no key " + quote_text(token) + suggestion_text(token, keys_of(*node)));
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
                                   suggestion_text(token, names_of(*node))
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

// A file on the extends chain being resolved: its name for messages and its identity.
struct ChainLink {
  std::string name;
  std::string identity;
};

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

}  // namespace

std::string pointer_token(std::string_view key) {
  std::string token;
  token.reserve(key.size());
  for (const char c : key) {
    if (c == '~') {
      token += "~0";
    } else if (c == '/') {
      token += "~1";
    } else {
      token += c;
    }
  }
  return printable(token);
}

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

json parse_strict_json(std::string_view text, const std::string& source) {
  return StrictJsonBuilder(text, source).parse();
}

json read_json_file(const fs::path& path, std::string_view what, const std::string& pointer) {
  return parse_strict_json(read_input_file(path, what, pointer), path.string());
}

std::string describe_json_type(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::array:
      return "an array";
    case nlohmann::json::value_t::string:
      return "a string";
    case nlohmann::json::value_t::boolean:
      return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

void check_number(const std::string& pointer, const nlohmann::json& value, std::string_view unit,
                  const Bounds& bounds) {
  if (value.is_string()) {
    // JSON has no NaN or infinity; accept their usual spellings only to reject them clearly.
    const auto text = value.get<std::string>();
    if (text == "NaN" || text == "nan" || text == "inf" || text == "-inf" || text == "Infinity") {
      throw InputError(pointer, "value " + text + " is not a finite number; expected" +
                                    unit_text(unit) + " in " + bounds.describe());
    }
  }
  if (!value.is_number()) {
    throw InputError(pointer, "expected a number" + unit_text(unit) + ", got " +
                                  describe_json_type(value) + " " + value_text(value));
  }
  const double number = value.get<double>();
  if (!bounds.contains(number)) {
    throw InputError(pointer, "value " + format_number(number) + unit_text(unit) +
                                  " is outside the allowed range " + bounds.describe() +
                                  unit_text(unit));
  }
}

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
    if (is_note(key) || read_.count(child) > 0) continue;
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
    throw InputError(child, "unknown key " + quote_text(key) + file + suggestion_text(key, known));
  }
}

ConfigNode::ConfigNode(std::shared_ptr<const ConfigDocument> document, const nlohmann::json* node,
                       std::string pointer)
    : document_(std::move(document)), node_(node), pointer_(std::move(pointer)) {}

ConfigNode ConfigNode::root(const std::shared_ptr<const ConfigDocument>& document) {
  return ConfigNode(document, &document->json(), "");
}

std::string ConfigNode::pointer_of(std::string_view key) const {
  return pointer_ + "/" + pointer_token(key);
}

const nlohmann::json* ConfigNode::find(std::string_view key) const {
  document_->mark_asked(pointer_, std::string(key));
  if (!node_->is_object()) return nullptr;
  const auto it = node_->find(std::string(key));
  return it == node_->end() ? nullptr : &*it;
}

bool ConfigNode::has(std::string_view key) const { return find(key) != nullptr; }

const nlohmann::json& ConfigNode::require(std::string_view key) const {
  const nlohmann::json* value = find(key);
  if (value == nullptr) {
    throw InputError(pointer_of(key), "missing required key \"" + std::string(key) + "\"");
  }
  return *value;
}

ConfigNode ConfigNode::object(std::string_view key) const {
  const nlohmann::json& value = require(key);
  if (!value.is_object()) {
    throw InputError(pointer_of(key), "expected an object, got " + describe_json_type(value));
  }
  document_->mark_asked(pointer_of(key), "");
  return ConfigNode(document_, &value, pointer_of(key));
}

std::optional<ConfigNode> ConfigNode::optional_object(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return object(key);
}

std::vector<ConfigNode> ConfigNode::array(std::string_view key, std::size_t min_size) const {
  const nlohmann::json& value = require(key);
  if (!value.is_array()) {
    throw InputError(pointer_of(key), "expected an array, got " + describe_json_type(value));
  }
  if (value.size() < min_size) {
    throw InputError(pointer_of(key), "expected at least " + std::to_string(min_size) + " element" +
                                          (min_size == 1 ? "" : "s") + ", got " +
                                          std::to_string(value.size()));
  }
  document_->mark_asked(pointer_of(key), "");
  std::vector<ConfigNode> elements;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string element = pointer_of(key) + "/" + std::to_string(i);
    if (!value[i].is_object()) document_->mark_read(element);
    elements.emplace_back(document_, &value[i], element);
  }
  return elements;
}

std::string ConfigNode::string(std::string_view key) const {
  const nlohmann::json& value = require(key);
  if (!value.is_string()) {
    throw InputError(pointer_of(key), "expected a string, got " + describe_json_type(value) + " " +
                                          value_text(value));
  }
  document_->mark_read(pointer_of(key));
  return value.get<std::string>();
}

std::string ConfigNode::string(std::string_view key, std::string fallback) const {
  return has(key) ? string(key) : fallback;
}

std::string ConfigNode::choice(std::string_view key, const std::vector<std::string>& choices,
                               std::optional<std::string> fallback) const {
  if (fallback && !has(key)) return *fallback;
  const std::string value = string(key);
  for (const auto& c : choices) {
    if (c == value) return value;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  throw InputError(pointer_of(key),
                   quote_text(value) + " is not one of " + list + suggestion_text(value, choices));
}

double ConfigNode::number(std::string_view key, std::string_view unit, const Bounds& bounds) const {
  const nlohmann::json& value = require(key);
  check_number(pointer_of(key), value, unit, bounds);
  document_->mark_read(pointer_of(key));
  return value.get<double>();
}

double ConfigNode::number(std::string_view key, std::string_view unit, const Bounds& bounds,
                          double fallback) const {
  return has(key) ? number(key, unit, bounds) : fallback;
}

std::vector<double> ConfigNode::numbers(std::string_view key, std::string_view unit,
                                        const Bounds& bounds, std::size_t size) const {
  const nlohmann::json& value = require(key);
  if (!value.is_array() || value.size() != size) {
    throw InputError(pointer_of(key), "expected an array of " + std::to_string(size) +
                                          " numbers, got " + describe_json_type(value) + " " +
                                          value_text(value));
  }
  std::vector<double> result;
  for (std::size_t i = 0; i < size; ++i) {
    check_number(pointer_of(key) + "/" + std::to_string(i), value[i], unit, bounds);
    result.push_back(value[i].get<double>());
  }
  document_->mark_read(pointer_of(key));
  return result;
}

long ConfigNode::integer(std::string_view key, long lower, long upper) const {
  const nlohmann::json& value = require(key);
  if (!value.is_number_integer()) {
    throw InputError(pointer_of(key), "expected a whole number in [" + std::to_string(lower) +
                                          ", " + std::to_string(upper) + "], got " +
                                          describe_json_type(value) + " " + value_text(value));
  }
  const long number = value.get<long>();
  if (number < lower || number > upper) {
    throw InputError(pointer_of(key),
                     "value " + std::to_string(number) + " is outside the allowed range [" +
                         std::to_string(lower) + ", " + std::to_string(upper) + "]");
  }
  document_->mark_read(pointer_of(key));
  return number;
}

long ConfigNode::integer(std::string_view key, long lower, long upper, long fallback) const {
  return has(key) ? integer(key, lower, upper) : fallback;
}

bool ConfigNode::boolean(std::string_view key, bool fallback) const {
  if (!has(key)) return fallback;
  const nlohmann::json& value = require(key);
  if (!value.is_boolean()) {
    throw InputError(pointer_of(key), "expected true or false, got " + describe_json_type(value) +
                                          " " + value_text(value));
  }
  document_->mark_read(pointer_of(key));
  return value.get<bool>();
}

void ConfigNode::mark_read() const { document_->mark_read(pointer_); }

}  // namespace tandem
