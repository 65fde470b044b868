// ROS map_server maps: YAML metadata plus a PGM or PNG raster, read in map_server's modes.
#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/yaml_fields.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/map/occupancy_grid.hpp"

namespace walkmate {

namespace {
namespace fs = std::filesystem;

// A map image's samples as the file holds them: per pixel its colour channels (1 grey or 3 RGB)
// and, when the image has one, its alpha last; values in [0, maxval].
struct Raster {
  int width = 0, height = 0, maxval = 0;
  int colour_channels = 1;
  bool alpha = false;
  std::vector<std::uint16_t> samples;  // row 0 = top of the image

  int samples_per_pixel() const { return colour_channels + (alpha ? 1 : 0); }
};

// The most cells a map may have (20000 x 20000), for both image formats.
constexpr std::size_t kMaxCells = 400u * 1000u * 1000u;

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
    throw InputError(file, "magic", magic, "not a PGM or PNG image (expected P5, P2 or the PNG signature)");
  }
  Raster r;
  r.width = header_int(in, file, "width");
  r.height = header_int(in, file, "height");
  r.maxval = header_int(in, file, "maxval");
  if (r.maxval > 65535) throw InputError(file, "maxval", std::to_string(r.maxval), "must be at most 65535");
  const std::size_t n = static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height);
  if (n > kMaxCells) throw InputError(file, "size", std::to_string(n), "image is implausibly large");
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
  r.samples.resize(n);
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
      r.samples[i] = static_cast<std::uint16_t>(bytes_per == 1 ? buf[i] : (buf[2 * i] << 8) | buf[2 * i + 1]);
    }
  } else {
    std::string tok;
    for (std::size_t i = 0; i < n; ++i) {
      if (!next_token(in, tok)) throw InputError(file, "raster", std::to_string(i) + " values", "truncated");
      char* end = nullptr;
      const long v = std::strtol(tok.c_str(), &end, 10);
      if (*end != '\0' || v < 0 || v > r.maxval) throw InputError(file, "raster", tok, "value out of range");
      r.samples[i] = static_cast<std::uint16_t>(v);
    }
  }
  return r;
}

// libpng reports errors through a callback that must not return: it keeps the message and
// jumps back to read_png_rows(), whose frame owns nothing that needs a destructor run.
struct PngErrorSink {
  char message[200] = "";
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", message);
  png_longjmp(png, 1);
}

// Warnings (an unknown chunk, a questionable colour profile) leave the image readable.
void on_png_warning(png_structp, png_const_charp) {}

struct PngFile {
  std::FILE* file = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngFile() {
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    if (file) std::fclose(file);
  }
};

// Interlaced images decode into a whole-image buffer sized by the header (the passes revisit
// every row), so they get a smaller bound than row-by-row images, whose memory grows only with
// the data actually decoded.
constexpr std::size_t kMaxInterlacedBytes = 256u * 1024u * 1024u;

// What read_png_header() learns. Plain data: it is filled across setjmp.
struct PngHeader {
  int width = 0, height = 0, bit_depth = 0, channels = 0;
  bool interlaced = false;
  std::size_t row_bytes = 0;
};

// One decoded row (8-bit samples, or 16-bit big-endian) onto the raster's samples.
void append_samples(const unsigned char* row, const PngHeader& h, Raster& r) {
  const std::size_t count = static_cast<std::size_t>(h.width) * static_cast<std::size_t>(h.channels);
  for (std::size_t i = 0; i < count; ++i) {
    r.samples.push_back(static_cast<std::uint16_t>(h.bit_depth == 16 ? (row[2 * i] << 8) | row[2 * i + 1] : row[i]));
  }
}

// Reads the header and sets the transforms. False when libpng stopped on an error (the
// message is in the error sink). Only plain data lives in this frame, which libpng's error
// path jumps back to.
bool read_png_header(const PngFile& f, PngHeader& h) {
  if (setjmp(png_jmpbuf(f.png))) return false;
  png_init_io(f.png, f.file);
  png_set_user_limits(f.png, 1000000, 1000000);
  png_read_info(f.png, f.info);
  const png_byte colour_type = png_get_color_type(f.png, f.info);
  if (colour_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(f.png);
  if (colour_type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(f.png, f.info) < 8) png_set_expand_gray_1_2_4_to_8(f.png);
  if (png_get_valid(f.png, f.info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(f.png);
  h.interlaced = png_set_interlace_handling(f.png) > 1;
  png_read_update_info(f.png, f.info);
  h.width = static_cast<int>(png_get_image_width(f.png, f.info));
  h.height = static_cast<int>(png_get_image_height(f.png, f.info));
  h.bit_depth = png_get_bit_depth(f.png, f.info);
  h.channels = png_get_channels(f.png, f.info);
  h.row_bytes = png_get_rowbytes(f.png, f.info);
  return true;
}

// Decodes the image into rows (rows_of: one pointer per image row into it, interlaced images;
// otherwise one row reused) and appends each decoded row's samples to r.samples. False when
// libpng stopped on an error. The containers belong to the caller, so the jump back here skips
// no destructor.
bool read_png_rows(const PngFile& f, const PngHeader& h, std::vector<unsigned char>& rows,
                   std::vector<png_bytep>& rows_of, Raster& r) {
  if (setjmp(png_jmpbuf(f.png))) return false;
  if (h.interlaced) {
    png_read_image(f.png, rows_of.data());
    for (png_bytep row : rows_of) append_samples(row, h, r);
  } else {
    for (int y = 0; y < h.height; ++y) {
      png_read_row(f.png, rows.data(), nullptr);
      append_samples(rows.data(), h, r);
    }
  }
  png_read_end(f.png, nullptr);
  return true;
}

// PNG through libpng: grey, grey + alpha, RGB, RGBA or palette, 1-16 bits; palettes and
// tRNS transparency are expanded to RGB(A), low bit depths to 8 bits.
Raster read_png(const std::string& file) {
  PngFile f;
  f.file = std::fopen(file.c_str(), "rb");
  if (!f.file) throw InputError(file, "", "", "cannot open the map image");
  PngErrorSink sink;
  f.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, on_png_error, on_png_warning);
  if (f.png) f.info = png_create_info_struct(f.png);
  if (!f.png || !f.info) throw InputError(file, "", "", "cannot set up the PNG reader (out of memory)");
  PngHeader h;
  if (!read_png_header(f, h)) throw InputError(file, "", "", std::string("not a readable PNG image: ") + sink.message);
  Raster r;
  r.width = h.width;
  r.height = h.height;
  r.alpha = h.channels == 2 || h.channels == 4;
  r.colour_channels = h.channels >= 3 ? 3 : 1;
  r.maxval = h.bit_depth == 16 ? 65535 : 255;
  const std::size_t n = static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height);
  if (n > kMaxCells) throw InputError(file, "size", std::to_string(n), "image is implausibly large");
  std::vector<unsigned char> rows;
  std::vector<png_bytep> rows_of;
  if (h.interlaced) {
    if (h.row_bytes * static_cast<std::size_t>(h.height) > kMaxInterlacedBytes) {
      throw InputError(file, "size", std::to_string(r.width) + " x " + std::to_string(r.height),
                       "an interlaced PNG this large is not read (save the map without interlacing)");
    }
    rows.resize(h.row_bytes * static_cast<std::size_t>(h.height));
    for (int y = 0; y < h.height; ++y) rows_of.push_back(rows.data() + static_cast<std::size_t>(y) * h.row_bytes);
  } else {
    rows.resize(h.row_bytes);
  }
  if (!read_png_rows(f, h, rows, rows_of, r)) {
    throw InputError(file, "raster", "", std::string("not a readable PNG image: ") + sink.message);
  }
  return r;
}

bool has_png_signature(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::array<unsigned char, 8> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  return in.gcount() == static_cast<std::streamsize>(head.size()) && png_sig_cmp(head.data(), 0, head.size()) == 0;
}

// map_server's value of one pixel (nav_msgs/OccupancyGrid: 0 free, 100 occupied, -1 unknown,
// 1..99 a probability in between); the rules are in docs/scenarios.md ("Map images").
enum class ImageMode { trinary, scale, raw };

struct PixelRule {
  ImageMode mode = ImageMode::trinary;
  bool negate = false;
  double occupied_thresh = 0.65, free_thresh = 0.196;
};

int map_server_value(const Raster& r, std::size_t pixel, const PixelRule& rule) {
  const std::size_t spp = static_cast<std::size_t>(r.samples_per_pixel());
  const std::uint16_t* px = r.samples.data() + pixel * spp;
  double colour_sum = 0.0;
  for (int c = 0; c < r.colour_channels; ++c) colour_sum += px[c];
  const double maxval = r.maxval;
  const double alpha = r.alpha ? px[r.colour_channels] : maxval;
  if (rule.mode == ImageMode::raw) {
    const double value = std::round(255.0 * colour_sum / (r.colour_channels * maxval));
    return value >= 0.0 && value <= 100.0 ? static_cast<int>(value) : -1;
  }
  if (rule.mode == ImageMode::scale && alpha < maxval) return -1;
  // Trinary mode averages the alpha (opacity) in with the colours, as map_server does.
  const bool alpha_averaged = rule.mode == ImageMode::trinary && r.alpha;
  const double sum = colour_sum + (alpha_averaged ? alpha : 0.0);
  const double full = (r.colour_channels + (alpha_averaged ? 1 : 0)) * maxval;
  const double occ = rule.negate ? sum / full : (full - sum) / full;
  if (occ > rule.occupied_thresh) return 100;
  if (occ < rule.free_thresh) return 0;
  if (rule.mode == ImageMode::trinary || !(rule.occupied_thresh > rule.free_thresh)) return -1;
  // Between the thresholds map_server scales to 1..99, never to 0 (free) or 100 (occupied).
  return 1 + static_cast<int>(98.0 * (occ - rule.free_thresh) / (rule.occupied_thresh - rule.free_thresh));
}

// walkmate's grid has three states and never counts a doubtful cell as free: a probability
// strictly between 0 and 100 is unknown, as trinary's in-between cells are.
Cell cell_of(int map_server_value) {
  return map_server_value == 0 ? Cell::free : map_server_value == 100 ? Cell::occupied : Cell::unknown;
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
  const Raster r = has_png_signature(meta.image_path) ? read_png(meta.image_path) : read_pgm(meta.image_path);

  PixelRule rule;
  rule.mode = meta.mode == "raw" ? ImageMode::raw : meta.mode == "scale" ? ImageMode::scale : ImageMode::trinary;
  rule.negate = meta.negate;
  rule.occupied_thresh = meta.occupied_thresh;
  rule.free_thresh = meta.free_thresh;
  OccupancyGrid grid(r.width, r.height, resolution, Pose2{origin[0], origin[1], origin[2]});
  for (int row_img = 0; row_img < r.height; ++row_img) {
    const int row = r.height - 1 - row_img;  // image row 0 is the max-y edge
    for (int col = 0; col < r.width; ++col) {
      const std::size_t pixel =
          static_cast<std::size_t>(row_img) * static_cast<std::size_t>(r.width) + static_cast<std::size_t>(col);
      grid.set(col, row, cell_of(map_server_value(r, pixel, rule)));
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
