// The sentences of the session summary. Every word comes from the strings table; numbers are
// rounded to what a person reads (0.1 m, whole seconds, whole percent).
#include "session/session_story.hpp"

#include <algorithm>
#include <cmath>

#include "session/strings.hpp"

namespace walkmate::session {

namespace {

std::string pct(double share) {
  return std::to_string(std::lround(100.0 * std::clamp(std::isfinite(share) ? share : 0.0, 0.0, 1.0)));
}

const StatusTime* find_status(const SessionSummary& s, Status st) {
  for (const StatusTime& t : s.statuses) {
    if (t.code == static_cast<int>(st)) return &t;
  }
  return nullptr;
}

// "2026-12-19T09:30:00Z" -> "2026-12-19 09:30 UTC"; anything else as given.
std::string readable_date(const std::string& iso) {
  if (iso.size() == 20 && iso[10] == 'T' && iso[19] == 'Z') return iso.substr(0, 10) + " " + iso.substr(11, 5) + " UTC";
  return iso;
}

class Story {
 public:
  Story(const SessionSummary& s, const SessionConfig& c, const SessionTruth* truth)
      : s_(s), lang_(c.language), truth_(truth) {}

  std::vector<StoryLine> tell(const std::string& title) {
    add(StoryLine::title, text::phrase(lang_, "title"));
    if (!title.empty()) add(StoryLine::text, title);
    add(StoryLine::text, s_.info.date.empty() ? text::phrase(lang_, "date.unknown")
                                              : say("date", {{"date", readable_date(s_.info.date)}}));
    const std::string none = text::phrase(lang_, "not_given");
    add(StoryLine::text, say("patient", {{"patient", s_.info.patient_id.empty() ? none : s_.info.patient_id}}));
    add(StoryLine::text, say("profile", {{"profile", s_.info.profile_id.empty() ? none : s_.info.profile_id}}));
    add(StoryLine::text, text::phrase(lang_, ("mode." + std::string(to_string(s_.info.mode))).c_str()));
    walk();
    steering();
    stops();
    knee();
    distance();
    return lines_;
  }

 private:
  bool follow() const { return s_.info.mode == ControlMode::follow; }
  std::string say(const char* key, std::initializer_list<std::pair<const char*, std::string>> v = {}) const {
    return text::say(lang_, key, v);
  }
  std::string dur(double t) const { return text::duration(lang_, t); }
  std::string num(double v, int d) const { return text::number(lang_, v, d); }
  void add(StoryLine::Kind k, std::string words, bool indent = false) {
    lines_.push_back(StoryLine{k, std::move(words), indent});
  }

  void walk() {
    add(StoryLine::heading, text::phrase(lang_, "section.walk"));
    if (s_.distance_m < 0.05) {
      add(StoryLine::text, say("walk.none", {{"session", dur(s_.session_time_s)}}));
    } else {
      add(StoryLine::text, say("walk", {{"distance", num(s_.distance_m, 1)},
                                        {"walking", dur(s_.walking_time_s)},
                                        {"session", dur(s_.session_time_s)},
                                        {"speed", num(s_.mean_walking_speed_mps, 2)}}));
    }
    const char* variant = follow() ? "follow" : "";
    if (s_.stops == 0) {
      add(StoryLine::text, text::phrase(lang_, "stops.none", variant));
    } else {
      const std::string key = follow() ? text::counted("stops.follow", s_.stops) : text::counted("stops", s_.stops);
      add(StoryLine::text, say(key.c_str(), {{"count", std::to_string(s_.stops)},
                                                                          {"total", dur(s_.stopped_time_s)},
                                                                          {"longest", dur(s_.longest_stop_s)}}));
    }
    if (follow()) {
      add(StoryLine::text,
          say("follow.tracked", {{"percent", pct(s_.session_time_s > 0 ? s_.person_tracked_s / s_.session_time_s : 0)}}));
    } else if (s_.pushes == 0) {
      add(StoryLine::text, text::phrase(lang_, "pushes.none"));
    } else {
      add(StoryLine::text, say(text::counted("pushes", s_.pushes).c_str(), {{"count", std::to_string(s_.pushes)},
                                                                            {"force", num(s_.mean_push_force_n, 0)},
                                                                            {"p90", num(s_.push_force_p90_n, 0)},
                                                                            {"max", num(s_.max_push_force_n, 0)}}));
    }
    if (s_.ask_less_load_s > 0.5) add(StoryLine::text, say("less_load", {{"time", dur(s_.ask_less_load_s)}}));
  }

  void steering() {
    add(StoryLine::heading, text::phrase(lang_, "section.steering"));
    if (s_.takeovers == 0) {
      add(StoryLine::text, text::phrase(lang_, "steer.none"));
    } else {
      const std::string base = follow() ? "steer.follow" : "steer";
      const double share = s_.session_time_s > 0 ? s_.takeover_time_s / s_.session_time_s : 0.0;
      add(StoryLine::text, say(text::counted(base.c_str(), s_.takeovers).c_str(),
                               {{"count", std::to_string(s_.takeovers)},
                                {"time", dur(s_.takeover_time_s)},
                                {"percent", pct(share)}}));
      const std::string strongest = pct(1.0 - s_.min_takeover_compliance);
      const char* variant = follow() ? "follow" : "";
      if (s_.strong_steering_time_s > 0.0) {
        add(StoryLine::text, text::fill(text::phrase(lang_, "steer.strong", variant),
                                        {{"time", dur(s_.strong_steering_time_s)}, {"percent", strongest}}));
      } else {
        add(StoryLine::text, text::fill(text::phrase(lang_, "steer.gentle", variant), {{"percent", strongest}}));
      }
    }
  }

  void stops() {
    add(StoryLine::heading, text::phrase(lang_, "section.stops"));
    if (s_.safety_stops.empty()) add(StoryLine::text, text::phrase(lang_, "safety.none"));
    for (const StatusTime& st : s_.safety_stops) {
      add(StoryLine::text, say(text::counted("safety", st.episodes).c_str(),
                               {{"count", std::to_string(st.episodes)},
                                {"reason", story_reason(lang_, static_cast<Status>(st.code))},
                                {"time", dur(st.seconds)}}));
    }
    std::vector<const StatusEpisode*> faults;
    for (const StatusEpisode& e : s_.status_episodes) {
      if (stage_of(e.status) != 2) faults.push_back(&e);
    }
    std::size_t fault_count = 0;
    for (const StatusTime& st : s_.fault_stops) fault_count += static_cast<std::size_t>(st.episodes);
    if (fault_count == 0) {
      add(StoryLine::text, text::phrase(lang_, "fault.none"));
    } else {
      add(StoryLine::text, text::phrase(lang_, "fault.heading"));
      constexpr std::size_t kShown = 6;  // the rest are in the JSON file
      for (std::size_t i = 0; i < std::min(kShown, faults.size()); ++i) {
        add(StoryLine::text,
            say("fault.episode", {{"clock", text::clock(faults[i]->start_s)},
                                  {"time", dur(faults[i]->duration_s)},
                                  {"reason", story_reason(lang_, faults[i]->status)}}),
            true);
      }
      const std::size_t shown = std::min(kShown, faults.size());
      if (fault_count > shown) add(StoryLine::text, say("fault.more", {{"count", std::to_string(fault_count - shown)}}), true);
    }
    if (const StatusTime* t = find_status(s_, Status::limited); t && t->seconds >= 0.5) {
      add(StoryLine::text, say("status.limited", {{"time", dur(t->seconds)}}));
    }
    if (const StatusTime* t = find_status(s_, Status::waiting_for_person); t && follow()) {
      add(StoryLine::text, say(text::counted("status.waiting", t->episodes).c_str(), {{"count", std::to_string(t->episodes)}, {"time", dur(t->seconds)}}));
    }
    if (const StatusTime* t = find_status(s_, Status::searching_person)) {
      add(StoryLine::text, say(text::counted("status.searching", t->episodes).c_str(), {{"count", std::to_string(t->episodes)}, {"time", dur(t->seconds)}}));
    }
    if (const StatusTime* t = find_status(s_, Status::locked)) {
      add(StoryLine::text, say("status.locked", {{"time", dur(t->seconds)}}));
    }
  }

  void knee() {
    add(StoryLine::heading, text::phrase(lang_, "section.knee"));
    if (!s_.knee_temperature_known) {
      add(StoryLine::text, text::phrase(lang_, "knee.unknown"));
      return;
    }
    const double limit = s_.info.knee_temperature_limit_c;
    const std::string max = num(s_.max_knee_temperature_c, 1), clock = text::clock(s_.max_knee_temperature_t_s);
    if (!std::isfinite(limit)) {
      add(StoryLine::text, say("knee.nolimit", {{"max", max}, {"clock", clock}}));
    } else if (s_.max_knee_temperature_c >= limit) {
      add(StoryLine::text, say("knee.reached", {{"max", max}, {"clock", clock}, {"limit", num(limit, 0)}}));
    } else {
      add(StoryLine::text, say("knee.limit", {{"max", max},
                                              {"clock", clock},
                                              {"limit", num(limit, 0)},
                                              {"margin", num(limit - s_.max_knee_temperature_c, 1)}}));
    }
  }

  void distance() {
    add(StoryLine::heading, text::phrase(lang_, "section.distance"));
    if (s_.clearance_known) {
      add(StoryLine::text, say("closest.estimate", {{"distance", num(s_.min_clearance_m, 2)},
                                                    {"clock", text::clock(s_.min_clearance_t_s)}}));
    } else {
      add(StoryLine::text, text::phrase(lang_, "closest.unknown"));
    }
    if (truth_ && std::isfinite(truth_->min_clearance_m)) {
      add(StoryLine::text, say("closest.truth", {{"distance", num(truth_->min_clearance_m, 2)}}));
    }
  }

  const SessionSummary& s_;
  const std::string& lang_;
  const SessionTruth* truth_;
  std::vector<StoryLine> lines_;
};

}  // namespace

std::vector<StoryLine> session_story(const SessionSummary& s, const SessionConfig& config, const std::string& title,
                                     const SessionTruth* truth) {
  return Story(s, config, truth).tell(title);
}

std::string story_reason(const std::string& language, Status status) {
  const std::string key = "reason." + std::to_string(static_cast<int>(status));
  std::string r = text::phrase(language, key.c_str());
  if (r == key) r = text::say(language, "reason.unknown", {{"code", std::to_string(static_cast<int>(status))}});
  return r;
}

}  // namespace walkmate::session
