// The language registry and the helpers that put numbers into sentences.
#include "session/strings.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "session/svg_drawing.hpp"

namespace walkmate::session::text {

extern const Language kEnglish;  // strings_en.cpp

namespace {
// A new language: its strings_<code>.cpp and one entry here.
const Language* const kLanguages[] = {&kEnglish};

const char* lookup(const Language& l, const char* key) noexcept {
  for (std::size_t i = 0; i < l.count; ++i) {
    if (std::strcmp(l.entries[i].key, key) == 0) return l.entries[i].text;
  }
  return nullptr;
}
}  // namespace

const Language* find_language(const std::string& code) noexcept {
  for (const Language* l : kLanguages) {
    if (code == l->code) return l;
  }
  return nullptr;
}

std::string language_codes() {
  std::string s;
  for (const Language* l : kLanguages) s += (s.empty() ? "" : ", ") + std::string(l->code);
  return s;
}

std::string phrase(const std::string& language, const char* key) {
  if (const Language* l = find_language(language)) {
    if (const char* t = lookup(*l, key)) return t;
  }
  if (const char* t = lookup(kEnglish, key)) return t;
  return key;
}

std::string phrase(const std::string& language, const char* key, const char* variant) {
  if (variant && *variant) {
    const std::string k = std::string(key) + "." + variant;
    std::string t = phrase(language, k.c_str());
    if (t != k) return t;
  }
  return phrase(language, key);
}

std::string fill(std::string s, std::initializer_list<std::pair<const char*, std::string>> values) {
  for (const auto& [name, value] : values) {
    const std::string tag = std::string("{") + name + "}";
    for (std::size_t at = s.find(tag); at != std::string::npos; at = s.find(tag, at + value.size())) {
      s.replace(at, tag.size(), value);
    }
  }
  return s;
}

std::string say(const std::string& language, const char* key,
                std::initializer_list<std::pair<const char*, std::string>> values) {
  return fill(phrase(language, key), values);
}

std::string counted(const char* base, long n) {
  return std::string(base) + (n == 1 ? ".one" : ".many");
}

std::string number(const std::string& language, double value, int decimals) {
  if (!std::isfinite(value)) return "?";
  decimals = std::clamp(decimals, 0, 6);
  if (std::fabs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;  // no "-0.0"
  std::string s = svg::fmt("%.*f", decimals, value);
  const std::string sep = phrase(language, "decimal_separator");
  if (sep != ".") {
    const std::size_t dot = s.find('.');
    if (dot != std::string::npos) s.replace(dot, 1, sep);
  }
  return s;
}

std::string duration(const std::string& language, double seconds) {
  const long t = std::lround(std::max(0.0, std::isfinite(seconds) ? seconds : 0.0));
  if (t == 0 && seconds > 0.0) return phrase(language, "duration.under_1s");  // never "0 s" of something that happened
  if (t < 60) return say(language, "duration.s", {{"s", std::to_string(t)}});
  if (t < 3600) {
    return say(language, "duration.min_s", {{"min", std::to_string(t / 60)}, {"s", svg::fmt("%02ld", t % 60)}});
  }
  return say(language, "duration.h_min", {{"h", std::to_string(t / 3600)}, {"min", svg::fmt("%02ld", (t / 60) % 60)}});
}

std::string clock(double seconds) {
  const long t = std::lround(std::max(0.0, std::isfinite(seconds) ? seconds : 0.0));
  return t >= 3600 ? svg::fmt("%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60)
                   : svg::fmt("%ld:%02ld", t / 60, t % 60);
}

}  // namespace walkmate::session::text
