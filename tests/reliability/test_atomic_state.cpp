// Personal state files survive a crash at any moment: a child process (fork) saves a new state
// over and over, each with the next `sessions` number, and reports each completed save through
// a pipe; the parent kills it with SIGKILL at a random moment, hundreds of times. After every
// kill the file on disk must parse (checksum, ranges) and hold either the last save the child
// reported complete or the one it was writing when it died: never a torn or empty file, never
// an older state.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <random>
#include <thread>

#include "walkmate/intent/personal_state.hpp"

using walkmate::intent::PersonalState;
namespace fs = std::filesystem;

namespace {

PersonalState state_with(long long sessions) {
  PersonalState s;
  s.person = "crash_test";
  s.sessions = sessions;
  s.pushing_seconds = 0.5 * static_cast<double>(sessions);
  s.threshold = 4.0 + 1e-3 * static_cast<double>(sessions % 1000);
  return s;
}

// The child: saves sessions = from, from + 1, ... until killed, writing each completed number
// to the pipe. Never returns.
[[noreturn]] void keep_saving(const std::string& path, long long from, int pipe_out) {
  for (long long n = from;; ++n) {
    try {
      walkmate::intent::save_personal_state(path, state_with(n));
    } catch (...) {
      _exit(3);
    }
    if (write(pipe_out, &n, sizeof n) != static_cast<ssize_t>(sizeof n)) _exit(4);
  }
}

}  // namespace

TEST(AtomicPersonalState, SigkillDuringSavesNeverLeavesATornFile) {
  const fs::path dir = fs::temp_directory_path() / ("walkmate_atomic_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "person.yaml").string();
  walkmate::intent::save_personal_state(path, state_with(0));

  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> delay_us(0, 25000);
  long long good = 0;  // what the file held after the last kill
  int kills = 0, advanced = 0, in_flight = 0;
  constexpr int kKills = 300;  // (a save with its fsyncs takes a few ms here: kills land before, during and after)
  for (int i = 0; i < kKills; ++i) {
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      close(fds[0]);
      keep_saving(path, good + 1, fds[1]);
    }
    close(fds[1]);
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
    ASSERT_EQ(kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the child ended on its own: " << status;
    ++kills;
    long long confirmed = good, n = 0;
    while (read(fds[0], &n, sizeof n) == static_cast<ssize_t>(sizeof n)) confirmed = n;
    close(fds[0]);

    const auto load = walkmate::intent::load_personal_state(path);
    ASSERT_TRUE(load.state) << "after kill " << i << ": " << load.error;
    const long long on_disk = load.state->sessions;
    // The last completed save, or the next one if the kill fell between its rename and the report.
    EXPECT_TRUE(on_disk == confirmed || on_disk == confirmed + 1)
        << "after kill " << i << ": file holds " << on_disk << ", last confirmed save " << confirmed;
    EXPECT_DOUBLE_EQ(load.state->pushing_seconds, state_with(on_disk).pushing_seconds);
    EXPECT_DOUBLE_EQ(load.state->threshold, state_with(on_disk).threshold);
    if (on_disk > good) ++advanced;
    if (on_disk == confirmed + 1) ++in_flight;
    good = on_disk;
  }
  std::cout << kills << " SIGKILLs: every file parsed; " << advanced << " kills after at least one new save, "
            << in_flight << " with the save in flight already on disk; last sessions = " << good << "\n";
  EXPECT_GT(advanced, kKills / 10) << "the kills should land after saves, not only before the first";
  fs::remove_all(dir);
}
