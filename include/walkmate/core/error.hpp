#pragma once
// The error thrown by everything that reads files or validates configuration (never by the
// real-time step). The message always names the file, the key and the offending value, e.g.
//   maps/scenarios/x.yaml:12:3: user.force_scale = 'abc': expected a number
#include <stdexcept>
#include <string>

namespace walkmate {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string key, std::string value, std::string reason, int line = 0,
             int column = 0);

  const std::string& file() const noexcept { return file_; }
  /// Dotted path of the offending field (e.g. "user.track.id"); empty for a whole-file problem.
  const std::string& key() const noexcept { return key_; }
  /// The offending value as text; empty when the value is missing.
  const std::string& value() const noexcept { return value_; }
  const std::string& reason() const noexcept { return reason_; }
  /// 1-based position in the file, 0 when unknown.
  int line() const noexcept { return line_; }
  int column() const noexcept { return column_; }

 private:
  std::string file_, key_, value_, reason_;
  int line_, column_;
};

}  // namespace walkmate
