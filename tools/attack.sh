#!/usr/bin/env bash
# Runs the command line against hostile inputs, each under `timeout 10`, and prints a table of
# attack / outcome / exit status / time / max RSS / first line of stderr. Not part of `mvn test`
# (it starts one JVM per attack: about two minutes on two cores); the cheap cases are also in
# src/test/java/org/traindyn/cli/BadInputCorpusTest.java. Usage: tools/attack.sh [FILTER]
# (only attacks whose name contains FILTER). Needs /usr/bin/time (Debian: apt-get install time).
#
# Outcomes: "refused" = exit 2, exactly one line on stderr, nothing on stdout (what every input
# outside the documented ranges must give); "ran" = exit 0 (an input inside the ranges);
# "TIMEOUT" = killed after 10 s; anything else is printed as "BAD".
set -uo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
filter=${1:-}
if [ ! -x /usr/bin/time ]; then
  echo "attack.sh: /usr/bin/time is missing (apt-get install -y time)" >&2
  exit 1
fi
./traindyn --help >/dev/null || exit 1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
ref=../shared/reference
ex=examples/data

# --- input makers -------------------------------------------------------------------------------
# train FILE: our train format, one locomotive; every value can be overridden by a variable.
DEF_RES='{"type": "davis", "aN": 2000, "bNsPerM": 30, "cNs2PerM2": 5}'
DEF_SECTIONS='[{"startM": 0, "endM": 10000, "speedLimitKmh": 100}]'
DEF_BRAKING='"brakingDecelerationMps2": 0.5'
train() {
  local res=${RES:-$DEF_RES} braking=${BRAKING:-$DEF_BRAKING}
  cat > "$W/$1" <<JSON
{"format": "traindyn-train/1", "name": "attack",
 "vehicles": [{"name": "loco", "tractionUnit": true, "massKg": ${MASS:-84000}, "loadKg": ${LOAD:-0},
   "rotatingMassFactor": ${RHO:-1.09}, "lengthM": ${LEN:-19}, "maxSpeedKmh": ${VMAX:-120}}],
 "resistance": $res,
 "tractiveEffort": {"speedsKmh": ${SPEEDS:-[0, 60, 120]}, "forcesN": ${FORCES:-[300000, 180000, 90000]}},
 $braking}
JSON
}
# route FILE: our route format; SECTIONS, STOPS and POIS are JSON arrays, or @FILE for one written to a file.
route() {
  { printf '{"format": "traindyn-route/1", "name": "attack",\n "sections": '; part "${SECTIONS:-$DEF_SECTIONS}"
    printf ',\n "stops": '; part "${STOPS:-[]}"; printf ', "pointsOfInterest": '; part "${POIS:-[]}"; printf '}\n'; } > "$W/$1"
}
part() { if [[ "$1" == @* ]]; then cat "${1#@}"; else printf '%s' "$1"; fi; }
# sections FILE N LENGTH_M LIMIT_KMH GRADIENT: N consecutive sections, alternating gradient sign.
sections() {
  awk -v n="$2" -v l="$3" -v v="$4" -v g="$5" 'BEGIN { printf "["; for (i = 0; i < n; i++) {
    printf "%s{\"startM\": %.3f, \"endM\": %.3f, \"speedLimitKmh\": %s, \"gradientPermille\": %s}",
      (i ? "," : ""), i * l, (i + 1) * l, v, (i % 2 ? -g : g) } printf "]" }' > "$W/$1"
}
# longline N: a line of N x characters.
longline() { head -c "$1" /dev/zero | tr '\0' x; }
# rtpath FILE ROWS: a railtoolkit path with ROWS rows of 100 m at 100 km/h.
rtpath() {
  { printf 'schema: https://railtoolkit.org/schema/running-path.json\nschema_version: "2022.05"\n'
    printf 'paths:\n  - name: p\n    characteristic_sections:\n'
    awk -v n="$2" 'BEGIN { for (i = 0; i <= n; i++) printf "      - [%d,100,0]\n", i * 100 }'; } > "$W/$1"
}

T=$W/train.json; R=$W/route.json
train train.json; route route.json

# --- the runner ----------------------------------------------------------------------------------
printf '%-44s %-8s %4s %7s %8s  %s\n' attack outcome exit time_s RSS_MB "stderr (first line, cut)"
count=0; refused=0; ran=0; bad=0; maxsecs=0; maxkb=0
run() {
  local name=$1; shift
  if [ -n "$filter" ] && [[ "$name" != *"$filter"* ]]; then return; fi
  rm -rf "$W/out"
  /usr/bin/time -f '%e %M' -o "$W/time.txt" timeout 10 ./traindyn "$@" >"$W/stdout.txt" 2>"$W/stderr.txt" </dev/null
  local rc=$?
  local secs kb
  read -r secs kb < <(tail -n 1 "$W/time.txt")
  local lines; lines=$(wc -l < "$W/stderr.txt")
  local outbytes; outbytes=$(wc -c < "$W/stdout.txt")
  local outcome
  if [ "$rc" = 124 ]; then outcome=TIMEOUT; bad=$((bad + 1))
  elif [ "$rc" = 2 ] && [ "$lines" = 1 ] && [ "$outbytes" = 0 ] && [ ! -e "$W/out" ]; then outcome=refused; refused=$((refused + 1))
  elif [ "$rc" = 0 ]; then outcome=ran; ran=$((ran + 1))
  else outcome=BAD; bad=$((bad + 1)); fi
  count=$((count + 1))
  local msg; msg=$(head -n 1 "$W/stderr.txt" | sed "s#$W/##g" | cut -c 1-110)
  printf '%-44s %-8s %4s %7s %8s  %s\n' "$name" "$outcome" "$rc" "$secs" "$((kb / 1024))" "$msg"
  if awk -v a="$secs" -v b="$maxsecs" 'BEGIN { exit !(a > b) }'; then maxsecs=$secs; fi
  if [ "$kb" -gt "$maxkb" ]; then maxkb=$kb; fi
}
rt() { run "$1" runtime --train "$2" --path "$3" "${@:4}"; }

# --- files that are no data files ------------------------------------------------------------------
{ printf '# '; head -c 200000000 /dev/zero | tr '\0' x; printf '\na: 1\n'; } > "$W/comment200M.yaml"
rt "200 MB YAML comment (train)" "$W/comment200M.yaml" "$R"
{ printf '# '; head -c 16000000 /dev/zero | tr '\0' x; printf '\n'; } > "$W/line16M.yaml"
rt "16 MB YAML on one line (path)" "$T" "$W/line16M.yaml"
l=$(longline 16000); for i in $(seq 1 1000); do printf '# %s\n' "$l"; done > "$W/lines16M.yaml"
rt "16 MB YAML, 1000 comment lines of 16,000" "$W/lines16M.yaml" "$R"
for i in $(seq 1 1000); do printf 'k%d: %s\n' "$i" "$l"; done > "$W/scalars16M.yaml"
rt "16 MB YAML, 1000 plain scalars of 16,000" "$W/scalars16M.yaml" "$R"
rt "/dev/zero as train" /dev/zero "$R"
rt "/dev/zero as path" "$T" /dev/zero
rt "/dev/urandom as train" /dev/urandom "$R"
mkfifo "$W/fifo"
rt "FIFO without writer as train" "$W/fifo" "$R"
rt "FIFO without writer as path" "$T" "$W/fifo"
rt "directory as train" "$W" "$R"
rt "missing file" "$W/nothing.json" "$R"
head -c 100000 /dev/urandom > "$W/random.bin"
rt "100 kB of random bytes" "$W/random.bin" "$R"
printf '{"format": "traindyn-train/1", "name": "\xff\xfe"}' > "$W/latin.json"
rt "invalid UTF-8" "$W/latin.json" "$R"
head -c 1000000 /dev/zero | tr '\0' '[' > "$W/deep.json"
rt "JSON nested 10^6 deep" "$W/deep.json" "$R"
{ printf 'a:\n'; for i in $(seq 1 200); do printf '%*sb:\n' "$i" ''; done; } > "$W/deep.yaml"
rt "YAML nested 200 deep" "$W/deep.yaml" "$R"
{ printf '['; head -c 15000000 /dev/zero | tr '\0' '\n' | sed 's/^/0,/' | tr -d '\n'; printf '0]'; } > "$W/tokens.json"
rt "JSON of 7.5 million numbers" "$W/tokens.json" "$R"
{ printf '{"format": "traindyn-train/1", "name": "'; head -c 15000000 /dev/zero | tr '\0' x; printf '"}'; } > "$W/string.json"
rt "JSON string of 15 MB" "$W/string.json" "$R"
{ printf '{"format": "traindyn-train/1", "massKg": 1'; head -c 1000000 /dev/zero | tr '\0' 0; printf '}'; } > "$W/number.json"
rt "JSON number of 10^6 digits" "$W/number.json" "$R"
sed 's/"massKg": 84000/"massKg": 1e999999/' "$T" > "$W/exp.json"
rt "massKg 1e999999" "$W/exp.json" "$R"
cat > "$W/laughs.yaml" <<'YAML'
a: &a ["x","x","x","x","x","x","x","x","x"]
b: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a]
c: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b]
d: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c]
e: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d]
f: &f [*e,*e,*e,*e,*e,*e,*e,*e,*e]
g: &g [*f,*f,*f,*f,*f,*f,*f,*f,*f]
YAML
rt "YAML billion laughs" "$W/laughs.yaml" "$R"
printf 'schema: !!java.net.URL ["http://localhost/"]\n' > "$W/tag.yaml"
rt "YAML with a Java type tag" "$W/tag.yaml" "$R"
{ printf '{"format": "traindyn-route/1", "sections": ['; printf '{"startM": 0, "endM": 1, "speedLimitKmh": 100},%.0s' $(seq 1 300000); printf '{}]}'; } > "$W/many.json"
rt "route of 300,000 sections (13 MB JSON)" "$T" "$W/many.json"
rtpath rows1M.yaml 1000000
rt "railtoolkit path of 10^6 rows (17 MB)" "$T" "$W/rows1M.yaml"
sections s.json 1000000 1 100 0; SECTIONS=@$W/s.json route r1M.json
rt "route of 10^6 sections (our JSON, 84 MB)" "$T" "$W/r1M.json"
rm -f "$W/rows1M.yaml" "$W/r1M.json"
rtpath rows100k.yaml 100000
rt "railtoolkit path of 100,000 rows (in range)" "$T" "$W/rows100k.yaml" --json
ln -s /dev/zero "$W/link.json"
rt "symbolic link to /dev/zero" "$W/link.json" "$R"
rm -f "$W/comment200M.yaml" "$W/line16M.yaml" "$W/lines16M.yaml" "$W/scalars16M.yaml" "$W/tokens.json" "$W/string.json"

# --- values out of range ----------------------------------------------------------------------------
SECTIONS='[{"startM": 0, "endM": 1e17, "speedLimitKmh": 100}]' route r.json; rt "route ending at 1e17 m" "$T" "$W/r.json"
SECTIONS='[{"startM": 0, "endM": 10000, "speedLimitKmh": 1e-9}]' route r.json; rt "speed limit 1e-9 km/h" "$T" "$W/r.json"
SECTIONS='[{"startM": 0, "endM": 10000, "speedLimitKmh": 1e-320}]' route r.json; rt "speed limit 1e-320 km/h" "$T" "$W/r.json"
SECTIONS='[{"startM": 0, "endM": 10000, "speedLimitKmh": 1e308}]' route r.json; rt "speed limit 1e308 km/h" "$T" "$W/r.json"
SECTIONS='[{"startM": 0, "endM": 10000, "speedLimitKmh": 100, "gradientPermille": 1e6}]' route r.json; rt "gradient 10^6 permille" "$T" "$W/r.json"
SECTIONS='[{"startM": 0, "endM": 10000, "speedLimitKmh": 100, "curveRadiusM": 1e300}]' route r.json; rt "curve radius 1e300 m" "$T" "$W/r.json"
SECTIONS='[{"startM": 0, "endM": 1e-9, "speedLimitKmh": 100}]' route r.json; rt "section of 1e-9 m" "$T" "$W/r.json"
STOPS='[{"name": "s", "positionM": 5000, "dwellS": 1e300}]' route r.json; rt "dwell 1e300 s" "$T" "$W/r.json"
POIS='[{"name": "p", "positionM": 1e300}]' route r.json; rt "point of interest at 1e300 m" "$T" "$W/r.json"
BRAKING='"brakingDecelerationMps2": 1e-300' train t.json; rt "braking deceleration 1e-300" "$W/t.json" "$R"
BRAKING='"brakingDecelerationMps2": 1e300' train t.json; rt "braking deceleration 1e300" "$W/t.json" "$R"
BRAKING='"brakingForceN": 1000' train t.json; rt "braking force 1000 N (84 t)" "$W/t.json" "$R"
MASS=1e30 train t.json; rt "locomotive of 1e30 kg (Davis)" "$W/t.json" "$R"
sed 's/"massKg": 84000,/"massKg": 1e30,/' $ex/train.json > "$W/t.json"; rt "locomotive of 1e30 kg (Wende)" "$W/t.json" "$R"
MASS=1e-30 train t.json; rt "locomotive of 1e-30 kg" "$W/t.json" "$R"
LOAD=1e30 train t.json; rt "load of 1e30 kg" "$W/t.json" "$R"
RHO=1e308 train t.json; rt "rho 1e308" "$W/t.json" "$R"
VMAX=1e-9 train t.json; rt "train maximum 1e-9 km/h" "$W/t.json" "$R"
LEN=1e300 train t.json; rt "train length 1e300 m" "$W/t.json" "$R"
FORCES='[1e300, 1e300, 1e300]' train t.json; rt "tractive effort 1e300 N" "$W/t.json" "$R"
SPEEDS='[0, 1e300, 2e300]' train t.json; rt "tractive-effort speeds to 2e300 km/h" "$W/t.json" "$R"
RES='{"type": "davis", "aN": 0, "bNsPerM": 0, "cNs2PerM2": 1e300}' train t.json; rt "Davis C 1e300" "$W/t.json" "$R"
RES='{"type": "davis", "aN": 0, "bNsPerM": -1e300, "cNs2PerM2": 0}' train t.json; rt "Davis B -1e300" "$W/t.json" "$R"
sed 's/mass: 68.0 /mass: 1e30 /' $ref/railtoolkit/trains/local.yaml > "$W/t.yaml"; rt "railtoolkit mass 1e30 t" "$W/t.yaml" "$R"
sed 's/a_braking: -0.4253/a_braking: -1e-300/' $ref/railtoolkit/trains/local.yaml > "$W/t.yaml"; rt "railtoolkit a_braking -1e-300" "$W/t.yaml" "$R"
sed 's/"mass": 850000/"mass": 1e30/' $ref/osrd/standard_train.json > "$W/o.json"; rt "OSRD mass 1e30 kg" "$W/o.json" "$R"
sed 's/"inertia_coefficient": 1.05/"inertia_coefficient": 1e308/' $ref/osrd/standard_train.json > "$W/o.json"; rt "OSRD inertia 1e308" "$W/o.json" "$R"
sed 's/"value": 0.5/"value": 1e-300/' $ref/osrd/standard_train.json > "$W/o.json"; rt "OSRD gamma 1e-300" "$W/o.json" "$R"
sed 's/"max_speed": 83.33333333333333/"max_speed": 1e-9/' $ref/osrd/standard_train.json > "$W/o.json"; rt "OSRD max_speed 1e-9 m/s" "$W/o.json" "$R"
sed 's/10000.0,                 160/1e17,                 160/' $ref/railtoolkit/paths/const.yaml > "$W/p.yaml"; rt "railtoolkit path to 1e17 m" "$T" "$W/p.yaml"

# --- options ------------------------------------------------------------------------------------------
for s in 1e-320 1e-9 1e-6 0 -1 NaN Infinity 1e308 0x1p3 abc; do
  rt "--step $s" "$T" "$R" --step "$s"
done
rt "--bogus (last)" "$T" "$R" --bogus
rt "--bogus value" "$T" "$R" --bogus 1
run "--train without value" runtime --train
rt "--out a file" "$T" "$R" --out "$T"
rt "--integrator fast" "$T" "$R" --integrator fast
rt "--mass-model heavy" "$T" "$R" --mass-model heavy
rt "--train name of 100,000 chars" "$(head -c 100000 /dev/zero | tr '\0' a)" "$R"
rt "--train file name of 300 chars" "$W/$(printf 'x%.0s' $(seq 1 300))/t.json" "$R"
run "unknown command" frobnicate
run "unknown option first" --frobnicate
run "example --duration 1e300" example --duration 1e300 --out "$W/out"
run "example --seed 1e300" example --seed 1e300 --out "$W/out"
echo '{"calculationPeriodS": 1e-9}' > "$W/s.json"; run "scenario period 1e-9 s" example --scenario "$W/s.json" --out "$W/out"
echo '{"interarrivalMinS": 1e-9, "interarrivalMaxS": 1e-9}' > "$W/s.json"; run "scenario interarrival 1e-9 s" example --scenario "$W/s.json" --out "$W/out"
echo '{"durationS": 1e300}' > "$W/s.json"; run "scenario duration 1e300 s" example --scenario "$W/s.json" --out "$W/out"
awk 'BEGIN { printf "{\"snapshotTimesS\": ["; for (i = 0; i < 1000000; i++) printf "%s%d", (i ? "," : ""), i % 9000; printf "]}" }' > "$W/s.json"
run "scenario of 10^6 snapshot times" example --scenario "$W/s.json" --out "$W/out"
run "scenario /dev/zero" example --scenario /dev/zero --out "$W/out"
run "scenario FIFO" example --scenario "$W/fifo" --out "$W/out"

# --- in range, but extreme: these must run (or be refused by the calculation) within 10 s -------------
MASS=1e8 LEN=10000 FORCES='[1e7, 1e7, 1e7]' train heavy.json
SECTIONS='[{"startM": 0, "endM": 20000, "speedLimitKmh": 100, "gradientPermille": 150}]' route r.json
rt "100,000 t up 150 permille (stall)" "$W/heavy.json" "$W/r.json"
SECTIONS='[{"startM": 0, "endM": 1e7, "speedLimitKmh": 1}]' route r.json
rt "10,000 km at 1 km/h" "$T" "$W/r.json" --json
VMAX=600 SPEEDS='[0, 300, 600]' FORCES='[300000, 200000, 100000]' RES='{"type": "davis", "aN": 0, "bNsPerM": 0, "cNs2PerM2": 0}' train fast.json
SECTIONS='[{"startM": 0, "endM": 1e7, "speedLimitKmh": 600}]' route r.json
rt "10,000 km at 600 km/h, no resistance" "$W/fast.json" "$W/r.json" --json
BRAKING='"brakingDecelerationMps2": 0.01' VMAX=600 SPEEDS='[0, 300, 600]' FORCES='[300000, 200000, 100000]' RES='{"type": "davis", "aN": 0, "bNsPerM": 0, "cNs2PerM2": 0}' train weak.json
SECTIONS='[{"startM": 0, "endM": 5e6, "speedLimitKmh": 600}, {"startM": 5e6, "endM": 1e7, "speedLimitKmh": 1}]' route r.json
rt "0.01 m/s2 from 600 to 1 km/h" "$W/weak.json" "$W/r.json" --json
sections s.json 100000 100 100 10; SECTIONS=@$W/s.json route r.json
rt "100,000 sections of 100 m, +-10 permille" "$T" "$W/r.json" --json
sections s.json 100000 0.01 100 0; SECTIONS=@$W/s.json route r.json
rt "100,000 sections of 1 cm" "$T" "$W/r.json" --json
sections s.json 100000 100 100 150; SECTIONS=@$W/s.json route r.json
rt "100,000 sections, +-150 permille" "$T" "$W/r.json" --json
awk 'BEGIN { printf "["; for (i = 1; i <= 10000; i++) printf "%s{\"name\": \"s%d\", \"positionM\": %d, \"dwellS\": 86400}", (i > 1 ? "," : ""), i, i * 1000; printf "]" }' > "$W/stops.json"
STOPS=@$W/stops.json SECTIONS='[{"startM": 0, "endM": 1e7, "speedLimitKmh": 100}]' route r.json
rt "10,000 stops of a day each" "$T" "$W/r.json" --json
awk 'BEGIN { printf "["; for (i = 1; i <= 100000; i++) printf "%s{\"name\": \"p\", \"positionM\": %d, \"measuredAt\": \"%s\"}", (i > 1 ? "," : ""), i * 10, (i % 2 ? "front" : "rear"); printf "]" }' > "$W/pois.json"
POIS=@$W/pois.json SECTIONS='[{"startM": 0, "endM": 1e6, "speedLimitKmh": 100}]' route r.json
rt "100,000 points of interest, front and rear" "$T" "$W/r.json" --json
rt "--step 0.01 on 1,000 km, 10^5 points" "$T" "$W/r.json" --step 0.01 --json
SECTIONS='[{"startM": 0, "endM": 1e7, "speedLimitKmh": 300}]' POIS='[]' route r.json
VMAX=300 train t300.json
rt "--step 0.01 on 10,000 km" "$W/t300.json" "$W/r.json" --step 0.01 --json
rt "--step 0.01 on 10,000 km, --out" "$W/t300.json" "$W/r.json" --step 0.01 --out "$W/out"
rt "--integrator dp on 10,000 km" "$W/t300.json" "$W/r.json" --integrator dp --json
SECTIONS='[{"startM": 0, "endM": 20000, "speedLimitKmh": 100, "gradientPermille": 150}]' route r.json
rt "--integrator dp, stall on 150 permille" "$W/heavy.json" "$W/r.json" --integrator dp
SECTIONS='[{"startM": 0, "endM": 5000, "speedLimitKmh": 100, "gradientPermille": -40}]' route r.json
sed 's/"brakingDecelerationMps2": 0.3/"brakingForceN": 1000/' $ex/train.json > "$W/weak1000.json"
rt "issue's weak brakes: 1000 N on 244 t" "$W/weak1000.json" "$W/r.json" --json
sed 's/"brakingDecelerationMps2": 0.3/"brakingForceN": 20000/' $ex/train.json > "$W/weak20k.json"
rt "20 kN on 244 t, -40 permille (in range)" "$W/weak20k.json" "$W/r.json" --json
STOPS='[{"name": "a", "positionM": 6000, "dwellS": 10}, {"name": "b", "positionM": 6000, "dwellS": 20}]' POIS='[]' SECTIONS='[{"startM": 0, "endM": 10000, "speedLimitKmh": 100}]' route r.json
rt "two stops at the same position" "$T" "$W/r.json" --json
rt "reference: freight on realworld.yaml" $ref/railtoolkit/trains/freight.yaml $ref/railtoolkit/paths/realworld.yaml --json
echo "attacks: $count, refused: $refused, ran: $ran, timeout or bad: $bad; longest $maxsecs s, largest RSS $((maxkb / 1024)) MB"
