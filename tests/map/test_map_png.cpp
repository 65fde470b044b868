// PNG map images in map_server's three modes (trinary, scale, raw), written here with libpng and
// read back through load_map_server(); the rules are docs/scenarios.md's "Map images".
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "walkmate/core/error.hpp"
#include "walkmate/map/occupancy_grid.hpp"

using namespace walkmate;
namespace fs = std::filesystem;

namespace {
const std::string kMaps = WALKMATE_MAPS_DIR;

fs::path scratch_dir() {
  const fs::path d = fs::temp_directory_path() / ("walkmate_png_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// Writes pixels (row 0 = top; samples per pixel as format says) with libpng's simplified API.
// 16-bit formats are written linear, so the file holds the samples as given.
void write_png(const fs::path& p, int width, int height, png_uint_32 format, const void* pixels) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = format;
  ASSERT_NE(png_image_write_to_file(&image, p.string().c_str(), 0, pixels, 0, nullptr), 0) << image.message;
}

// Writes an 8-bit grey image with Adam7 interlacing (libpng's full API: the simplified one
// writes no interlaced images). libpng's default error handling aborts, which fails the test.
void write_interlaced_grey_png(const fs::path& p, int width, int height, const std::vector<std::uint8_t>& grey) {
  std::FILE* file = std::fopen(p.string().c_str(), "wb");
  ASSERT_NE(file, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_GRAY,
               PNG_INTERLACE_ADAM7, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  std::vector<png_bytep> rows;
  for (int y = 0; y < height; ++y) {
    rows.push_back(const_cast<png_bytep>(grey.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width)));
  }
  png_set_rows(png, info, rows.data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
}

// A one-row map of the given pixels; returns its cells from left to right.
std::vector<Cell> cells_of(const std::string& name, const std::string& yaml_extra, int width, png_uint_32 format,
                           const void* pixels) {
  const fs::path dir = scratch_dir();
  write_png(dir / (name + ".png"), width, 1, format, pixels);
  write_text(dir / (name + ".yaml"), "image: " + name + ".png\nresolution: 0.05\norigin: [0, 0, 0]\n" + yaml_extra);
  const OccupancyGrid g = load_map_server((dir / (name + ".yaml")).string());
  std::vector<Cell> cells;
  for (int c = 0; c < g.width(); ++c) cells.push_back(g.at(c, 0));
  return cells;
}

// The grey samples of an 8-bit binary PGM (P5), as the file holds them.
std::vector<std::uint8_t> pgm_samples(const std::string& path, int& width, int& height) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int maxval = 0;
  in >> magic;
  const auto skip_comments = [&] {
    in >> std::ws;
    while (in.peek() == '#') {
      std::string line;
      std::getline(in, line);
      in >> std::ws;
    }
  };
  skip_comments();
  in >> width;
  skip_comments();
  in >> height;
  skip_comments();
  in >> maxval;
  in.get();
  std::vector<std::uint8_t> samples(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  in.read(reinterpret_cast<char*>(samples.data()), static_cast<std::streamsize>(samples.size()));
  EXPECT_EQ(magic, "P5");
  EXPECT_EQ(maxval, 255);
  EXPECT_EQ(static_cast<std::size_t>(in.gcount()), samples.size());
  return samples;
}

constexpr Cell F = Cell::free, O = Cell::occupied, U = Cell::unknown;
}  // namespace

TEST(MapPng, ARealPgmMapAndTheSameMapAsPngGiveTheSameGrid) {
  int width = 0, height = 0;
  const std::vector<std::uint8_t> samples = pgm_samples(kMaps + "/intel_lab.pgm", width, height);
  const fs::path dir = scratch_dir();
  write_png(dir / "intel_lab.png", width, height, PNG_FORMAT_GRAY, samples.data());
  std::ifstream yaml_in(kMaps + "/intel_lab.yaml");
  std::stringstream yaml;
  yaml << yaml_in.rdbuf();
  std::string text = yaml.str();
  text.replace(text.find("intel_lab.pgm"), std::string("intel_lab.pgm").size(), "intel_lab.png");
  write_text(dir / "intel_lab.yaml", text);

  const OccupancyGrid from_pgm = load_map_server(kMaps + "/intel_lab.yaml");
  const OccupancyGrid from_png = load_map_server((dir / "intel_lab.yaml").string());
  ASSERT_EQ(from_png.width(), from_pgm.width());
  ASSERT_EQ(from_png.height(), from_pgm.height());
  EXPECT_DOUBLE_EQ(from_png.resolution(), from_pgm.resolution());
  EXPECT_TRUE(from_png.cells() == from_pgm.cells());
  EXPECT_GT(from_png.count(Cell::occupied), 10000u);  // a real map, not an empty one
  EXPECT_GT(from_png.count(Cell::free), 100000u);
}

TEST(MapPng, TrinaryClassifiesTheMeanOfTheColours) {
  // Grey 0 / 254 / 205 (map_saver's occupied, free, unknown), then RGB means 170 (occ 0.33:
  // unknown), 236 (occ 0.07: free) and 60 (occ 0.76: occupied).
  const std::uint8_t grey[] = {0, 254, 205};
  EXPECT_EQ(cells_of("grey", "", 3, PNG_FORMAT_GRAY, grey), (std::vector<Cell>{O, F, U}));
  const std::uint8_t rgb[] = {255, 255, 0, 200, 254, 254, 180, 0, 0};
  EXPECT_EQ(cells_of("rgb", "", 3, PNG_FORMAT_RGB, rgb), (std::vector<Cell>{U, F, O}));
  // negate: occ = shade, so dark is free, light occupied, and 100 (occ 0.39) unknown.
  const std::uint8_t grey_negate[] = {0, 254, 100, 205};
  EXPECT_EQ(cells_of("grey_negate", "negate: 1\n", 4, PNG_FORMAT_GRAY, grey_negate), (std::vector<Cell>{F, O, U, O}));
  // Thresholds of the YAML: with occupied_thresh 0.9 the 0.76 pixel is no longer occupied.
  EXPECT_EQ(cells_of("rgb_thresh", "occupied_thresh: 0.9\n", 3, PNG_FORMAT_RGB, rgb), (std::vector<Cell>{U, F, U}));
}

TEST(MapPng, TrinaryAveragesTheAlphaInAsMapServerDoes) {
  // White opaque: free. White fully transparent: (3 * 255 + 0) / 4 -> occ 0.25: unknown.
  // Black transparent: occupied. Black half opaque: occ (4 * 255 - 128) / 1020 = 0.87: occupied.
  const std::uint8_t rgba[] = {255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 0, 0, 0, 0, 0, 128};
  EXPECT_EQ(cells_of("rgba_trinary", "mode: trinary\n", 4, PNG_FORMAT_RGBA, rgba), (std::vector<Cell>{F, U, O, O}));
}

TEST(MapPng, ScaleMakesEveryPixelThatIsNotOpaqueUnknown) {
  // Grey + alpha: white opaque free, white half transparent unknown, black opaque occupied,
  // black transparent unknown, grey 150 opaque (occ 0.41, between the thresholds: a
  // probability, hence unknown), grey 205 opaque (occ just above free_thresh: still 1, not free).
  const std::uint8_t ga[] = {255, 255, 255, 128, 0, 255, 0, 0, 150, 255, 205, 255};
  EXPECT_EQ(cells_of("ga_scale", "mode: scale\n", 6, PNG_FORMAT_GA, ga), (std::vector<Cell>{F, U, O, U, U, U}));
  const std::uint8_t rgba[] = {255, 255, 255, 255, 255, 255, 255, 254, 10, 10, 10, 255, 10, 10, 10, 0};
  EXPECT_EQ(cells_of("rgba_scale", "mode: scale\n", 4, PNG_FORMAT_RGBA, rgba), (std::vector<Cell>{F, U, O, U}));
  // Without alpha, scale and trinary agree on every cell.
  const std::uint8_t grey[] = {0, 30, 90, 150, 205, 230, 254, 255};
  EXPECT_EQ(cells_of("grey_scale", "mode: scale\n", 8, PNG_FORMAT_GRAY, grey),
            cells_of("grey_trinary", "mode: trinary\n", 8, PNG_FORMAT_GRAY, grey));
}

TEST(MapPng, RawTakesThePixelAsTheOccupancyValue) {
  // 0 free, 100 occupied, 50 a probability (unknown), 255 map_saver's unknown, 101 out of range.
  const std::uint8_t grey[] = {0, 100, 50, 255, 101};
  EXPECT_EQ(cells_of("grey_raw", "mode: raw\n", 5, PNG_FORMAT_GRAY, grey), (std::vector<Cell>{F, O, U, U, U}));
  // negate does not apply in raw mode.
  EXPECT_EQ(cells_of("grey_raw_negate", "mode: raw\nnegate: 1\n", 5, PNG_FORMAT_GRAY, grey),
            (std::vector<Cell>{F, O, U, U, U}));
}

TEST(MapPng, SixteenBitGreyReadsLikeEightBit) {
  const std::uint16_t grey16[] = {0, 65278, 52685};  // 0, 254, 205 scaled by 257
  EXPECT_EQ(cells_of("grey16", "", 3, PNG_FORMAT_LINEAR_Y, grey16), (std::vector<Cell>{O, F, U}));
}

TEST(MapPng, AnInterlacedPngReadsLikeTheSameImageWithoutInterlacing) {
  const int width = 37, height = 23;  // not multiples of Adam7's 8 x 8 blocks
  std::vector<std::uint8_t> grey(static_cast<std::size_t>(width * height));
  for (std::size_t i = 0; i < grey.size(); ++i) grey[i] = static_cast<std::uint8_t>((i * 97u) % 256u);
  const fs::path dir = scratch_dir();
  write_png(dir / "plain.png", width, height, PNG_FORMAT_GRAY, grey.data());
  write_interlaced_grey_png(dir / "adam7.png", width, height, grey);
  write_text(dir / "plain.yaml", "image: plain.png\nresolution: 0.05\norigin: [0, 0, 0]\n");
  write_text(dir / "adam7.yaml", "image: adam7.png\nresolution: 0.05\norigin: [0, 0, 0]\n");
  const OccupancyGrid plain = load_map_server((dir / "plain.yaml").string());
  const OccupancyGrid adam7 = load_map_server((dir / "adam7.yaml").string());
  ASSERT_EQ(adam7.width(), width);
  ASSERT_EQ(adam7.height(), height);
  EXPECT_TRUE(adam7.cells() == plain.cells());
  EXPECT_GT(adam7.count(Cell::free), 0u);
  EXPECT_GT(adam7.count(Cell::occupied), 0u);
  EXPECT_GT(adam7.count(Cell::unknown), 0u);
}

TEST(MapPng, ImageRowZeroIsTheTopEdge) {
  const std::uint8_t column[] = {0, 254};  // top occupied, bottom free
  const fs::path dir = scratch_dir();
  write_png(dir / "column.png", 1, 2, PNG_FORMAT_GRAY, column);
  write_text(dir / "column.yaml", "image: column.png\nresolution: 1.0\norigin: [0, 0, 0]\n");
  const OccupancyGrid g = load_map_server((dir / "column.yaml").string());
  EXPECT_EQ(g.at(0, 1), Cell::occupied);
  EXPECT_EQ(g.at(0, 0), Cell::free);
}

TEST(MapPng, ABrokenPngIsAnErrorNamingTheFile) {
  const fs::path dir = scratch_dir();
  const auto error_of = [&](const std::string& name, const std::string& bytes) {
    write_text(dir / (name + ".png"), bytes);
    write_text(dir / (name + ".yaml"), "image: " + name + ".png\nresolution: 0.05\norigin: [0, 0, 0]\n");
    try {
      load_map_server((dir / (name + ".yaml")).string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string signature = "\x89PNG\r\n\x1a\n";
  const std::string garbage = error_of("garbage", signature + std::string(64, '\x5a'));
  EXPECT_NE(garbage.find((dir / "garbage.png").string()), std::string::npos) << garbage;
  EXPECT_NE(garbage.find("not a readable PNG image"), std::string::npos) << garbage;

  // A good image cut short: the header reads, the rows do not.
  std::vector<std::uint8_t> noise(64 * 64);
  for (std::size_t i = 0; i < noise.size(); ++i) noise[i] = static_cast<std::uint8_t>((i * 7919u) % 251u);
  write_png(dir / "whole.png", 64, 64, PNG_FORMAT_GRAY, noise.data());
  std::ifstream whole(dir / "whole.png", std::ios::binary);
  std::stringstream bytes;
  bytes << whole.rdbuf();
  const std::string truncated = error_of("truncated", bytes.str().substr(0, bytes.str().size() / 2));
  EXPECT_NE(truncated.find((dir / "truncated.png").string()), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("not a readable PNG image"), std::string::npos) << truncated;

  // Neither PNG nor PGM.
  const std::string neither = error_of("neither", "GIF89a and so on");
  EXPECT_NE(neither.find((dir / "neither.png").string()), std::string::npos) << neither;
  EXPECT_NE(neither.find("not a PGM or PNG image"), std::string::npos) << neither;
}
