#include "core/yaml_fields.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace walkmate::yaml {

namespace {
std::string join_options(std::initializer_list<const char*> options) {
  std::string s;
  for (const char* o : options) {
    if (!s.empty()) s += " | ";
    s += o;
  }
  return s;
}

// Levenshtein distance, for "did you mean" hints on unknown keys.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "";
  if (n.IsScalar()) return n.Scalar();
  if (n.IsMap()) return "<map>";
  return "<sequence>";
}

YAML::Node load_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "", "cannot open the file");
  std::stringstream buf;
  buf << in.rdbuf();
  return load_string(buf.str(), path);
}

YAML::Node load_string(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name, "", "", "YAML syntax error: " + e.msg, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                     e.mark.column >= 0 ? e.mark.column + 1 : 0);
  }
}

Fields::Fields(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)), read_(std::make_shared<std::set<std::string>>()) {
  if (!node_.IsDefined() || !node_.IsMap()) {
    const std::string what = !node_.IsDefined() || node_.IsNull() ? "is empty" : "is not a map of keys";
    int line = 0, col = 0;
    if (node_.IsDefined() && node_.Mark().line >= 0) {
      line = node_.Mark().line + 1;
      col = node_.Mark().column + 1;
    }
    throw InputError(file_, path_, describe(node_), path_.empty() ? "the document " + what : "the value " + what,
                     line, col);
  }
}

std::string Fields::key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

bool Fields::has(const std::string& key) const {
  const YAML::Node n = node_[key];
  return n.IsDefined() && !n.IsNull();
}

YAML::Node Fields::get(const std::string& key) const {
  read_->insert(key);
  return node_[key];
}

YAML::Node Fields::require(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) fail_at(node_, key, "", "is required but missing");
  return n;
}

void Fields::fail_at(const YAML::Node& at, const std::string& key, const std::string& value,
                     const std::string& reason) const {
  int line = 0, col = 0;
  if (at.IsDefined() && at.Mark().line >= 0) {
    line = at.Mark().line + 1;
    col = at.Mark().column + 1;
  }
  throw InputError(file_, key_path(key), value, reason, line, col);
}

void Fields::fail(const std::string& key, const std::string& value, const std::string& reason) const {
  const YAML::Node n = node_[key];
  fail_at(n.IsDefined() ? n : node_, key, value, reason);
}

void Fields::fail_here(const std::string& reason) const {
  int line = 0, col = 0;
  if (node_.Mark().line >= 0) {
    line = node_.Mark().line + 1;
    col = node_.Mark().column + 1;
  }
  throw InputError(file_, path_, "", reason, line, col);
}

double Fields::to_number(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail_at(n, key, describe(n), "expected a number");
  const std::string& s = n.Scalar();
  // strtod accepts what YAML writes for numbers; we then insist on finiteness ourselves, so
  // that '.nan', 'nan', '.inf' and overflowing literals are all rejected by name.
  std::string t = s;
  if (t == ".nan" || t == ".NaN" || t == ".NAN") t = "nan";
  if (t == ".inf" || t == "+.inf" || t == ".Inf") t = "inf";
  if (t == "-.inf" || t == "-.Inf") t = "-inf";
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end == t.c_str() || *end != '\0') fail_at(n, key, s, "expected a number");
  if (!std::isfinite(v) || errno == ERANGE) fail_at(n, key, s, "must be a finite number");
  return v;
}

double Fields::number(const std::string& key) const { return to_number(require(key), key); }

double Fields::number(const std::string& key, double fallback) const {
  const YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  return to_number(n, key);
}

std::optional<double> Fields::optional_number(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) return std::nullopt;
  return to_number(n, key);
}

double Fields::number_in(const std::string& key, double lo, double hi) const {
  const double v = number(key);
  if (v < lo || v > hi) {
    std::ostringstream r;
    r << "must be in [" << lo << ", " << hi << "]";
    fail(key, describe(node_[key]), r.str());
  }
  return v;
}

double Fields::number_in(const std::string& key, double fallback, double lo, double hi) const {
  if (!has(key)) {
    read_->insert(key);
    return fallback;
  }
  return number_in(key, lo, hi);
}

long long Fields::integer(const std::string& key) const {
  const YAML::Node n = require(key);
  const double v = to_number(n, key);
  if (v != std::floor(v) || std::fabs(v) > 9.0e15) fail_at(n, key, n.Scalar(), "expected a whole number");
  return static_cast<long long>(v);
}

long long Fields::integer(const std::string& key, long long fallback) const {
  if (!has(key)) {
    read_->insert(key);
    return fallback;
  }
  return integer(key);
}

long long Fields::integer_in(const std::string& key, long long fallback, long long lo, long long hi) const {
  const long long v = integer(key, fallback);
  if (v < lo || v > hi) {
    fail(key, std::to_string(v), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

bool Fields::flag(const std::string& key, bool fallback) const {
  const YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "TRUE" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "False" || s == "FALSE" || s == "no" || s == "off") return false;
  }
  fail_at(n, key, describe(n), "expected true or false");
}

std::string Fields::text(const std::string& key) const {
  const YAML::Node n = require(key);
  if (!n.IsScalar()) fail_at(n, key, describe(n), "expected text");
  return n.Scalar();
}

std::string Fields::text(const std::string& key, const std::string& fallback) const {
  const YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  if (!n.IsScalar()) fail_at(n, key, describe(n), "expected text");
  return n.Scalar();
}

std::string Fields::choice(const std::string& key, std::initializer_list<const char*> options) const {
  const std::string v = text(key);
  for (const char* o : options) {
    if (v == o) return v;
  }
  fail(key, v, "expected one of: " + join_options(options));
}

std::string Fields::choice(const std::string& key, const std::string& fallback,
                           std::initializer_list<const char*> options) const {
  if (!has(key)) {
    read_->insert(key);
    return fallback;
  }
  return choice(key, options);
}

std::vector<double> Fields::numbers(const std::string& key, std::size_t length) const {
  const YAML::Node n = require(key);
  if (!n.IsSequence()) fail_at(n, key, describe(n), "expected a list of numbers");
  if (length != 0 && n.size() != length) {
    fail_at(n, key, describe(n), "expected a list of " + std::to_string(length) + " numbers, got " +
                                     std::to_string(n.size()));
  }
  std::vector<double> out;
  out.reserve(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(to_number(n[i], key + "[" + std::to_string(i) + "]"));
  return out;
}

std::vector<std::pair<double, double>> Fields::pairs(const std::string& key) const {
  const YAML::Node n = require(key);
  if (!n.IsSequence()) fail_at(n, key, describe(n), "expected a list of [x, y] pairs");
  std::vector<std::pair<double, double>> out;
  out.reserve(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    if (!n[i].IsSequence() || n[i].size() != 2) fail_at(n[i], item, describe(n[i]), "expected [x, y]");
    out.emplace_back(to_number(n[i][0], item + ".x"), to_number(n[i][1], item + ".y"));
  }
  return out;
}

Fields Fields::map(const std::string& key) const {
  const YAML::Node n = require(key);
  if (!n.IsMap()) fail_at(n, key, describe(n), "expected a map of keys");
  return Fields(n, file_, key_path(key));
}

std::optional<Fields> Fields::optional_map(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) return std::nullopt;
  if (!n.IsMap()) fail_at(n, key, describe(n), "expected a map of keys");
  return Fields(n, file_, key_path(key));
}

std::vector<Fields> Fields::maps(const std::string& key) const {
  const YAML::Node n = get(key);
  std::vector<Fields> out;
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) fail_at(n, key, describe(n), "expected a list");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) fail_at(n[i], item, describe(n[i]), "expected a map of keys");
    out.emplace_back(n[i], file_, key_path(item));
  }
  return out;
}

YAML::Node Fields::raw(const std::string& key) const { return get(key); }

void Fields::finish() const {
  Problems problems;
  finish(problems);
  if (!problems.empty()) throw problems.errors().front();
}

void Fields::finish(Problems& problems) const {
  for (const auto& kv : node_) {
    const YAML::Node k = kv.first;
    const std::string name = k.IsScalar() ? k.Scalar() : describe(k);
    if (read_->count(name)) continue;
    std::string hint;
    std::size_t best = 3;
    for (const std::string& known : *read_) {
      const std::size_t d = edit_distance(name, known);
      if (d < best) {
        best = d;
        hint = " (did you mean '" + known + "'?)";
      }
    }
    problems.check([&] { fail_at(k, name, "", "unknown key" + hint); });
  }
}

bool Problems::clean(const std::string& key) const {
  for (const InputError& e : errors_) {
    const std::string& k = e.key();
    if (k == key || (k.size() > key.size() && k.compare(0, key.size(), key) == 0 &&
                     (k[key.size()] == '.' || k[key.size()] == '['))) {
      return false;
    }
  }
  return true;
}

}  // namespace walkmate::yaml
