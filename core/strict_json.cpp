#include <algorithm>

#include "core/config.hpp"
#include "core/config_detail.hpp"
#include "core/errors.hpp"

namespace tandem {

namespace {

using config_detail::printable;
using config_detail::quote_text;
using nlohmann::json;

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

}  // namespace

json parse_strict_json(std::string_view text, const std::string& source) {
  return StrictJsonBuilder(text, source).parse();
}

}  // namespace tandem
