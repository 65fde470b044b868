#include "walkmate/session/session_recorder.hpp"

#include <optional>

#include "core/atomic_file.hpp"
#include "session/session_state.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/session/session_report.hpp"

namespace walkmate::session {

struct SessionRecorder::Impl {
  SessionState state;
  std::optional<OccupancyGrid> map;  // only for the picture
  bool configured = false;
};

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
  if (impl_) impl_->state.reset();
}

void SessionRecorder::record(const StepInput& in, const StepOutput& out) noexcept {
  record(in, out, nullptr);
}

void SessionRecorder::record(const StepInput& in, const StepOutput& out, const intent::IntentOutput* intent) noexcept {
  if (!configured()) return;
  impl_->state.record(in, out, intent);
}

SessionSummary SessionRecorder::summary() const {
  if (!configured()) return SessionSummary{};
  SessionState closed = impl_->state;  // the live session keeps its open episodes
  closed.finish();
  return closed.to_summary();
}

void SessionRecorder::write_json(const std::string& path) const {
  const SessionConfig c = configured() ? impl_->state.config : SessionConfig{};
  core::write_file_atomically(path, session_json_text(summary(), c));
}

void SessionRecorder::write_svg(const std::string& path, const std::string& title) const {
  const OccupancyGrid* map = configured() && impl_->map ? &*impl_->map : nullptr;
  core::write_file_atomically(path, session_svg_text(summary(), map, title));
}

}  // namespace walkmate::session
