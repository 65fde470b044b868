#pragma once
// Strict reading of YAML maps for configuration, scenarios and profiles (internal: yaml-cpp
// stays out of the public headers). Every problem becomes an InputError naming the file, the
// dotted key, the value and the reason, with the line and column from the YAML parser. Keys
// that are never read are reported by finish(): nothing in a file is silently ignored.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "walkmate/core/error.hpp"

namespace walkmate::yaml {

/// Parses a file; a missing file or a syntax error throws InputError naming it.
YAML::Node load_file(const std::string& path);
/// Parses text (name is used in messages).
YAML::Node load_string(const std::string& text, const std::string& name);

class Problems;

class Fields {
 public:
  /// node must be a YAML map (else InputError). path is the dotted key of node ("" at the top).
  Fields(const YAML::Node& node, std::string file, std::string path = "");

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  /// "path.key" (or "key" at the top level).
  std::string key_path(const std::string& key) const;

  bool has(const std::string& key) const;

  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  /// A finite number in [lo, hi].
  double number_in(const std::string& key, double lo, double hi) const;
  double number_in(const std::string& key, double fallback, double lo, double hi) const;
  std::optional<double> optional_number(const std::string& key) const;
  long long integer(const std::string& key) const;
  long long integer(const std::string& key, long long fallback) const;
  long long integer_in(const std::string& key, long long fallback, long long lo, long long hi) const;
  bool flag(const std::string& key, bool fallback) const;
  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  /// One of options (exact match); the message lists the options.
  std::string choice(const std::string& key, std::initializer_list<const char*> options) const;
  std::string choice(const std::string& key, const std::string& fallback,
                     std::initializer_list<const char*> options) const;
  /// A sequence of finite numbers, with an optional required length (0: any).
  std::vector<double> numbers(const std::string& key, std::size_t length = 0) const;
  /// A sequence of [x, y] pairs of finite numbers.
  std::vector<std::pair<double, double>> pairs(const std::string& key) const;

  Fields map(const std::string& key) const;
  std::optional<Fields> optional_map(const std::string& key) const;
  /// A sequence of maps (each with path "key[i]"); an absent key gives an empty list.
  std::vector<Fields> maps(const std::string& key) const;
  /// The raw node of a key, marked as read (for callers that parse it themselves).
  YAML::Node raw(const std::string& key) const;

  /// Throws InputError for the first key of this map that was never read.
  void finish() const;
  /// Adds one problem per key of this map that was never read (see Problems).
  void finish(Problems& problems) const;
  /// Throws InputError for key with the given value text and reason.
  [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& reason) const;
  /// Throws InputError about this map as a whole.
  [[noreturn]] void fail_here(const std::string& reason) const;

 private:
  YAML::Node get(const std::string& key) const;  // marks read; Null node if absent
  YAML::Node require(const std::string& key) const;
  [[noreturn]] void fail_at(const YAML::Node& at, const std::string& key, const std::string& value,
                            const std::string& reason) const;
  double to_number(const YAML::Node& n, const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<std::set<std::string>> read_;
};

/// The problems of one file, collected so that a reader reports all of them at once: each part
/// of the file that can be read on its own is read inside check(), which keeps the InputError
/// it throws and lets reading go on with the next part.
class Problems {
 public:
  /// Runs read(); keeps the InputError it throws. True when read() finished.
  template <class Read>
  bool check(Read&& read) {
    try {
      read();
      return true;
    } catch (const InputError& e) {
      errors_.push_back(e);
      return false;
    }
  }
  void add(const InputError& e) { errors_.push_back(e); }
  bool empty() const noexcept { return errors_.empty(); }
  /// True when no problem concerns key or a key inside it ("user" covers "user.track.id").
  bool clean(const std::string& key) const;
  /// In the order found.
  const std::vector<InputError>& errors() const noexcept { return errors_; }

 private:
  std::vector<InputError> errors_;
};

/// Text of a scalar node for messages (or "<map>", "<sequence>", "" for null).
std::string describe(const YAML::Node& n);

}  // namespace walkmate::yaml
