#pragma once
// The words a person reads in an SVG: the contents of its <text> and <title> elements, entities
// decoded, joined by spaces so a sentence wrapped over lines reads whole (attributes, colours
// and coordinates left out).
#include <string>

namespace walkmate::session::test {

inline std::string decode_entities(std::string s) {
  const std::pair<const char*, const char*> entities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}};
  for (const auto& [from, to] : entities) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + 1)) {
      s.replace(at, std::string(from).size(), to);
    }
  }
  return s;
}

inline std::string svg_words(const std::string& svg) {
  std::string words;
  for (const char* tag : {"<text", "<title"}) {
    const std::string close = std::string("</") + (tag + 1) + ">";
    for (std::size_t at = svg.find(tag); at != std::string::npos; at = svg.find(tag, at + 1)) {
      const std::size_t begin = svg.find('>', at);
      const std::size_t end = svg.find(close, begin);
      if (begin == std::string::npos || end == std::string::npos) break;
      words += decode_entities(svg.substr(begin + 1, end - begin - 1)) + " ";
    }
  }
  return words;
}

}  // namespace walkmate::session::test
