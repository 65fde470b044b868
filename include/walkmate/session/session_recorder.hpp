#pragma once
// Records a walking session cycle by cycle (running aggregates, fixed-capacity path and episode
// buffers: record() is real-time) and, afterwards, gives the therapist's summary as a struct,
// a JSON file (units in the key names) and an SVG picture (the map, the path coloured by R_c,
// takeovers and stops marked, the headline numbers).
#include <memory>
#include <string>

#include "walkmate/control/step_io.hpp"
#include "walkmate/intent/intent_estimator.hpp"
#include "walkmate/map/occupancy_grid.hpp"
#include "walkmate/session/session_config.hpp"
#include "walkmate/session/session_report.hpp"
#include "walkmate/session/session_summary.hpp"

namespace walkmate::session {

class SessionRecorder {
 public:
  SessionRecorder();
  ~SessionRecorder();
  SessionRecorder(SessionRecorder&&) noexcept;
  SessionRecorder& operator=(SessionRecorder&&) noexcept;

  /// Checks the configuration (InputError naming "session.<key>"), preallocates every buffer,
  /// keeps a copy of map for the picture (nullptr: no map drawn) and starts an empty session.
  /// May allocate.
  void configure(const SessionConfig& config, const OccupancyGrid* map = nullptr);
  bool configured() const noexcept;
  const SessionConfig& config() const;
  /// Starts a new, empty session with the same configuration, map and info. Never allocates.
  void reset() noexcept;
  /// Who walks, the date, the mode and the knee's limit (SessionInfo). Before or after the
  /// session, outside the control loop (it allocates); kept across reset().
  void set_info(const SessionInfo& info);

  /// One control cycle: what the controller was given and what it answered. Cycles must come
  /// in time order (a cycle whose time does not increase is ignored). Never allocates or
  /// throws; does nothing before configure().
  void record(const StepInput& in, const StepOutput& out) noexcept;
  /// The same, plus the intent estimator's output (thermal state, knee temperature, the
  /// ask-less-load flag) when the caller has it; nullptr is the same as the overload above.
  void record(const StepInput& in, const StepOutput& out, const intent::IntentOutput* intent) noexcept;

  /// The session so far (it may be called during the session; it allocates).
  SessionSummary summary() const;
  /// summary() as JSON, written atomically. Throws InputError naming the file on I/O failure.
  /// truth: a simulator's ground truth, shown next to the robot's estimates (optional).
  void write_json(const std::string& path, const SessionTruth* truth = nullptr) const;
  /// The picture, written atomically. Throws InputError naming the file on I/O failure.
  void write_svg(const std::string& path, const std::string& title = "", const SessionTruth* truth = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace walkmate::session
