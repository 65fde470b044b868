#include "walkmate/session/session_recorder.hpp"

#include <ctime>
#include <optional>

#include "core/atomic_file.hpp"
#include "session/session_state.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/session/session_report.hpp"

namespace walkmate::session {

struct SessionRecorder::Impl {
  SessionState state;
  std::optional<OccupancyGrid> map;  // only for the picture
  SessionInfo info;
  std::time_t first_cycle = 0;  // wall clock of the session's first cycle (0: none yet)
  bool configured = false;
};

namespace {
std::string iso_date(std::time_t t) {
  std::tm utc{};
  gmtime_r(&t, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}
}  // namespace

SessionRecorder::SessionRecorder() : impl_(std::make_unique<Impl>()) {}
SessionRecorder::~SessionRecorder() = default;
SessionRecorder::SessionRecorder(SessionRecorder&&) noexcept = default;
SessionRecorder& SessionRecorder::operator=(SessionRecorder&&) noexcept = default;

void SessionRecorder::configure(const SessionConfig& config, const OccupancyGrid* map) {
  const std::string problem = config.check();
  if (!problem.empty()) throw InputError("<session config>", "session", "", problem);
  if (!impl_) impl_ = std::make_unique<Impl>();
  impl_->state.configure(config);
  impl_->map.reset();
  if (map && !map->empty()) impl_->map = *map;
  impl_->configured = true;
}

bool SessionRecorder::configured() const noexcept {
  return impl_ && impl_->configured;
}

const SessionConfig& SessionRecorder::config() const {
  static const SessionConfig kDefaults;  // a moved-from recorder still answers
  return impl_ ? impl_->state.config : kDefaults;
}

void SessionRecorder::reset() noexcept {
  if (!impl_) return;
  impl_->state.reset();
  impl_->first_cycle = 0;
}

void SessionRecorder::set_info(const SessionInfo& info) {
  if (!impl_) impl_ = std::make_unique<Impl>();
  impl_->info = info;
}

void SessionRecorder::record(const StepInput& in, const StepOutput& out) noexcept {
  record(in, out, nullptr);
}

void SessionRecorder::record(const StepInput& in, const StepOutput& out, const intent::IntentOutput* intent) noexcept {
  if (!configured()) return;
  if (impl_->first_cycle == 0) impl_->first_cycle = std::time(nullptr);
  impl_->state.record(in, out, intent);
}

SessionSummary SessionRecorder::summary() const {
  if (!configured()) return SessionSummary{};
  SessionState closed = impl_->state;  // the live session keeps its open episodes
  closed.finish();
  SessionSummary s = closed.to_summary();
  s.info = impl_->info;
  if (s.info.date.empty() && impl_->first_cycle != 0) s.info.date = iso_date(impl_->first_cycle);
  return s;
}

void SessionRecorder::write_json(const std::string& path, const SessionTruth* truth) const {
  core::write_file_atomically(path, session_json_text(summary(), config(), truth));
}

void SessionRecorder::write_svg(const std::string& path, const std::string& title, const SessionTruth* truth) const {
  const OccupancyGrid* map = configured() && impl_->map ? &*impl_->map : nullptr;
  core::write_file_atomically(path, session_svg_text(summary(), config(), map, title, truth));
}

}  // namespace walkmate::session
