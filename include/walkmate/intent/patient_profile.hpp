#pragma once
// Per-patient input mapping (docs/method.md section 5, findings 1-4 and 7): where the person pushes,
// which joints are read and with what gain, reversed orientation for front-shoulder pushing,
// backward motion on/off, rotation or lateral translation for east/west, the speed gains and the
// initial push threshold. Read from a strict YAML file (config/patients/example.yaml).
#include <array>
#include <cstdint>
#include <string>

#include "walkmate/core/modes.hpp"
#include "walkmate/core/sensor_data.hpp"

namespace walkmate::intent {

/// What a sideways push (east/west) asks for. Patients preferred rotation (finding 1).
enum class EastWest : std::uint8_t { rotation = 0, lateral };
const char* to_string(EastWest e) noexcept;

struct JointInput {
  bool enabled = false;
  double gain = 1.0;  ///< multiplies this joint's force estimate (> 0)
};

struct PatientProfile {
  std::string name = "default";
  ContactPoint contact = ContactPoint::back;
  /// The person stands in front of the robot and pushes its front shoulders: the base drives
  /// reversed (finding 3). Person-forward is then base -x and person-left base -y.
  bool reversed = false;
  /// Backward motion (a pull, towards the person). Off by default: the medical team asked for it
  /// (finding 2); a still robot steadies the patient.
  bool backward = false;
  EastWest east_west = EastWest::rotation;
  /// Joints read and their gains, by JointId (finding 4). Default: knee pitch, hip pitch and hip
  /// roll at gain 1; the head joints off (a neck profile enables head_pitch and head_yaw).
  std::array<JointInput, kJointCount> inputs{{{true, 1.0}, {true, 1.0}, {true, 1.0}, {false, 1.0}, {false, 1.0}}};
  double speed_gain = 0.0175;  ///< m/s per N of forward push above the deadband (15 N -> 0.245 m/s)
  double turn_gain = 0.06;     ///< rad/s per N of sideways push above the deadband (rotation)
  double push_threshold = 4.0; ///< initial push threshold K (N); adapts when `adapt`
  bool adapt = true;           ///< personalise threshold, noise floor and gain online (finding 7)
};

/// Empty when valid, else "profile.<key> = <value>: rule".
std::string check(const PatientProfile& p);

/// Reads a profile file. Every key is checked; unknown keys, wrong types and out-of-range values
/// throw InputError naming the file, the key and the value. Keys (all optional but `version`):
///   version: 1
///   name: text
///   contact: back | front_shoulders | neck
///   orientation: normal | reversed
///   backward: bool
///   east_west: rotation | lateral
///   inputs: {knee_pitch: gain, hip_pitch: gain, hip_roll: gain, head_yaw: gain, head_pitch: gain}
///           (listed joints are read; absent ones are not; gain in (0, 10])
///   speed_gain: m/s per N, (0, 0.1]
///   turn_gain: rad/s per N, (0, 0.5]
///   push_threshold: N, [0.5, 30]
///   adapt: bool
PatientProfile load_patient_profile(const std::string& path);
/// The same from text; `name` stands for the file in messages.
PatientProfile parse_patient_profile(const std::string& text, const std::string& name);

}  // namespace walkmate::intent
