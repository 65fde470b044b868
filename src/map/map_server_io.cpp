// ROS map_server maps: YAML metadata plus a PGM raster.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/yaml_fields.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/map/occupancy_grid.hpp"

namespace walkmate {

namespace {
namespace fs = std::filesystem;

struct Raster {
  int width = 0, height = 0, maxval = 0;
  std::vector<int> values;  // row 0 = top of the image
};

// Reads the next header token of a PGM, skipping whitespace and '#' comments.
bool next_token(std::istream& in, std::string& tok) {
  tok.clear();
  int c = 0;
  while ((c = in.get()) != EOF) {
    if (c == '#') {
      while ((c = in.get()) != EOF && c != '\n') {
      }
      continue;
    }
    if (!std::isspace(c)) break;
  }
  if (c == EOF) return false;
  tok.push_back(static_cast<char>(c));
  while ((c = in.peek()) != EOF && !std::isspace(c) && c != '#') tok.push_back(static_cast<char>(in.get()));
  return true;
}

int header_int(std::istream& in, const std::string& file, const char* field) {
  std::string tok;
  if (!next_token(in, tok)) throw InputError(file, field, "", "the PGM header ends early");
  char* end = nullptr;
  const long v = std::strtol(tok.c_str(), &end, 10);
  if (*end != '\0' || v <= 0 || v > 1000000) throw InputError(file, field, tok, "expected a positive whole number");
  return static_cast<int>(v);
}

Raster read_pgm(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "", "", "cannot open the map image");
  std::string magic;
  if (!next_token(in, magic) || (magic != "P5" && magic != "P2")) {
    throw InputError(file, "magic", magic, "not a PGM image (expected P5 or P2; convert PNG maps to PGM)");
  }
  Raster r;
  r.width = header_int(in, file, "width");
  r.height = header_int(in, file, "height");
  r.maxval = header_int(in, file, "maxval");
  if (r.maxval > 65535) throw InputError(file, "maxval", std::to_string(r.maxval), "must be at most 65535");
  const std::size_t n = static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height);
  if (n > 400u * 1000u * 1000u) throw InputError(file, "size", std::to_string(n), "image is implausibly large");
  // The header alone must not decide how much memory we take: a few bytes claiming 20000 x
  // 20000 would allocate gigabytes (found by fuzz_map_server; tests/regressions). Every pixel needs at least one
  // byte of the file (two in a 16-bit P5, a digit in P2), so a shorter file is truncated.
  const std::size_t min_bytes = magic == "P5" && r.maxval > 255 ? 2 * n : n;
  const std::size_t p5_separator = magic == "P5" ? 1 : 0;  // the one whitespace byte after maxval
  const std::size_t header_end = static_cast<std::size_t>(static_cast<std::streamoff>(in.tellg())) + p5_separator;
  std::error_code size_error;
  const std::uintmax_t file_bytes = fs::file_size(file, size_error);
  const std::uintmax_t raster_bytes = size_error ? 0 : file_bytes - std::min<std::uintmax_t>(file_bytes, header_end);
  if (raster_bytes < min_bytes) {
    throw InputError(file, "raster", std::to_string(raster_bytes) + " bytes",
                     "truncated: the header claims " + std::to_string(r.width) + " x " + std::to_string(r.height) +
                         " pixels, at least " + std::to_string(min_bytes) + " bytes");
  }
  r.values.resize(n);
  if (magic == "P5") {
    in.get();  // the single whitespace byte after maxval
    const std::size_t bytes_per = r.maxval > 255 ? 2 : 1;
    std::vector<unsigned char> buf(n * bytes_per);
    in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size()));
    if (static_cast<std::size_t>(in.gcount()) != buf.size()) {
      throw InputError(file, "raster", std::to_string(in.gcount()) + " bytes",
                       "truncated: expected " + std::to_string(buf.size()) + " bytes for " + std::to_string(r.width) +
                           " x " + std::to_string(r.height));
    }
    for (std::size_t i = 0; i < n; ++i) {
      r.values[i] = bytes_per == 1 ? buf[i] : (buf[2 * i] << 8) | buf[2 * i + 1];
    }
  } else {
    std::string tok;
    for (std::size_t i = 0; i < n; ++i) {
      if (!next_token(in, tok)) throw InputError(file, "raster", std::to_string(i) + " values", "truncated");
      char* end = nullptr;
      const long v = std::strtol(tok.c_str(), &end, 10);
      if (*end != '\0' || v < 0 || v > r.maxval) throw InputError(file, "raster", tok, "value out of range");
      r.values[i] = static_cast<int>(v);
    }
  }
  return r;
}
}  // namespace

OccupancyGrid load_map_server(const std::string& yaml_path, MapServerMetadata* metadata) {
  const YAML::Node root = yaml::load_file(yaml_path);
  const yaml::Fields f(root, yaml_path);
  MapServerMetadata meta;
  meta.yaml_path = yaml_path;
  const std::string image = f.text("image");
  const double resolution = f.number("resolution");
  if (!(resolution > 0.0) || resolution > 10.0) f.fail("resolution", yaml::describe(root["resolution"]), "must be in (0, 10] m");
  const std::vector<double> origin = f.numbers("origin", 3);
  meta.negate = f.integer_in("negate", 0, 0, 1) == 1;
  meta.occupied_thresh = f.number_in("occupied_thresh", 0.65, 0.0, 1.0);
  meta.free_thresh = f.number_in("free_thresh", 0.196, 0.0, 1.0);
  meta.mode = f.choice("mode", "trinary", {"trinary", "scale", "raw"});
  if (meta.free_thresh > meta.occupied_thresh) {
    f.fail("free_thresh", yaml::describe(root["free_thresh"]), "must not exceed occupied_thresh");
  }
  f.finish();

  fs::path img(image);
  if (img.is_relative()) img = fs::path(yaml_path).parent_path() / img;
  meta.image_path = img.string();
  // The error_code overload: a name the file system refuses (too long, bad bytes) is a bad
  // value of this key, not an exception that escapes the loader.
  std::error_code exists_error;
  if (!fs::exists(img, exists_error)) {
    f.fail("image", image, "the image file " + meta.image_path + " does not exist" +
                               (exists_error ? " (" + exists_error.message() + ")" : std::string()));
  }
  const Raster r = read_pgm(meta.image_path);

  OccupancyGrid grid(r.width, r.height, resolution, Pose2{origin[0], origin[1], origin[2]});
  const double maxval = r.maxval;
  for (int row_img = 0; row_img < r.height; ++row_img) {
    const int row = r.height - 1 - row_img;  // image row 0 is the max-y edge
    for (int col = 0; col < r.width; ++col) {
      const double v = r.values[static_cast<std::size_t>(row_img) * static_cast<std::size_t>(r.width) +
                                static_cast<std::size_t>(col)];
      const double p = meta.negate ? v / maxval : (maxval - v) / maxval;
      Cell c = Cell::unknown;
      if (p > meta.occupied_thresh) {
        c = Cell::occupied;
      } else if (p < meta.free_thresh) {
        c = Cell::free;
      }
      grid.set(col, row, c);
    }
  }
  if (metadata) *metadata = meta;
  return grid;
}

void save_map_server(const OccupancyGrid& grid, const std::string& yaml_path) {
  const fs::path yp(yaml_path);
  const fs::path pgm = fs::path(yaml_path).replace_extension(".pgm");
  {
    std::ofstream out(pgm, std::ios::binary);
    if (!out) throw InputError(pgm.string(), "", "", "cannot write the map image");
    out << "P5\n# walkmate occupancy grid\n" << grid.width() << " " << grid.height() << "\n255\n";
    std::vector<unsigned char> row_bytes(static_cast<std::size_t>(grid.width()));
    for (int row_img = 0; row_img < grid.height(); ++row_img) {
      const int row = grid.height() - 1 - row_img;
      for (int col = 0; col < grid.width(); ++col) {
        const Cell c = grid.at(col, row);
        row_bytes[static_cast<std::size_t>(col)] = c == Cell::free ? 254 : c == Cell::occupied ? 0 : 205;
      }
      out.write(reinterpret_cast<const char*>(row_bytes.data()), static_cast<std::streamsize>(row_bytes.size()));
    }
    if (!out) throw InputError(pgm.string(), "", "", "writing the map image failed");
  }
  std::ofstream y(yp);
  if (!y) throw InputError(yaml_path, "", "", "cannot write the map YAML");
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "image: %s\nresolution: %.9g\norigin: [%.9g, %.9g, %.9g]\nnegate: 0\noccupied_thresh: 0.65\n"
                "free_thresh: 0.196\n",
                pgm.filename().string().c_str(), grid.resolution(), grid.map_T_grid().x, grid.map_T_grid().y,
                grid.map_T_grid().yaw);
  y << buf;
  if (!y) throw InputError(yaml_path, "", "", "writing the map YAML failed");
}

}  // namespace walkmate
