#include "core/config_reader.hpp"

namespace walkmate::schema {

InputError located_error(const YAML::Node& root, const std::string& file, const std::string& message) {
  const std::size_t eq = message.find(" = ");
  const std::size_t colon = eq == std::string::npos ? std::string::npos : message.find(": ", eq);
  if (colon == std::string::npos) return InputError(file, "", "", message);
  const std::string key = message.substr(0, eq);
  const std::string value = message.substr(eq + 3, colon - eq - 3);
  const std::string rule = message.substr(colon + 2);
  // Walk the dotted key down the document; "name[i]" steps into a sequence.
  YAML::Node at = root;
  int line = 0, column = 0;
  const auto mark = [&](const YAML::Node& n) {
    if (n.IsDefined() && n.Mark().line >= 0) {
      line = n.Mark().line + 1;
      column = n.Mark().column + 1;
    }
  };
  mark(at);
  std::size_t start = 0;
  while (start <= key.size() && at.IsDefined() && at.IsMap()) {
    const std::size_t dot = key.find('.', start);
    std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    std::size_t index = std::string::npos;
    if (const std::size_t b = part.find('['); b != std::string::npos) {
      index = static_cast<std::size_t>(std::strtoul(part.c_str() + b + 1, nullptr, 10));
      part.resize(b);
    }
    const YAML::Node next = at[part];
    if (!next.IsDefined() || next.IsNull()) break;
    at = next;
    mark(at);
    if (index != std::string::npos && at.IsSequence() && index < at.size()) {
      at = at[index];
      mark(at);
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return InputError(file, key, value, rule, line, column);
}

}  // namespace walkmate::schema
