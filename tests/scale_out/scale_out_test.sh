#!/usr/bin/env bash
# The scale-out scripts, as ctest runs them (tests/CMakeLists.txt):
#   scale_out_test.sh slurm    PERA SOURCE_DIR
#       starts a one-node Slurm cluster on loopback in a temporary folder (munged, slurmctld,
#       slurmd: their own key, socket, ports, state, spool, pid and log files), runs
#       tools/slurm_sweep.sh on tests/sweeps/paper_grid.yaml as a 4-task array and its merge
#       job, and compares the merged files with one `pera sweep` process's. The daemons are
#       stopped by their pid files whatever happens.
#   scale_out_test.sh parallel PERA SOURCE_DIR
#       the same with tools/parallel_sweep.sh (GNU parallel, 4 shards)
# Slurm, munge and GNU parallel are test-only extras (.ci/run installs them, tools/bootstrap.sh
# does not): where one is missing the test exits 77, which ctest reports as skipped, and says
# which package to install.
set -euo pipefail

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

skip() {
  echo "skipped: $*"
  exit 77
}

mode=${1:?mode: slurm or parallel}
pera=${2:?pera binary}
src=${3:?source dir}
sweep=$src/tests/sweeps/paper_grid.yaml
tasks=4
[[ -x $pera ]] || fail "$pera: no pera binary"

# Each needed command and the Debian package it comes from.
need() {
  local missing=() cmd pkg
  while [[ $# -gt 0 ]]; do
    cmd=$1 pkg=$2
    shift 2
    command -v "$cmd" >/dev/null 2>&1 || missing+=("$cmd (Debian package $pkg)")
  done
  if [[ ${#missing[@]} -gt 0 ]]; then
    skip "not installed: $(printf '%s, ' "${missing[@]}")which .ci/run installs"
  fi
}

# The sweep's runs that shard K of N holds: i % N == K (the split is pera's; the test checks the
# records each task left, which says each task got its own K).
check_shards() {
  local out=$1 k i want have
  for ((k = 0; k < tasks; ++k)); do
    want=
    for ((i = k; i < 6; i += tasks)); do want+=$(printf 'run_%07d.txt ' "$i"); done
    have=$(cd "$out/shard_$k/records" && printf '%s ' run_*.txt) ||
      fail "shard $k left no records folder"
    [[ $have == "$want" ]] || fail "shard $k holds '$have', not '$want'"
  done
}

# The merged outputs against one process's: runs.csv and summary.yaml byte for byte, worst.yaml
# after its first line (a comment naming the sweep file as it was given on the command line).
compare_with_single() {
  local merged=$1 reference=$2 f
  wait "$single_pid" || {
    cat "$work/single.out" >&2
    fail "the single-process sweep"
  }
  single_pid=
  for f in runs.csv summary.yaml; do
    [[ -f $merged/$f ]] || fail "the merge wrote no $f"
    cmp "$reference/$f" "$merged/$f" || {
      diff "$reference/$f" "$merged/$f" | head -20
      fail "$f of the merged shards differs from one process's"
    }
  done
  cmp <(tail -n +2 "$reference/worst.yaml") <(tail -n +2 "$merged/worst.yaml") ||
    fail "worst.yaml of the merged shards differs from one process's"
  echo "runs.csv, summary.yaml and worst.yaml are one process's bytes"
}

case $mode in
slurm)
  need slurmctld slurmctld slurmd slurmd sbatch slurm-client scontrol slurm-client \
    sinfo slurm-client munged munge
  [[ $(id -u) -eq 0 ]] || skip "the loopback Slurm cluster needs root (slurmd runs as root)"
  ;;
parallel) need parallel parallel ;;
*) fail "unknown mode $mode" ;;
esac

# A short path: munged's socket lives under it (a socket path has at most 107 bytes).
work=$(mktemp -d /tmp/pera_scale_out.XXXXXX)
cluster=$work/cluster
log_tail() {
  local f
  for f in "$@"; do
    [[ -f $f ]] || continue
    echo "--- $f" >&2
    tail -n 30 "$f" >&2
  done
}

# Stops what this test started: Slurm jobs first (a slurmstepd outlives slurmd), then each daemon
# by its pid file (TERM to all, then KILL to any still there after 10 s). Prints the logs if the
# test failed.
job_list=
single_pid=
cleanup() {
  local status=$? f pid pids i ids
  set +e
  if [[ -n $single_pid ]]; then
    kill "$single_pid" 2>/dev/null
    wait "$single_pid" 2>/dev/null
  fi
  if [[ -n $job_list ]]; then
    IFS=, read -ra ids <<<"$job_list"
    scancel "${ids[@]}" 2>/dev/null
    for ((i = 0; i < 50; ++i)); do
      [[ -z $(squeue -h -j "$job_list" 2>/dev/null) ]] && break
      sleep 0.2
    done
  fi
  pids=()
  for f in slurmd.pid slurmctld.pid munge/munged.pid; do
    [[ -f $cluster/$f ]] || continue
    pid=$(cat "$cluster/$f")
    [[ $pid =~ ^[0-9]+$ ]] && kill "$pid" 2>/dev/null && pids+=("$pid")
  done
  for pid in "${pids[@]}"; do
    for ((i = 0; i < 50; ++i)); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.2
    done
    kill -0 "$pid" 2>/dev/null && kill -9 "$pid" 2>/dev/null
  done
  if [[ $status -ne 0 && $status -ne 77 ]]; then
    log_tail "$cluster"/log/*.log "$work"/out/logs/*.out
  fi
  rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# One process's outputs, the bytes the shards must give: made meanwhile (most of a sweep's time
# goes into its plots, which wait on the file system more than they use a core).
"$pera" sweep "$sweep" --out "$work/single" --quiet >"$work/single.out" 2>&1 &
single_pid=$!

if [[ $mode == parallel ]]; then
  "$src/tools/parallel_sweep.sh" --tasks "$tasks" --pera "$pera" "$sweep" "$work/out" \
    </dev/null >"$work/parallel.out" 2>&1 || {
    cat "$work/parallel.out" >&2
    fail "tools/parallel_sweep.sh"
  }
  [[ $(awk -F'\t' 'NR > 1' "$work/out/logs/parallel.log" | wc -l) -eq $tasks ]] ||
    fail "parallel's job log does not list $tasks shards"
  check_shards "$work/out"
  compare_with_single "$work/out/merged" "$work/single"
  exit 0
fi

# ---- Slurm: a cluster of this machine alone, on 127.0.0.1.
# Two free ports next to each other, picked at random in 20000..31999 (above the usual services,
# below Linux's ephemeral ports, which outgoing connections take): nothing answers on them now.
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
for ((try = 0; ; ++try)); do
  [[ $try -lt 50 ]] || fail "no two free ports found on 127.0.0.1"
  port=$((20000 + RANDOM % 12000))
  port_free "$port" && port_free $((port + 1)) && break
done

# The controller decides it is SlurmctldHost by this machine's short host name.
node=$(hostname -s)
mkdir -p "$cluster"/{munge,munge_key,state,spool,log}
chmod 0755 "$cluster/munge"     # the socket's folder: clients must reach it
chmod 0700 "$cluster/munge_key" # the key's: root's alone
if command -v mungekey >/dev/null; then
  mungekey --create --keyfile="$cluster/munge_key/munge.key"
else
  head -c 1024 /dev/urandom >"$cluster/munge_key/munge.key"
fi
chmod 0400 "$cluster/munge_key/munge.key"
# --force: munged otherwise refuses folders it finds too open (a /tmp with other users).
munged --force --socket="$cluster/munge/munge.socket" --key-file="$cluster/munge_key/munge.key" \
  --pid-file="$cluster/munge/munged.pid" --seed-file="$cluster/munge/munged.seed" \
  --log-file="$cluster/log/munged.log" || fail "munged did not start"

cat >"$cluster/slurm.conf" <<EOF
# A one-node cluster on loopback for tests/scale_out/scale_out_test.sh: no systemd, no cgroups,
# no accounting, every file under $cluster.
ClusterName=peratest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$cluster/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$cluster/state
SlurmdSpoolDir=$cluster/spool
SlurmctldPidFile=$cluster/slurmctld.pid
SlurmdPidFile=$cluster/slurmd.pid
SlurmctldLogFile=$cluster/log/slurmctld.log
SlurmdLogFile=$cluster/log/slurmd.log
PlugStackConfig=$cluster/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
NodeName=$node NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
: >"$cluster/plugstack.conf"
# The clients read the same file; a Slurm job around ctest must not leak its variables in.
for v in $(compgen -v SLURM_); do unset "$v"; done
export SLURM_CONF=$cluster/slurm.conf
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" -N "$node" || fail "slurmd did not start"

# The node registers within a second or two; 30 s means the cluster is not coming up.
for ((i = 0; ; ++i)); do
  state=$(sinfo -h -n "$node" -o %T 2>/dev/null || true)
  [[ $state == idle ]] && break
  [[ $i -lt 150 ]] || fail "the node is '$state', not idle, 30 s after slurmd started"
  sleep 0.2
done
echo "slurm: node $node idle on 127.0.0.1:$port"

"$src/tools/slurm_sweep.sh" --tasks "$tasks" --pera "$pera" "$sweep" "$work/out" \
  >"$work/submit.out" 2>&1 || {
  cat "$work/submit.out" >&2
  fail "tools/slurm_sweep.sh"
}
cat "$work/submit.out"
read -r array_id merge_id < <(sed -n 's/^array job \([0-9]*\) .*merge job \([0-9]*\)$/\1 \2/p' \
  "$work/submit.out")
[[ -n ${merge_id:-} ]] || fail "tools/slurm_sweep.sh printed no job ids"
job_list=$array_id,$merge_id

# Until the merge job has ended. A hang guard, not a speed check: the sweep takes seconds
# (slower under the sanitizers), 300 s means something is stuck.
for ((i = 0; ; ++i)); do
  state=$(scontrol show job -o "$merge_id" 2>/dev/null | grep -o 'JobState=[A-Z_]*' || true)
  state=${state#JobState=}
  case $state in
  COMPLETED) break ;;
  FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE)
    scontrol show job "$array_id" >&2 || true
    fail "the merge job $merge_id ended $state"
    ;;
  esac
  [[ $i -lt 1500 ]] || fail "the merge job $merge_id is still '$state' after 300 s"
  sleep 0.2
done
# The array's tasks all completed (afterok), each with its own SLURM_ARRAY_TASK_ID.
tasks_done=$(squeue -h -j "$array_id" 2>/dev/null | wc -l)
[[ $tasks_done -eq 0 ]] || fail "array tasks are still queued after the merge"
# When each job ran (seconds since the first started), for the log.
times='StartTime=\([^ ]*\) EndTime=\([^ ]*\)'
scontrol show job -o 2>/dev/null | sed -n \
  -e "s/^JobId=[0-9]* .*ArrayTaskId=\([0-9]*\).*$times.*/array task \1: \2 .. \3/p" \
  -e "s/^JobId=[0-9]* .*JobName=[^ ]*_merge .*$times.*/merge: \1 .. \2/p"
check_shards "$work/out"
[[ $(find "$work/out/logs" -name "shard_${array_id}_*.out" | wc -l) -eq $tasks ]] ||
  fail "the array did not leave $tasks task logs"
compare_with_single "$work/out/merged" "$work/single"
