#include "walkmate/bench/runner.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "bench/session_truth.hpp"
#include "walkmate/bench/cycles_csv.hpp"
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

// What the exception being handled says (inside a catch block).
std::string current_exception_text(const std::string& file) {
  try {
    throw;
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return file + ": failed with an exception that is not a std::exception";
  }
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
  r.kind = s.kind;
  r.map = file_stem(s.map);
  r.contact = to_string(s.user.contact);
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
      write_cycles_csv(stem + ".cycles.csv", log);  // the report's plots and a spreadsheet's input
      if (picture_file) r.picture = *picture_file;
    }
    r.metrics = std::move(m);
  } catch (...) {
    r.error = current_exception_text(s.file);
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return r;
}

// Counts finished runs and reports them (under the caller's lock).
class ProgressCounter {
 public:
  ProgressCounter(std::size_t total, const RunOptions& options) : options_(options), start_(std::chrono::steady_clock::now()) {
    progress_.total = total;
  }
  void add(const ScenarioResult& r, std::size_t runs = 1) {
    progress_.done += runs;
    if (r.error) ++progress_.errors;
    if (r.metrics && r.metrics->success) ++progress_.successes;
    if (r.metrics && r.metrics->collisions > 0) ++progress_.with_collisions;
    report();
  }
  void report() {
    progress_.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (options_.on_progress) options_.on_progress(progress_);
  }

 private:
  const RunOptions& options_;
  std::chrono::steady_clock::time_point start_;
  Progress progress_;
};

int seed_count(const RunOptions& options) { return std::max(1, options.seeds); }
std::size_t controller_count(const RunOptions& options) { return std::max<std::size_t>(1, options.controllers.size()); }

// The seed offsets of file `index` that belong to the run's shard.
std::vector<int> owned_seeds(std::size_t index, const RunOptions& options) {
  std::vector<int> owned;
  const int seeds = seed_count(options);
  for (int k = 0; k < seeds; ++k) {
    if (in_shard(index * static_cast<std::size_t>(seeds) + static_cast<std::size_t>(k), options.shard)) owned.push_back(k);
  }
  return owned;
}

// Runs the shard's seeds of file `index`; `finished` is called (by the caller's rules, under
// its lock) with each row and the number of planned runs it stands for.
void run_file(std::size_t index, const std::string& file, const RunOptions& options,
              const std::function<void(ScenarioResult, std::size_t, bool)>& finished) {
  const std::vector<int> owned = owned_seeds(index, options);
  if (owned.empty()) return;
  const std::size_t first_pair = index * static_cast<std::size_t>(seed_count(options));
  Scenario s;
  std::unique_ptr<sim::Simulation> simulation;
  try {
    s = load_scenario(file);
    simulation = std::make_unique<sim::Simulation>(s);
  } catch (...) {
    // One error row per file, as in a single run: the shard that owns its first seed writes it.
    ScenarioResult r = error_row(file, current_exception_text(file));
    r.run_index = first_pair;
    finished(std::move(r), owned.size() * controller_count(options), owned.front() == 0);
    return;
  }
  std::vector<std::string> controllers = options.controllers;
  if (controllers.empty()) controllers.push_back(default_controller(s));
  const std::uint64_t first_seed = s.seed;
  const int seeds = seed_count(options);
  for (const int k : owned) {
    s.seed = first_seed + static_cast<std::uint64_t>(k);
    simulation->reseed(s.seed);
    for (const std::string& c : controllers) {
      std::string picture, path;
      if (options.pictures && !options.out_dir.empty()) {
        picture = picture_name(s.name, c, controllers.size() > 1, seeds > 1 ? std::optional<std::uint64_t>(s.seed) : std::nullopt);
        path = (std::filesystem::path(options.out_dir) / picture).string();
      }
      ScenarioResult r = run_with(s, *simulation, c, path, &picture);
      r.run_index = first_pair + static_cast<std::size_t>(k);
      finished(std::move(r), 1, true);
    }
  }
}

}  // namespace

ScenarioResult run_one(const Scenario& s, const std::string& controller) {
  try {
    const sim::Simulation simulation(s);
    return run_with(s, simulation, controller, "", nullptr);
  } catch (...) {
    ScenarioResult r = error_row(s.file, current_exception_text(s.file));
    r.name = s.name;
    r.controller = controller;
    return r;
  }
}

std::vector<ScenarioResult> run_scenarios(const std::vector<std::string>& files, const RunOptions& options) {
  std::error_code out_error;  // a folder that cannot be made fails each run's pictures, as its row's error
  if (!options.out_dir.empty()) std::filesystem::create_directories(options.out_dir, out_error);
  std::vector<std::vector<ScenarioResult>> per_file(files.size());
  std::size_t planned = 0;
  for (std::size_t i = 0; i < files.size(); ++i) planned += owned_seeds(i, options).size() * controller_count(options);
  std::mutex mutex;
  ProgressCounter progress(planned, options);
  progress.report();
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= files.size()) return;
      auto finished = [&](ScenarioResult r, std::size_t runs, bool keep) {
        const std::lock_guard<std::mutex> lock(mutex);
        progress.add(r, runs);
        if (keep) per_file[i].push_back(std::move(r));
      };
      try {
        run_file(i, files[i], options, finished);
      } catch (...) {  // never let one file take the run down (its rows so far are kept)
        ScenarioResult r = error_row(files[i], current_exception_text(files[i]));
        r.run_index = i * static_cast<std::size_t>(seed_count(options));
        const std::lock_guard<std::mutex> lock(mutex);
        per_file[i].push_back(std::move(r));
      }
    }
  };
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(std::max<std::size_t>(files.size(), 1))));
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  std::vector<ScenarioResult> rows;
  for (auto& v : per_file) {
    // Run order (as merge orders shards), also when a file's rows ended in an error row.
    std::stable_sort(v.begin(), v.end(), [](const ScenarioResult& a, const ScenarioResult& b) { return a.run_index < b.run_index; });
    for (auto& r : v) rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<ScenarioResult> missing_file_rows(const std::vector<std::string>& missing, std::size_t files,
                                              const RunOptions& options) {
  std::vector<ScenarioResult> rows;
  for (std::size_t m = 0; m < missing.size(); ++m) {
    const std::size_t u = files * static_cast<std::size_t>(seed_count(options)) + m;
    if (!in_shard(u, options.shard)) continue;
    ScenarioResult r = error_row(missing[m], missing[m] + ": no such file or folder");
    r.run_index = u;
    rows.push_back(std::move(r));
  }
  return rows;
}

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  auto number = [&](const std::string& part, int* out) {
    if (part.empty() || part.size() > 6 || !std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return false;
    *out = std::stoi(part);
    return true;
  };
  Shard s;
  if (slash == std::string::npos || !number(text.substr(0, slash), &s.index) || !number(text.substr(slash + 1), &s.count))
    throw InputError("", "--shard", text, "expected K/N, e.g. 2/8 (the second of eight parts)");
  if (s.count < 1 || s.index < 1 || s.index > s.count)
    throw InputError("", "--shard", text, "expected 1 <= K <= N in K/N");
  return s;
}

bool in_shard(std::size_t u, const Shard& shard) {
  return u % static_cast<std::size_t>(std::max(1, shard.count)) == static_cast<std::size_t>(shard.index - 1);
}

ShardInfo shard_info(const std::vector<std::string>& files, const std::vector<std::string>& missing,
                     const RunOptions& options) {
  ShardInfo info;
  info.shard = options.shard;
  info.pairs = files.size() * static_cast<std::size_t>(seed_count(options)) + missing.size();
  // FNV-1a over everything that decides the list and its rows: shards of other runs differ.
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const std::string& text) {
    for (const char c : text + '\0') {
      h ^= static_cast<unsigned char>(c);
      h *= 1099511628211ull;
    }
  };
  for (const std::string& f : files) mix(f);
  mix("missing");
  for (const std::string& f : missing) mix(f);
  mix("seeds " + std::to_string(seed_count(options)));
  for (const std::string& c : options.controllers) mix("controller " + c);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  info.key = hex;
  return info;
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
