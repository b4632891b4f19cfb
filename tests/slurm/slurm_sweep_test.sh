#!/usr/bin/env bash
# The shipped Slurm job script (scripts/slurm/sweep_array.sh) on a one-node
# Slurm cluster this test starts and stops itself.
#
#  1. A sweep submitted as a 2-task array plus its merge gives a sweep.csv
#     byte-identical to one `hbird sweep` process.
#  2. Faults: task 2 is cancelled (scancel) after it has written some but not
#     all of its cases; the merge, which depended on it, must not run. Task 2
#     is resubmitted (--tasks 2, --resume): the table is still identical, the
#     case files written before the cancel are untouched (same inode and
#     mtime: not run again), and the resumed task ran only the rest.
#  3. A fit's scripts from `hbird fit --emit-slurm` (tests/slurm/slurm_fit.yaml)
#     submitted as written: the starts' array, the replicas' array after it,
#     the merge; fit.json, residuals.csv and fitted.yaml byte-identical to one
#     `hbird fit -j 1` process.
#
# Needs root and the Debian packages slurm-wlm and munge. Without them it
# fails under CI=true and is skipped (exit 77) elsewhere. Everything lives in
# one temporary directory: munged on its own socket, slurmctld and slurmd on
# unused localhost ports. On any exit the jobs are cancelled, every daemon it
# started is stopped by its PID, and the directory is removed.
#
# Usage: slurm_sweep_test.sh HBIRD_EXECUTABLE SOURCE_DIR
set -euo pipefail

hbird=$(realpath -e -- "$1")
source_dir=$(realpath -e -- "$2")
sweep_file=$source_dir/tests/slurm/slurm_sweep.yaml
submit=$source_dir/scripts/slurm/sweep_array.sh
shards=2

log() { echo "slurm_sweep_test: $*" >&2; }
fail() { log "FAIL: $*"; exit 1; }
unavailable() {
  if [[ ${CI:-} == true ]]; then fail "$* (required in CI)"; fi
  log "SKIP: $*"
  exit 77
}

[[ $(id -u) -eq 0 ]] || unavailable "needs root (slurmd and munged as their users)"
for tool in munged munge unmunge slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  command -v "$tool" >/dev/null || unavailable "$tool not found (apt-get install slurm-wlm munge)"
done
[[ -r /etc/munge/munge.key ]] || unavailable "/etc/munge/munge.key missing (package munge)"
getent passwd munge >/dev/null || unavailable "no user munge (package munge)"

tmp=$(mktemp -d /tmp/hbird-slurm-test.XXXXXX)
chmod 755 "$tmp"  # munged, as user munge, reaches its directory below
export SLURM_CONF=$tmp/slurm.conf
# Every process of this cluster (daemons, job steps, hbird) inherits this.
cluster_marker="SLURM_CONF=$SLURM_CONF"

# PIDs of processes whose environment carries the marker: what this test
# started, and nothing else.
cluster_pids() {
  local file pid
  for file in $(grep -lzxF -- "$cluster_marker" /proc/[0-9]*/environ 2>/dev/null); do
    pid=${file#/proc/}
    pid=${pid%/environ}
    [[ $pid == "$$" || $pid == "$BASHPID" ]] || echo "$pid"
  done
}

stop_pid_file() {  # SIGTERM, up to 10 s, then SIGKILL
  local file=$1 pid
  [[ -s $file ]] || return 0
  pid=$(<"$file")
  [[ $pid =~ ^[0-9]+$ ]] || return 0
  kill "$pid" 2>/dev/null || return 0
  for _ in $(seq 100); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  kill -KILL "$pid" 2>/dev/null || true
}

cluster_stopped=0
stop_cluster() {
  ((cluster_stopped)) && return 0
  cluster_stopped=1
  # Jobs first, so that no job step outlives slurmd. The client commands
  # get a time limit in case slurmctld never came up.
  if [[ -s $tmp/slurmctld.pid ]]; then
    timeout 15 scancel --full --quiet --user=root 2>/dev/null || true
    for _ in $(seq 50); do
      [[ -z $(timeout 5 squeue -h -o %i 2>/dev/null) ]] && break
      sleep 0.2
    done
  fi
  stop_pid_file "$tmp/slurmd.pid"
  stop_pid_file "$tmp/slurmctld.pid"
  stop_pid_file "$tmp/munge/munged.pid"
  local pid
  for pid in $(cluster_pids); do kill -KILL "$pid" 2>/dev/null || true; done
}

cleanup() {
  local status=$?
  trap - EXIT INT TERM
  stop_cluster
  if ((status != 0 && status != 77)); then
    for f in "$tmp"/slurmctld.log "$tmp"/slurmd.log "$tmp"/*/logs/*.log \
      "$tmp"/fit/slurm/logs/*.log; do
      [[ -f $f ]] && { log "--- $f (last lines)"; tail -n 15 "$f" >&2; }
    done
  fi
  rm -rf -- "$tmp"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

unused_port() {  # a localhost port nothing listens on
  local port
  for _ in $(seq 50); do
    port=$((20000 + RANDOM % 40000))
    if ! ss -Htln "sport = :$port" | grep -q .; then
      echo "$port"
      return
    fi
  done
  fail "no unused port found"
}

wait_for() {  # wait_for SECONDS DESCRIPTION COMMAND...
  local seconds=$1 what=$2
  shift 2
  local deadline=$((SECONDS + seconds))
  until "$@"; do
    ((SECONDS < deadline)) || fail "timed out after ${seconds}s waiting for $what"
    sleep 0.2
  done
}

# --- munge, on a socket of its own ---------------------------------------
mkdir -p "$tmp/munge"
chown munge:munge "$tmp/munge"
chmod 755 "$tmp/munge"  # munged: its socket's directory must be o+x
socket=$tmp/munge/munge.socket
runuser -u munge -- /usr/sbin/munged --socket="$socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" \
  --seed-file="$tmp/munge/munged.seed" --key-file=/etc/munge/munge.key
wait_for 10 "munged" test -S "$socket"
munge -n -S "$socket" | unmunge -S "$socket" >/dev/null ||
  fail "munge credential round trip failed"

# --- slurm.conf and the two daemons --------------------------------------
host=$(hostname -s)
memory_mb=$(($(awk '/^MemTotal:/ {print $2}' /proc/meminfo) / 1024 / 2))
mkdir -p "$tmp/state" "$tmp/spool"
cat >"$SLURM_CONF" <<CONF
ClusterName=hbirdtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
SlurmctldPort=$(unused_port)
SlurmdPort=$(unused_port)
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$memory_mb State=UNKNOWN
PartitionName=hbirdtest Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
node_idle() { [[ $(sinfo -h -N -o %t 2>/dev/null) == idle ]]; }
wait_for 60 "the node to be idle (sinfo)" node_idle
log "cluster up ($host, $(nproc) CPUs)"

# --- helpers on jobs ------------------------------------------------------
job_state() {  # the state of job (or array task) $1, e.g. COMPLETED
  scontrol show job -o "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -n 1 |
    cut -d= -f2
}
job_gone_or_done() {
  case $(job_state "$1") in
    PENDING | RUNNING | CONFIGURING | COMPLETING | SUSPENDED | REQUEUED) return 1 ;;
    *) return 0 ;;
  esac
}
submit_sweep() {  # submit_sweep OUT [--tasks LIST]; sets array_job, merge_job
  local out=$1
  shift
  local ids
  ids=$(bash "$submit" --shards "$shards" --hbird "$hbird" "$@" "$sweep_file" "$out")
  array_job=$(awk '$1 == "array" {print $2}' <<<"$ids")
  merge_job=$(awk '$1 == "merge" {print $2}' <<<"$ids")
  [[ $array_job =~ ^[0-9]+$ && $merge_job =~ ^[0-9]+$ ]] ||
    fail "sweep_array.sh printed no job ids: $ids"
}
case_files() {  # "NAME INODE MTIME" per case file under $1, sorted
  { find "$1" -name 'case_*.json' -printf '%P %i %T@\n' 2>/dev/null || true; } | sort
}
count_lines() { grep -c . || true; }

# --- the reference: one process ------------------------------------------
"$hbird" sweep "$sweep_file" --out "$tmp/single" -q -j 1 >/dev/null ||
  fail "the single-process sweep failed"
[[ -f $tmp/single/sweep.csv ]] || fail "the single-process sweep wrote no sweep.csv"
total=$(($(wc -l <"$tmp/single/sweep.csv") - 1))
((total == 8)) || fail "the reference sweep has $total cases, expected 8"
per_shard=$((total / shards))

# --- 1. the job array and its merge --------------------------------------
submit_sweep "$tmp/a"
wait_for 240 "merge job $merge_job" job_gone_or_done "$merge_job"
[[ $(job_state "$merge_job") == COMPLETED ]] ||
  fail "merge job $merge_job ended $(job_state "$merge_job")"
cmp "$tmp/single/sweep.csv" "$tmp/a/all/sweep.csv" ||
  fail "sharded sweep.csv differs from the single-process one"
for ((i = 1; i <= shards; ++i)); do
  n=$(case_files "$tmp/a/s$i" | count_lines)
  ((n == per_shard)) || fail "shard $i wrote $n case files, expected $per_shard"
done
log "array + merge: sweep.csv identical to one process ($total cases)"

# --- 2. cancel task 2 half-way, resubmit it ------------------------------
submit_sweep "$tmp/b"
first_array=$array_job first_merge=$merge_job
some_cases_written() {
  local n
  n=$(case_files "$tmp/b/s2/cases" | count_lines)
  ((n >= 1))
}
# Polled often: on an idle machine the window is about 1 s (3 cases).
for ((i = 0; i < 4800; ++i)); do
  some_cases_written && break
  sleep 0.05
done
some_cases_written || fail "task 2 wrote no case within 240 s"
scancel "${first_array}_2"
wait_for 60 "task 2 to end" job_gone_or_done "${first_array}_2"
wait_for 60 "task 1 to end" job_gone_or_done "${first_array}_1"
[[ $(job_state "${first_array}_2") == CANCELLED ]] ||
  fail "task 2 ended $(job_state "${first_array}_2"), expected CANCELLED"
wait_for 60 "the first merge job to be dropped" job_gone_or_done "$first_merge"
[[ ! -e $tmp/b/all ]] || fail "the merge ran although task 2 was cancelled"
before=$(case_files "$tmp/b/s2/cases")
written=$(count_lines <<<"$before")
((written < per_shard)) ||
  fail "task 2 finished all $per_shard cases before the cancel: nothing to resume"
log "task 2 cancelled after $written of $per_shard cases; merge not run"

submit_sweep "$tmp/b" --tasks 2
wait_for 240 "merge job $merge_job" job_gone_or_done "$merge_job"
[[ $(job_state "$merge_job") == COMPLETED ]] ||
  fail "merge job $merge_job ended $(job_state "$merge_job")"
cmp "$tmp/single/sweep.csv" "$tmp/b/all/sweep.csv" ||
  fail "sweep.csv after the resubmission differs from the single-process one"
after=$(case_files "$tmp/b/s2/cases")
# Each file written before the cancel is still the same file, same mtime.
missing=$(comm -23 <(echo "$before") <(echo "$after"))
[[ -z $missing ]] || fail "case files rewritten by the resumed task: $missing"
((($(count_lines <<<"$after") == per_shard))) || fail "shard 2 is incomplete"
grep -q "\"cases_skipped\": $written" "$tmp/b/s2/timing.json" &&
  grep -q "\"cases_run\": $((per_shard - written))" "$tmp/b/s2/timing.json" ||
  fail "the resumed task did not skip exactly the $written finished cases: $(tr -d '\n' <"$tmp/b/s2/timing.json")"
log "resubmitted task 2 ran $((per_shard - written)) case(s), skipped $written; sweep.csv identical"

# --- 3. a fit: its starts' array, its replicas' array, its merge ---------
# The scripts `hbird fit --emit-slurm` writes, submitted as they are: the
# merged fit.json byte-identical to one `hbird fit -j 1` process.
fit_file=$source_dir/tests/slurm/slurm_fit.yaml
"$hbird" fit "$fit_file" --out "$tmp/fit_one" -q -j 1 >/dev/null ||
  fail "the single-process fit failed"
"$hbird" fit "$fit_file" --out "$tmp/fit" --emit-slurm >/dev/null ||
  fail "hbird fit --emit-slurm failed"
ids=$(bash "$tmp/fit/slurm/submit.sh")
fit_merge=$(awk '$1 == "merge" {print $2}' <<<"$ids")
[[ $fit_merge =~ ^[0-9]+$ ]] || fail "submit.sh printed no merge job id: $ids"
wait_for 240 "fit merge job $fit_merge" job_gone_or_done "$fit_merge"
[[ $(job_state "$fit_merge") == COMPLETED ]] ||
  fail "fit merge job $fit_merge ended $(job_state "$fit_merge")"
for file in fit.json residuals.csv fitted.yaml; do
  cmp "$tmp/fit_one/$file" "$tmp/fit/$file" ||
    fail "the fit's $file from Slurm differs from the single-process one"
done
log "fit: 2 start tasks, 2 replica tasks, merge: fit.json identical to one process"

# --- nothing left behind --------------------------------------------------
stop_cluster
left=$(cluster_pids)
[[ -z $left ]] || fail "processes left after stopping the cluster: $left"
log "PASS"
