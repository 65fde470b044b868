// Scenario YAML (spec v1): parse_scenario() over arbitrary text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "walkmate/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(walkmate::fuzz::as_text(data, size));
  const std::string name = "fuzz/scenario.yaml";
  walkmate::fuzz::expect_input_error_only(name, [&] { (void)walkmate::parse_scenario(text, name); });
  return 0;
}
