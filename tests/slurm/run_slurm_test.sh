#!/usr/bin/env bash
# Runs a tiny campaign through a real, private Slurm started here (slurmctld and
# slurmd on this machine, config and state in a temporary folder) and checks that
# its results are identical to the same campaign run by the local backend.
# Exit codes: 0 passed, 1 failed, 77 skipped (the reason is printed; CTest
# SKIP_RETURN_CODE 77). Needs root (the daemons run as SlurmUser=root);
# installs slurmctld, slurmd and slurm-client from Debian when missing.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
python=/usr/bin/python3
campaign=("$python" "$repo/tools/campaign")
binary=${SWARMSIM_BINARY:-$repo/build/swarmsim}
# 2 experiments (the wander plugin, one GECCO 2017 medea_rf experiment) x 2 seeds, 400
# iterations of 30 robots with 100-iteration epochs and 200-iteration seasons
experiments='["config/wander.properties", "config/gecco2017/scarce-s5000-evo_il.properties"]'
seeds="[1, 2]"
iterations=400
runs=4

skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*" >&2; exit 1; }
note() { echo "slurm test: $*"; }

# ---- can it run here? ------------------------------------------------------
[[ $(id -u) -eq 0 ]] || skip "needs root to start slurmctld and slurmd"
[[ -x $binary ]] || fail "$binary is not built"
for plugin in wander medea_rf; do
  [[ -f $(dirname "$binary")/plugins/$plugin.so ]] || fail "the $plugin plugin is not built beside $binary"
done
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null \
    || ! command -v sbatch >/dev/null; then
  note "installing slurmctld slurmd slurm-client"
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y -qq slurmctld slurmd slurm-client >/dev/null 2>&1 \
    || { apt-get update -qq >/dev/null 2>&1 \
         && apt-get install -y -qq slurmctld slurmd slurm-client >/dev/null 2>&1; } \
    || skip "could not install Debian's slurmctld slurmd slurm-client"
fi

# ---- a private Slurm in a temporary folder, stopped on exit ----------------------
work=$(mktemp -d /tmp/swarmsim-slurm-test.XXXXXX)
daemon_pids=()
cleanup() {
  local status=$?
  if ((${#daemon_pids[@]})); then
    scancel --quiet --user=root >/dev/null 2>&1 || true
    for pid in "${daemon_pids[@]}"; do kill "$pid" 2>/dev/null || true; done
    # (SIGKILL only to a daemon still there after 5 s: once it is gone, its pid may already
    # be another process's; this machine's pid_max is 32768)
    for pid in "${daemon_pids[@]}"; do
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || continue 2; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
    done
  fi
  if [[ $status -ne 0 && $status -ne 77 ]]; then
    for log in "$work"/slurmctld.log "$work"/slurmd.log; do
      [[ -f $log ]] && { echo "---- tail of $log" >&2; tail -n 20 "$log" >&2; }
    done
  fi
  rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# two free TCP ports for slurmctld and slurmd
read -r controller_port node_port < <("$python" - <<'EOF'
import socket
sockets = [socket.socket() for _ in range(2)]
for s in sockets:
    s.bind(("127.0.0.1", 0))
print(*(s.getsockname()[1] for s in sockets))
EOF
)
mkdir -p "$work/state" "$work/spool"
cpus=$(nproc)
export SLURM_CONF=$work/slurm.conf
cat > "$SLURM_CONF" <<EOF
ClusterName=swarmsimtest
SlurmctldHost=localhost
SlurmctldPort=$controller_port
SlurmdPort=$node_port
AuthType=auth/none
CredType=cred/none
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF

slurmctld -D -f "$SLURM_CONF" >"$work/slurmctld.out" 2>&1 &
daemon_pids+=($!)
slurmd -D -f "$SLURM_CONF" -N localhost >"$work/slurmd.out" 2>&1 &
daemon_pids+=($!)
for _ in $(seq 100); do
  [[ $(sinfo -h -N -o %t 2>/dev/null) == idle ]] && break
  for pid in "${daemon_pids[@]}"; do
    kill -0 "$pid" 2>/dev/null && continue
    if grep -qs "Address already in use" "$work"/*.out "$work"/*.log; then
      skip "a Slurm port is busy: $(grep -hs "Address already in use" "$work"/*.out "$work"/*.log | head -n 1)"
    fi
    fail "a Slurm daemon exited at start: $(tail -n 5 "$work"/*.out 2>/dev/null)"
  done
  sleep 0.2
done
[[ $(sinfo -h -N -o %t) == idle ]] || skip "the Slurm node never became idle: $(sinfo -N 2>&1)"
note "Slurm is up (ports $controller_port, $node_port; $cpus CPUs)"

# ---- the same tiny campaign, by Slurm and locally ---------------------------------
spec=$work/tiny.toml
cat > "$spec" <<EOF
[campaign]
name = "slurm-test"
root = "$repo"
dir = "$work/by-slurm"
binary = "$binary"
iterations = $iterations
seeds = $seeds

[campaign.overrides]
gInitialNumberOfRobots = 30
gLogEpoch = 100
gSeasonLength = 200

[experiments]
files = $experiments
EOF

wait_for_queue() {
  for _ in $(seq 600); do
    [[ -z $(squeue -h -o %i) ]] && return 0
    sleep 0.2
  done
  fail "the Slurm jobs did not finish within 120 s: $(squeue)"
}
status_counts() {  # prints "done running failed todo"
  "${campaign[@]}" status "$spec" --dir "$1" --json \
    | "$python" -c 'import json,sys; c=json.load(sys.stdin); print(c["done"], c["running"], c["failed"], c["to do"])'
}

# submitted held, so that it is surely still queued while the next checks run
"${campaign[@]}" run "$spec" --backend slurm --partition debug --time 00:10:00 --mem 100M \
  --cpus-per-task 1 --hold | tee "$work/submit.txt"
job_id=$(sed -n "s/^submitted Slurm job \([0-9]*\): $runs array tasks.*/\1/p" "$work/submit.txt")
[[ -n $job_id ]] || fail "submission: $(cat "$work/submit.txt")"

# while the job is queued: status names it, and neither backend starts the runs again
"${campaign[@]}" status "$spec" | tee "$work/status.txt"
grep -q "Slurm jobs still queued or running: $job_id" "$work/status.txt" || fail "status misses job $job_id"
for backend in local slurm; do
  code=0
  "${campaign[@]}" run "$spec" --backend $backend 2>"$work/refused.txt" || code=$?
  if [[ $code -ne 3 ]] || ! grep -q "Slurm job(s) $job_id of this campaign are still queued" "$work/refused.txt"; then
    fail "a $backend run while job $job_id is queued: exit $code, $(cat "$work/refused.txt")"
  fi
done
note "job $job_id held: status lists it, local and slurm reruns refused (exit 3)"
scontrol release "$job_id"
wait_for_queue
[[ $(status_counts "$work/by-slurm") == "$runs 0 0 0" ]] || fail "status after Slurm: $(status_counts "$work/by-slurm")"
note "$runs array tasks complete"

"${campaign[@]}" run "$spec" --dir "$work/local" --jobs 2
[[ $(status_counts "$work/local") == "$runs 0 0 0" ]] || fail "status after the local run"

compare_campaigns() {
  "$python" - "$1" "$2" "$repo/tests/tools" <<'EOF'
import sys
from pathlib import Path
sys.path.insert(0, sys.argv[3])
from campaign_testlib import deterministic_outputs
a, b = Path(sys.argv[1]), Path(sys.argv[2])
runs = sorted(p.parent.relative_to(a) for p in a.glob("*/seed-*/run.json"))
assert runs, f"no runs in {a}"
for run in runs:
    outputs_a, outputs_b = deterministic_outputs(a / run), deterministic_outputs(b / run)
    assert any(name.endswith(".csv") for name in outputs_a), f"{run}: no CSV output"
    if run.parts[0] != "wander":
        assert {"epochs.csv", "seasons.csv"} <= set(outputs_a), f"{run}: {sorted(outputs_a)}"
        assert outputs_a["run.json fields"]["results"], f"{run}: no results in run.json"
    differing = sorted(n for n in set(outputs_a) | set(outputs_b) if outputs_a.get(n) != outputs_b.get(n))
    assert not differing, f"{run}: {differing} differ"
print(f"{len(runs)} runs identical: " + ", ".join(map(str, runs)))
EOF
}
compare_campaigns "$work/by-slurm" "$work/local" || fail "Slurm and local results differ"

# ---- resume through Slurm: only the missing run is submitted again ----------------
rm -rf "$work/by-slurm/scarce-s5000-evo_il/seed-2"
[[ $(status_counts "$work/by-slurm") == "$((runs - 1)) 0 0 1" ]] || fail "status with one run removed"
"${campaign[@]}" run "$spec" --backend slurm | tee "$work/resubmit.txt"
grep -q "1 array tasks" "$work/resubmit.txt" || fail "resubmission: $(cat "$work/resubmit.txt")"
wait_for_queue
[[ $(status_counts "$work/by-slurm") == "$runs 0 0 0" ]] || fail "status after the resubmission"
compare_campaigns "$work/by-slurm" "$work/local" || fail "resumed Slurm results differ"

echo "slurm test: PASSED"
