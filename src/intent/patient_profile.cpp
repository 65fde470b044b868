#include "walkmate/intent/patient_profile.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/yaml_fields.hpp"
#include "walkmate/core/error.hpp"

namespace walkmate::intent {

namespace {

// Profile keys use the snake_case joint names of JointId.
constexpr const char* kInputKeys[kJointCount] = {"knee_pitch", "hip_pitch", "hip_roll", "head_yaw", "head_pitch"};

template <class T>
std::string bad(const std::string& key, const T& v, const char* rule) {
  std::ostringstream s;
  s << "profile." << key << " = " << v << ": " << rule;
  return s.str();
}

bool is_head(int j) {
  return j == static_cast<int>(JointId::head_yaw) || j == static_cast<int>(JointId::head_pitch);
}

}  // namespace

const char* to_string(EastWest e) noexcept { return e == EastWest::rotation ? "rotation" : "lateral"; }

std::string check(const PatientProfile& p) {
  if (static_cast<int>(p.contact) >= kContactPointCount) return bad("contact", static_cast<int>(p.contact), "unknown contact");
  bool forward = false;
  for (int j = 0; j < kJointCount; ++j) {
    const JointInput& in = p.inputs[static_cast<std::size_t>(j)];
    if (!in.enabled) continue;
    if (!std::isfinite(in.gain) || in.gain <= 0.0 || in.gain > 10.0)
      return bad(std::string("inputs.") + kInputKeys[j], in.gain, "gain must be in (0, 10]");
    // The head joints only feel a push applied to the head (the neck contact).
    if (is_head(j) && p.contact != ContactPoint::neck)
      return bad(std::string("inputs.") + kInputKeys[j], in.gain, "the head joints feel a push only with contact: neck");
    if (j != static_cast<int>(JointId::hip_roll) && j != static_cast<int>(JointId::head_yaw)) forward = true;
  }
  if (!forward) return bad("inputs", "<map>", "needs at least one of knee_pitch, hip_pitch, head_pitch");
  if (!std::isfinite(p.speed_gain) || p.speed_gain <= 0.0 || p.speed_gain > 0.1)
    return bad("speed_gain", p.speed_gain, "must be in (0, 0.1] m/s per N");
  if (!std::isfinite(p.turn_gain) || p.turn_gain <= 0.0 || p.turn_gain > 0.5)
    return bad("turn_gain", p.turn_gain, "must be in (0, 0.5] rad/s per N");
  if (!std::isfinite(p.push_threshold) || p.push_threshold < 0.5 || p.push_threshold > 30.0)
    return bad("push_threshold", p.push_threshold, "must be in [0.5, 30] N");
  return {};
}

PatientProfile parse_patient_profile(const std::string& text, const std::string& name) {
  const YAML::Node root = yaml::load_string(text, name);
  const yaml::Fields f(root, name);
  const long long version = f.integer("version");
  if (version != 1) f.fail("version", std::to_string(version), "only version 1 is known");
  PatientProfile p;
  p.name = f.text("name", p.name);
  // choice() accepts only these names, so the parse always succeeds.
  p.contact = *contact_from_string(f.choice("contact", "back", {"back", "front_shoulders", "neck"}));
  p.reversed = f.choice("orientation", "normal", {"normal", "reversed"}) == "reversed";
  p.backward = f.flag("backward", p.backward);
  p.east_west = f.choice("east_west", "rotation", {"rotation", "lateral"}) == "lateral" ? EastWest::lateral : EastWest::rotation;
  if (const auto inputs = f.optional_map("inputs")) {
    for (int j = 0; j < kJointCount; ++j) {
      JointInput& in = p.inputs[static_cast<std::size_t>(j)];
      in.enabled = inputs->has(kInputKeys[j]);
      if (in.enabled) in.gain = inputs->number_in(kInputKeys[j], 0.01, 10.0);
    }
    inputs->finish();
    for (int j = 0; j < kJointCount; ++j) {
      if (is_head(j) && p.inputs[static_cast<std::size_t>(j)].enabled && p.contact != ContactPoint::neck)
        inputs->fail(kInputKeys[j], "", "the head joints feel a push only with contact: neck");
    }
  } else if (p.contact == ContactPoint::neck) {
    // A neck contact without an explicit list reads the head (the hemiplegic patient's case).
    p.inputs = {{{false, 1.0}, {false, 1.0}, {false, 1.0}, {true, 1.0}, {true, 1.0}}};
  }
  p.speed_gain = f.number_in("speed_gain", p.speed_gain, 1e-4, 0.1);
  p.turn_gain = f.number_in("turn_gain", p.turn_gain, 1e-4, 0.5);
  p.push_threshold = f.number_in("push_threshold", p.push_threshold, 0.5, 30.0);
  p.adapt = f.flag("adapt", p.adapt);
  f.finish();
  const std::string problem = check(p);
  if (!problem.empty()) throw InputError(name, "", "", problem);
  return p;
}

PatientProfile load_patient_profile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "", "cannot open the patient profile");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_patient_profile(text.str(), path);
}

}  // namespace walkmate::intent
