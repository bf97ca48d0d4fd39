#!/usr/bin/env bash
# Issue 11: SUMO's rail model and TrainDyn on the same scenario (one 100 km single track, 400 ICE1 one every 30 s
# from 0 m/s, 1 s step, moving block), on this machine, one right after the other. Not part of mvn test or CI.
#
# Prints SUMO's vehicle updates per second (its own "UPS", wall clock), ours (train-steps = trains on the network
# at each calculation, counted the same way, per second of wall clock inside the run) and the ratio; then the
# same per second of CPU time of each whole process (bash's time: user + sys, JVM start, JIT and GC included),
# which is the fairer figure on a shared machine. Finally checks every train's exit time against
# bench/sumo/exit-times-moving-block.csv (to the ms) and runs our fixed-block variant (a signal every 2 km).
#
# Usage: bench/vs-sumo.sh [--no-signals]     (SUMO is the Debian package sumo: installed with apt-get if missing)
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v sumo >/dev/null 2>&1 || ! command -v netconvert >/dev/null 2>&1; then
    echo "SUMO is not installed: installing the Debian package 'sumo' with apt-get (needs root)"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq sumo >/dev/null
fi
echo "$(sumo --version 2>/dev/null | sed -n 1p)"
java -version 2>&1 | sed -n 1p
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"

# Our side: the examples JAR with the scenario (org.traindyn.examples.sumo.SumoLineScenario).
# (Maven's colour codes, stripped, would run into SUMO's line below; its errors still show.)
mvn -q -B -ntp -Dstyle.color=never package -DskipTests -Dmaven.javadoc.skip=true -pl core,examples 2>&1 | sed 's/\x1b\[[0-9;]*m//g'

CP="examples/target/traindyn-examples.jar:examples/target/lib/*"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
netconvert --node-files bench/sumo/line.nod.xml --edge-files bench/sumo/line.edg.xml -o "$tmp/line.net.xml" \
    >"$tmp/netconvert.txt" 2>&1
TIMEFORMAT='%R %U %S'

{ time sumo -n "$tmp/line.net.xml" -r bench/sumo/line.rou.xml --step-length 1 --no-step-log \
    --duration-log.statistics >"$tmp/sumo.txt" 2>&1 ; } 2>"$tmp/sumo.time"
{ time java -cp "$CP" org.traindyn.examples.sumo.SumoLineScenario \
    --check bench/sumo/exit-times-moving-block.csv >"$tmp/ours.txt" 2>&1 ; } 2>"$tmp/ours.time"

sumo_ups=$(sed -n 's/^ *UPS: *//p' "$tmp/sumo.txt")
sumo_wall=$(sed -n 's/^ *Duration: *\([0-9.]*\)s.*/\1/p' "$tmp/sumo.txt")
sumo_end=$(sed -n 's/^Simulation ended at time: *//p' "$tmp/sumo.txt")
read -r s_real s_user s_sys <"$tmp/sumo.time"
read -r o_real o_user o_sys <"$tmp/ours.time"
ours_line=$(grep '^traindyn:' "$tmp/ours.txt")
ours_steps=$(sed -n 's/.* \([0-9]*\) train-steps in .*/\1/p' <<<"$ours_line")
ours_rate=$(sed -n 's/.*: \([0-9]*\) train-steps\/s$/\1/p' <<<"$ours_line")
check=$(grep '^exit times:' "$tmp/ours.txt")

awk -v su="$sumo_ups" -v sw="$sumo_wall" -v se="$sumo_end" -v scpu="$(awk "BEGIN{print $s_user+$s_sys}")" \
    -v os="$ours_steps" -v orate="$ours_rate" -v ocpu="$(awk "BEGIN{print $o_user+$o_sys}")" -v ol="$ours_line" 'BEGIN {
    supd = su * sw
    printf "SUMO:     %d vehicle updates in %.2f s, last arrival at %s s: %.0f updates/s (its UPS, wall clock)\n", supd, sw, se, su
    printf "TrainDyn: %s\n", ol
    printf "ratio (wall clock, each as it reports):  %.2f x SUMO\n", orate / su
    printf "per CPU second of the whole process:     SUMO %.0f updates/s (%.2f s CPU), TrainDyn %.0f train-steps/s (%.2f s CPU): %.2f x SUMO\n", supd / scpu, scpu, os / ocpu, ocpu, (os / ocpu) / (supd / scpu)
}'
echo "$check"
if [[ "${1:-}" != "--no-signals" ]]; then
    java -cp "$CP" org.traindyn.examples.sumo.SumoLineScenario --signals 2000 \
        --check bench/sumo/exit-times-signals-2km.csv | sed -n '1p;$p'
fi
