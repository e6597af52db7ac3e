#!/usr/bin/env bash
# Run ctest and fail when a test reports skipped: CI installs every package the tests
# need, so a skip there means something it installed did not work (a ParaView test
# whose Python modules failed to unpack, a data package missing) and must not pass
# as green.
#
#   Scripts/ctest-no-skips.sh [--allow REGEX] [ctest arguments]
#
# Run in the build folder (as ctest is). --allow REGEX: skipped tests whose names match
# REGEX are reported but accepted (a machine that left a package out on purpose, e.g.
# --allow paraview with SKIP_PARAVIEW=1). Exit status: ctest's when it failed, else 1
# when a test skipped that was not allowed, else 0. The list of tests comes from
# ctest's JUnit report (ctest >= 3.21), whose skipped tests are the ones ctest counts
# as "Not Run": a SKIP_RETURN_CODE, a SKIP_REGULAR_EXPRESSION or a missing executable.
set -uo pipefail
allow=""
if [ "${1:-}" = "--allow" ]; then
  allow="${2:?--allow needs a regular expression}"
  shift 2
fi
report="$(mktemp "${TMPDIR:-/tmp}/ctest-junit.XXXXXX.xml")"
trap 'rm -f "$report"' EXIT

ctest --output-junit "$report" "$@"
rc=$?
if [ ! -s "$report" ]; then
  echo "ctest-no-skips: ctest wrote no JUnit report (ctest 3.21 or newer is needed)" >&2
  exit $((rc ? rc : 1))
fi

# <testcase name="..." ... status="notrun"> ... <skipped .../>: one line per test case
skipped="$(tr '\n' ' ' < "$report" | sed 's/<testcase /\n<testcase /g' |
  grep -E '^<testcase [^>]*status="(notrun|disabled)"|^<testcase .*<skipped' |
  sed -E 's/^<testcase [^>]*name="([^"]*)".*/\1/')"
bad=0
if [ -n "$skipped" ]; then
  while IFS= read -r name; do
    if [ -n "$allow" ] && [[ "$name" =~ $allow ]]; then
      echo "ctest-no-skips: skipped, allowed (--allow $allow): $name"
    else
      echo "ctest-no-skips: ERROR: skipped: $name"
      bad=1
    fi
  done <<< "$skipped"
fi
[ $rc -ne 0 ] && exit $rc
if [ $bad -ne 0 ]; then
  echo "ctest-no-skips: tests skipped although their packages were meant to be installed" >&2
  exit 1
fi
echo "ctest-no-skips: no test skipped${allow:+ (but those allowed)}"
exit 0
