// The sensor layout file (config/pepper_sensors.yaml): load_sensor_layout() over arbitrary bytes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "walkmate/perception/sensor_layout_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = walkmate::fuzz::write_temp("sensors.yaml", data, size);
  walkmate::fuzz::expect_input_error_only(path, [&] {
    const walkmate::SensorLayout l = walkmate::load_sensor_layout(path);
    if (!walkmate::check(l).empty()) __builtin_trap();  // documented: the result passes check()
  });
  return 0;
}
