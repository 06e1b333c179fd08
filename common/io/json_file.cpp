#include "common/io/json_file.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/io/atomic_file.hpp"

namespace aero::io {

namespace {
/// nlohmann's message without its "[json.exception.parse_error.101] " tag.
std::string reason_of(const Json::exception& e) {
  const std::string w = e.what();
  const auto tag = w.find("] ");
  return w.rfind("[json.exception.", 0) == 0 && tag != std::string::npos ? w.substr(tag + 2) : w;
}

const char* type_words(const Json& j) {
  switch (j.type()) {
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::null: return "null";
    default: return "a number";
  }
}
}  // namespace

Json parse_json_object(const std::string& text, const std::string& what) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw std::runtime_error(what + ": not a JSON object (" + reason_of(e) + ")");
  }
  if (!j.is_object()) throw std::runtime_error(what + ": not a JSON object (the text is " + type_words(j) + ")");
  return j;
}

Json read_json_object(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_json_object(ss.str(), path);
}

std::string json_text(const Json& j) { return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n"; }

void write_json_atomic(const std::string& path, const Json& j) { write_file_atomic(path, json_text(j)); }

std::string json_string(const Json& j, const std::string& key) {
  if (!j.is_object()) return "";
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace aero::io
