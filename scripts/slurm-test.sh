#!/usr/bin/env bash
# fuzzyforce sweep --slurm on a real Slurm: installs Debian's slurm-wlm and munge, starts a
# single-node cluster on localhost (munged, slurmctld, slurmd with 2 CPUs; slurm.conf, key,
# sockets, state and logs in a temporary folder, ports chosen free), then
#  1. runs a 200-run sweep as a job array of 4 tasks into a folder with an awkward name and
#     checks results.csv byte for byte against the same sweep run locally with --jobs 2;
#  2. runs it again into another folder, scancels one array task mid-run, checks that the merge
#     job refused the incomplete shard, resubmits the same command and checks that only that
#     shard was submitted, that results.csv is again identical and that no finished run ran
#     twice (each run's metrics.json, written atomically, keeps its inode and time; the runs
#     simulated, as every task's log counts them, add up to exactly 200).
# Every daemon it started is stopped by pid on exit. Needs root (it installs packages and runs
# slurmd). Uses build/fuzzyforce (scripts/test.sh builds it) or builds it.
# Environment: SLURM_TEST_KEEP=1 keeps the temporary folder; SLURM_TEST_TIMEOUT (s, default
# 600) bounds the cluster part.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
start=$(date +%s)

say() { echo "slurm-test: $*"; }
T=""
fail() {
  echo "slurm-test: FAILED: $*" >&2
  if [ -n "$T" ] && [ -d "$T/log" ]; then
    for f in "$T"/log/*.log; do
      echo "---- last lines of $f" >&2
      tail -n 15 "$f" >&2 || true
    done
  fi
  exit 1
}
[ "$(id -u)" = 0 ] || fail "needs root (it installs slurm-wlm and munge and runs slurmd)"

# --- packages ---------------------------------------------------------------------------------
scripts/deps.sh --slurm > /dev/null || fail "scripts/deps.sh --slurm (installs slurm-wlm and munge)"
for c in munged munge slurmctld slurmd sbatch squeue scancel sinfo; do
  command -v "$c" > /dev/null || fail "$c not found after installing slurm-wlm and munge"
done

# --- fuzzyforce -------------------------------------------------------------------------------
BIN=$ROOT/build/fuzzyforce
if [ ! -x "$BIN" ]; then
  say "building fuzzyforce"
  scripts/deps.sh
  [ -f build/CMakeCache.txt ] || cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
  cmake --build build --target fuzzyforce_app -j "$(nproc)" > /dev/null
fi

# --- the cluster ------------------------------------------------------------------------------
T=$(mktemp -d /tmp/fuzzyforce-slurm.XXXXXX)
chmod 755 "$T"  # munged wants the socket's folders searchable by all
mkdir -p "$T/munge" "$T/ctld" "$T/spool" "$T/log"
chmod 755 "$T/munge"
PIDS=()
NAMES=()
cleanup() {
  local rc=$?
  set +e
  local i n pid
  if [ -n "${SLURM_CONF:-}" ] && [ -e "$SLURM_CONF" ] && kill -0 "${PIDS[1]:-0}" 2> /dev/null; then
    # this test cluster's jobs only (SLURM_CONF), and give slurmd time to end them
    scancel --user="$(id -un)" > /dev/null 2>&1
    for n in $(seq 1 150); do
      [ -z "$(squeue -h -o %i 2> /dev/null)" ] && break
      sleep 0.2
    done
  fi
  for ((i = ${#PIDS[@]} - 1; i >= 0; --i)); do  # slurmd, slurmctld, then munged
    kill "${PIDS[$i]}" 2> /dev/null
  done
  for ((i = ${#PIDS[@]} - 1; i >= 0; --i)); do
    n=0
    while kill -0 "${PIDS[$i]}" 2> /dev/null && [ $n -lt 100 ]; do sleep 0.1; n=$((n + 1)); done
    if kill -0 "${PIDS[$i]}" 2> /dev/null; then
      echo "slurm-test: ${NAMES[$i]} (pid ${PIDS[$i]}) ignored SIGTERM; killing it" >&2
      kill -9 "${PIDS[$i]}" 2> /dev/null
    fi
  done
  # what the daemons left (a slurmstepd or a task of a job cut short): the processes whose
  # environment names this test's slurm.conf, by pid
  if [ -n "${SLURM_CONF:-}" ]; then
    local stray=()
    for d in /proc/[0-9]*; do
      pid=${d#/proc/}
      [ "$pid" = $$ ] && continue
      grep -qzxF "SLURM_CONF=$SLURM_CONF" "$d/environ" 2> /dev/null && stray+=("$pid")
    done
    if [ ${#stray[@]} -gt 0 ]; then
      echo "slurm-test: stopping ${#stray[@]} process(es) the cluster left: ${stray[*]}" >&2
      kill "${stray[@]}" 2> /dev/null
      sleep 2
      kill -9 "${stray[@]}" 2> /dev/null
    fi
  fi
  if [ "${SLURM_TEST_KEEP:-0}" = 1 ]; then
    echo "slurm-test: kept $T"
  else
    rm -rf "$T"
  fi
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# a TCP port nobody listens on (bash's /dev/tcp: a refused connection means free)
free_port() {
  local p
  for _ in $(seq 1 50); do
    p=$((20000 + RANDOM % 30000))
    if ! (exec 3<> "/dev/tcp/127.0.0.1/$p") 2> /dev/null; then
      echo "$p"
      return
    fi
  done
  fail "no free TCP port found"
}
CTLD_PORT=$(free_port)
SLURMD_PORT=$(free_port)
[ "$CTLD_PORT" != "$SLURMD_PORT" ] || SLURMD_PORT=$((CTLD_PORT + 1))
HOST=$(hostname -s 2> /dev/null || uname -n)
DEADLINE=$(($(date +%s) + ${SLURM_TEST_TIMEOUT:-600}))

# wait_for WHAT SECONDS COMMAND...: until COMMAND succeeds, at most SECONDS (and the deadline)
wait_for() {
  local what=$1 seconds=$2 limit=$(($(date +%s) + $2))
  shift 2
  [ "$limit" -le "$DEADLINE" ] || limit=$DEADLINE
  local i
  until "$@"; do
    for ((i = 0; i < ${#PIDS[@]}; ++i)); do
      kill -0 "${PIDS[$i]}" 2> /dev/null || fail "${NAMES[$i]} (pid ${PIDS[$i]}) died while waiting for $what"
    done
    [ "$(date +%s)" -lt "$limit" ] || fail "timed out waiting for $what (limit $seconds s, SLURM_TEST_TIMEOUT ${SLURM_TEST_TIMEOUT:-600} s in all)"
    sleep 0.2
  done
}

dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$T/munge/munge.key"
SOCK=$T/munge/munge.socket
munged --foreground --socket="$SOCK" --key-file="$T/munge/munge.key" \
  --log-file="$T/log/munged.log" --pid-file="$T/munge/munged.pid" \
  --seed-file="$T/munge/munged.seed" > "$T/log/munged.out" 2>&1 &
PIDS+=($!)
NAMES+=(munged)
wait_for "munged" 20 sh -c "munge --socket='$SOCK' --no-input > /dev/null 2>&1"

export SLURM_CONF=$T/slurm.conf
cat > "$SLURM_CONF" << EOF
# a single-node test cluster written by scripts/slurm-test.sh
ClusterName=fuzzyforce-test
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$SOCK
CredType=cred/munge
StateSaveLocation=$T/ctld
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
KillWait=10
MinJobAge=600
NodeName=ffnode NodeAddr=127.0.0.1 NodeHostname=$HOST CPUs=2 State=UNKNOWN
PartitionName=test Nodes=ffnode Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -i -f "$SLURM_CONF" > "$T/log/slurmctld.out" 2>&1 &
PIDS+=($!)
NAMES+=(slurmctld)
wait_for "slurmctld" 30 sh -c 'sinfo -h > /dev/null 2>&1'
slurmd -D -N ffnode -f "$SLURM_CONF" > "$T/log/slurmd.out" 2>&1 &
PIDS+=($!)
NAMES+=(slurmd)
wait_for "node ffnode to be idle" 60 sh -c 'sinfo -h -n ffnode -o %t | grep -qx idle'
say "cluster up: $(sinfo -h -o '%P %D node(s) %c CPUs %t') (ports $CTLD_PORT, $SLURMD_PORT)"

# --- the sweep --------------------------------------------------------------------------------
# 200 runs of 6 s simulated time: random pulses (start, magnitude) on the fuzzy controller;
# timeseries sampled every 0.25 s so that --keep-timeseries writes a small per-run record
SWEEP=$T/mc.yaml
cat > "$SWEEP" << EOF
base: $ROOT/scenarios/huang2003-fuzzy.yaml
set: {simulation.duration: 6.0, output.sample_period: 0.25}
random:
  count: 200
  seed: 18
  draws:
    - {key: "disturbances[0].start", uniform: [1.0, 5.0]}
    - {key: "disturbances[0].magnitude", uniform: [0.0, 10.0]}
EOF
RUNS=200
SHARDS=4
PER_SHARD=$((RUNS / SHARDS))

# seconds since $1 (from now_ms), one decimal
now_ms() { echo $(($(date +%s%N) / 1000000)); }
since() { local ms=$(($(now_ms) - $1)); echo "$((ms / 1000)).$((ms % 1000 / 100))"; }

t0=$(now_ms)
"$BIN" sweep "$SWEEP" --jobs 2 --no-plot --out "$T/local" 2> /dev/null
say "local reference: $(tail -n +2 "$T/local/results.csv" | wc -l) runs with --jobs 2 in $(since "$t0") s"

# no job of this cluster queued or running
no_jobs_left() {
  local queue
  queue=$(squeue -h -o %i) || return 1
  [ -z "$queue" ]
}
rows() { if [ -f "$1" ]; then echo $(($(wc -l < "$1") - 1)); else echo 0; fi; }
# job_id LABEL FILE: the id on the line "LABEL <id>: ..." of fuzzyforce's output
job_id() { sed -n "s/^$1 \([0-9][0-9]*\):.*/\1/p" "$2"; }

# 1. straight through, into a folder with a space, quotes and a '%' in its name ---------------
OUT1="$T/cluster out's \"first\" 100%"
say "\$ fuzzyforce sweep mc.yaml --slurm --array $SHARDS --jobs 1 --out $(printf %q "$OUT1")"
t0=$(now_ms)
"$BIN" sweep "$SWEEP" --slurm --array $SHARDS --jobs 1 --out "$OUT1" | tee "$T/submit1.txt"
A1=$(job_id "array job" "$T/submit1.txt")
M1=$(job_id "merge job" "$T/submit1.txt")
[ -n "$A1" ] && [ -n "$M1" ] || fail "no job ids in the output of fuzzyforce sweep --slurm"
sleep 1
squeue -o '%.10i %.8T %.20j %R' | sed 's/^/slurm-test:   /'
wait_for "jobs $A1 and $M1 to end" 300 no_jobs_left
say "array and merge ended $(since "$t0") s after the submission"
"$BIN" sweep "$OUT1" --status | sed 's/^/slurm-test:   /'
[ -f "$OUT1/results.csv" ] || fail "no results.csv in $OUT1 (merge log: $(cat "$OUT1"/slurm-merge-*.out))"
cmp "$OUT1/results.csv" "$T/local/results.csv" \
  || fail "results.csv of the cluster sweep differs from the local run"
for k in $(seq 0 $((SHARDS - 1))); do
  [ -f "$OUT1/shards/$k/slurm-${A1}_$k.out" ] || fail "no log of task $k in its shard folder"
  [ "$(rows "$OUT1/shards/$k/results.csv")" = $PER_SHARD ] || fail "shard $k is not complete"
done
say "OK: results.csv of the 4-task array is byte-identical to the local --jobs 2 run"

# 2. one task killed mid-run, then the same command resubmitted ----------------------------------
OUT2="$T/resumed run"
KILL=1
S="$OUT2/shards/$KILL"
"$BIN" sweep "$SWEEP" --slurm --array $SHARDS --jobs 1 --keep-timeseries --out "$OUT2" \
  > "$T/submit2.txt"
A2=$(job_id "array job" "$T/submit2.txt")
M2=$(job_id "merge job" "$T/submit2.txt")
[ -n "$A2" ] && [ -n "$M2" ] || fail "no job ids in the output of the second submission"
at_least_rows() { [ "$(rows "$1")" -ge "$2" ]; }
wait_for "task ${A2}_$KILL to write rows" 120 at_least_rows "$S/results.csv" 5
at_kill=$(rows "$S/results.csv")
[ "$at_kill" -lt $PER_SHARD ] || fail "task $KILL finished before it could be cancelled"
say "\$ scancel ${A2}_$KILL   (shard $KILL at $at_kill of $PER_SHARD runs)"
scancel "${A2}_$KILL"
wait_for "jobs $A2 and $M2 to end" 300 no_jobs_left
done_before=$(rows "$S/results.csv")
[ "$done_before" -lt $PER_SHARD ] || fail "shard $KILL is complete although its task was cancelled"
grep -q "CANCELLED" "$S/slurm-${A2}_$KILL.out" || fail "the log of task $KILL does not say CANCELLED"
merge_log="$OUT2/slurm-merge-$M2.out"
grep -q "expected the $PER_SHARD runs of shard $KILL/$SHARDS, found $done_before" "$merge_log" \
  || fail "the merge job did not refuse the incomplete shard: $(cat "$merge_log")"
[ ! -f "$OUT2/results.csv" ] || fail "the merge job wrote results.csv from an incomplete shard"
say "task $KILL stopped at $done_before of $PER_SHARD runs; the merge job said: $(sed 's/^error: //' "$merge_log")"
"$BIN" sweep "$OUT2" --status | sed 's/^/slurm-test:   /'

# what must not change: the records of every finished run, the other shards' files
stamp() { stat -c '%i %y' "$1"; }
: > "$T/before.txt"
for i in $(tail -n +2 "$S/results.csv" | cut -d, -f1); do
  echo "$i $(stamp "$S/runs/$i/metrics.json")" >> "$T/before.txt"
done
for k in $(seq 0 $((SHARDS - 1))); do
  [ $k = $KILL ] && continue
  echo "shard $k $(stamp "$OUT2/shards/$k/results.csv") $(md5sum < "$OUT2/shards/$k/results.csv")"
done > "$T/others-before.txt"

say "\$ fuzzyforce sweep mc.yaml --slurm --array $SHARDS --jobs 1 --keep-timeseries --out $(printf %q "$OUT2")"
"$BIN" sweep "$SWEEP" --slurm --array $SHARDS --jobs 1 --keep-timeseries --out "$OUT2" \
  | tee "$T/submit3.txt"
A3=$(job_id "array job" "$T/submit3.txt")
grep -q "^array job $A3: shard $KILL of $SHARDS ($((PER_SHARD - done_before)) of $RUNS runs to do)" \
  "$T/submit3.txt" || fail "the resubmission did not submit shard $KILL alone"
wait_for "the resubmitted jobs to end" 300 no_jobs_left
cmp "$OUT2/results.csv" "$T/local/results.csv" \
  || fail "results.csv after the resubmission differs from the local run"
say "OK: after scancel and resubmission results.csv is again byte-identical to the local run"

# no finished run ran twice
while read -r i rest; do
  [ "$(stamp "$S/runs/$i/metrics.json")" = "$rest" ] || fail "run $i, finished before the kill, ran again"
done < "$T/before.txt"
[ "$(find "$S/runs" -name metrics.json | wc -l)" = $PER_SHARD ] || fail "shard $KILL lacks run records"
for k in $(seq 0 $((SHARDS - 1))); do
  [ $k = $KILL ] && continue
  echo "shard $k $(stamp "$OUT2/shards/$k/results.csv") $(md5sum < "$OUT2/shards/$k/results.csv")"
  ! ls "$OUT2/shards/$k/slurm-${A3}_"* > /dev/null 2>&1 || fail "shard $k was resubmitted"
done > "$T/others-after.txt"
cmp -s "$T/others-before.txt" "$T/others-after.txt" || fail "a complete shard was touched again"
# the runs each task simulated, from its log line "...: X of 50 runs in ... (N new in ...)"
simulated=0
for log in "$OUT2"/shards/*/slurm-*.out; do
  n=$(sed -n 's/.* runs in .* (\([0-9][0-9]*\) new in .*/\1/p' "$log")
  [ -n "$n" ] || fail "no summary line in $log"
  simulated=$((simulated + n))
done
resumed=$(sed -n 's/.* runs in .* (\([0-9][0-9]*\) new in .*/\1/p' "$S/slurm-${A3}_$KILL.out")
[ "$resumed" = $((PER_SHARD - done_before)) ] || fail "the resumed task ran $resumed runs, expected $((PER_SHARD - done_before))"
[ "$simulated" = $RUNS ] || fail "the tasks simulated $simulated runs in all, expected exactly $RUNS"
say "OK: no finished run ran twice ($done_before run records unchanged; the resumed task ran the $resumed missing runs; $simulated runs simulated in all)"

say "passed in $(($(date +%s) - start)) s"
