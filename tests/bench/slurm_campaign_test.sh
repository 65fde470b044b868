#!/usr/bin/env bash
# Tests of scripts/slurm-campaign.sh.
#   slurm_campaign_test.sh commands BENCH SCRIPT MAPS_DIR WORK   the sbatch commands it submits (--dry-run)
#   slurm_campaign_test.sh real     BENCH SCRIPT MAPS_DIR WORK   a small campaign as a real Slurm array
#       job on a one-node cluster started here (munged, slurmctld, slurmd on free localhost ports,
#       everything under WORK) and stopped at the end; its merged results.json must equal a single
#       run's but for wall-clock fields. Exits 77 (skipped, with the reason) without Slurm or root.
set -euo pipefail
mode=$1 bench=$2 script=$3 maps=$4 work=$5
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work"

write_walks() {  # three 4-second walks on the care home corridor
  mkdir -p "$1"
  for w in "a -23.0 3" "b -21.0 11" "c -25.0 7"; do
    set -- "$1" $w
    cat >"$1/$2_walk.yaml" <<YAML
version: 1
name: $2_walk
map: $maps/aaf_care_home.yaml
start: {x: -30.0, y: -70.2, yaw: 0.0}
mode: assisted
route:
  - {x: -16.0, y: -70.2}
duration: 4
seed: $4
user: {profile: steady, contact: back}
obstacles:
  - {type: box, x: $3, y: -70.0, yaw: 0.3, size_x: 0.45, size_y: 0.45}
YAML
  done
}

if [ "$mode" = commands ]; then
  out=$(bash "$script" --dry-run --out "$work/c" --shards 4 --maps "$maps/aaf_care_home.yaml $maps/intel_lab.yaml" \
          --count 200 --seed 7 --seeds 2 --controller blend --jobs-per-task 2 --bench "$bench" 2>&1)
  echo "$out"
  expect() { grep -qF -- "$1" <<<"$out" || fail "no '$1' in the dry run"; }
  expect "--job-name=walkmate-generate"
  expect "$bench generate $maps/aaf_care_home.yaml $maps/intel_lab.yaml --count 200 --seed 7 --out $work/c/scenarios"
  expect "--job-name=walkmate-run --array=1-4 --cpus-per-task=2"
  expect "--dependency=afterok:<walkmate-generate>"
  expect "$bench run $work/c/scenarios --seeds 2 --controller blend --jobs 2 --shard \$SLURM_ARRAY_TASK_ID/4 --out $work/c/shards/\$SLURM_ARRAY_TASK_ID"
  expect "test -s $work/c/shards/\$SLURM_ARRAY_TASK_ID/results.json"
  expect "--job-name=walkmate-merge --dependency=afterany:<walkmate-run>"
  expect "$bench merge $work/c/shards/1 $work/c/shards/2 $work/c/shards/3 $work/c/shards/4 --out $work/c/merged"
  [ "$(grep -c '^sbatch ' <<<"$out")" = 3 ] || fail "expected three sbatch commands"
  # Existing scenarios: no generate job, no dependency of the array on it.
  write_walks "$work/s"
  out=$(bash "$script" --dry-run --out "$work/d" --shards 2 --scenarios "$work/s" --bench "$bench" 2>&1)
  grep -q "walkmate-generate" <<<"$out" && fail "generated although --scenarios was given"
  grep -qF -- "run $work/s --seeds 1 --jobs 1 --shard \$SLURM_ARRAY_TASK_ID/2" <<<"$out" || fail "run command: $out"
  # Bad arguments: exit 2 with the reason.
  for args in "--out x --shards 0 --scenarios $work/s" "--out x --shards 2" "--shards 2 --scenarios $work/s" \
              "--out x --shards 2 --maps m.yaml" "--out x --shards 2 --scenarios $work/s --maps m.yaml --count 3" \
              "--out x --shards 2 --scenarios $work/s --bogus"; do
    rc=0
    msg=$(bash "$script" --dry-run $args 2>&1) || rc=$?
    [ "$rc" = 2 ] || fail "'$args': exit $rc, expected 2"
    grep -q "^slurm-campaign: " <<<"$msg" || fail "'$args': no reason given: $msg"
  done
  echo "slurm-campaign commands: ok"
  exit 0
fi

[ "$mode" = real ] || fail "mode '$mode': expected commands or real"
skip() { echo "SKIPPED: no real Slurm test: $*" >&2; exit 77; }
for tool in munged mungekey slurmctld slurmd sbatch sinfo squeue scancel; do
  command -v "$tool" >/dev/null || skip "$tool not found (install Debian's slurm-wlm and munge: scripts/install-deps.sh)"
done
[ "$(id -u)" = 0 ] || skip "slurmd must run as root to start jobs (this test runs as uid $(id -u))"

t=$(mktemp -d /tmp/walkmate-slurm-XXXXXX)
pids=()
cleanup() {
  squeue -h -o %i 2>/dev/null | xargs -r scancel 2>/dev/null || true
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[$i]}" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$t"
}
trap cleanup EXIT
free_port() {  # two consecutive free ports from a per-process start
  local p=$((20000 + ($$ % 2000) * 4))
  while (exec 3<>/dev/tcp/127.0.0.1/$p) 2>/dev/null || (exec 3<>/dev/tcp/127.0.0.1/$((p + 1))) 2>/dev/null; do p=$((p + 2)); done
  echo "$p"
}
port=$(free_port)
mkdir -p "$t/munge" "$t/state" "$t/spool" "$t/log"
chmod 700 "$t/munge"
mungekey --create --keyfile="$t/munge/munge.key" --force
munged -F --force --socket="$t/munge/socket" --key-file="$t/munge/munge.key" --pid-file="$t/munge/pid" \
  --log-file="$t/munge/log" --seed-file="$t/munge/seed" &
pids+=($!)
cat >"$t/slurm.conf" <<CONF
ClusterName=walkmatetest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$t/munge/socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$t/state
SlurmdSpoolDir=$t/spool
SlurmctldPidFile=$t/slurmctld.pid
SlurmdPidFile=$t/slurmd.pid
SlurmctldLogFile=$t/log/slurmctld.log
SlurmdLogFile=$t/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
SlurmdParameters=config_overrides
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=walkmate Nodes=localhost Default=YES MaxTime=10 State=UP
CONF
export SLURM_CONF="$t/slurm.conf"
for _ in $(seq 50); do [ -S "$t/munge/socket" ] && break; sleep 0.1; done
slurmctld -D -i &
pids+=($!)
slurmd -D -N localhost &
pids+=($!)
up=0
for _ in $(seq 60); do
  if sinfo -h -o %T 2>/dev/null | grep -q idle; then up=1; break; fi
  sleep 0.5
done
[ "$up" = 1 ] || { tail -20 "$t"/log/*.log >&2; fail "the one-node cluster did not come up in 30 s"; }
echo "slurm: one node up on ports $port/$((port + 1))"

write_walks "$work/scenarios"
cd "$work"
"$bench" run "$work/scenarios" --seeds 2 --controller non_assisted --out "$work/single" >/dev/null 2>&1 ||
  fail "the single run failed"
start=$(date +%s)
rc=0
timeout 150 bash "$script" --scenarios "$work/scenarios" --shards 3 --seeds 2 --controller non_assisted \
  --bench "$bench" --out "$work/campaign" --wait || rc=$?
echo "slurm: campaign of 3 shards took $(( $(date +%s) - start )) s, merge exit $rc"
for f in "$work"/campaign/logs/*.log; do echo "== $f"; cat "$f"; done
[ "$rc" = 0 ] || { tail -30 "$t"/log/*.log >&2; fail "the campaign's merge exited $rc"; }
for k in 1 2 3; do [ -s "$work/campaign/shards/$k/results.json" ] || fail "shard $k wrote no results.json"; done
# The rows without the wall-clock fields (wall_s, cycle_us, sim_speed): the same text.
strip() { awk '/"cycle_us": \{/ {skip = 1} skip { if (/\}/) skip = 0; next } !/"(wall_s|sim_speed)":/' "$1"; }
diff <(strip "$work/single/results.json") <(strip "$work/campaign/merged/results.json") ||
  fail "the merged campaign differs from the single run"
rows=$(grep -c '"run_index"' "$work/campaign/merged/results.json")
[ "$rows" = 6 ] || fail "merged results.json has $rows rows, expected 6 (3 walks x 2 seeds)"
ls "$work"/campaign/merged/*.session.svg >/dev/null || fail "no session summaries beside the merged results"
echo "slurm campaign: ok ($rows rows merged from 3 array tasks, equal to the single run)"
