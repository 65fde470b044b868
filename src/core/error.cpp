#include "walkmate/core/error.hpp"

#include <utility>

namespace walkmate {

namespace {
std::string compose(const std::string& file, const std::string& key, const std::string& value,
                    const std::string& reason, int line, int column) {
  std::string m = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    m += ":" + std::to_string(line);
    if (column > 0) m += ":" + std::to_string(column);
  }
  m += ": ";
  if (!key.empty()) {
    m += key;
    if (!value.empty()) m += " = '" + value + "'";
    m += ": ";
  } else if (!value.empty()) {
    m += "'" + value + "': ";
  }
  return m + reason;
}
}  // namespace

InputError::InputError(std::string file, std::string key, std::string value, std::string reason, int line,
                       int column)
    : std::runtime_error(compose(file, key, value, reason, line, column)),
      file_(std::move(file)),
      key_(std::move(key)),
      value_(std::move(value)),
      reason_(std::move(reason)),
      line_(line),
      column_(column) {}

}  // namespace walkmate
