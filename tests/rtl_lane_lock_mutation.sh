#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The lane lock's mutation check (docs/design.md §4): emo_processor takes a beat only in a cycle
# of its lane's phase; a processor that takes beats regardless of phase must fail the backpressure
# tests, where gaps in FIFO-in put beats out of step with the phase. (Fed on every edge, beat n is
# taken at cycle n either way, so the smooth tests cannot tell.)
#
# In a scratch copy of the working tree (the tree and its build/ are only read) this configures a
# build with processor models for 1 and 2 replicas and the RTL's assertions off (so that the tests'
# own comparisons must catch the mutant, not LockedBeatTakenInPhase), builds test_emo_rtl on one
# core, runs the backpressure tests on the unmutated RTL (they must pass), then on the mutant (they
# must fail).
#
#   tests/rtl_lane_lock_mutation.sh      # it verilates and compiles the models
#
# Exit status: 0 when the mutant is caught, 1 when it survives, 2 when the check cannot run (the
# build fails, the mutated line is no longer in hdl/emo_processor.sv, the unmutated RTL fails).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
scratch=$(mktemp -d /tmp/emocosim_lane_lock_mutation.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
fail_setup() { echo "rtl_lane_lock_mutation: $*" >&2; exit 2; }

# The lane lock is the second line of take_beat's assignment; the mutant drops it.
original='                       (lanes_free || beat_lane_q == phase_q);'
mutant="                       1'b1;"
filter='Replicas/EmoProcessorRtl.BackpressureChangesNothing/R1:Replicas/EmoProcessorRtl.BackpressureChangesNothing/R2'

# The working tree's files as they stand, tracked and new, without what git ignores (build trees,
# generated traces).
mkdir -p "$scratch/src"
(cd "$root" && git ls-files -z --cached --others --exclude-standard |
   while IFS= read -r -d '' f; do [[ -f $f ]] && printf '%s\0' "$f"; done |
   tar --null -T - -cf -) | tar -xf - -C "$scratch/src"

rtl="$scratch/src/hdl/emo_processor.sv"
[[ $(grep -cxF -- "$original" "$rtl") == 1 ]] ||
  fail_setup "the lane lock's line is not in hdl/emo_processor.sv as expected: $original"

echo "configuring a build with processor models for 1 and 2 replicas, assertions off"
cmake -S "$scratch/src" -B "$scratch/build" -DCMAKE_BUILD_TYPE=Release \
  -DEMO_PROCESSOR_REPLICAS="1;2" -DEMO_UNGATED_REPLICAS=2 -DEMO_RTL_ASSERT=OFF \
  >"$scratch/configure.log" 2>&1 || { tail -20 "$scratch/configure.log"; fail_setup "configure failed"; }

build() {  # $1: what is being built, for the log
  echo "building test_emo_rtl ($1) on one core"
  cmake --build "$scratch/build" -j 1 --target test_emo_rtl >"$scratch/build.log" 2>&1 ||
    { tail -30 "$scratch/build.log"; fail_setup "the build of $1 failed"; }
}

run_tests() {  # prints the summary; status 0 when every selected test passes
  local log="$scratch/run.log" status=0
  ( "$scratch/build/tests/test_emo_rtl" --gtest_filter="$filter" >"$log" 2>&1 ) 2>/dev/null || status=$?
  grep -E '^\[ +(OK|FAILED) +\] .*\([0-9]+ ms\)$' "$log" | sed 's/^/  /' || true
  grep -m 2 -A 2 -E ': Failure$' "$log" | sed 's/^/    /' || true
  return "$status"
}

build "the unmutated RTL"
run_tests || fail_setup "the unmutated RTL fails the backpressure tests"

MUTANT=$mutant ORIGINAL=$original perl -e '
  my ($path) = @ARGV;
  open(my $in, "<", $path) or die; my $text = do { local $/; <$in> }; close $in;
  $text =~ s/^\Q$ENV{ORIGINAL}\E$/$ENV{MUTANT}/m or die "no match\n";
  open(my $out, ">", $path) or die; print $out $text; close $out;' "$rtl"
echo "mutant: beats taken regardless of phase"
echo "  $mutant"

build "the mutant"
if run_tests; then
  echo "SURVIVED: the backpressure tests pass on a processor that ignores the lane's phase"
  exit 1
fi
echo "killed: the backpressure tests fail on a processor that ignores the lane's phase"
