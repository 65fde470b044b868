// The planner configuration (config/walkmate.yaml): parse_planner_config() over arbitrary text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "walkmate/control/planner_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(walkmate::fuzz::as_text(data, size));
  const std::string name = "fuzz/walkmate.yaml";
  walkmate::fuzz::expect_input_error_only(name, [&] {
    const walkmate::PlannerConfig c = walkmate::parse_planner_config(text, name);
    // Validated at start-up means: whatever parses also passes check().
    if (!walkmate::check(c).empty()) __builtin_trap();
  });
  return 0;
}
