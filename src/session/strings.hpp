#pragma once
// The words of the session summary, one table per language (strings_en.cpp, ...): the picture
// and the plain-language sentences read only through phrase(), so a French or German table is a
// new file and one line in strings.cpp. Placeholders are named ("{count}"), never printf
// formats: a translation may order them differently. Internal to the library.
#include <cstddef>
#include <initializer_list>
#include <string>
#include <utility>

namespace walkmate::session::text {

struct Entry {
  const char* key;
  const char* text;
};

struct Language {
  const char* code;  ///< ISO 639-1, e.g. "en"
  const Entry* entries;
  std::size_t count;
};

/// The table for an ISO 639-1 code, or nullptr when there is none.
const Language* find_language(const std::string& code) noexcept;
/// The codes that have a table, comma-separated (for error messages).
std::string language_codes();

/// The text of key in language (English when the language lacks the key; the key itself when
/// English lacks it too, so a missing word shows instead of vanishing).
std::string phrase(const std::string& language, const char* key);

/// The text of "<key>.<variant>" (e.g. "legend.still.follow"), or of key when no table has the
/// variant: a mode words only what differs.
std::string phrase(const std::string& language, const char* key, const char* variant);

/// s with every "{name}" replaced by its value.
std::string fill(std::string s, std::initializer_list<std::pair<const char*, std::string>> values);

/// phrase() then fill().
std::string say(const std::string& language, const char* key,
                std::initializer_list<std::pair<const char*, std::string>> values = {});

/// The key for a count: "<base>.one" for 1, "<base>.many" otherwise.
std::string counted(const char* base, long n);

/// A number with `decimals` decimals and the language's decimal separator.
std::string number(const std::string& language, double value, int decimals);
/// A duration as the language writes it: "45 s", "3 min 20 s", "1 h 05 min".
std::string duration(const std::string& language, double seconds);
/// A time since the session's start as a clock reading, "m:ss" or "h:mm:ss".
std::string clock(double seconds);

}  // namespace walkmate::session::text
