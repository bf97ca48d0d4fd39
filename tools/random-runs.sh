#!/usr/bin/env bash
# The long run of the running-time calculation's random-scenario suite (issue 13): builds the core's
# test classes with the reactor (never `mvn install`), copies them aside so that a later build cannot
# change them under the run, and runs org.traindyn.runtime.RandomRuns for N seeded cases. Each case
# (RandomScenario) is computed with its trajectory and again without, checked by RunInvariants (limits
# recomputed from the sections, inside steps too; each step taken again; stops, points, bounded work),
# and compared bit for bit; a refusal must be physically justified; a calculation over 30 s is a
# violation. Progress every minute, a summary at the end.
#
# Usage: tools/random-runs.sh [CASES [FIRST_SEED [THREADS [MINUTES]]]]   (defaults: 1000000, 1, 1, none)
# MINUTES is a time budget: no case is begun after it, and the summary says how many cases were run.
# Exit status: 0 if no case broke an invariant, failed with an error or was slow; 1 otherwise (the
# first cases are printed as Java builder calls, for a regression test); 2 if the build failed.
set -euo pipefail
cd "$(dirname "$0")/.."
cases=${1:-1000000}
first=${2:-1}
threads=${3:-1}
minutes=${4:-Infinity}
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
echo "random-runs: building the core's test classes ..." >&2
if ! mvn -q -B -ntp -Dstyle.color=never test-compile -pl core >"$W/build.log" 2>&1 \
    || ! mvn -q -B -ntp -Dstyle.color=never dependency:build-classpath -pl core -Dmdep.includeScope=test \
        -Dmdep.outputFile="$W/cp.txt" >>"$W/build.log" 2>&1; then
  sed 's/\x1b\[[0-9;]*m//g' "$W/build.log" >&2
  exit 2
fi
cp -r core/target/classes "$W/main"
cp -r core/target/test-classes "$W/test"
gc=()
if [ "$threads" = 1 ]; then
  gc=(-XX:+UseSerialGC)
fi
echo "random-runs: $cases cases from seed $first on $threads thread(s), $(date -u '+%Y-%m-%d %H:%M:%S UTC')" >&2
status=0
java "${gc[@]}" -cp "$W/main:$W/test:$(cat "$W/cp.txt")" org.traindyn.runtime.RandomRuns "$cases" "$first" "$threads" "$minutes" \
  || status=$?
echo "random-runs: finished $(date -u '+%Y-%m-%d %H:%M:%S UTC'), exit status $status" >&2
exit "$status"
