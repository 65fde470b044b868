// The controller configuration (config/walkmate.yaml): parse_controller_config() over arbitrary text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "walkmate/controller/controller_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(walkmate::fuzz::as_text(data, size));
  const std::string name = "fuzz/walkmate.yaml";
  walkmate::fuzz::expect_input_error_only(name, [&] {
    const walkmate::SharedControllerConfig c = walkmate::parse_controller_config(text, name);
    // Validated at start-up means: whatever parses also passes check().
    if (!walkmate::check(c).empty()) __builtin_trap();
  });
  return 0;
}
