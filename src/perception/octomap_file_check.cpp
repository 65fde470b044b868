#include "perception/octomap_file_check.hpp"

#include <array>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace walkmate::perception {
namespace {

constexpr int kTreeDepth = 16;  // OctoMap's fixed depth: leaves at 16, inner nodes above

// OctoMap's header loop (AbstractOccupancyOcTree::readBinaryFileHeader, AbstractOcTree::
// readHeader): tokens until "data", the node stream starts after that line. Returns the
// offset of the stream, or a reason in error.
std::size_t read_header(const std::string& bytes, const std::string& magic, std::string& error) {
  std::istringstream s(bytes);
  std::string line;
  std::getline(s, line);
  if (line.compare(0, magic.size(), magic) != 0) {
    error = "the first line is not \"" + magic + "\" (older OctoMap formats are not read)";
    return 0;
  }
  std::string token, id;
  while (s >> token) {
    if (token == "id") {
      s >> id;
    } else if (token == "data" || token[0] == '#' || (token != "size" && token != "res")) {
      std::getline(s, line);  // OctoMap skips the rest of the line
      if (token != "data") continue;
      if (id != "OcTree") {
        error = "the tree type is '" + id + "', not OcTree";
        return 0;
      }
      // At the end of the file tellg() is -1: the node stream is empty (and checked as such).
      const std::streamoff at = s ? static_cast<std::streamoff>(s.tellg()) : -1;
      return at < 0 ? bytes.size() : static_cast<std::size_t>(at);
    } else {
      s >> line;  // size and res: OctoMap checks them itself after reading
    }
  }
  error = "the header has no 'data' line";
  return 0;
}

}  // namespace

std::string check_octomap_file(const std::string& path, bool binary) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open the file";
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::string error;
  std::size_t pos = read_header(bytes, binary ? "# Octomap OcTree binary file" : "# Octomap OcTree file", error);
  if (!error.empty()) return error;

  // Depth-first in OctoMap's order (children 0..7); the stack holds the depth of each node
  // still to be read, at most 8 per level.
  const std::size_t node_bytes = binary ? 2 : sizeof(float) + 1;
  std::vector<int> pending{0};
  pending.reserve(8 * kTreeDepth + 1);
  while (!pending.empty()) {
    const int depth = pending.back();
    pending.pop_back();
    if (bytes.size() - pos < node_bytes) return "the node stream ends early (truncated file)";
    std::array<bool, 8> inner{};
    if (binary) {
      // Two bits per child: 11 = the child has children of its own (10, 01: a leaf, 00: none).
      for (int i = 0; i < 8; ++i) {
        const auto b = static_cast<unsigned char>(bytes[pos + static_cast<std::size_t>(i / 4)]);
        inner[static_cast<std::size_t>(i)] = ((b >> (2 * (i % 4))) & 3U) == 3U;
      }
    } else {
      // A child bit set = the child follows with its own value and child byte.
      const auto b = static_cast<unsigned char>(bytes[pos + sizeof(float)]);
      for (int i = 0; i < 8; ++i) inner[static_cast<std::size_t>(i)] = ((b >> i) & 1U) != 0;
    }
    pos += node_bytes;
    for (int i = 7; i >= 0; --i) {
      if (!inner[static_cast<std::size_t>(i)]) continue;
      if (depth + 1 >= kTreeDepth + (binary ? 0 : 1)) return "the tree is deeper than OctoMap's 16 levels";
      pending.push_back(depth + 1);
    }
  }
  return {};
}

}  // namespace walkmate::perception
