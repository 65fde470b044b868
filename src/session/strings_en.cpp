// English, the default language of the session summary. Another language copies this table
// into strings_<code>.cpp with the same keys (a missing key falls back to English) and adds one
// line to kLanguages in strings.cpp. Placeholders in braces are filled by the summary.
#include "session/strings.hpp"

namespace walkmate::session::text {

namespace {
const Entry kEntries[] = {
    {"decimal_separator", "."},
    {"duration.s", "{s} s"},
    {"duration.under_1s", "less than 1 s"},
    {"duration.min_s", "{min} min {s} s"},
    {"duration.h_min", "{h} h {min} min"},
    {"not_given", "not given"},

    // --- header -----------------------------------------------------------------------------
    {"title", "Walking session"},
    {"date", "Date: {date}"},
    {"date.unknown", "Date: not recorded"},
    {"patient", "Patient: {patient}"},
    {"profile", "Profile: {profile}"},
    {"mode.assisted", "The person pushed the robot; it helped steer around obstacles."},
    {"mode.non_assisted", "The person pushed the robot; it did not help steer (no assistance)."},
    {"mode.follow", "Follow mode: the robot walked beside the person; nobody pushes it."},

    // --- the walk ---------------------------------------------------------------------------
    {"section.walk", "The walk"},
    {"walk", "Walked {distance} m in {walking} (the session lasted {session}), at {speed} m/s on average."},
    {"walk.none", "The person did not walk in this session ({session})."},
    {"stops.one", "Stood still once after walking ({total})."},
    {"stops.many", "Stood still {count} times after walking ({total} in all, the longest {longest})."},
    {"stops.none", "Did not stand still on the way."},
    {"stops.follow.one", "The robot stood still once after walking ({total})."},
    {"stops.follow.many", "The robot stood still {count} times after walking ({total} in all, the longest {longest})."},
    {"stops.follow.none", "The robot did not stand still on the way."},
    {"pushes.one", "Pushed the robot once, with {force} N on average (at most {max} N)."},
    {"pushes.many", "Pushed the robot {count} times, with {force} N on average (firm pushes {p90} N, at most {max} N)."},
    {"pushes.none", "Nobody pushed the robot."},
    {"follow.tracked", "The robot kept track of the person {percent} % of the time."},
    {"less_load", "The robot asked the person to lean on it less for {time}."},

    // --- steering ---------------------------------------------------------------------------
    {"section.steering", "How much the robot steered"},
    {"steer.one", "The robot helped steer once, for {time} ({percent} % of the session)."},
    {"steer.many", "The robot helped steer {count} times, {time} in all ({percent} % of the session)."},
    {"steer.follow.one", "The robot changed its course around an obstacle once, for {time}."},
    {"steer.follow.many", "The robot changed its course around obstacles {count} times, {time} in all."},
    {"steer.none", "The robot never had to steer: the person was in control all the time."},
    {"steer.strong", "It steered strongly (more than the person) for {time}; at its strongest it did {percent} % of the steering."},
    {"steer.gentle", "It always steered gently: at its strongest it did {percent} % of the steering."},
    {"steer.strong.follow", "It changed course strongly for {time}."},
    {"steer.gentle.follow", "It always changed course gently."},

    // --- stops by the robot -----------------------------------------------------------------
    {"section.stops", "When the robot stopped by itself"},
    {"safety.one", "The robot stopped once because {reason} ({time})."},
    {"safety.many", "The robot stopped {count} times because {reason} ({time} in all)."},
    {"safety.none", "The robot never had to stop for safety."},
    {"fault.heading", "Stops for a fault of the robot's sensors or software:"},
    {"fault.episode", "At {clock} it stopped for {time} because {reason}."},
    {"fault.more", "... and {count} more (listed in the session file)."},
    {"fault.none", "No fault of the robot's sensors or software."},
    {"status.limited", "It slowed down to protect its joints from heat or to keep to the speed limit for {time}."},
    {"status.waiting.one", "It waited for the person once ({time})."},
    {"status.waiting.many", "It waited for the person {count} times ({time} in all)."},
    {"status.searching.one", "It lost sight of the person once and looked for them ({time})."},
    {"status.searching.many", "It lost sight of the person {count} times and looked for them ({time} in all)."},
    {"status.locked", "The therapist locked its motion for {time}."},

    // Why the robot stopped, to follow "because".
    {"reason.-101", "its wheel sensors stopped sending fresh readings"},
    {"reason.-102", "a laser scanner stopped sending fresh readings"},
    {"reason.-103", "a distance sensor (sonar) stopped sending fresh readings"},
    {"reason.-104", "its joint sensors stopped sending fresh readings"},
    {"reason.-105", "its touch sensors and bumpers stopped sending fresh readings"},
    {"reason.-106", "the person tracker stopped sending fresh readings"},
    {"reason.-111", "its wheel sensors sent readings that were not valid"},
    {"reason.-112", "a laser scanner sent readings that were not valid"},
    {"reason.-113", "a distance sensor (sonar) sent readings that were not valid"},
    {"reason.-114", "a joint sensor sent a reading outside what is possible"},
    {"reason.-115", "its clock was not valid"},
    {"reason.-116", "a joint sensor kept repeating exactly the same reading (it may be stuck)"},
    {"reason.-201", "its bumper was pressed (it waits for the therapist to release it)"},
    {"reason.-202", "something was too close in its way"},
    {"reason.-203", "a leg joint reached its temperature limit and had to cool down"},
    {"reason.-204", "it would otherwise have touched something"},
    {"reason.-205", "something that is not on its map stood in its way"},
    {"reason.-206", "driving with its back first, where it cannot see, its back sensor heard something close behind it"},
    {"reason.-207", "in follow mode, people were too close on every side and it moved as far out of their way as it could"},
    {"reason.-301", "it had neither a map nor sensor readings"},
    {"reason.-302", "it was outside the area its map covers"},
    {"reason.-401", "it found no way to the goal"},
    {"reason.-402", "the goal was inside an obstacle"},
    {"reason.-501", "it could not work out a safe movement"},
    {"reason.-601", "it was not set up yet"},
    {"reason.unknown", "of a fault it does not know (code {code})"},

    // --- heat and distance ------------------------------------------------------------------
    {"section.knee", "Knee temperature"},
    {"knee.limit", "Highest {max} °C (at {clock}); the robot stops at {limit} °C, {margin} °C higher."},
    {"knee.reached", "Highest {max} °C (at {clock}): it reached the limit of {limit} °C."},
    {"knee.nolimit", "Highest {max} °C (at {clock})."},
    {"knee.unknown", "The knee's temperature was not measured."},
    {"section.distance", "Closest to an obstacle"},
    {"closest.estimate", "{distance} m at {clock}: the robot's own estimate."},
    {"closest.truth", "{distance} m: the simulator's true measurement."},
    {"closest.unknown", "The robot did not measure its distance to obstacles."},

    // --- picture ----------------------------------------------------------------------------
    {"legend", "On the picture"},
    {"legend.person_steers", "the person steered"},
    {"legend.robot_steers", "the robot steered"},
    {"legend.takeover", "the robot helped steer (numbered)"},
    {"legend.person_steers.follow", "it went where the person led"},
    {"legend.robot_steers.follow", "it kept off obstacles"},
    {"legend.takeover.follow", "it changed course around an obstacle (numbered)"},
    {"legend.cause.follow", "what it changed course for or stopped for"},
    {"legend.still.follow", "the robot stood still"},
    {"legend.cause", "what it steered round or stopped for"},
    {"legend.near", "obstacles and people it sensed within {distance} m"},
    {"legend.still", "the person stood still"},
    {"legend.safety", "the robot stopped for safety"},
    {"legend.fault", "the robot stopped for a fault"},
    {"legend.closest", "closest to an obstacle (robot's estimate)"},
    {"legend.followed", "the person it followed (robot's estimate)"},
    {"legend.truth_obstacle", "obstacles not on its map, where they really were (simulator)"},
    {"legend.truth_people", "people and moving things, where they really went (simulator)"},
    {"legend.map", "walls and furniture on the robot's map"},
    {"start", "start"},
    {"end", "end"},
    {"scale", "1 m"},
    {"tip.takeover", "{number}: at {clock} the robot helped steer for {time}, at most {percent} % of the steering"},
    {"tip.takeover.follow", "{number}: at {clock} the robot changed course around an obstacle for {time}"},
    {"tip.still", "stood still for {time} at {clock}"},
    {"tip.stop", "at {clock} the robot stopped for {time} because {reason}"},
};
}  // namespace

extern const Language kEnglish;
const Language kEnglish{"en", kEntries, sizeof kEntries / sizeof kEntries[0]};

}  // namespace walkmate::session::text
