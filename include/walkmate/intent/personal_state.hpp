#pragma once
// What the estimator has learned about one person (noise floor, threshold, gain, push level),
// saved at the end of a session and loaded at the next. Saving is atomic (temporary file, fsync,
// rename, fsync of the folder) so a crash never leaves half a file; loading a corrupt or
// out-of-range file reports why and gives nothing, it never throws.
#include <optional>
#include <string>

namespace walkmate::intent {

struct PersonalState {
  std::string person;          ///< who (letters, digits, '_', '-', '.'; used in messages only)
  double noise_floor = 0.3;    ///< N: mean rectified force estimate at rest
  double threshold = 4.0;      ///< N: push threshold K
  double gain_scale = 1.0;     ///< multiplies the profile's speed and turn gains
  double push_level = 15.0;    ///< N: the person's typical push
  long long sessions = 0;      ///< sessions this state has been saved after
  double pushing_seconds = 0.0;///< total time spent pushing (confidence in the learned values)
};

/// Writes the state as YAML via path + ".tmp", fsync, rename(2). Throws InputError (file = path)
/// when the file cannot be written.
void save_personal_state(const std::string& path, const PersonalState& s);

struct PersonalStateLoad {
  std::optional<PersonalState> state;  ///< set when the file was read and is valid
  std::string error;                   ///< why not, naming file, key and value; empty on success
};
/// Reads a state file. A missing, unreadable, truncated or corrupt file, or values that are not
/// finite or out of their physical range, give an error message and no state.
PersonalStateLoad load_personal_state(const std::string& path);

}  // namespace walkmate::intent
