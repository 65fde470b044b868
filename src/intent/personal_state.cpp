#include "walkmate/intent/personal_state.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/yaml_fields.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate::intent {

namespace {

// The file ends with "checksum: <16 hex digits>" over every byte before that line, so a file
// that still parses after a torn write or a flipped digit is recognised as corrupt.
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex(std::uint64_t v) {
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << v;
  return s.str();
}

bool valid_person(const std::string& p) {
  if (p.empty() || p.size() > 64) return false;
  for (char c : p) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

void save_personal_state(const std::string& path, const PersonalState& s) {
  if (!valid_person(s.person)) throw InputError(path, "person", s.person, "letters, digits, '_', '-', '.' (1-64)");
  std::ostringstream body;
  body << std::setprecision(17);
  body << "# walkmate personal intent state (written by the intent estimator; do not edit)\n"
       << "version: 1\n"
       << "person: " << s.person << "\n"
       << "noise_floor: " << s.noise_floor << "\n"
       << "threshold: " << s.threshold << "\n"
       << "gain_scale: " << s.gain_scale << "\n"
       << "push_level: " << s.push_level << "\n"
       << "sessions: " << s.sessions << "\n"
       << "pushing_seconds: " << s.pushing_seconds << "\n";
  const std::string text = body.str();
  const std::string data = text + "checksum: " + hex(fnv1a(text)) + "\n";

  // Atomic replace: a reader sees the old file or the new one, never a torn one.
  core::write_file_atomically(path, data);
}

PersonalStateLoad load_personal_state(const std::string& path) {
  PersonalStateLoad out;
  try {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      out.error = path + ": cannot open the personal state file";
      return out;
    }
    std::ostringstream buf;
    buf << in.rdbuf();
    const std::string data = buf.str();
    const std::size_t at = data.rfind("checksum: ");
    if (at == std::string::npos || (at > 0 && data[at - 1] != '\n')) {
      out.error = path + ": checksum: missing: the file is truncated or not a personal state file";
      return out;
    }
    std::string stored = data.substr(at + 10);
    while (!stored.empty() && (stored.back() == '\n' || stored.back() == '\r' || stored.back() == ' ')) stored.pop_back();
    const std::string computed = hex(fnv1a(data.substr(0, at)));
    if (stored != computed) {
      out.error = path + ": checksum = '" + stored + "': does not match the content (" + computed + "): corrupt file";
      return out;
    }
    const YAML::Node root = yaml::load_string(data, path);
    const yaml::Fields f(root, path);
    if (f.integer("version") != 1) f.fail("version", std::to_string(f.integer("version")), "only version 1 is known");
    PersonalState s;
    s.person = f.text("person");
    if (!valid_person(s.person)) f.fail("person", s.person, "letters, digits, '_', '-', '.' (1-64)");
    s.noise_floor = f.number_in("noise_floor", 0.0, 20.0);
    s.threshold = f.number_in("threshold", 0.1, 50.0);
    s.gain_scale = f.number_in("gain_scale", 0.01, 20.0);
    s.push_level = f.number_in("push_level", 0.5, 200.0);
    s.sessions = f.integer("sessions");
    if (s.sessions < 0) f.fail("sessions", std::to_string(s.sessions), "must be >= 0");
    s.pushing_seconds = f.number_in("pushing_seconds", 0.0, 1e9);
    f.text("checksum");
    f.finish();
    out.state = s;
  } catch (const std::exception& e) {
    // InputError (names file, key, value) or anything yaml-cpp throws: reported, never fatal.
    out.state.reset();
    out.error = e.what();
  }
  return out;
}

}  // namespace walkmate::intent
