#include "controller/step_status.hpp"

namespace walkmate {

Status merge_status(const StatusVotes& v) noexcept {
  const Status faults[] = {v.safety, v.source, v.proxemics, v.blend, v.blind_lead, v.stop_zone, v.applied};
  for (Status s : faults)
    if (!is_ok(s)) return s;
  const Status notices[] = {v.proxemics, v.blend, v.source, v.safety, v.corridor, v.route};
  for (Status s : notices)
    if (s != Status::ok) return s;
  return Status::ok;
}

}  // namespace walkmate
