// Patient profiles (config/patients/*.yaml): parse_patient_profile() over arbitrary text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "walkmate/intent/patient_profile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(walkmate::fuzz::as_text(data, size));
  const std::string name = "fuzz/patient.yaml";
  walkmate::fuzz::expect_input_error_only(name, [&] {
    const walkmate::intent::PatientProfile p = walkmate::intent::parse_patient_profile(text, name);
    // What the parser accepts must be a valid profile: the estimator relies on it.
    if (!walkmate::intent::check(p).empty()) __builtin_trap();
  });
  return 0;
}
