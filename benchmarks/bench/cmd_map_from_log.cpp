// walkmate-bench map-from-log LOG --out DIR [--resolution 0.05]: builds the OctoMap of a CARMEN
// log's scans and writes DIR/map.bt plus its 2D projection DIR/map.yaml + DIR/map.pgm (ROS
// map_server format, in the log's frame). Exit status 0 on success, 2 on bad input.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "walkmate/core/error.hpp"
#include "walkmate/perception/map_from_log.hpp"

namespace walkmate::bench {

void add_map_from_log_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("map-from-log", "build a map (OctoMap + map_server grid) from a CARMEN laser log");
  struct Args {
    std::string log, out;
    MapFromLogOptions options;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("LOG", args->log, "CARMEN log with FLASER lines (corrected poses)")->required();
  cmd->add_option("--out", args->out, "output folder for map.bt, map.yaml, map.pgm")->required();
  cmd->add_option("--resolution", args->options.resolution_m, "cell size in metres")->capture_default_str();
  cmd->add_option("--max-range", args->options.max_range_m, "readings beyond this are treated as no return (m)")
      ->capture_default_str();
  cmd->callback([args, exit_code] {
    try {
      const MapFromLogResult r = map_from_log(args->log, args->out, args->options);
      std::printf("%zu scans read, %zu inserted, %llu rejected", r.scans_read, r.scans_inserted,
                  static_cast<unsigned long long>(r.rejected.total()));
      for (int i = 0; i < kRejectReasonCount; ++i) {
        const auto reason = static_cast<RejectReason>(i);
        if (r.rejected[reason] > 0) {
          std::printf(" (%s: %llu)", to_string(reason), static_cast<unsigned long long>(r.rejected[reason]));
        }
      }
      std::printf("\ngrid %d x %d cells at %.3f m: %zu occupied, %zu free\nwrote %s/map.bt, %s/map.yaml, %s/map.pgm\n",
                  r.grid.width(), r.grid.height(), r.grid.resolution(), r.occupied_cells, r.free_cells,
                  args->out.c_str(), args->out.c_str(), args->out.c_str());
      *exit_code = 0;
    } catch (const InputError& e) {
      std::fprintf(stderr, "ERROR %s\n", e.what());
      *exit_code = 2;
    }
  });
}

}  // namespace walkmate::bench
