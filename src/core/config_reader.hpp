#pragma once
// The YAML reader derived from the fields() declarations (see core/config_schema.hpp). Every key
// is optional (the member keeps its default); a wrong type, an out-of-range value or an unknown
// key is an InputError naming the file, line, dotted key, value and rule. Rules across fields are
// left to check() on the whole structure: located_error() turns its message into an InputError
// at the key's line.
#include <string>
#include <vector>

#include "core/config_schema.hpp"
#include "core/yaml_fields.hpp"

namespace walkmate::schema {

class Reader {
 public:
  explicit Reader(const yaml::Fields& top) : stack_{top} {}

  template <class D>
  void number(const char* key, D& value, Range r, const char* unit, const char* /*doc*/) {
    const yaml::Fields& f = stack_.back();
    if (const auto v = f.optional_number(key)) {
      if (!r.contains(*v)) f.fail(key, yaml::describe(f.node()[key]), describe(r, unit));
      value = static_cast<D>(*v);
    }
  }
  template <class I>
  void integer(const char* key, I& value, long long lo, long long hi, const char* /*doc*/) {
    const yaml::Fields& f = stack_.back();
    if (!f.has(key)) {
      f.raw(key);
      return;
    }
    const long long v = f.integer(key);
    if (v < lo || v > hi) {
      f.fail(key, std::to_string(v), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    value = static_cast<I>(v);
  }
  void flag(const char* key, bool& value, const char* /*doc*/) { value = stack_.back().flag(key, value); }
  void text(const char* key, std::string& value, const char* /*doc*/) { value = stack_.back().text(key, value); }
  template <class E, std::size_t N>
  void choice(const char* key, E& value, const Option<E> (&options)[N], const char* /*doc*/) {
    const yaml::Fields& f = stack_.back();
    if (!f.has(key)) {
      f.raw(key);
      return;
    }
    const std::string name = f.text(key);
    for (const Option<E>& o : options) {
      if (name == o.name) {
        value = o.value;
        return;
      }
    }
    f.fail(key, name, "expected one of: " + option_list(options));
  }
  template <std::size_t N>
  void numbers(const char* key, std::array<double, N>& values, Range r, const char* unit, const char* /*doc*/) {
    const yaml::Fields& f = stack_.back();
    if (!f.has(key)) {
      f.raw(key);
      return;
    }
    const std::vector<double> v = f.numbers(key, N);
    for (std::size_t i = 0; i < N; ++i) {
      if (!r.contains(v[i])) f.fail(key, format_number(v[i]), "item " + std::to_string(i) + " " + describe(r, unit));
      values[i] = v[i];
    }
  }
  template <std::size_t N>
  void flags(const char* key, std::array<bool, N>& values, const char* /*doc*/) {
    const yaml::Fields& f = stack_.back();
    if (!f.has(key)) {
      f.raw(key);
      return;
    }
    const YAML::Node n = f.raw(key);
    const std::string expected = "expected a list of " + std::to_string(N) + " true/false";
    if (!n.IsSequence() || n.size() != N) f.fail(key, yaml::describe(n), expected);
    for (std::size_t i = 0; i < N; ++i) {
      const std::string s = n[i].IsScalar() ? n[i].Scalar() : "";
      if (s == "true") {
        values[i] = true;
      } else if (s == "false") {
        values[i] = false;
      } else {
        f.fail(key, yaml::describe(n[i]), expected);
      }
    }
  }
  void points(const char* key, std::vector<Vec2>& values, const char* /*unit*/, const char* /*doc*/) {
    const yaml::Fields& f = stack_.back();
    if (!f.has(key)) {
      f.raw(key);
      return;
    }
    values.clear();
    for (const auto& p : f.pairs(key)) values.push_back(Vec2{p.first, p.second});
  }
  template <class F>
  void section(const char* key, const char* /*doc*/, F&& visit_fields) {
    auto s = stack_.back().optional_map(key);
    if (!s) return;
    stack_.push_back(*s);
    visit_fields(*this);
    stack_.back().finish();
    stack_.pop_back();
  }
  void rule(bool, const std::string&, double, const std::string&) {}

 private:
  std::vector<yaml::Fields> stack_;
};

/// check()'s message "a.b.c = value: rule" as an InputError at a.b.c's line in root (or the
/// nearest enclosing key the file has).
InputError located_error(const YAML::Node& root, const std::string& file, const std::string& message);

}  // namespace walkmate::schema
