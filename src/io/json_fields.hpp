#pragma once
// Typed access to the fields of a JSON document, for asymov's strict readers of its own JSON
// files (the replay file in io/html_export.cpp, the result file in post/report.cpp): every
// failure is an InputError naming the file and saying which field is wrong and why.
// Header-only: each reader's .cpp links nlohmann_json itself.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "geometry/world.hpp"

namespace asymov::io {

// Parses `text` (the contents of `fileName`); a syntax error is an InputError at the line and
// column of the byte where nlohmann stopped, with its message after the location.
inline nlohmann::json parseJson(const std::string& text, const std::string& fileName) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::string message = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 2: ..." -> the part after
    // the location, since we print our own.
    if (auto colon = message.find(": "); colon != std::string::npos) message = message.substr(colon + 2);
    SourceLocation where{fileName, 1, 1};
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    for (std::size_t i = 0; i < std::min(offset, text.size()); ++i) {
      if (text[i] == '\n') {
        ++where.line;
        where.column = 1;
      } else {
        ++where.column;
      }
    }
    throw InputError(where, message);
  }
}

class JsonFields {
 public:
  using json = nlohmann::json;

  explicit JsonFields(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& message) const { throw InputError(SourceLocation{file_}, message); }

  // The array under `key`, or an empty one when the key is absent (or null, when `nullIsEmpty`).
  const json& array(const json& j, const char* key, const std::string& what, bool nullIsEmpty = false) const {
    static const json empty = json::array();
    if (!j.contains(key) || (nullIsEmpty && j[key].is_null())) return empty;
    if (!j[key].is_array()) fail(what + ": \"" + key + "\" must be an array");
    return j[key];
  }
  const json& required(const json& j, const char* key, const std::string& what) const {
    if (!j.contains(key)) fail(what + ": missing \"" + key + "\"");
    return j[key];
  }
  std::string string(const json& j, const std::string& what) const {
    if (!j.is_string()) fail(what + " must be a string");
    return j.get<std::string>();
  }
  double number(const json& j, const std::string& what) const {
    if (!j.is_number()) fail(what + " must be a number");
    return j.get<double>();
  }
  // A number, or null for +infinity (an interval open at its end).
  double numberOrInfinity(const json& j, const std::string& what) const {
    return j.is_null() ? std::numeric_limits<double>::infinity() : number(j, what);
  }
  std::vector<double> numbers(const json& j, const std::string& what) const {
    if (!j.is_array()) fail(what + " must be an array of numbers");
    std::vector<double> out;
    out.reserve(j.size());
    for (const json& v : j) out.push_back(number(v, what + " (an element)"));
    return out;
  }
  // A robot or object of `world` named by the string `j`.
  geometry::RobotId robotNamed(const json& j, const geometry::World& world, const std::string& what) const {
    const std::string name = string(j, what);
    auto id = world.findRobot(name);
    if (!id) fail(what + ": no robot or object named '" + name + "' in world '" + world.name() + "'");
    return *id;
  }

 protected:
  std::string file_;
};

}  // namespace asymov::io
