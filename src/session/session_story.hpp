#pragma once
// The session told in sentences for the therapist and the patient: the picture's text panel,
// from the summary, in the configured language. Internal to the library.
#include <string>
#include <vector>

#include "walkmate/core/status.hpp"
#include "walkmate/session/session_config.hpp"
#include "walkmate/session/session_report.hpp"
#include "walkmate/session/session_summary.hpp"

namespace walkmate::session {

struct StoryLine {
  enum Kind { title, heading, text };
  Kind kind = text;
  std::string words;
  bool indent = false;
};

/// The lines, in reading order: title, date, patient and profile, mode, then the walk, the
/// steering, the robot's own stops and faults, the knee's heat and the closest approach.
std::vector<StoryLine> session_story(const SessionSummary& s, const SessionConfig& config, const std::string& title,
                                     const SessionTruth* truth);

/// Why the robot stopped, to follow "because" ("it would otherwise have touched something").
std::string story_reason(const std::string& language, Status status);

}  // namespace walkmate::session
