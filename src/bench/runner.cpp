#include "walkmate/bench/runner.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "bench/session_truth.hpp"
#include "walkmate/bench/svg.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/session/recording_controller.hpp"
#include "walkmate/sim/simulation.hpp"

namespace walkmate::bench {

namespace {

std::string file_stem(const std::string& f) { return std::filesystem::path(f).stem().string(); }

std::string picture_name(const std::string& scenario_name, const std::string& controller, bool several,
                         std::optional<std::uint64_t> seed) {
  std::string n = scenario_name;
  if (several) n += "__" + controller;
  if (seed) n += "__seed" + std::to_string(*seed);
  for (char& c : n) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
  }
  return n + ".svg";
}

ScenarioResult error_row(const std::string& file, const std::string& message) {
  ScenarioResult r;
  r.file = file;
  r.name = file_stem(file);
  r.error = message;
  return r;
}

ScenarioResult run_with(const Scenario& s, const sim::Simulation& simulation, const std::string& controller_name,
                        const std::string& picture_path, std::string* picture_file) {
  ScenarioResult r;
  r.file = s.file;
  r.name = s.name;
  r.controller = controller_name;
  r.mode = to_string(s.mode);
  r.profile = to_string(s.user.profile);
  r.seed = s.seed;
  r.has_expect = s.expect.success || s.expect.collisions || s.expect.min_clearance_m || s.expect.min_agreement ||
                 s.expect.max_time_s;
  const auto w0 = std::chrono::steady_clock::now();
  try {
    const ControllerSetup setup{s, simulation.prior_map(), simulation.config().layout};
    std::unique_ptr<Controller> c = make_controller(controller_name, setup);
    // The therapist's session summary sees every cycle the controller sees.
    session::SessionRecorder recorder;
    if (!picture_path.empty()) recorder.configure(session::SessionConfig{}, &simulation.prior_map());
    recorder.set_info(session_info(s));
    session::RecordingController recorded(*c, recorder);
    const sim::RunLog log = simulation.run(recorded);  // each run starts from the loaded world
    RunMetrics m = compute_metrics(s, log, simulation.config());
    r.expect_failures = check_expect(s, m);
    if (!picture_path.empty()) {
      write_run_svg(picture_path, simulation, log, m, s.name + " (" + controller_name + ")");
      // <picture>.svg -> <picture>.session.json and <picture>.session.svg, next to it.
      const std::string stem = picture_path.substr(0, picture_path.size() - 4);
      const session::SessionTruth truth = session_truth(simulation, log, m);
      recorder.write_json(stem + ".session.json", &truth);
      recorder.write_svg(stem + ".session.svg", s.name + " (" + controller_name + ")", &truth);
      if (picture_file) r.picture = *picture_file;
    }
    r.metrics = std::move(m);
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return r;
}

std::vector<ScenarioResult> run_file(const std::string& file, const RunOptions& options) {
  std::vector<ScenarioResult> rows;
  Scenario s;
  std::unique_ptr<sim::Simulation> simulation;
  try {
    s = load_scenario(file);
    simulation = std::make_unique<sim::Simulation>(s);
  } catch (const std::exception& e) {
    rows.push_back(error_row(file, e.what()));
    return rows;
  }
  std::vector<std::string> controllers = options.controllers;
  if (controllers.empty()) controllers.push_back(default_controller(s));
  const std::uint64_t first_seed = s.seed;
  const int seeds = std::max(1, options.seeds);
  for (int k = 0; k < seeds; ++k) {
    s.seed = first_seed + static_cast<std::uint64_t>(k);
    simulation->reseed(s.seed);
    for (const std::string& c : controllers) {
      std::string picture, path;
      if (options.pictures && !options.out_dir.empty()) {
        picture = picture_name(s.name, c, controllers.size() > 1, seeds > 1 ? std::optional<std::uint64_t>(s.seed) : std::nullopt);
        path = (std::filesystem::path(options.out_dir) / picture).string();
      }
      rows.push_back(run_with(s, *simulation, c, path, &picture));
    }
  }
  return rows;
}

}  // namespace

ScenarioResult run_one(const Scenario& s, const std::string& controller) {
  try {
    const sim::Simulation simulation(s);
    return run_with(s, simulation, controller, "", nullptr);
  } catch (const std::exception& e) {
    ScenarioResult r = error_row(s.file, e.what());
    r.name = s.name;
    r.controller = controller;
    return r;
  }
}

std::vector<ScenarioResult> run_scenarios(const std::vector<std::string>& files, const RunOptions& options) {
  if (!options.out_dir.empty()) std::filesystem::create_directories(options.out_dir);
  std::vector<std::vector<ScenarioResult>> per_file(files.size());
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex mutex;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= files.size()) return;
      std::vector<ScenarioResult> rows;
      try {
        rows = run_file(files[i], options);
      } catch (const std::exception& e) {  // never let one file take the run down
        rows.push_back(error_row(files[i], e.what()));
      }
      const std::lock_guard<std::mutex> lock(mutex);
      per_file[i] = std::move(rows);
      ++done;
      if (options.on_file_done) options.on_file_done(done, files.size(), per_file[i]);
    }
  };
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(std::max<std::size_t>(files.size(), 1))));
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  std::vector<ScenarioResult> rows;
  for (auto& v : per_file) {
    for (auto& r : v) rows.push_back(std::move(r));
  }
  return rows;
}

int exit_status(const std::vector<ScenarioResult>& rows) {
  bool missed = false;
  for (const ScenarioResult& r : rows) {
    if (r.error) return 2;
    if (!r.expect_failures.empty()) missed = true;
  }
  return missed ? 1 : 0;
}

}  // namespace walkmate::bench
