#!/usr/bin/env bash
# Runs spark/target/traindyn-spark.jar as spark-submit runs it on a cluster: through org.apache.spark.deploy.SparkSubmit
# (the class bin/spark-submit starts) on the class path of Spark 3.5.10 with its own dependencies, Jackson 2.15 among
# them, as a Spark distribution has them, not the build's (whose Jackson is the library's 2.22). Then compares what
# it wrote with traindyn simulate's and traindyn runtime's on the same input. Not part of CI: it resolves Spark's own
# dependency set once (into ~/.m2, never installing anything of ours) and runs two jobs, about a minute.
#
# Usage: tools/spark-submit-check.sh [REPLICATIONS]   (default 4, of the case-study day)
# Exit status 0 if every file is the same, 1 otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
replications=${1:-4}
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT

# The JARs: the Spark module's (with the library inside, relocated) and the examples' (the single-machine commands).
./traindyn-spark --help >/dev/null
./traindyn --help >/dev/null

# Spark's own class path: a throwaway project that depends on spark-sql alone, so that no version of ours applies.
cat > "$W/pom.xml" <<'POM'
<project xmlns="http://maven.apache.org/POM/4.0.0">
  <modelVersion>4.0.0</modelVersion>
  <groupId>check</groupId><artifactId>spark-distribution</artifactId><version>1</version><packaging>pom</packaging>
  <dependencies>
    <dependency><groupId>org.apache.spark</groupId><artifactId>spark-sql_2.12</artifactId><version>3.5.10</version></dependency>
  </dependencies>
</project>
POM
(cd "$W" && mvn -q -B -ntp -Dstyle.color=never dependency:build-classpath -Dmdep.outputFile="$W/classpath.txt" \
  > "$W/mvn.log" 2>&1) || { cat "$W/mvn.log"; exit 1; }
echo "Spark's own Jackson: $(tr ':' '\n' < "$W/classpath.txt" | grep -o 'jackson-databind-[0-9.]*jar')"

opens=$(sed -n 's:.*<spark.java.options>\(.*\)</spark.java.options>.*:\1:p' spark/pom.xml)
submit() {
  # shellcheck disable=SC2086
  SPARK_LOCAL_IP=127.0.0.1 java $opens -cp "$(cat "$W/classpath.txt")" org.apache.spark.deploy.SparkSubmit \
    --master 'local[2]' --conf spark.ui.enabled=false spark/target/traindyn-spark.jar "$@"
}
net=examples/data/case-study.network.json
day=examples/data/case-study.timetable.json
status=0

submit simulate --network $net --timetable $day --replications "$replications" --out "$W/submit" \
  > "$W/submit.txt" 2> "$W/submit.err" || { echo "spark-submit simulate failed:"; tail -5 "$W/submit.err"; exit 1; }
./traindyn simulate --network $net --timetable $day --replications "$replications" --out "$W/one" > /dev/null 2>&1
for f in "$W"/one/*; do
  if cmp -s "$f" "$W/submit/$(basename "$f")"; then echo "same   $(basename "$f")"; else echo "DIFFER $(basename "$f")"; status=1; fi
done

train=../shared/reference/railtoolkit/trains/local.yaml
path=../shared/reference/railtoolkit/paths/const.yaml
printf 'train,path\n%s,%s\n' "$PWD/$train" "$PWD/$path" > "$W/pairs.csv"
submit runtimes --pairs "$W/pairs.csv" --out "$W/rt" > /dev/null 2> "$W/rt.err" \
  || { echo "spark-submit runtimes failed:"; tail -5 "$W/rt.err"; exit 1; }
mine=$(sed -n 2p "$W/rt/runtimes.csv" | awk -F, '{print $(NF-5)}')
theirs=$(./traindyn runtime --train $train --path $path --json | sed 's/.*"runningTime_s":\([0-9.]*\).*/\1/')
if awk -v a="$mine" -v b="$theirs" 'BEGIN { exit !(a + 0 == b + 0) }'; then
  echo "same   running time, $mine s"
else
  echo "DIFFER running time: $mine s on Spark, $theirs s by traindyn runtime"; status=1
fi
exit $status
