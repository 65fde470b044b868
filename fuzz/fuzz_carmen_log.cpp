// CARMEN text logs (maps/laser/*.log): read_carmen_log() over arbitrary bytes, then every scan
// as LiveMap input view (the beam geometry must stay finite for whatever the parser accepted).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "walkmate/perception/carmen_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = walkmate::fuzz::write_temp("scans.log", data, size);
  walkmate::fuzz::expect_input_error_only(path, [&] {
    const walkmate::CarmenLog log = walkmate::read_carmen_log(path);
    for (const walkmate::CarmenScan& s : log.scans) {
      const walkmate::ScanView v = walkmate::carmen_scan_view(s, 0.3);
      if (!std::isfinite(v.angle_min) || !std::isfinite(v.angle_increment) || !walkmate::is_finite(v.map_T_sensor)) {
        __builtin_trap();
      }
      for (const float r : s.ranges) {
        if (std::isnan(r) || r < 0.0F) __builtin_trap();  // documented as rejected
      }
    }
  });
  return 0;
}
