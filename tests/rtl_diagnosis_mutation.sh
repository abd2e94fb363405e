#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The diagnosis on real bugs (docs/design.md §6, "When a result is wrong"): mutant processor models
# built from patched copies of the RTL, a short trace run on each, and the diagnosis's first line
# required to name the mutated unit (the lane, for the lane mix-up). On each mutant it also
# requires --wave-on-mismatch's dump to show the wrong result leaving its replica, and the replay
# command the diagnosis prints to name the same unit at the same contribution.
#
# In a scratch copy of the working tree (the tree and its build/ are only read) this configures a
# build with processor models for 1 and 2 replicas, builds emocosim, runs the trace on the
# unmutated RTL (it must pass), then applies each mutant to a fresh copy of its file and rebuilds.
#
#   tests/rtl_diagnosis_mutation.sh      # it verilates and compiles the models five times
#
# Exit status: 0 when every diagnosis names its unit, 1 when one does not, 2 when the check cannot
# run (a build fails, a mutated line is no longer in its file, the unmutated RTL fails).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
scratch=$(mktemp -d /tmp/emocosim_diagnosis_mutation.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
fail_setup() { echo "rtl_diagnosis_mutation: $*" >&2; exit 2; }
jobs=${EMO_MUTATION_JOBS:-2}
# ccache (the build's compiler launcher when present) then sees paths relative to the scratch
# copy, the same from one run to the next, and the unchanged sources hit its cache.
export CCACHE_BASEDIR=$scratch
started=$SECONDS

trace=workload/traces/agent_simple_stressed_0.1.bin  # 3 cycles of about 1500 contributions
run_args=(run --trace "$trace" --platform stratix4-pcie --replicas 2 --no-progress)

# The working tree's files as they stand, tracked and new, without what git ignores.
mkdir -p "$scratch/src"
(cd "$root" && git ls-files -z --cached --others --exclude-standard |
   while IFS= read -r -d '' f; do [[ -f $f ]] && printf '%s\0' "$f"; done |
   tar --null -T - -cf -) | tar -xf - -C "$scratch/src"
mkdir -p "$scratch/pristine"
cp "$scratch/src/hdl/"*.sv "$scratch/pristine/"

echo "configuring a build with processor models for 1 and 2 replicas"
cmake -S "$scratch/src" -B "$scratch/build" -DCMAKE_BUILD_TYPE=Release \
  -DEMO_PROCESSOR_REPLICAS="1;2" -DEMO_UNGATED_REPLICAS=1 \
  >"$scratch/configure.log" 2>&1 || { tail -20 "$scratch/configure.log"; fail_setup "configure failed"; }

build() {  # $1: what is being built, for the log
  local t=$SECONDS
  cmake --build "$scratch/build" -j "$jobs" --target emocosim >"$scratch/build.log" 2>&1 ||
    { tail -30 "$scratch/build.log"; fail_setup "the build of $1 failed"; }
  echo "  built emocosim ($1) in $((SECONDS - t)) s"
}

# mutate FILE PERL_SUBSTITUTION: the pristine FILE with one substitution that must match once.
mutate() {
  cp "$scratch/pristine/"*.sv "$scratch/src/hdl/"
  SUBST=$2 perl -e '
    my ($path) = @ARGV;
    open(my $in, "<", $path) or die; my $text = do { local $/; <$in> }; close $in;
    my $n = eval "\$text =~ $ENV{SUBST}"; die $@ if $@;
    exit 3 unless $n == 1;
    open(my $out, ">", $path) or die; print $out $text; close $out;' "$scratch/src/hdl/$1" ||
    fail_setup "hdl/$1 no longer has the line the mutant changes: $2"
}

emocosim="$scratch/build/emocosim"
cd "$scratch/src"

echo "the unmutated RTL"
build "the unmutated RTL"
"$emocosim" "${run_args[@]}" >"$scratch/clean.txt" 2>&1 ||
  { tail -5 "$scratch/clean.txt"; fail_setup "the unmutated RTL fails the trace"; }
"$emocosim" "${run_args[@]}" --wave-on-mismatch "$scratch/none.fst" >/dev/null 2>"$scratch/none.err" ||
  fail_setup "--wave-on-mismatch fails a clean run"
[[ ! -e $scratch/none.fst ]] || fail_setup "--wave-on-mismatch wrote a dump of a clean run"

survivors=0
# check NAME EXPECTED: runs the trace on the mutant built last and checks its diagnosis.
check() {
  local name=$1 expected=$2 out="$scratch/$1.txt" wave="$scratch/$1.fst" status=0
  "$emocosim" "${run_args[@]}" --results "$scratch/$name.csv" --json "$scratch/$name.json" \
    --wave-on-mismatch "$wave" >"$out" 2>"$scratch/$name.err" || status=$?
  local first
  first=$(grep -m 1 -E '^    diagnosis 1: ' "$out" | sed 's/^    diagnosis 1: //' || true)
  local mismatched
  mismatched=$(grep -E '^    results ' "$out" | awk '{s += $7} END {print s + 0}')
  echo "  exit $status, $mismatched wrong results; diagnosis 1: ${first:0:240}"
  if [[ $status != 1 || -z $first ]]; then
    echo "  SURVIVED: no diagnosis"; survivors=$((survivors + 1)); return
  fi
  if [[ $first != *"$expected"* ]]; then
    echo "  WRONG UNIT: the first line does not name '$expected'"; survivors=$((survivors + 1)); return
  fi
  # The dump shows the wrong result leaving its replica with its tag.
  local replica tag es
  read -r replica tag es < <(python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
g = next(x for c in d["cycles"] for x in c.get("diagnoses", []))
print(g["replica"], g["tag"], int(g["es"], 16))' "$scratch/$name.json")
  fst2vcd -f "$wave" -o "$scratch/$name.vcd" >/dev/null 2>&1 || { echo "  NO DUMP"; survivors=$((survivors + 1)); return; }
  if ! python3 - "$scratch/$name.vcd" "$replica" "$tag" "$es" <<'EOF'
import sys
path, replica, tag, es = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
scope, ids, want = [], {}, f"gen_replica[{replica}].u_operator."
values, seen = {}, False
for line in open(path):
    w = line.split()
    if not w: continue
    if w[0] == "$scope": scope.append(w[2])
    elif w[0] == "$upscope": scope.pop()
    elif w[0] == "$var":
        name = ".".join(scope + [w[4]])
        for s in ("valid_o", "tag_o", "es_o"):
            if name.endswith(want + s): ids[w[3]] = s
    elif w[0].startswith("#"):
        if values.get("valid_o") == 1 and values.get("tag_o") == tag and values.get("es_o") == es:
            seen = True
    elif line[0] in "01" and line[1:].strip() in ids: values[ids[line[1:].strip()]] = int(line[0])
    elif line[0] == "b" and len(w) == 2 and w[1] in ids: values[ids[w[1]]] = int(w[0][1:], 2)
sys.exit(0 if seen else 1)
EOF
  then
    echo "  THE DUMP does not show replica $replica's wrong result (tag $tag)"; survivors=$((survivors + 1)); return
  fi
  # The replay command it printed names the same unit at the same contribution. (Its values may
  # differ where the bug reads a neighbour: alone, the lane mix-up adds lane 4's idle sum.)
  local command replay_first named replay_named
  command=$(grep -m 1 -E '^      replay: ' "$out" | sed 's/^      replay: //')
  replay_first=$(eval "$command" 2>&1 | head -1 || true)
  named=$(grep -o 'first difference in [^:]*' <<<"$first" || true)
  replay_named=$(grep -o 'first difference in [^:]*' <<<"$replay_first" || true)
  if [[ -z $named || $replay_named != "$named" ]]; then
    echo "  THE REPLAY differs: $replay_first"; survivors=$((survivors + 1)); return
  fi
  echo "  named: $expected; the dump shows it; the replay agrees"
}

echo "mutant: a rounding error in fp_mul (its sticky bit dropped: products just above a halfway point round down)"
# (The dropped bits stay in the expression, ANDed away: -Wall would refuse them unused.)
mutate fp_mul.sv 's/(\.mag\.sticky\s*=\s*)(\|[^;]+);/${1}1'"'"'b0 \& ($2);/'
build "the fp_mul mutant"
check fp_mul "fp_mul "

echo "mutant: a wrong sticky bit in fp_div (set when the final remainder is zero, not when it is not)"
mutate fp_div.sv "s/(\\bsticky\\s*=\\s*[^;]*?)!=(\\s*'0;)/\${1}==\${2}/"
build "the fp_div mutant"
check fp_div "fp_div u_quotient in emo_tanh"

echo "mutant: exp table entry e^0 one binary32 ulp high (2^40 in its Q63)"
mutate fp_exp_tables_pkg.sv "s/7'd48: exp_t1 = 64'h8000000000000000;/7'd48: exp_t1 = 64'h8000010000000000;/"
build "the fp_exp mutant"
check fp_exp "fp_exp u_exp in emo_tanh"

echo "mutant: an accumulator lane mix-up (lane 3's contributions added to lane 4's latest sum)"
# (lane_q and lane_sums_q, the dump's lane counter and lane sums, are declared further down;
# Verilator resolves the names over the whole module.)
mutate emo_operator.sv 's/(acc_a = \(c_valid && marks_at_j\.first\) \? emo_pkg::FpNegZero : )lane_sum;/${1}((lane_q == LaneWidth\x27(3)) ? lane_sums_q[4] : lane_sum);/'
build "the lane mix-up mutant"
check lane_mixup "the accumulator's lane 3 in emo_operator"

echo "the diagnosis check took $((SECONDS - started)) s"
if ((survivors > 0)); then
  echo "FAILED: $survivors of 4 mutants not diagnosed as they should be"
  exit 1
fi
echo "every mutant diagnosed: its unit (or lane) named on the first line"
