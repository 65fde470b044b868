#!/usr/bin/env bash
# A walkmate-bench campaign on a Slurm cluster: one job generates the scenarios once, an array
# job runs one shard of the (scenario x seed) list per task, and a dependent job merges the
# shards into one results.json (row for row what a single run writes). OUT must be on a file
# system every node sees.
#
#   scripts/slurm-campaign.sh --out OUT --shards N (--maps "A.yaml B.yaml" --count C [--seed S] | --scenarios DIR)
#       [--seeds K] [--controller NAME]... [--jobs-per-task J] [--bench PATH] [--sbatch-arg ARG]...
#       [--wait] [--dry-run]
#
# OUT/scenarios   the generated scenarios (with --maps)
# OUT/shards/K    shard K's results.json and pictures (run --shard K/N)
# OUT/merged      the merged results.json, pictures and session summaries
# OUT/logs        the jobs' logs
# --wait blocks until the merge has ended and exits with its status; --dry-run prints the sbatch
# commands instead of submitting them.
set -euo pipefail

usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; exit 0; }
die() { echo "slurm-campaign: $*" >&2; exit 2; }

out="" shards="" maps=() count="" seed=1 scenarios="" seeds=1 controllers=() per_task=1 bench="" extra=() wait=0 dry=0
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --shards) shards=$2; shift 2 ;;
    --maps) read -r -a maps <<<"$2"; shift 2 ;;
    --count) count=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --scenarios) scenarios=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --controller) controllers+=(--controller "$2"); shift 2 ;;
    --jobs-per-task) per_task=$2; shift 2 ;;
    --bench) bench=$2; shift 2 ;;
    --sbatch-arg) extra+=("$2"); shift 2 ;;
    --wait) wait=1; shift ;;
    --dry-run) dry=1; shift ;;
    -h|--help) usage ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
done

is_count() { [[ "$1" =~ ^[1-9][0-9]*$ ]]; }
[ -n "$out" ] || die "--out is required"
is_count "$shards" || die "--shards '$shards': expected a count >= 1"
is_count "$seeds" || die "--seeds '$seeds': expected a count >= 1"
is_count "$per_task" || die "--jobs-per-task '$per_task': expected a count >= 1"
if [ ${#maps[@]} -gt 0 ]; then
  [ -z "$scenarios" ] || die "give either --maps (generate) or --scenarios (existing files), not both"
  is_count "$count" || die "--count '$count': expected a count >= 1 (scenarios per map)"
  [[ "$seed" =~ ^[0-9]+$ ]] || die "--seed '$seed': expected a number"
elif [ -z "$scenarios" ]; then
  die "give --maps \"MAP.yaml...\" --count N (generate) or --scenarios DIR"
fi

# Jobs run elsewhere: every path absolute.
absolute() { case "$1" in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac; }
out=$(absolute "$out")
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if [ -z "$bench" ]; then
  if [ -x "$here/../build/benchmarks/walkmate-bench" ]; then bench="$here/../build/benchmarks/walkmate-bench"
  else bench=$(command -v walkmate-bench || true); fi
fi
if [ -z "$bench" ]; then
  [ "$dry" = 1 ] || die "walkmate-bench not found: build it or pass --bench PATH"
  bench=walkmate-bench
else
  bench=$(absolute "$bench")
fi
for i in "${!maps[@]}"; do maps[$i]=$(absolute "${maps[$i]}"); done
if [ -n "$scenarios" ]; then
  scenarios=$(absolute "$scenarios")
  [ "$dry" = 1 ] || [ -d "$scenarios" ] || die "--scenarios $scenarios: no such folder"
else
  scenarios="$out/scenarios"
fi
if [ "$dry" = 0 ]; then
  command -v sbatch >/dev/null || die "sbatch not found: is this a Slurm submit host?"
  [ -x "$bench" ] || die "$bench: not an executable"
  mkdir -p "$out/logs" "$out/shards"
fi

q() { printf '%q ' "$@"; }                   # a command line for --wrap
submit() {                                   # submit NAME SBATCH-ARGS... -- COMMAND-LINE
  local name=$1; shift
  local args=()
  while [ "$1" != -- ]; do args+=("$1"); shift; done
  shift
  if [ "$dry" = 1 ]; then
    echo "sbatch --parsable --job-name=$name ${args[*]} ${extra[*]} --wrap=\"$*\"" >&2
    echo "<$name>"
  else
    sbatch --parsable --job-name="$name" "${args[@]}" "${extra[@]}" --wrap="$*" | cut -d';' -f1
  fi
}

dependency=()
if [ ${#maps[@]} -gt 0 ]; then
  gen=$(submit walkmate-generate --output="$out/logs/generate-%j.log" -- \
    "$(q "$bench" generate "${maps[@]}" --count "$count" --seed "$seed" --out "$scenarios")")
  dependency=(--dependency="afterok:$gen")
  echo "slurm-campaign: generate job $gen -> $scenarios" >&2
fi

# A task succeeds when its results.json is written (exit 1 or 2 only say how the runs went);
# the merge then reports any shard whose results.json is missing.
shard_dir="$(printf '%q' "$out/shards")/\$SLURM_ARRAY_TASK_ID"
run_cmd="rm -rf $shard_dir; $(q "$bench" run "$scenarios" --seeds "$seeds" "${controllers[@]}" --jobs "$per_task")"
run_cmd+="--shard \$SLURM_ARRAY_TASK_ID/$shards --out $shard_dir; test -s $shard_dir/results.json"
runs=$(submit walkmate-run --array="1-$shards" --cpus-per-task="$per_task" --output="$out/logs/shard-%a.log" \
  "${dependency[@]}" -- "$run_cmd")
echo "slurm-campaign: run array job $runs: $shards shard(s) -> $out/shards" >&2

shard_list=""
for k in $(seq 1 "$shards"); do shard_list+="$(q "$out/shards/$k")"; done
wait_arg=()
[ "$wait" = 1 ] && wait_arg=(--wait)
merge_status=0
merge=$(submit walkmate-merge --dependency="afterany:$runs" --output="$out/logs/merge-%j.log" "${wait_arg[@]}" -- \
  "$(q "$bench" merge)$shard_list$(q --out "$out/merged")") || merge_status=$?
echo "slurm-campaign: merge job ${merge:-?} -> $out/merged/results.json (log: $out/logs/merge-*.log)" >&2
exit "$merge_status"
