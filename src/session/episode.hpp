#pragma once
// An on/off episode over time with a merge gap: a condition that drops out for less than the
// gap continues the same episode, so a flickering detector gives one episode, not many.
namespace walkmate::session {

class Episode {
 public:
  enum class Edge { none, started, ended };

  void set_gap(double gap_s) noexcept { gap_ = gap_s; }
  void reset() noexcept {
    open_ = false;
    start_ = last_end_ = 0.0;
  }

  /// The cycle covering (t0, t1] with the condition on or off. On `ended`, start() and
  /// duration() describe the episode that just closed.
  Edge update(bool active, double t0, double t1) noexcept {
    if (active) {
      if (!open_) {
        open_ = true;
        start_ = t0;
        last_end_ = t1;
        return Edge::started;
      }
      last_end_ = t1;
      return Edge::none;
    }
    if (open_ && t1 - last_end_ >= gap_) {
      open_ = false;
      return Edge::ended;
    }
    return Edge::none;
  }
  /// Closes an open episode at the end of the session; true when one was open.
  bool close() noexcept {
    const bool was = open_;
    open_ = false;
    return was;
  }
  bool open() const noexcept { return open_; }
  double start() const noexcept { return start_; }
  /// From the start to the end of the last active cycle (the merge gap's tail excluded).
  double duration() const noexcept { return last_end_ - start_; }

 private:
  double gap_ = 0.0;
  bool open_ = false;
  double start_ = 0.0, last_end_ = 0.0;
};

}  // namespace walkmate::session
