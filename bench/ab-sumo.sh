#!/usr/bin/env bash
# Issue 11: the SUMO scenario (org.traindyn.examples.sumo.SumoLineScenario) of two checkouts, alternately, on this
# machine: for a change whose effect is smaller than the machine's noise (±15-25 % run to run when it is shared),
# one run of each is not a measurement. Builds both, then runs each ROUNDS times in turn (A, B, A, B, ...), each run
# a JVM of its own doing the scenario three times; prints every run's thread CPU (first = cold, third = warm), the
# medians, and B's medians as a ratio of A's. Every run checks the exit times against the recorded file.
#
# Usage: bench/ab-sumo.sh DIR_A DIR_B [ROUNDS]     (ROUNDS default 5; DIR_* are checkouts, e.g. git worktrees)
#        SIGNALS=2000 bench/ab-sumo.sh ...          (the variant with a signal every 2 km)
set -euo pipefail
if [[ $# -lt 2 ]]; then
    sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
fi
a=$(cd "$1" && pwd)
b=$(cd "$2" && pwd)
rounds=${3:-5}
args=(--repeat 3)
expected=bench/sumo/exit-times-moving-block.csv
if [[ -n "${SIGNALS:-}" ]]; then
    args+=(--signals "$SIGNALS")
    expected=bench/sumo/exit-times-signals-2km.csv
fi
for d in "$a" "$b"; do
    (cd "$d" && mvn -q -B -ntp package -DskipTests -Dmaven.javadoc.skip=true -pl core,examples)
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "A: $a ($(git -C "$a" log --oneline -1 | cut -c1-60))"
echo "B: $b ($(git -C "$b" log --oneline -1 | cut -c1-60))"
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq "$rounds"); do
    for side in A B; do
        d=$a
        [[ $side == B ]] && d=$b
        out=$(cd "$d" && java -cp "examples/target/traindyn-examples.jar:examples/target/lib/*" \
            org.traindyn.examples.sumo.SumoLineScenario "${args[@]}" --check "$expected")
        cpu=$(sed -n 's/^traindyn:.*(\([0-9.]*\) s CPU).*/\1/p' <<<"$out" | tr '\n' ' ')
        check=$(grep '^exit times:' <<<"$out")
        echo "round $r $side: thread CPU per run (s): $cpu| $check"
        read -r cold _ warm <<<"$cpu"
        echo "$cold" >>"$tmp/$side.cold"
        echo "$warm" >>"$tmp/$side.warm"
    done
done
median() { sort -g "$1" | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
ac=$(median "$tmp/A.cold"); aw=$(median "$tmp/A.warm"); bc=$(median "$tmp/B.cold"); bw=$(median "$tmp/B.warm")
awk -v ac="$ac" -v aw="$aw" -v bc="$bc" -v bw="$bw" 'BEGIN {
    printf "median thread CPU, cold (first run): A %.3f s, B %.3f s: B/A %.2f\n", ac, bc, bc / ac
    printf "median thread CPU, warm (third run): A %.3f s, B %.3f s: B/A %.2f\n", aw, bw, bw / aw
}'
