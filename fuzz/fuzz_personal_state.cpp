// Personal state files: load_personal_state() never throws; it reports an error or returns a
// state whose values are finite and in range. A loaded state must also save and load back.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "walkmate/intent/personal_state.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace wi = walkmate::intent;
  const std::string path = walkmate::fuzz::write_temp("person.yaml", data, size);
  wi::PersonalStateLoad load;
  try {
    load = wi::load_personal_state(path);
  } catch (...) {
    __builtin_trap();  // documented: "it never throws"
  }
  if (load.state.has_value() == !load.error.empty()) __builtin_trap();  // exactly one of them
  if (!load.state) return 0;
  const wi::PersonalState& s = *load.state;
  for (const double v : {s.noise_floor, s.threshold, s.gain_scale, s.push_level, s.pushing_seconds}) {
    if (!std::isfinite(v)) __builtin_trap();
  }
  const std::string copy = walkmate::fuzz::temp_dir().file("person_copy.yaml");
  wi::save_personal_state(copy, s);
  const wi::PersonalStateLoad again = wi::load_personal_state(copy);
  if (!again.state || again.state->person != s.person || again.state->sessions != s.sessions) __builtin_trap();
  return 0;
}
