#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# A stand-in for a randomized gtest suite (make regress's tests): writes a gtest XML report where
# --gtest_output=xml:PATH says, Math.Adds always passing and Math.Flips failing when EMOCOSIM_SEED
# is 2, and exits as a gtest binary would.
xml=""
for a in "$@"; do case "$a" in --gtest_output=xml:*) xml="${a#--gtest_output=xml:}";; esac; done
fail=""
[ "$EMOCOSIM_SEED" = 2 ] && fail='<failure message="flipped under seed 2"/>'
cat > "$xml" <<EOX
<?xml version="1.0" encoding="UTF-8"?>
<testsuites tests="2"><testsuite name="Math" tests="2">
<testcase name="Adds" classname="Math" time="0.01" result="completed"/>
<testcase name="Flips" classname="Math" time="0.02" result="completed">$fail</testcase>
</testsuite></testsuites>
EOX
[ -z "$fail" ]
