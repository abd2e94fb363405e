#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Mutation check of the firmware's tests: each mutant is firmware/emo_firmware.c with one
# deliberate fault, built with tests/test_firmware.cpp in a scratch copy of the tree (the working
# tree is only read), and every test case is run on it alone. A mutant is killed when at least one
# case fails on it. Prints each mutant with the cases that kill it, then each case with the number
# of mutants it kills, so that both "every mutant is caught" and "every case catches something"
# can be read off.
#
#   tests/firmware_mutations.sh [-v]     # -v: every killing case and the compiler's warnings
#
# Exit status: 0 when the unmutated firmware passes and every mutant is killed, 1 when a mutant
# survives, 2 when the check itself cannot run (no compiler or GoogleTest, a mutation whose text
# is no longer in the firmware, the unmutated firmware failing its tests).
# Needs gcc, g++, perl and libgtest-dev.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
verbose=0
[[ ${1:-} == -v ]] && verbose=1

scratch=$(mktemp -d /tmp/emocosim_firmware_mutations.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$scratch/src"
cp -r "$root/core" "$root/firmware" "$root/tests" "$scratch/src/"
source_c="$scratch/src/firmware/emo_firmware.c"
pristine="$scratch/emo_firmware.c.orig"
cp "$source_c" "$pristine"

CFLAGS=(-std=c99 -O1 -Wall -Wextra -Wpedantic -I"$scratch/src")
CXXFLAGS=(-std=c++17 -O1 -Wall -Wextra -I"$scratch/src")
LIBS=(-lgtest_main -lgtest -lz -pthread)  # -lz: core/crc32 is zlib's

fail_setup() { echo "firmware_mutations: $*" >&2; exit 2; }

# ---- The mutants: a name, the exact text of the firmware it replaces (once), and the replacement.
names=() froms=() tos=()
mutant() { names+=("$1"); froms+=("$2"); tos+=("$3"); }

mutant "engines started in the other order" \
'  IOWR(hal, EMO_RESULT_BASE, EMO_RESULT_CONTROL, EMO_CONTROL_START | EMO_CONTROL_IRQ_ENABLE);
  IOWR(hal, EMO_STREAM_BASE, EMO_STREAM_CONTROL, EMO_CONTROL_START | EMO_CONTROL_IRQ_ENABLE);' \
'  IOWR(hal, EMO_STREAM_BASE, EMO_STREAM_CONTROL, EMO_CONTROL_START | EMO_CONTROL_IRQ_ENABLE);
  IOWR(hal, EMO_RESULT_BASE, EMO_RESULT_CONTROL, EMO_CONTROL_START | EMO_CONTROL_IRQ_ENABLE);'
mutant "COMMAND read before POINTER" \
'  message.pointer = IORD(hal, EMO_MBOX_CMD_BASE, EMO_MBOX_POINTER);
  message.command = IORD(hal, EMO_MBOX_CMD_BASE, EMO_MBOX_COMMAND);' \
'  message.command = IORD(hal, EMO_MBOX_CMD_BASE, EMO_MBOX_COMMAND);
  message.pointer = IORD(hal, EMO_MBOX_CMD_BASE, EMO_MBOX_POINTER);'
mutant "response COMMAND written before POINTER" \
'  IOWR(hal, EMO_MBOX_RESP_BASE, EMO_MBOX_POINTER, response.detail);
  IOWR(hal, EMO_MBOX_RESP_BASE, EMO_MBOX_COMMAND, response.code);' \
'  IOWR(hal, EMO_MBOX_RESP_BASE, EMO_MBOX_COMMAND, response.code);
  IOWR(hal, EMO_MBOX_RESP_BASE, EMO_MBOX_POINTER, response.detail);'
mutant "run's detail taken from the descriptor, not COUNT_DONE" \
'make_response(EMO_RESP_OK, IORD(hal, EMO_RESULT_BASE, EMO_RESULT_COUNT_DONE))' \
'make_response(EMO_RESP_OK, descriptor[EMO_DESC_RESULTS])'
mutant "no clear of the stream engine's STATUS" \
'  IOWR(hal, EMO_STREAM_BASE, EMO_STREAM_STATUS, STATUS_CLEAR_ALL);' ''
mutant "no clear of the result engine's STATUS" \
'  IOWR(hal, EMO_RESULT_BASE, EMO_RESULT_STATUS, STATUS_CLEAR_ALL);' ''
mutant "no abort after a failed stage" \
'    abort_engines(hal);
    return failure;' \
'    return failure;'
mutant "result engine aborted before the stream engine" \
'  IOWR(hal, EMO_STREAM_BASE, EMO_STREAM_CONTROL, EMO_CONTROL_ABORT);
  IOWR(hal, EMO_RESULT_BASE, EMO_RESULT_CONTROL, EMO_CONTROL_ABORT);' \
'  IOWR(hal, EMO_RESULT_BASE, EMO_RESULT_CONTROL, EMO_CONTROL_ABORT);
  IOWR(hal, EMO_STREAM_BASE, EMO_STREAM_CONTROL, EMO_CONTROL_ABORT);'
mutant "writes into a full response mailbox" \
'  wait_for_response_space(hal);
  /* POINTER then COMMAND' \
'  /* POINTER then COMMAND'
mutant "polls the full response mailbox without sleeping" \
'(void)wait_irq(hal, NO_IRQ_LINES, EMO_FW_RESPONSE_POLL_CYCLES);' ''
mutant "replicas = 0 accepted" \
'replicas == 0u || replicas > EMO_FW_MAX_REPLICAS' 'replicas > EMO_FW_MAX_REPLICAS'
mutant "more than 16 replicas accepted" \
'replicas == 0u || replicas > EMO_FW_MAX_REPLICAS ||' 'replicas == 0u ||'
mutant "more replicas than the processor has accepted" \
' ||
      replicas > IORD(hal, EMO_SYS_BASE, EMO_SYS_REPLICAS)' ''
mutant "replica limit off by one (16 refused)" \
'replicas > EMO_FW_MAX_REPLICAS' 'replicas >= EMO_FW_MAX_REPLICAS'
mutant "processor's replica count off by one (all of them refused)" \
'replicas > IORD(hal, EMO_SYS_BASE, EMO_SYS_REPLICAS)' 'replicas >= IORD(hal, EMO_SYS_BASE, EMO_SYS_REPLICAS)'
mutant "beats = 0 accepted" \
'  if (descriptor[EMO_DESC_BEATS] == 0u) {
    return EMO_DESC_BEATS;
  }' ''
mutant "bytes = 0 accepted" \
'  if (descriptor[EMO_DESC_BYTES] == 0u) {
    return EMO_DESC_BYTES;
  }' ''
mutant "results = 0 accepted" \
'  if (descriptor[EMO_DESC_RESULTS] == 0u) {
    return EMO_DESC_RESULTS;
  }' ''
mutant "results checked before beats (the later invalid word named)" \
'  if (descriptor[EMO_DESC_BEATS] == 0u) {
    return EMO_DESC_BEATS;
  }
  if (descriptor[EMO_DESC_BYTES] == 0u) {
    return EMO_DESC_BYTES;
  }
  if (descriptor[EMO_DESC_RESULTS] == 0u) {
    return EMO_DESC_RESULTS;
  }' \
'  if (descriptor[EMO_DESC_RESULTS] == 0u) {
    return EMO_DESC_RESULTS;
  }
  if (descriptor[EMO_DESC_BEATS] == 0u) {
    return EMO_DESC_BEATS;
  }
  if (descriptor[EMO_DESC_BYTES] == 0u) {
    return EMO_DESC_BYTES;
  }'
mutant "unaligned descriptor pointer accepted" \
'if (offset % WORD_BYTES != 0u || bytes > EMO_ONCHIP_RAM_SIZE) {' 'if (bytes > EMO_ONCHIP_RAM_SIZE) {'
mutant "descriptor at the end of RAM refused (off by one)" \
'return offset <= EMO_ONCHIP_RAM_SIZE - bytes;' 'return offset < EMO_ONCHIP_RAM_SIZE - bytes;'
mutant "descriptor pointer not checked" \
'  if (!block_fits_in_ram(pointer, DESCRIPTOR_BYTES)) {' '  if (!block_fits_in_ram(pointer, DESCRIPTOR_BYTES) && 0) {'
mutant "FORM word not checked" \
'  if (descriptor[EMO_DESC_FORM] != EMO_STREAM_FORM_PAPER &&' '  if (0 &&'
mutant "FORM word not programmed" \
'  IOWR(hal, EMO_STREAM_BASE, EMO_STREAM_FORM, descriptor[EMO_DESC_FORM]);
' ''
mutant "TBL1 served as an unknown command" \
'    case EMO_CMD_LOAD_TABLE:
      return load_table(hal, message->pointer);
' ''
mutant "table descriptor pointer not checked" \
'  if (!block_fits_in_ram(pointer, TABLE_DESCRIPTOR_BYTES)) {' '  if (0) {'
mutant "a table deeper than the port accepted (off by one)" \
'entries > IORD(hal, EMO_TABLE_BASE, EMO_TABLE_DEPTH) ||' 'entries > IORD(hal, EMO_TABLE_BASE, EMO_TABLE_DEPTH) + 1u ||'
mutant "table entries' address not checked" \
'  if (!block_fits_in_ram(descriptor[EMO_TDESC_ADDRESS], entries * TABLE_ENTRY_BYTES)) {' '  if (0) {'
mutant "table not cleared before the load" \
'  set_state(hal, EMO_FW_STATE_LOAD_TABLE);
  IOWR(hal, EMO_TABLE_BASE, EMO_TABLE_CONTROL, EMO_TABLE_CONTROL_CLEAR);' '  set_state(hal, EMO_FW_STATE_LOAD_TABLE);'
mutant "the table's first word skipped" \
'for (index = 0u; index < words; ++index) {' 'for (index = 1u; index < words; ++index) {'
mutant "table port STATUS not checked" \
'if ((IORD(hal, EMO_TABLE_BASE, EMO_TABLE_STATUS) & EMO_STATUS_ERROR) != 0u) {' 'if (0) {'
mutant "table entry count not checked" \
'} else if (IORD(hal, EMO_TABLE_BASE, EMO_TABLE_ENTRIES) != entries) {' '} else if (0) {'
mutant "table CRC-32 not checked" \
'} else if (IORD(hal, EMO_TABLE_BASE, EMO_TABLE_CRC) != descriptor[EMO_TDESC_CRC]) {' '} else if (0) {'
mutant "a failed table load left loaded" \
'    IOWR(hal, EMO_TABLE_BASE, EMO_TABLE_CONTROL, EMO_TABLE_CONTROL_CLEAR);
    return make_response(EMO_RESP_ERR_TABLE, fault);' '    return make_response(EMO_RESP_ERR_TABLE, fault);'
mutant "CRC programmed with the sequence number" \
'EMO_STREAM_CRC, descriptor[EMO_DESC_CRC]' 'EMO_STREAM_CRC, descriptor[EMO_DESC_SEQUENCE]'
mutant "host address high word programmed with the low word" \
'EMO_RESULT_HOST_HI, descriptor[EMO_DESC_HOST_HI]' 'EMO_RESULT_HOST_HI, descriptor[EMO_DESC_HOST_LO]'
mutant "a timeout always names WAIT_STREAM" \
'make_response(EMO_RESP_ERR_TIMEOUT, stage->wait_state)' 'make_response(EMO_RESP_ERR_TIMEOUT, EMO_FW_STATE_WAIT_STREAM)'
mutant "an engine error always reported as a stream error" \
'make_response(stage->error_response, status)' 'make_response(EMO_RESP_ERR_STREAM, status)'
mutant "DONE looked at before ERROR" \
'    if ((status & EMO_STATUS_ERROR) != 0u) {
      *failure = make_response(stage->error_response, status);
      return 0;
    }
    if ((status & EMO_STATUS_DONE) != 0u) {
      return 1;
    }' \
'    if ((status & EMO_STATUS_DONE) != 0u) {
      return 1;
    }
    if ((status & EMO_STATUS_ERROR) != 0u) {
      *failure = make_response(stage->error_response, status);
      return 0;
    }'
mutant "no message interrupt enabled at boot" \
'  IOWR(hal, EMO_MBOX_CMD_BASE, EMO_MBOX_INTMASK, EMO_MBOX_INT_MESSAGE);' ''
mutant "the result engine started without its interrupt" \
'EMO_RESULT_CONTROL, EMO_CONTROL_START | EMO_CONTROL_IRQ_ENABLE' 'EMO_RESULT_CONTROL, EMO_CONTROL_START'
mutant "the stream engine started without its interrupt" \
'EMO_STREAM_CONTROL, EMO_CONTROL_START | EMO_CONTROL_IRQ_ENABLE' 'EMO_STREAM_CONTROL, EMO_CONTROL_START'
mutant "no timeout on the stream stage" \
'wait_for_engine(hal, &stream, timeout, &failure)' 'wait_for_engine(hal, &stream, WAIT_FOREVER, &failure)'
mutant "no timeout on the result stage" \
'wait_for_engine(hal, &result, timeout, &failure)' 'wait_for_engine(hal, &result, WAIT_FOREVER, &failure)'
mutant "no bound on spurious wake-ups" \
'    if (spurious_wakeups == EMO_FW_MAX_SPURIOUS_WAKEUPS) {' '    if (spurious_wakeups == EMO_FW_MAX_SPURIOUS_WAKEUPS && 0) {'
mutant "the stage timeout wraps instead of saturating" \
'  if (stream_bytes > max_bytes) {
    return UINT32_MAX;
  }' ''
mutant "the stage timeout without its base" \
'  return EMO_FW_TIMEOUT_BASE_CYCLES + EMO_FW_TIMEOUT_CYCLES_PER_BYTE * stream_bytes;' \
'  return EMO_FW_TIMEOUT_CYCLES_PER_BYTE * stream_bytes;'
mutant "idle wait with a timeout" \
'(void)wait_irq(hal, IRQ_MASK(EMO_IRQ_MBOX_CMD), WAIT_FOREVER);' '(void)wait_irq(hal, IRQ_MASK(EMO_IRQ_MBOX_CMD), 1000u);'
mutant "no STATUS re-check after an idle wake-up" \
'  while ((IORD(hal, EMO_MBOX_CMD_BASE, EMO_MBOX_STATUS) & EMO_MBOX_STATUS_PENDING) == 0u) {' \
'  if ((IORD(hal, EMO_MBOX_CMD_BASE, EMO_MBOX_STATUS) & EMO_MBOX_STATUS_PENDING) == 0u) {'
mutant "the served command not shown in FW_COMMAND" \
'  IOWR(hal, EMO_SYS_BASE, EMO_SYS_FW_COMMAND, message.command);' ''
mutant "no DECODE state" \
'    set_state(hal, EMO_FW_STATE_DECODE);' ''
mutant "no PROGRAM state" \
'  set_state(hal, EMO_FW_STATE_PROGRAM);' ''
mutant "PING answered without its echo" \
'make_response(EMO_RESP_OK, message->pointer)' 'make_response(EMO_RESP_OK, 0u)'
mutant "an unknown command answered without naming it" \
'make_response(EMO_RESP_ERR_UNKNOWN_CMD, message->command)' 'make_response(EMO_RESP_ERR_UNKNOWN_CMD, 0u)'
mutant "SHUTDOWN not answered" \
'    respond(hal, serve(hal, &message));
    if (message.command == EMO_CMD_SHUTDOWN) {' \
'    if (message.command != EMO_CMD_SHUTDOWN) respond(hal, serve(hal, &message));
    if (message.command == EMO_CMD_SHUTDOWN) {'
mutant "SHUTDOWN does not stop the firmware" \
'      halt(hal);
      return 0;' \
'      halt(hal);'
mutant "the mailbox interrupt left enabled at halt" \
'  IOWR(hal, EMO_MBOX_CMD_BASE, EMO_MBOX_INTMASK, 0u);' ''
mutant "no HALTED state" \
'  set_state(hal, EMO_FW_STATE_HALTED);' ''

# Writes mutant $1 into the scratch copy's firmware, from the pristine text.
apply_mutant() {
  local i=$1
  cp "$pristine" "$source_c"
  FROM=${froms[$i]} TO=${tos[$i]} perl -e '
    my ($path) = @ARGV; my $from = $ENV{FROM};
    open(my $in, "<", $path) or die "cannot read $path\n";
    my $text = do { local $/; <$in> }; close $in;
    my $count = () = $text =~ /\Q$from\E/g;
    die "matches $count times\n" unless $count == 1;
    $text =~ s/\Q$from\E/$ENV{TO}/;
    open(my $out, ">", $path) or die "cannot write $path\n";
    print $out $text; close $out;' "$source_c" 2>"$scratch/perl.txt" ||
    fail_setup "mutant '${names[$i]}': its text $(cat "$scratch/perl.txt") in firmware/emo_firmware.c"
  if cmp -s "$pristine" "$source_c"; then fail_setup "mutant '${names[$i]}' changes nothing"; fi
}

# Every mutation must still apply before anything is built: a firmware change that moved one
# is reported at once.
for i in "${!names[@]}"; do apply_mutant "$i"; done
cp "$pristine" "$source_c"

# ---- Build the test once, then the pristine firmware, which must pass every case.
command -v gcc >/dev/null && command -v g++ >/dev/null && command -v perl >/dev/null ||
  fail_setup "needs gcc, g++ and perl"
g++ "${CXXFLAGS[@]}" -c "$scratch/src/tests/test_firmware.cpp" -o "$scratch/test_firmware.o" ||
  fail_setup "tests/test_firmware.cpp does not build (libgtest-dev installed?)"
# The fake table port computes CRC-32 as the platform's does.
g++ "${CXXFLAGS[@]}" -c "$scratch/src/core/crc32.cpp" -o "$scratch/crc32.o" || fail_setup "core/crc32.cpp does not build"

build_firmware() {  # the scratch copy's firmware as it stands into $binary; "$@": extra C flags
  local warnings="$scratch/warnings.txt"
  gcc "${CFLAGS[@]}" "$@" -c "$source_c" -o "$scratch/emo_firmware.o" 2>"$warnings" || return 1
  [[ $verbose == 1 && -s $warnings ]] && sed 's/^/      /' "$warnings"
  g++ "$scratch/test_firmware.o" "$scratch/crc32.o" "$scratch/emo_firmware.o" "${LIBS[@]}" -o "$binary" || return 1
}

binary="$scratch/test_firmware"
build_firmware -Werror || fail_setup "the unmutated firmware does not build with -Werror"
mapfile -t cases < <("$binary" --gtest_list_tests | awk '
  /^Running main/ { next }
  /^[^ ]/ { suite = $1; next }
  /^  / { print suite $1 }')
[[ ${#cases[@]} -gt 0 ]] || fail_setup "no test cases listed"

run_case() {  # $1: case; status 0 when it passes. The subshell keeps bash's report of a
  # mutant that aborts the test program (the fake's last resort against a runaway) off the output.
  ( timeout 20 "$binary" --gtest_filter="$1" >/dev/null 2>&1 ) 2>/dev/null
}

for c in "${cases[@]}"; do
  run_case "$c" || fail_setup "the unmutated firmware fails $c"
done
echo "unmutated firmware: all ${#cases[@]} cases pass"

# ---- Each mutant in turn.
declare -A kills_of_case
for c in "${cases[@]}"; do kills_of_case[$c]=0; done
killed=0 survived=0
for i in "${!names[@]}"; do
  apply_mutant "$i"
  printf '%2d %-62s ' "$((i + 1))" "${names[$i]}"
  if ! build_firmware; then
    echo "does not build (fix the mutation)"
    fail_setup "mutant '${names[$i]}' does not compile"
  fi
  failing=()
  for c in "${cases[@]}"; do
    if ! run_case "$c"; then
      failing+=("$c")
      kills_of_case[$c]=$((kills_of_case[$c] + 1))
    fi
  done
  if [[ ${#failing[@]} -gt 0 ]]; then
    killed=$((killed + 1))
    echo "killed by ${#failing[@]} case(s)"
    shown=${#failing[@]}
    [[ $verbose == 0 && $shown -gt 3 ]] && shown=3
    for c in "${failing[@]:0:$shown}"; do echo "      $c"; done
    [[ $shown -lt ${#failing[@]} ]] && echo "      ... and $(( ${#failing[@]} - shown )) more"
  else
    survived=$((survived + 1))
    echo "SURVIVED"
  fi
done

echo
echo "cases, with the number of mutants each kills:"
idle=0
for c in "${cases[@]}"; do
  printf '  %3d  %s\n' "${kills_of_case[$c]}" "$c"
  [[ ${kills_of_case[$c]} -eq 0 ]] && idle=$((idle + 1))
done
echo
echo "${#names[@]} mutants: $killed killed, $survived survived;" \
     "$(( ${#cases[@]} - idle )) of ${#cases[@]} cases kill at least one"
[[ $survived -eq 0 ]]
