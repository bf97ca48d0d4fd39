#!/usr/bin/env bash
# SUMO's rail model and TrainDyn on the same scenario, one right after the other on this machine: one 100 km single
# track, ICE1 trains one every 30 s from 0 m/s (SUMO's built-in ICE1 tables on both sides), 1 s step; moving block
# (no signals), and fixed block with a signal every 2 km (SUMO: a rail_signal node every 2 km, 50 edges). Ours runs
# the paper's way (calculateSpeeds on a cyclic event of 1 s, RK4; and again planned in closed form and supervised at
# events, "cyclic-cf-events") and event-driven (planned in closed form, each train re-planned only at the end of a
# piece or when its authority grows, supervised at events), and on moving block event-driven with the followers'
# release rule at 5 km/h (--ato 5) and with the followers planned against the motion of the train ahead over 240 s
# (--follow-ahead 240), event-driven and calculated every second in closed form.
#
# For each variant it prints each side's own run time (SUMO's "Duration", our time inside the run) and their ratio
# (SUMO / ours: how many times faster we are), the updates per second of each (SUMO's UPS; our train-steps per
# second, counted as SUMO counts its updates), and each whole process's CPU time. Then, for 400 trains, it checks
# every train's exit time against bench/sumo/exit-times-*.csv (to the ms).
#
# With WARM=K each of our runs is repeated K times in its process (--repeat K), and the least of the repeats after
# the first is printed as well, with its ratio: the time of a replication in a JVM that has run the model before
# (the cold ratio stays the first run's; the CPU column then counts all K).
#
# Usage: [WARM=K] bench/vs-sumo.sh [TRAINS]      (default 1200; SUMO is the Debian package sumo, installed if missing)
set -euo pipefail
cd "$(dirname "$0")/.."
trains=${1:-1200}
warm=${WARM:-}
if ! command -v sumo >/dev/null 2>&1 || ! command -v netconvert >/dev/null 2>&1; then
    echo "SUMO is not installed: installing the Debian package 'sumo' with apt-get (needs root)"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq sumo >/dev/null
fi
echo "$(sumo --version 2>/dev/null | sed -n 1p)"
java -version 2>&1 | sed -n 1p
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg); commit $(git log --oneline -1 | cut -c1-12); $trains trains"

# Our side: the examples JAR with the scenario (org.traindyn.examples.sumo.SumoLineScenario).
# (Maven's colour codes, stripped, would run into SUMO's lines below; its errors still show.)
mvn -q -B -ntp -Dstyle.color=never package -DskipTests -Dmaven.javadoc.skip=true -pl core,examples 2>&1 | sed 's/\x1b\[[0-9;]*m//g'
CP="examples/target/traindyn-examples.jar:examples/target/lib/*"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
TIMEFORMAT='%R %U %S'

# The two SUMO networks: the one edge of bench/sumo, and 50 edges of 2 km joined by rail signals.
netconvert --node-files bench/sumo/line.nod.xml --edge-files bench/sumo/line.edg.xml -o "$tmp/line.net.xml" \
    >"$tmp/netconvert.txt" 2>&1
{
    echo '<nodes>'
    for k in $(seq 0 50); do
        type=$([[ $k -eq 0 || $k -eq 50 ]] && echo priority || echo rail_signal)
        echo "  <node id=\"n$k\" x=\"$((k * 2000)).0\" y=\"0.0\" type=\"$type\"/>"
    done
    echo '</nodes>'
} >"$tmp/signals.nod.xml"
{
    echo '<edges>'
    for k in $(seq 0 49); do
        echo "  <edge id=\"e$k\" from=\"n$k\" to=\"n$((k + 1))\" numLanes=\"1\" speed=\"70.0\" allow=\"rail rail_electric rail_fast\"/>"
    done
    echo '</edges>'
} >"$tmp/signals.edg.xml"
netconvert --node-files "$tmp/signals.nod.xml" --edge-files "$tmp/signals.edg.xml" -o "$tmp/signals.net.xml" \
    >>"$tmp/netconvert.txt" 2>&1
edges=$(seq -s ' ' -f 'e%g' 0 49)
for net in line signals; do
    route_edges=$([[ $net == line ]] && echo line || echo "$edges")
    sed -e "s/number=\"400\"/number=\"$trains\"/" -e "s/edges=\"line\"/edges=\"$route_edges\"/" bench/sumo/line.rou.xml \
        >"$tmp/$net.rou.xml"
done

run_sumo() {  # NET -> prints "duration ups cpu updates"
    { time sumo -n "$tmp/$1.net.xml" -r "$tmp/$1.rou.xml" --step-length 1 --no-step-log \
        --duration-log.statistics >"$tmp/sumo-$1.txt" 2>&1 ; } 2>"$tmp/sumo-$1.time"
    local ups wall real user sys
    ups=$(sed -n 's/^ *UPS: *//p' "$tmp/sumo-$1.txt")
    wall=$(sed -n 's/^ *Duration: *\([0-9.]*\)s.*/\1/p' "$tmp/sumo-$1.txt")
    read -r real user sys <"$tmp/sumo-$1.time"
    echo "$wall $ups $(awk "BEGIN{print $user+$sys}")"
}
run_ours() {  # NAME ARGS... -> prints "seconds rate cpu warm-seconds"
    local name=$1; shift
    local repeat=()
    [[ -n $warm ]] && repeat=(--repeat "$warm")
    { time java -cp "$CP" org.traindyn.examples.sumo.SumoLineScenario --trains "$trains" "$@" "${repeat[@]}" \
        >"$tmp/ours-$name.txt" 2>&1 ; } 2>"$tmp/ours-$name.time"
    local line steps rate real user sys least
    line=$(grep '^traindyn:' "$tmp/ours-$name.txt" | head -1)
    steps=$(sed -n 's/.* \([0-9]*\) train-steps in .*/\1/p' <<<"$line")
    rate=$(sed -n 's/.*: \([0-9]*\) train-steps\/s$/\1/p' <<<"$line")
    # The least of the repeats after the first: the run's time inside the process, as printed.
    least=$(grep '^traindyn:' "$tmp/ours-$name.txt" | sed -n '2,$p' | sed -n 's/.* train-steps in \([0-9.]*\) s .*/\1/p' \
        | sort -g | head -1)
    read -r real user sys <"$tmp/ours-$name.time"
    echo "$(awk "BEGIN{print $steps/$rate}") $rate $(awk "BEGIN{print $user+$sys}") ${least:-nan}"
}

printf '%-36s %10s %10s %8s %14s %14s %10s %10s' variant "SUMO s" "ours s" ratio "SUMO upd/s" "ours steps/s" \
    "SUMO CPU" "ours CPU"
[[ -n $warm ]] && printf ' %10s %8s' "warm s" "warm"
echo
for variant in moving-block signals-2km; do
    net=$([[ $variant == moving-block ]] && echo line || echo signals)
    sig=$([[ $variant == moving-block ]] && echo "" || echo "--signals 2000")
    read -r s_wall s_ups s_cpu < <(run_sumo "$net")
    ways="cyclic cyclic-cf-events event-driven"
    # On moving block, the followers' release rule too (event-driven, a braking follower released at 5 km/h), and the
    # followers planned against the motion ahead.
    [[ $variant == moving-block ]] && ways="$ways event-driven-ato5 event-driven-follow240 cyclic-cf-events-follow240"
    for way in $ways; do
        # shellcheck disable=SC2086
        if [[ $way == cyclic ]]; then
            read -r o_wall o_rate o_cpu o_warm < <(run_ours "$variant-$way" $sig)
        elif [[ $way == cyclic-cf-events ]]; then
            read -r o_wall o_rate o_cpu o_warm < <(run_ours "$variant-$way" $sig --closed-form --at-events)
        elif [[ $way == event-driven ]]; then
            read -r o_wall o_rate o_cpu o_warm < <(run_ours "$variant-$way" $sig --event-driven)
        elif [[ $way == cyclic-cf-events-follow240 ]]; then
            read -r o_wall o_rate o_cpu o_warm < <(run_ours "$variant-$way" $sig --closed-form --at-events --follow-ahead 240)
        elif [[ $way == event-driven-ato5 ]]; then
            read -r o_wall o_rate o_cpu o_warm < <(run_ours "$variant-$way" $sig --ato 5)
        else
            read -r o_wall o_rate o_cpu o_warm < <(run_ours "$variant-$way" $sig --follow-ahead 240)
        fi
        awk -v v="$variant, $way" -v sw="$s_wall" -v su="$s_ups" -v sc="$s_cpu" -v ow="$o_wall" -v orr="$o_rate" \
            -v oc="$o_cpu" -v warm="$warm" -v owm="$o_warm" 'BEGIN {
            printf "%-36s %10.2f %10.2f %7.2fx %14.0f %14.0f %10.2f %10.2f", v, sw, ow, sw / ow, su, orr, sc, oc
            if (warm != "") printf " %10.2f %7.2fx", owm, sw / owm
            printf "\n" }'
    done
done
echo "(ratio: SUMO's run time / ours for the same scenario; CPU: each whole process, JVM start and JIT included)"
[[ -n $warm ]] && echo "(warm: the least of runs 2-$warm in the same process, against SUMO's one run)"

# The exit times of 400 trains, each to the ms as recorded.
java -cp "$CP" org.traindyn.examples.sumo.SumoLineScenario --check bench/sumo/exit-times-moving-block.csv \
    | grep '^exit times:'
java -cp "$CP" org.traindyn.examples.sumo.SumoLineScenario --signals 2000 \
    --check bench/sumo/exit-times-signals-2km.csv | grep '^exit times:'
java -cp "$CP" org.traindyn.examples.sumo.SumoLineScenario --ato 5 --check bench/sumo/exit-times-moving-block-ato.csv \
    | grep '^exit times:'
java -cp "$CP" org.traindyn.examples.sumo.SumoLineScenario --follow-ahead 240 \
    --check bench/sumo/exit-times-moving-block-following.csv | grep '^exit times:'
