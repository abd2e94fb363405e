#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# The Slurm launcher for real: a single-node Slurm on this machine (single_node.sh), the QUICK
# sweep (small) and the QUICK report through it against the local launcher's runs, failing and
# cancelled tasks, a refused submission, no sbatch, emoregress's seeds as array tasks, and the
# launcher options' bad values. Every daemon started here is stopped by pid when the script ends,
# however it ends. Runs as root or as any other user (single_node.sh); where the machine cannot
# host a cluster at all it says why in one line and exits 77, CTest's SKIP_RETURN_CODE for it.
#
#   test_slurm_launcher.sh EMOSWEEP EMOREPORT EMOREGRESS EMOCOSIM
set -u
[ $# -eq 4 ] || { echo "usage: $0 EMOSWEEP EMOREPORT EMOREGRESS EMOCOSIM" >&2; exit 2; }
emosweep=$1
emoreport=$2
emoregress=$3
emocosim=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d /tmp/emo_slurm_test.XXXXXX)
# munged (as root: the munge user) must reach its socket's folder below this one.
chmod 0755 "$work"
cluster=$work/cluster
begin=$(date +%s)
# The test's own stdout and stderr, for its verdict from inside a redirected tool run.
exec 3>&1 4>&2

cleanup() {
  local status=$? name pid
  exec 1>&3 2>&4
  if [ $status -ne 0 ] && [ $status -ne 77 ] && [ -f "$cluster/slurm.conf" ]; then
    echo "== the cluster as the test failed: squeue, sinfo -R, the daemons' logs" >&2
    SLURM_CONF=$cluster/slurm.conf timeout 10 squeue >&2
    SLURM_CONF=$cluster/slurm.conf timeout 10 sinfo -R >&2
    tail -n 15 "$cluster/slurmctld.log" "$cluster/slurmd.log" >&2
  fi
  "$here/single_node.sh" stop "$cluster"
  while read -r name pid; do
    if kill -0 "$pid" 2>/dev/null; then
      echo "FAIL: $name (pid $pid) still runs after single_node.sh stop" >&2
      status=1
    fi
  done < <(cat "$cluster/daemons" 2>/dev/null)
  local verdict=FAILED
  [ $status -eq 0 ] && verdict=passed
  [ $status -eq 77 ] && verdict=skipped
  if [ $status -eq 0 ] || [ $status -eq 77 ]; then rm -rf "$work"; else echo "kept $work for its logs" >&2; fi
  echo "test_slurm_launcher: $verdict in $(( $(date +%s) - begin )) s"
  exit $status
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP

fail() {
  echo "FAIL: $*" >&4
  exit 1
}

# CTest kills a test past its TIMEOUT with SIGKILL, which no trap sees: the daemons would outlive
# it. So every tool runs under timeout(1), all of them within 240 s of the start; a tool told to
# stop cancels its array, and the test fails with the cluster's state printed and its daemons
# stopped.
limited() {
  local left=$(( begin + 240 - $(date +%s) ))
  [ $left -gt 0 ] || fail "over 240 s before: $*"
  timeout --kill-after=15 $left "$@"
  local rc=$?
  [ $rc -ne 124 ] && [ $rc -ne 137 ] || fail "still running after 240 s from the start, stopped: $*"
  return $rc
}

# The whole of a run's stderr must be one line matching the pattern, and its exit status `rc`.
expect_one_line() {
  local what=$1 rc=$2 want_rc=$3 err=$4 pattern=$5
  [ "$rc" -eq "$want_rc" ] || { cat "$err" >&2; fail "$what: exit $rc, expected $want_rc"; }
  [ "$(wc -l < "$err")" -eq 1 ] || { cat "$err" >&2; fail "$what: $(wc -l < "$err") lines on stderr, expected one"; }
  grep -Eq "$pattern" "$err" || fail "$what: stderr '$(cat "$err")' does not match '$pattern'"
  echo "ok: $what: $(cat "$err")"
}

# A sweep CSV without its wall-time column, which is this machine's, not the simulation's.
simulated_figures() {
  awk -F, -v rows="${2:-}" '
    NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "wall_s") w = i; if ($i == "replicas") r = i }
              if (!w || !r) { print "no wall_s or replicas column" > "/dev/stderr"; exit 1 } }
    NR == 1 || rows == "" || $r == rows {
      line = ""; for (i = 1; i <= NF; i++) if (i != w) line = line (line == "" ? "" : ",") $i; print line }' "$1"
}

same_figures() {
  local what=$1 got=$2 rows=${3:-}
  simulated_figures "$work/local/sweep.csv" "$rows" > "$work/expected.csv" || fail "$what: local CSV unreadable"
  simulated_figures "$got" "$rows" > "$work/got.csv" || fail "$what: $got unreadable"
  [ "$(wc -l < "$work/expected.csv")" -gt 1 ] || fail "$what: the local run has no points"
  diff "$work/expected.csv" "$work/got.csv" >&2 || fail "$what: simulated figures differ from the local launcher's"
  echo "ok: $what: $(( $(wc -l < "$work/got.csv") - 1 )) points, the same simulated figures as the local launcher's"
}

sweep=(--quick --replicas 1,2 --contributions 20000 --streams paper)
slurm=(--launcher slurm --slurm-partition emo --slurm-max-tasks 2)

"$here/single_node.sh" start "$cluster"
rc=$?
[ $rc -ne 77 ] || exit 77
[ $rc -eq 0 ] || fail "the single-node Slurm did not start (its logs are above)"
[ "$(wc -l < "$cluster/daemons")" -eq 3 ] || fail "single_node.sh start recorded $(wc -l < "$cluster/daemons") daemons, not 3"
export SLURM_CONF=$cluster/slurm.conf

limited "$emosweep" "${sweep[@]}" --launcher local --out "$work/local" > "$work/local.out" 2>&1 \
  || { cat "$work/local.out" >&2; fail "the local sweep failed"; }

limited "$emosweep" "${sweep[@]}" "${slurm[@]}" --out "$work/slurm" > "$work/slurm.out" 2>&1 \
  || { cat "$work/slurm.out" >&2; fail "the sweep through Slurm failed"; }
grep -q "a Slurm job array on partition emo, at most 2 at a time" "$work/slurm.out" \
  || fail "the sweep does not say it ran as a Slurm job array"
points=$(ls "$work"/local/points/*.json | wc -l)
statuses=$(ls "$work"/slurm/points/slurm/task_*.status.* 2>/dev/null | wc -l)
[ "$statuses" -eq "$points" ] || fail "$statuses array tasks left a status, expected one for each of the $points points"
same_figures "sweep through Slurm" "$work/slurm/sweep.csv"

# Two points' tasks fail (a stand-in emocosim): one exits 3, one is cancelled before it can leave
# a status. A line each naming the point, the job and the task, exit 1, and the other points'
# JSON kept for --reuse, which then runs only the two.
cat > "$work/flaky_emocosim" <<FLAKY
#!/bin/bash
case " \$* " in
  *" --device stratix4 --link pcie-paper --replicas 2 --stream paper "*) echo "flaky_emocosim: refused" >&2; exit 3 ;;
  *" --device stratix3 --link pcie-paper --replicas 2 --stream paper "*)
    scancel "\${SLURM_ARRAY_JOB_ID}_\${SLURM_ARRAY_TASK_ID}"; sleep 60; exit 0 ;;
esac
exec "$emocosim" "\$@"
FLAKY
chmod +x "$work/flaky_emocosim"
limited "$emosweep" --quick --replicas 2 --contributions 20000 --streams paper "${slurm[@]}" --emocosim "$work/flaky_emocosim" \
  --out "$work/flaky" > "$work/flaky.out" 2> "$work/flaky.err"
rc=$?
[ $rc -eq 1 ] || { cat "$work/flaky.err" >&2; fail "failing tasks: exit $rc, expected 1"; }
[ "$(wc -l < "$work/flaky.err")" -eq 2 ] || { cat "$work/flaky.err" >&2; fail "failing tasks: not one line each"; }
grep -Eq '^emosweep: stratix4 \+ pcie-paper R=2 .* failed \(exit 3; slurm job [0-9]+, task [0-9]+\); see .*stratix4_pcie-paper_r2_n20000\.log$' \
  "$work/flaky.err" || { cat "$work/flaky.err" >&2; fail "no line for the task that exits 3"; }
grep -Eq '^emosweep: stratix3 \+ pcie-paper R=2 .* failed \(ended without an exit status, see .*/slurm-[0-9]+_[0-9]+\.out; slurm job [0-9]+, task [0-9]+\); see ' \
  "$work/flaky.err" || { cat "$work/flaky.err" >&2; fail "no line for the cancelled task"; }
echo "ok: failing tasks:"; cat "$work/flaky.err"
kept=$(ls "$work"/flaky/points/*.json | wc -l)
planned=$("$emosweep" --quick --replicas 2 --contributions 20000 --streams paper --plan-only --out "$work/plan" |
  sed -n 's/.* \([0-9][0-9]*\) points, .*/\1/p')
[ -n "$planned" ] || fail "emosweep --plan-only does not say how many points it plans"
[ "$kept" -eq $((planned - 2)) ] || fail "failing tasks: $kept points' JSON kept, expected the $((planned - 2)) that finished"
[ ! -e "$work/flaky/sweep.csv" ] || fail "failing tasks: a sweep.csv was written beside failed points"
limited "$emosweep" --quick --replicas 2 --contributions 20000 --streams paper "${slurm[@]}" --reuse --out "$work/flaky" \
  > "$work/reuse.out" 2>&1 || { cat "$work/reuse.out" >&2; fail "the --reuse run after the failing tasks failed"; }
grep -q '\[2/2 ' "$work/reuse.out" && ! grep -q '\[3/' "$work/reuse.out" \
  || fail "--reuse ran other than the two points that had failed"
same_figures "--reuse after failing tasks" "$work/flaky/sweep.csv" 2

# Interrupted while its array runs (SIGTERM once a task has finished; the R = 1 points, started
# last as the cheapest, never end): the array is cancelled, one line says so, exit 1, and what
# finished is kept.
cat > "$work/slow_emocosim" <<SLOW
#!/bin/bash
case " \$* " in *" --replicas 1 "*) sleep 60 ;; esac
exec "$emocosim" "\$@"
SLOW
chmod +x "$work/slow_emocosim"
# (timeout(1) passes the test's SIGTERM on to emosweep.)
timeout --kill-after=15 100 "$emosweep" --quick --replicas 1,2 --contributions 20000 --streams paper "${slurm[@]}" --emocosim "$work/slow_emocosim" \
  --out "$work/interrupted" > "$work/interrupted.out" 2> "$work/interrupted.err" &
sweep_pid=$!
for _ in $(seq 150); do
  grep -q '^  \[1/24 ' "$work/interrupted.out" 2>/dev/null && break
  sleep 0.2
done
grep -q '^  \[1/24 ' "$work/interrupted.out" || fail "an interrupted sweep: no task finished within 30 s"
kill -TERM $sweep_pid
wait $sweep_pid
rc=$?
expect_one_line "an interrupted sweep" $rc 1 "$work/interrupted.err" \
  '^emosweep: slurm: interrupted by signal 15: job [0-9]+ \(emosweep\) cancelled; ([1-9]|1[0-9]|2[0-3]) of 24 tasks finished, their outputs kept$'
for _ in $(seq 25); do [ -z "$(squeue -h)" ] && break; sleep 0.2; done
[ -z "$(squeue -h)" ] || fail "an interrupted sweep: its array still runs: $(squeue -h | head -3)"
[ "$(ls "$work"/interrupted/points/*.json 2>/dev/null | wc -l)" -ge 1 ] \
  || fail "an interrupted sweep: the points that finished were not kept"

limited "$emosweep" --quick --replicas 1 --contributions 20000 --streams paper --launcher slurm --slurm-partition nopartition \
  --out "$work/refused" > /dev/null 2> "$work/refused.err"
expect_one_line "a refused submission" "$?" 1 "$work/refused.err" \
  '^emosweep: slurm: sbatch refused job array emosweep \(12 tasks, exit 1\): .*[Ii]nvalid partition'

# The QUICK report: its co-simulations through Slurm, on the local run's multicore measurements
# (--reuse takes multicore.csv; they are this machine's timings, not the launcher's business),
# must give the same comparison.csv.
report=(--quick --multicore-cycles 1 --no-realtime)
limited "$emoreport" "${report[@]}" --launcher local --out "$work/report_local" > "$work/report_local.out" 2>&1 \
  || { cat "$work/report_local.out" >&2; fail "the local QUICK report failed"; }
mkdir -p "$work/report_slurm"
cp "$work/report_local/multicore.csv" "$work/report_slurm/"
limited "$emoreport" "${report[@]}" "${slurm[@]}" --reuse --out "$work/report_slurm" > "$work/report_slurm.out" 2>&1 \
  || { cat "$work/report_slurm.out" >&2; fail "the QUICK report through Slurm failed"; }
cosims=$(ls "$work"/report_local/cosim/*.json | wc -l)
[ "$(ls "$work"/report_slurm/cosim/slurm/task_*.status.* 2>/dev/null | wc -l)" -eq "$cosims" ] \
  || fail "the report's $cosims co-simulations did not each run as an array task"
diff "$work/report_local/comparison.csv" "$work/report_slurm/comparison.csv" >&2 \
  || fail "the report through Slurm differs from the local launcher's"
echo "ok: QUICK report through Slurm: $cosims co-simulations as array tasks, the same comparison.csv as local"

# make regress: each suite x seed an array task, its JUnit read back from its own file. A stand-in
# suite that fails one testcase under seed 2 must give the same table and replay lines either way.
echo "stand_in $here/../regress_stand_in_suite.sh" > "$work/suites.txt"
for launcher in local slurm; do
  args=(--launcher local)
  [ $launcher = slurm ] && args=("${slurm[@]}")
  limited "$emoregress" --seeds 3 --suites "$work/suites.txt" --out "$work/regress_$launcher" "${args[@]}" \
    > "$work/regress_$launcher.out" 2>&1
  rc=$?
  [ $rc -eq 1 ] || { cat "$work/regress_$launcher.out" >&2; fail "emoregress --launcher $launcher: exit $rc, expected 1"; }
  grep -E '^  stand_in |^FAILED ' "$work/regress_$launcher.out" > "$work/regress_$launcher.table"
  grep -q '^  stand_in  *2/2  *1/2  *2/2$' "$work/regress_$launcher.table" \
    || { cat "$work/regress_$launcher.out" >&2; fail "emoregress --launcher $launcher: not the stand-in's table"; }
done
grep -q "a Slurm job array on partition emo" "$work/regress_slurm.out" || fail "emoregress did not run as a Slurm job array"
[ "$(ls "$work"/regress_slurm/slurm/task_*.status.* | wc -l)" -eq 3 ] || fail "emoregress: not one array task per seed"
diff "$work/regress_local.table" "$work/regress_slurm.table" >&2 \
  || fail "emoregress: the table and replay lines differ between the launchers"
echo "ok: emoregress through Slurm: 3 seeds as 3 array tasks, the same table and replay line as local"

mkdir -p "$work/no_slurm_path"
# (The exit status is taken at once: a $(...) among the arguments would reset $? first.)
for tool in "$emosweep" "$emoreport" "$emoregress"; do
  name=$(basename "$tool")
  limited env PATH="$work/no_slurm_path" "$tool" --launcher slurm --out "$work/nosbatch" \
    $([ "$name" = emoregress ] && echo --suites "$work/suites.txt") > /dev/null 2> "$work/nosbatch.err"
  rc=$?
  expect_one_line "$name without sbatch" $rc 1 "$work/nosbatch.err" "^$name: --launcher slurm: sbatch is not on PATH"
  limited "$tool" --launcher pbs --out "$work/bad" > /dev/null 2> "$work/bad.err"
  rc=$?
  expect_one_line "$name --launcher pbs" $rc 2 "$work/bad.err" "^$name: --launcher 'pbs': not local or slurm"
  limited "$tool" --launcher slurm --slurm-args "--time=5 --array=0-3" --out "$work/bad" > /dev/null 2> "$work/bad.err"
  rc=$?
  expect_one_line "$name --slurm-args with --array" $rc 2 "$work/bad.err" \
    "^$name: --slurm-args '--time=5 --array=0-3': --array is the launcher's own"
  limited "$tool" --slurm-partition emo --out "$work/bad" > /dev/null 2> "$work/bad.err"
  rc=$?
  expect_one_line "$name --slurm-partition without slurm" $rc 2 "$work/bad.err" \
    "^$name: --slurm-partition needs --launcher slurm"
done
