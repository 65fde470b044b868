#pragma once
// The one declaration of every configuration field (internal). Each configuration struct has a
// `fields(v, c)` function template that names its fields once, with key, member, unit, range and
// a line of documentation:
//
//   v.number("max_speed", c.max_speed, above(0.0, 0.55), "m/s", "planar speed limit");
//   v.integer("confirm_hits", c.confirm_hits, 1, 100, "matched frames before a track is confirmed");
//   v.flag("adapt", c.adapt, "personalise the threshold online");
//   v.choice("solver", c.solver, kSolverNames, "which solver computes the blend");
//   v.numbers("notch_hz", c.notch_hz, in(0.5, 20.0), "Hz", "notch centres");
//   v.points("vertices", c.vertices, "m", "convex polygon, counter-clockwise");
//   v.section("detection", "push detection", [&](auto& s) { fields(s, c.detection); });
//   v.rule(ok, "threshold_max", c.threshold_max, "must be >= threshold_min");  // across fields
//
// Visitors derive everything else from that one list: Checker (check(): the first violation as
// "section.key = value: rule"), the YAML reader (core/config_reader.hpp, file:line errors) and
// Writer (the documented YAML file, config/walkmate.yaml). Ranges are static; a rule that
// relates two fields is a rule(), evaluated by check() on the whole structure.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "walkmate/core/geometry.hpp"

namespace walkmate::schema {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// An interval of admissible values; either end may be open or infinite.
struct Range {
  double lo = -kInf;
  double hi = kInf;
  bool open_lo = false;
  bool open_hi = false;

  bool contains(double v) const noexcept {
    return std::isfinite(v) && (open_lo ? v > lo : v >= lo) && (open_hi ? v < hi : v <= hi);
  }
};

/// [lo, hi]
constexpr Range in(double lo, double hi) { return Range{lo, hi, false, false}; }
/// (lo, hi]
constexpr Range above(double lo, double hi = kInf) { return Range{lo, hi, true, false}; }
/// [lo, hi)
constexpr Range below(double lo, double hi) { return Range{lo, hi, false, true}; }
/// any finite number
constexpr Range finite() { return Range{}; }

/// A number as the messages and the documented file write it: the shortest text that reads
/// back as the same double.
inline std::string format_number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  // At least the integer part's digits, so that 50 is "50", not "5e+01".
  const int digits = std::fabs(v) >= 1.0 ? static_cast<int>(std::floor(std::log10(std::fabs(v)))) + 1 : 1;
  for (int precision = std::min(digits, 17); precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

/// "must be in [lo, hi] unit", "must be > lo unit", "must be a finite number".
inline std::string describe(const Range& r, const char* unit) {
  const std::string u = unit && *unit ? std::string(" ") + unit : std::string();
  const bool has_lo = std::isfinite(r.lo), has_hi = std::isfinite(r.hi);
  if (has_lo && has_hi) {
    return "must be in " + std::string(r.open_lo ? "(" : "[") + format_number(r.lo) + ", " + format_number(r.hi) +
           (r.open_hi ? ")" : "]") + u;
  }
  if (has_lo) return std::string("must be ") + (r.open_lo ? "> " : ">= ") + format_number(r.lo) + u;
  if (has_hi) return std::string("must be ") + (r.open_hi ? "< " : "<= ") + format_number(r.hi) + u;
  return "must be a finite number";
}

/// One option of an enumerated field: its spelling in files and its value.
template <class E>
struct Option {
  const char* name;
  E value;
};

template <class E, std::size_t N>
const char* option_name(const Option<E> (&options)[N], E value) {
  for (const Option<E>& o : options) {
    if (o.value == value) return o.name;
  }
  return nullptr;
}

template <class E, std::size_t N>
std::string option_list(const Option<E> (&options)[N]) {
  std::string s;
  for (const Option<E>& o : options) s += (s.empty() ? "" : " | ") + std::string(o.name);
  return s;
}

/// The dotted path of the section being visited, shared by the visitors.
class Path {
 public:
  explicit Path(std::string root = "") : path_(std::move(root)) {}
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  void push(const char* k) {
    stack_.push_back(path_.size());
    path_ = key(k);
  }
  void pop() {
    path_.resize(stack_.back());
    stack_.pop_back();
  }
  const std::string& str() const { return path_; }
  int depth() const { return static_cast<int>(stack_.size()); }

 private:
  std::string path_;
  std::vector<std::size_t> stack_;
};

/// check(): finds the first field outside its range or the first broken rule.
class Checker {
 public:
  explicit Checker(std::string root) : path_(std::move(root)) {}
  const std::string& error() const noexcept { return error_; }

  template <class D>
  void number(const char* key, const D& value, Range r, const char* unit, const char* /*doc*/) {
    if (error_.empty() && !r.contains(static_cast<double>(value))) fail(key, format_number(value), describe(r, unit));
  }
  template <class I>
  void integer(const char* key, const I& value, long long lo, long long hi, const char* /*doc*/) {
    const auto v = static_cast<long long>(value);
    if (error_.empty() && (v < lo || v > hi)) {
      fail(key, std::to_string(v), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
  }
  void flag(const char*, const bool&, const char*) {}
  void text(const char*, const std::string&, const char*) {}
  template <class E, std::size_t N>
  void choice(const char* key, const E& value, const Option<E> (&options)[N], const char* /*doc*/) {
    if (error_.empty() && !option_name(options, value)) {
      fail(key, std::to_string(static_cast<long long>(value)), "must be one of: " + option_list(options));
    }
  }
  template <std::size_t N>
  void numbers(const char* key, const std::array<double, N>& values, Range r, const char* unit, const char* /*doc*/) {
    for (std::size_t i = 0; i < N && error_.empty(); ++i) {
      if (!r.contains(values[i])) fail(indexed(key, i), format_number(values[i]), describe(r, unit));
    }
  }
  template <std::size_t N>
  void flags(const char*, const std::array<bool, N>&, const char*) {}
  void points(const char* key, const std::vector<Vec2>& values, const char* /*unit*/, const char* /*doc*/) {
    for (std::size_t i = 0; i < values.size() && error_.empty(); ++i) {
      if (!is_finite(values[i])) fail(indexed(key, i) + ".x", format_number(values[i].x), "must be finite");
    }
  }
  template <class F>
  void section(const char* key, const char* /*doc*/, F&& visit_fields) {
    if (!error_.empty()) return;
    path_.push(key);
    visit_fields(*this);
    path_.pop();
  }
  /// A rule across fields (or a check no range expresses); key names the field it blames.
  void rule(bool ok, const std::string& key, double value, const std::string& text) {
    if (error_.empty() && !ok) fail(key, format_number(value), text);
  }

 private:
  static std::string indexed(const char* key, std::size_t i) { return std::string(key) + "[" + std::to_string(i) + "]"; }
  void fail(const std::string& key, const std::string& value, const std::string& rule) {
    error_ = path_.key(key) + " = " + value + ": " + rule;
  }

  Path path_;
  std::string error_;
};

/// The documented YAML file: every field with its value, unit, range and documentation.
class Writer {
 public:
  std::string text() const { return out_.str(); }

  template <class D>
  void number(const char* key, const D& value, Range r, const char* unit, const char* doc) {
    line(key, format_number(static_cast<double>(value)), doc, unit, range_text(r));
  }
  template <class I>
  void integer(const char* key, const I& value, long long lo, long long hi, const char* doc) {
    line(key, std::to_string(static_cast<long long>(value)), doc, "",
         "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  void flag(const char* key, const bool& value, const char* doc) { line(key, value ? "true" : "false", doc, "", ""); }
  void text(const char* key, const std::string& value, const char* doc) { line(key, quoted(value), doc, "", ""); }
  template <class E, std::size_t N>
  void choice(const char* key, const E& value, const Option<E> (&options)[N], const char* doc) {
    const char* name = option_name(options, value);
    line(key, name ? name : "?", doc, "", option_list(options));
  }
  template <std::size_t N>
  void numbers(const char* key, const std::array<double, N>& values, Range r, const char* unit, const char* doc) {
    std::string v = "[";
    for (std::size_t i = 0; i < N; ++i) v += (i ? ", " : "") + format_number(values[i]);
    line(key, v + "]", doc, unit, "each " + range_text(r));
  }
  template <std::size_t N>
  void flags(const char* key, const std::array<bool, N>& values, const char* doc) {
    std::string v = "[";
    for (std::size_t i = 0; i < N; ++i) v += std::string(i ? ", " : "") + (values[i] ? "true" : "false");
    line(key, v + "]", doc, "", "");
  }
  void points(const char* key, const std::vector<Vec2>& values, const char* unit, const char* doc) {
    std::string v = "[";
    for (std::size_t i = 0; i < values.size(); ++i) {
      v += (i ? ", " : "") + std::string("[") + format_number(values[i].x) + ", " + format_number(values[i].y) + "]";
    }
    line(key, v + "]", doc, unit, "");
  }
  template <class F>
  void section(const char* key, const char* doc, F&& visit_fields) {
    if (depth_ == 0) out_ << "\n";
    after_section_ = false;
    comment(doc);
    out_ << indent() << key << ":\n";
    ++depth_;
    visit_fields(*this);
    --depth_;
    after_section_ = depth_ == 0;
  }
  void rule(bool, const std::string&, double, const std::string&) {}

 private:
  static std::string range_text(const Range& r) {
    const std::string d = describe(r, "");
    const std::string prefix = "must be ";
    return d.compare(0, prefix.size(), prefix) == 0 ? d.substr(prefix.size()) : d;
  }
  static std::string quoted(const std::string& s) {
    if (s.empty()) return "\"\"";
    return s;
  }
  std::string indent() const { return std::string(static_cast<std::size_t>(2 * depth_), ' '); }
  // Documentation as comment lines of at most 100 columns.
  void comment(const char* doc) {
    if (!doc || !*doc) return;
    std::istringstream words(doc);
    std::string word, current;
    const std::size_t width = 100 - indent().size() - 2;
    while (words >> word) {
      if (!current.empty() && current.size() + 1 + word.size() > width) {
        out_ << indent() << "# " << current << "\n";
        current.clear();
      }
      current += (current.empty() ? "" : " ") + word;
    }
    if (!current.empty()) out_ << indent() << "# " << current << "\n";
  }
  void line(const char* key, const std::string& value, const char* doc, const char* unit, const std::string& range) {
    if (after_section_) out_ << "\n";
    after_section_ = false;
    std::string note = doc ? doc : "";
    std::string bounds = unit && *unit ? std::string(unit) : std::string();
    if (!range.empty() && range != "a finite number") bounds += (bounds.empty() ? "" : ", ") + range;
    if (!bounds.empty()) note += (note.empty() ? "" : " ") + std::string("(") + bounds + ")";
    comment(note.c_str());
    out_ << indent() << key << ": " << value << "\n";
  }

  std::ostringstream out_;
  int depth_ = 0;
  bool after_section_ = false;  // a top-level key after a section gets a blank line
};

/// check() of a structure with a fields() declaration, under the given root key ("" for none).
/// The declarations take a mutable structure (the reader fills it); the Checker and the Writer
/// only read through it.
template <class C>
std::string check_fields(const C& c, const std::string& root) {
  Checker v(root);
  fields(v, const_cast<C&>(c));
  return v.error();
}

template <class C>
std::string documented_yaml(const C& c) {
  Writer v;
  fields(v, const_cast<C&>(c));
  return v.text();
}

}  // namespace walkmate::schema
