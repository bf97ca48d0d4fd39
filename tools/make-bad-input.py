#!/usr/bin/env python3
"""Writes the malformed-input corpus examples/src/test/resources/bad-input/ (see its README.md).

The files it writes are the corpus; this script only saves typing them. Each case is one small file
that differs from a good file (bad-input/good/) in one place, and one line of cases.tsv:
case file, role (train | route | scenario | network | timetable | osrd-network | osrd-timetable | infrastructure |
infrastructure-recover | args), the field path the message must name, a fragment of
the reason, and for role args the command line. Run from the repository root: tools/make-bad-input.py.
It removes and rewrites the case directories, and keeps nothing else.
"""
import copy
import json
import os
import shutil

ROOT = os.path.join("examples", "src", "test", "resources", "bad-input")
cases = []


def write(rel, text):
    path = os.path.join(ROOT, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)


def write_bytes(rel, data):
    path = os.path.join(ROOT, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)


def case(rel, role, field, reason, content=None, args=""):
    """A case: content is a dict/list (written as JSON), a str (written as is), bytes, or None (no file)."""
    if content is not None:
        if isinstance(content, (dict, list)):
            text = json.dumps(content, indent=1, ensure_ascii=False) + "\n"
            # big cases on one line, so that the corpus stays small
            write(rel, text if len(text) < 20000 else json.dumps(content, ensure_ascii=False) + "\n")
        elif isinstance(content, bytes):
            write_bytes(rel, content)
        else:
            write(rel, content)
    assert "\t" not in field + reason + args, rel
    cases.append("\t".join([rel, role, field, reason, args]))


# ---------------------------------------------------------------------------------------------------
# good files: every case below is one of these with one thing changed
TRAIN = json.load(open("examples/data/train.json", encoding="utf-8"))
ROUTE = json.load(open("examples/data/route.json", encoding="utf-8"))
SCENARIO = json.load(open("examples/data/scenario.json", encoding="utf-8"))
NETWORK = json.load(open("examples/data/passing-loop.network.json", encoding="utf-8"))
OSRD = json.load(open("../shared/reference/osrd/standard_train.json", encoding="utf-8"))


def rt_vehicles():
    return [
        {"id": "L", "name": "loco", "vehicle_type": "traction unit", "length": "20", "mass": "80",
         "mass_traction": "80", "speed_limit": "120", "rotation_mass": "1.09", "base_resistance": "2.5",
         "rolling_resistance": "1.4", "air_resistance": "6", "a_braking": "-0.4",
         "tractive_effort": "[[0, 200000], [50, 150000], [100, 100000]]"},
        {"id": "W", "name": "wagon", "vehicle_type": "freight", "length": "15", "mass": "20", "load_limit": "60",
         "speed_limit": "100", "base_resistance": "1.4", "air_resistance": "3.9"},
    ]


RT_HEAD = ("schema: https://railtoolkit.org/schema/rolling-stock.json\n"
           "schema_version: \"2022.05\"\n")


def rt_train(vehicles=None, formation="[L, W, W]", head=RT_HEAD, trains=None):
    """A railtoolkit train file; a vehicle value None leaves the field out."""
    out = [head]
    if trains is None:
        out.append("trains:\n  - name: t\n    id: t\n    formation: %s\n" % formation)
    else:
        out.append(trains)
    out.append("vehicles:\n")
    for v in (rt_vehicles() if vehicles is None else vehicles):
        first = True
        for k, val in v.items():
            if val is None:
                continue
            out.append(("  - " if first else "    ") + "%s: %s\n" % (k, val))
            first = False
    return "".join(out)


def rt_with(index, **changes):
    vs = rt_vehicles()
    for k, val in changes.items():
        vs[index][k] = val
    return rt_train(vs)


PATH_HEAD = ("schema: https://railtoolkit.org/schema/running-path.json\n"
             "schema_version: \"2022.05\"\n")
PATH_ROWS = ["[0, 100, 0]", "[2000, 120, 5]", "[5000, 100, -2]", "[10000, 100, 0]"]
PATH_POIS = ["[1000, signal, front]", "[6000, platform end, rear]"]


def rt_path(rows=None, pois=None, head=PATH_HEAD, paths=None):
    out = [head]
    if paths is not None:
        out.append(paths)
        return "".join(out)
    out.append("paths:\n  - name: p\n    id: p\n")
    pois = PATH_POIS if pois is None else pois
    if pois:
        out.append("    points_of_interest:\n")
        out.extend("      - %s\n" % p for p in pois)
    out.append("    characteristic_sections:\n")
    out.extend("      - %s\n" % r for r in (PATH_ROWS if rows is None else rows))
    return "".join(out)


def rows_with(i, row):
    rows = list(PATH_ROWS)
    rows[i] = row
    return rows


def t(f):
    """A copy of the good train changed by f."""
    d = copy.deepcopy(TRAIN)
    f(d)
    return d


def r(f):
    d = copy.deepcopy(ROUTE)
    f(d)
    return d


def o(f):
    d = copy.deepcopy(OSRD)
    f(d)
    return d


def s(f):
    d = copy.deepcopy(SCENARIO)
    f(d)
    return d


def setv(d, path, value):
    """Sets d[path] where path is a list of keys and indices; value DELETE removes the key."""
    for k in path[:-1]:
        d = d[k]
    if value is DELETE:
        del d[path[-1]]
    else:
        d[path[-1]] = value


DELETE = object()


def tv(path, value):
    return t(lambda d: setv(d, path, value))


def rv(path, value):
    return r(lambda d: setv(d, path, value))


def ov(path, value):
    return o(lambda d: setv(d, path, value))


def sv(path, value):
    return s(lambda d: setv(d, path, value))


for d in ["good", "trains", "routes", "scenarios", "networks", "timetables", "infrastructures"]:
    shutil.rmtree(os.path.join(ROOT, d), ignore_errors=True)
write("good/train.json", json.dumps(TRAIN, indent=1) + "\n")
write("good/route.json", json.dumps(ROUTE, indent=1) + "\n")
write("good/train.yaml", rt_train())
write("good/path.yaml", rt_path())
write("good/osrd.json", json.dumps(OSRD, indent=1) + "\n")
write("good/scenario.json", json.dumps(SCENARIO, indent=1) + "\n")

M = "must be between 100 kg and 100000000 kg"
MT = "must be between 0.1 t and 100000 t"
RHO = "must be between 1 and 2"
LEN = "must be between 1 m and 10000 m"
SPEED = "must be between 1 km/h and 600 km/h"
DEC = "must be between 0.01 m/s^2 and 5 m/s^2"
BASE = "must be between 0 permille and 20 permille"
AIR = "must be between 0 permille and 100 permille"
POS = "must be between -10000000 m and 10000000 m"
NUM = "expected a number"
MISSING = "required field is missing"

# ---------------------------------------------------------------------------------------------------
# trains, our JSON format (vehicles[0] is the locomotive, [1] and [2] loaded wagons: 244 t in all)
J = "trains/json/"
case(J + "format-missing.json", "train", "", "not a recognised data file", tv(["format"], DELETE))
case(J + "format-version-2.json", "train", "format", "unknown format", tv(["format"], "traindyn-train/2"))
case(J + "format-route.json", "train", "format", "TrainDyn route file, not a train", tv(["format"], "traindyn-route/1"))
case(J + "format-number.json", "train", "format", "unknown format the number 1", tv(["format"], 1))
case(J + "name-number.json", "train", "name", "expected a string, found the number 5", tv(["name"], 5))
case(J + "unknown-top-field.json", "train", "colour", "unknown field", tv(["colour"], "red"))
case(J + "vehicles-missing.json", "train", "vehicles", MISSING, tv(["vehicles"], DELETE))
case(J + "vehicles-empty.json", "train", "vehicles", "expected at least 1 element, found 0", tv(["vehicles"], []))
case(J + "vehicles-object.json", "train", "vehicles", "expected an array, found an object", tv(["vehicles"], {}))
case(J + "vehicles-null.json", "train", "vehicles", MISSING, tv(["vehicles"], None))
case(J + "vehicles-1001.json", "train", "vehicles", "expected at most 1000 elements, found 1001",
     tv(["vehicles"], [{"name": "w", "massKg": 1000, "lengthM": 1}] * 1001))
case(J + "vehicle-number.json", "train", "vehicles[1]", "expected an object, found the number 3", tv(["vehicles", 1], 3))
case(J + "vehicle-name-missing.json", "train", "vehicles[0].name", MISSING, tv(["vehicles", 0, "name"], DELETE))
case(J + "vehicle-unknown-field.json", "train", "vehicles[0].massTonnes", "unknown field",
     tv(["vehicles", 0, "massTonnes"], 84))
case(J + "traction-unit-string.json", "train", "vehicles[0].tractionUnit", "expected true or false",
     tv(["vehicles", 0, "tractionUnit"], "yes"))
case(J + "mass-missing.json", "train", "vehicles[0].massKg", MISSING, tv(["vehicles", 0, "massKg"], DELETE))
case(J + "mass-string.json", "train", "vehicles[0].massKg", 'expected a number, found the string "heavy"',
     tv(["vehicles", 0, "massKg"], "heavy"))
case(J + "mass-quoted-number.json", "train", "vehicles[0].massKg", 'found the string "84000"',
     tv(["vehicles", 0, "massKg"], "84000"))
case(J + "mass-boolean.json", "train", "vehicles[0].massKg", "found the boolean true", tv(["vehicles", 0, "massKg"], True))
case(J + "mass-array.json", "train", "vehicles[0].massKg", "found an array", tv(["vehicles", 0, "massKg"], [84000]))
case(J + "mass-negative.json", "train", "vehicles[0].massKg", M + ", was -84000.0 kg", tv(["vehicles", 0, "massKg"], -84000))
case(J + "mass-zero.json", "train", "vehicles[0].massKg", M + ", was 0.0 kg", tv(["vehicles", 0, "massKg"], 0))
case(J + "mass-50kg.json", "train", "vehicles[1].massKg", M + ", was 50.0 kg", tv(["vehicles", 1, "massKg"], 50))
case(J + "mass-1e30.json", "train", "vehicles[0].massKg", M + ", was 1.0E30 kg", tv(["vehicles", 0, "massKg"], 1e30))
case(J + "mass-tiny.json", "train", "vehicles[0].massKg", M + ", was 1.0E-300 kg", tv(["vehicles", 0, "massKg"], 1e-300))
case(J + "mass-infinite.json", "train", "vehicles[0].massKg", "expected a finite number",
     json.dumps(TRAIN, indent=1).replace('"massKg": 84000', '"massKg": 1e999', 1))
case(J + "mass-nan.json", "train", "", "JSON syntax error",
     json.dumps(TRAIN, indent=1).replace('"massKg": 84000', '"massKg": NaN', 1))
case(J + "load-negative.json", "train", "vehicles[1].loadKg", "must be between 0 kg and 100000000 kg, was -5.0 kg",
     tv(["vehicles", 1, "loadKg"], -5))
case(J + "load-2e8.json", "train", "vehicles[1].loadKg", "must be between 0 kg and 100000000 kg, was 2.0E8 kg",
     tv(["vehicles", 1, "loadKg"], 2e8))
case(J + "train-mass-over-100000t.json", "train", "vehicles", "the train's loaded mass must be between 100 kg and"
     " 100000000 kg", t(lambda d: [d["vehicles"][1].update(loadKg=9e7), d["vehicles"][2].update(loadKg=9e7)]))
case(J + "rho-below-1.json", "train", "vehicles[0].rotatingMassFactor", RHO + ", was 0.9",
     tv(["vehicles", 0, "rotatingMassFactor"], 0.9))
case(J + "rho-3.json", "train", "vehicles[1].rotatingMassFactor", RHO + ", was 3.0",
     tv(["vehicles", 1, "rotatingMassFactor"], 3))
case(J + "rho-1e308.json", "train", "vehicles[0].rotatingMassFactor", RHO + ", was 1.0E308",
     tv(["vehicles", 0, "rotatingMassFactor"], 1e308))
case(J + "length-missing.json", "train", "vehicles[0].lengthM", MISSING, tv(["vehicles", 0, "lengthM"], DELETE))
case(J + "length-zero.json", "train", "vehicles[0].lengthM", LEN + ", was 0.0 m", tv(["vehicles", 0, "lengthM"], 0))
case(J + "length-half-metre.json", "train", "vehicles[2].lengthM", LEN + ", was 0.5 m", tv(["vehicles", 2, "lengthM"], 0.5))
case(J + "length-20km.json", "train", "vehicles[0].lengthM", LEN + ", was 20000.0 m", tv(["vehicles", 0, "lengthM"], 20000))
case(J + "max-speed-zero.json", "train", "vehicles[0].maxSpeedKmh", SPEED + ", was 0.0 km/h",
     tv(["vehicles", 0, "maxSpeedKmh"], 0))
case(J + "max-speed-1e-9.json", "train", "vehicles[0].maxSpeedKmh", SPEED + ", was 1.0E-9 km/h",
     tv(["vehicles", 0, "maxSpeedKmh"], 1e-9))
case(J + "max-speed-700.json", "train", "vehicles[1].maxSpeedKmh", SPEED + ", was 700.0 km/h",
     tv(["vehicles", 1, "maxSpeedKmh"], 700))
case(J + "max-speed-none.json", "train", "", "maxSpeed is required when no vehicle has one",
     t(lambda d: [v.pop("maxSpeedKmh") for v in d["vehicles"]]))
case(J + "train-max-speed-601.json", "train", "maxSpeedKmh", SPEED + ", was 601.0 km/h", tv(["maxSpeedKmh"], 601))
case(J + "train-max-speed-negative.json", "train", "maxSpeedKmh", SPEED, tv(["maxSpeedKmh"], -10))
case(J + "train-rho-2.5.json", "train", "rotatingMassFactor", RHO + ", was 2.5", tv(["rotatingMassFactor"], 2.5))
case(J + "train-length-1e5.json", "train", "lengthM", LEN + ", was 100000.0 m", tv(["lengthM"], 1e5))
case(J + "train-length-string.json", "train", "lengthM", NUM, tv(["lengthM"], "long"))
# resistances
W0 = ["vehicles", 0, "resistance"]
W1 = ["vehicles", 1, "resistance"]
case(J + "resistance-type-unknown.json", "train", "vehicles[0].resistance.type", "expected one of", tv(W0 + ["type"], "magic"))
case(J + "resistance-type-missing.json", "train", "vehicles[0].resistance.type", MISSING, tv(W0 + ["type"], DELETE))
case(J + "resistance-not-object.json", "train", "vehicles[0].resistance", "expected an object", tv(W0, 5))
case(J + "wende-unknown-field.json", "train", "vehicles[0].resistance.aN", "unknown field", tv(W0 + ["aN"], 1))
case(J + "wende-driven-permille-25.json", "train", "vehicles[0].resistance.drivenPermille", BASE + ", was 25.0 permille",
     tv(W0 + ["drivenPermille"], 25))
case(J + "wende-carrying-permille-negative.json", "train", "vehicles[0].resistance.carryingPermille", BASE,
     tv(W0 + ["carryingPermille"], -1))
case(J + "wende-air-150.json", "train", "vehicles[0].resistance.airPermille", AIR + ", was 150.0 permille",
     tv(W0 + ["airPermille"], 150))
case(J + "wende-driven-mass-negative.json", "train", "vehicles[0].resistance.drivenMassKg",
     "must be between 0 kg and 100000000 kg", tv(W0 + ["drivenMassKg"], -1))
case(J + "wende-carrying-mass-2e8.json", "train", "vehicles[0].resistance.carryingMassKg",
     "must be between 0 kg and 100000000 kg, was 2.0E8 kg", tv(W0 + ["carryingMassKg"], 2e8))
case(J + "wende-air-missing.json", "train", "vehicles[0].resistance.airPermille", MISSING, tv(W0 + ["airPermille"], DELETE))
case(J + "specific-a-negative.json", "train", "vehicles[1].resistance.aPermille", BASE, tv(W1 + ["aPermille"], -1.4))
case(J + "specific-a-30.json", "train", "vehicles[1].resistance.aPermille", BASE + ", was 30.0 permille",
     tv(W1 + ["aPermille"], 30))
case(J + "specific-b-1.json", "train", "vehicles[1].resistance.bPermillePerKmh",
     "must be between -0.1 permille per km/h and 0.1 permille per km/h, was 1.0", tv(W1 + ["bPermillePerKmh"], 1))
case(J + "specific-c-half.json", "train", "vehicles[1].resistance.cPermillePerKmh2",
     "must be between 0 permille per (km/h)^2 and 0.01 permille per (km/h)^2", tv(W1 + ["cPermillePerKmh2"], 0.5))
case(J + "specific-c-negative.json", "train", "vehicles[1].resistance.cPermillePerKmh2", "must be between 0 permille",
     tv(W1 + ["cPermillePerKmh2"], -0.0004))
case(J + "specific-mass-1kg.json", "train", "vehicles[1].resistance.massKg", M + ", was 1.0 kg", tv(W1 + ["massKg"], 1))
case(J + "specific-c-string.json", "train", "vehicles[1].resistance.cPermillePerKmh2", NUM,
     tv(W1 + ["cPermillePerKmh2"], "0.0004"))
DAVIS = {"type": "davis", "aN": 2000, "bNsPerM": 30, "cNs2PerM2": 5}


def davis(**kw):
    d = dict(DAVIS)
    d.update(kw)
    return t(lambda x: [x.__setitem__("resistance", d)] + [v.pop("resistance") for v in x["vehicles"]])


case(J + "davis-a-negative.json", "train", "resistance.aN", "must be between 0 N and 20000000 N, was -1.0 N", davis(aN=-1))
case(J + "davis-a-1e9.json", "train", "resistance.aN", "must be between 0 N and 20000000 N, was 1.0E9 N", davis(aN=1e9))
case(J + "davis-b-1e6.json", "train", "resistance.bNsPerM", "must be between -400000 N s/m and 400000 N s/m",
     davis(bNsPerM=1e6))
case(J + "davis-b-minus-1e300.json", "train", "resistance.bNsPerM", "was -1.0E300 N s/m", davis(bNsPerM=-1e300))
case(J + "davis-c-negative.json", "train", "resistance.cNs2PerM2", "must be between 0 N s^2/m^2 and 10000 N s^2/m^2",
     davis(cNs2PerM2=-0.1))
case(J + "davis-c-1e5.json", "train", "resistance.cNs2PerM2", "was 100000.0 N s^2/m^2", davis(cNs2PerM2=1e5))
case(J + "davis-c-missing.json", "train", "resistance.cNs2PerM2", MISSING,
     t(lambda x: [x.__setitem__("resistance", {"type": "davis", "aN": 1, "bNsPerM": 1})]
       + [v.pop("resistance") for v in x["vehicles"]]))
case(J + "davis-unknown-field.json", "train", "resistance.dN", "unknown field", davis(dN=1))
case(J + "resistance-none.json", "train", "", "resistance is required (for the train or for its vehicles)",
     t(lambda x: [v.pop("resistance") for v in x["vehicles"]]))
STRAHL = {"type": "strahl", "massKg": 80000, "basePermille": 1.4, "airPermille": 3.9}
SAUTHOFF = {"type": "sauthoff", "massKg": 80000, "basePermille": 1.4, "rollingPermille": 0.7, "airPermille": 3.6}


def with1(res):
    return tv(W1, res)


case(J + "strahl-mass-zero.json", "train", "vehicles[1].resistance.massKg", M + ", was 0.0 kg", with1(dict(STRAHL, massKg=0)))
case(J + "strahl-base-30.json", "train", "vehicles[1].resistance.basePermille", BASE, with1(dict(STRAHL, basePermille=30)))
case(J + "strahl-air-negative.json", "train", "vehicles[1].resistance.airPermille", AIR, with1(dict(STRAHL, airPermille=-1)))
case(J + "strahl-rolling-not-allowed.json", "train", "vehicles[1].resistance.rollingPermille", "unknown field",
     with1(dict(STRAHL, rollingPermille=1)))
case(J + "sauthoff-rolling-21.json", "train", "vehicles[1].resistance.rollingPermille", BASE + ", was 21.0 permille",
     with1(dict(SAUTHOFF, rollingPermille=21)))
case(J + "sauthoff-air-101.json", "train", "vehicles[1].resistance.airPermille", AIR + ", was 101.0 permille",
     with1(dict(SAUTHOFF, airPermille=101)))
case(J + "sauthoff-mass-missing.json", "train", "vehicles[1].resistance.massKg", MISSING,
     with1({k: v for k, v in SAUTHOFF.items() if k != "massKg"}))
case(J + "sum-parts-empty.json", "train", "vehicles[1].resistance.parts", "expected at least 1 element",
     with1({"type": "sum", "parts": []}))
case(J + "sum-parts-object.json", "train", "vehicles[1].resistance.parts", "expected an array",
     with1({"type": "sum", "parts": {}}))
case(J + "sum-part-bad.json", "train", "vehicles[1].resistance.parts[1].aN", "must be between 0 N and 20000000 N",
     with1({"type": "sum", "parts": [STRAHL, dict(DAVIS, aN=-5)]}))
case(J + "sum-nested-bad.json", "train", "vehicles[1].resistance.parts[0].parts[0].basePermille", BASE,
     with1({"type": "sum", "parts": [{"type": "sum", "parts": [dict(STRAHL, basePermille=99)]}]}))
# tractive effort
TE = ["tractiveEffort"]
case(J + "effort-missing.json", "train", "tractiveEffort", MISSING, tv(TE, DELETE))
case(J + "effort-array.json", "train", "tractiveEffort", "expected an object, found an array", tv(TE, [1, 2]))
case(J + "effort-unknown-field.json", "train", "tractiveEffort.unit", "unknown field", tv(TE + ["unit"], "kN"))
case(J + "effort-speeds-missing.json", "train", "tractiveEffort.speedsKmh", MISSING, tv(TE + ["speedsKmh"], DELETE))
case(J + "effort-speeds-empty.json", "train", "tractiveEffort.speedsKmh", "expected at least 1 element",
     t(lambda d: d["tractiveEffort"].update(speedsKmh=[], forcesN=[])))
case(J + "effort-speeds-unsorted.json", "train", "tractiveEffort.speedsKmh[2]",
     "speeds must increase strictly: 20.0 km/h follows 40.0 km/h", tv(TE + ["speedsKmh"], [0, 40, 20, 60, 80, 100, 120]))
case(J + "effort-speeds-duplicate.json", "train", "tractiveEffort.speedsKmh[1]", "increase strictly",
     tv(TE + ["speedsKmh"], [0, 0, 40, 60, 80, 100, 120]))
case(J + "effort-speed-negative.json", "train", "tractiveEffort.speedsKmh[0]", "must be between 0 km/h and 600 km/h",
     tv(TE + ["speedsKmh"], [-5, 20, 40, 60, 80, 100, 120]))
case(J + "effort-speed-700.json", "train", "tractiveEffort.speedsKmh[6]", "must be between 0 km/h and 600 km/h, was 700.0",
     tv(TE + ["speedsKmh"], [0, 20, 40, 60, 80, 100, 700]))
case(J + "effort-speed-string.json", "train", "tractiveEffort.speedsKmh[3]", NUM,
     tv(TE + ["speedsKmh"], [0, 20, 40, "60", 80, 100, 120]))
case(J + "effort-force-negative.json", "train", "tractiveEffort.forcesN[1]", "must be between 0 N and 10000000 N",
     tv(TE + ["forcesN"], [300000, -1, 250000, 180000, 135000, 108000, 90000]))
case(J + "effort-force-2e7.json", "train", "tractiveEffort.forcesN[0]", "was 2.0E7 N",
     tv(TE + ["forcesN"], [2e7, 300000, 250000, 180000, 135000, 108000, 90000]))
case(J + "effort-force-1e300.json", "train", "tractiveEffort.forcesN[0]", "was 1.0E300 N",
     tv(TE + ["forcesN"], [1e300, 300000, 250000, 180000, 135000, 108000, 90000]))
case(J + "effort-above-weight.json", "train", "tractiveEffort.forcesN[0]", "exceeds the train's weight",
     tv(TE + ["forcesN"], [3e6, 300000, 250000, 180000, 135000, 108000, 90000]))
case(J + "effort-lengths-differ.json", "train", "tractiveEffort.forcesN", "has 6 values but speedsKmh has 7",
     tv(TE + ["forcesN"], [300000, 300000, 250000, 180000, 135000, 108000]))
case(J + "effort-forces-not-array.json", "train", "tractiveEffort.forcesN", "expected an array", tv(TE + ["forcesN"], 300000))
case(J + "effort-10001-points.json", "train", "tractiveEffort.speedsKmh", "expected at most 10000 elements, found 10001",
     t(lambda d: d["tractiveEffort"].update(speedsKmh=[round(i * 0.05, 2) for i in range(10001)], forcesN=[100000] * 10001)))
# braking
case(J + "braking-missing.json", "train", "brakingDecelerationMps2", "required field is missing (or give brakingForceN",
     tv(["brakingDecelerationMps2"], DELETE))
case(J + "braking-both.json", "train", "brakingForceN", "give only one of brakingDecelerationMps2 and brakingForceN",
     tv(["brakingForceN"], 100000))
case(J + "braking-zero.json", "train", "brakingDecelerationMps2", DEC + ", was 0.0 m/s^2", tv(["brakingDecelerationMps2"], 0))
case(J + "braking-negative.json", "train", "brakingDecelerationMps2", DEC, tv(["brakingDecelerationMps2"], -0.5))
case(J + "braking-0.001.json", "train", "brakingDecelerationMps2", DEC + ", was 0.001 m/s^2",
     tv(["brakingDecelerationMps2"], 0.001))
case(J + "braking-1e-300.json", "train", "brakingDecelerationMps2", DEC + ", was 1.0E-300 m/s^2",
     tv(["brakingDecelerationMps2"], 1e-300))
case(J + "braking-6.json", "train", "brakingDecelerationMps2", DEC + ", was 6.0 m/s^2", tv(["brakingDecelerationMps2"], 6))
case(J + "braking-string.json", "train", "brakingDecelerationMps2", NUM, tv(["brakingDecelerationMps2"], "0.3"))


def force(v):
    return t(lambda d: [d.pop("brakingDecelerationMps2"), d.__setitem__("brakingForceN", v)])


case(J + "braking-force-zero.json", "train", "brakingForceN", "must be between 1 N and 500000000 N, was 0.0 N", force(0))
case(J + "braking-force-1e9.json", "train", "brakingForceN", "must be between 1 N and 500000000 N, was 1.0E9 N", force(1e9))
case(J + "braking-force-too-weak.json", "train", "brakingForceN", "gives this train (m·ρ = 256.4 t) a deceleration of"
     " 0.00390 m/s^2; it must be between 0.01 m/s^2 and 5 m/s^2", force(1000))
case(J + "braking-force-too-strong.json", "train", "brakingForceN", "a deceleration of 19.5 m/s^2", force(5e6))
# syntax and structure
GOOD_TRAIN_TEXT = json.dumps(TRAIN, indent=1) + "\n"
case(J + "duplicate-key.json", "train", "", "Duplicate field 'name'",
     GOOD_TRAIN_TEXT.replace('"name": "Example freight train",', '"name": "a", "name": "b",'))
case(J + "syntax-missing-comma.json", "train", "", "JSON syntax error at line",
     GOOD_TRAIN_TEXT.replace('"lengthM": 19.0,', '"lengthM": 19.0'))
case(J + "syntax-unclosed.json", "train", "", "JSON syntax error", GOOD_TRAIN_TEXT[:200])
# Not starting with { or [, it is read as YAML (the content decides, never the name).
case(J + "syntax-comment.json", "train", "", "YAML syntax error", "// a train\n" + GOOD_TRAIN_TEXT)
case(J + "syntax-single-quotes.json", "train", "", "JSON syntax error", GOOD_TRAIN_TEXT.replace('"format"', "'format'"))
case(J + "trailing-object.json", "train", "", "Trailing token", GOOD_TRAIN_TEXT + "{}\n")
case(J + "two-trains.json", "train", "", "Trailing token", GOOD_TRAIN_TEXT + GOOD_TRAIN_TEXT)
case(J + "empty.json", "train", "", "the file is empty", "")
case(J + "blank.json", "train", "", "the file is empty", "  \n\n \n")
case(J + "null.json", "train", "", "the file is empty", "null\n")
case(J + "array-root.json", "train", "", "the file holds an array, not an object", "[1, 2]\n")
case(J + "string-root.json", "train", "", 'the file holds the string "a train", not an object', '"a train"\n')
case(J + "number-root.json", "train", "", "the file holds the number 42, not an object", "42\n")
case(J + "not-utf8.json", "train", "", "the file is not UTF-8 text",
     GOOD_TRAIN_TEXT.replace("Example freight train", "Ex\udcff").encode("utf-8", "surrogateescape"))
case(J + "nested-too-deep.json", "train", "", "nesting depth (65) exceeds the maximum allowed (64)",
     '{"format": "traindyn-train/1", "name": ' + "[" * 100 + "]" * 100 + "}\n")
case(J + "number-200-digits.json", "train", "", "Number value length (200) exceeds the maximum allowed (100)",
     GOOD_TRAIN_TEXT.replace('"massKg": 84000', '"massKg": ' + "8" * 200, 1))
case(J + "name-100001-chars.json", "train", "", "String value length (100001) exceeds the maximum allowed (100000)",
     tv(["name"], "x" * 100_001))
case(J + "field-name-2000-chars.json", "train", "", "Name length", tv(["n" * 2000], 1))
case(J + "binary.json", "train", "", "not UTF-8 text", bytes(range(256)) * 4)
case(J + "nul-bytes.json", "train", "", "syntax error", b"{\x00\x00\x00}")

# ---------------------------------------------------------------------------------------------------
# trains, railtoolkit YAML (vehicles[0] the locomotive L, [1] the wagon W; formation L, W, W)
Y = "trains/railtoolkit/"
case(Y + "schema-missing.yaml", "train", "", "not a recognised data file", rt_train(head='schema_version: "2022.05"\n'))
case(Y + "schema-unknown.yaml", "train", "schema", "unknown schema",
     rt_train(head='schema: https://example.org/train.json\nschema_version: "2022.05"\n'))
case(Y + "schema-running-path.yaml", "train", "schema", "railtoolkit running-path file, not a train", rt_path())
case(Y + "schema-version-missing.yaml", "train", "schema_version", MISSING,
     rt_train(head="schema: https://railtoolkit.org/schema/rolling-stock.json\n"))
case(Y + "schema-version-2021.yaml", "train", "schema_version", 'only version "2022.05" is supported, found "2021.01"',
     rt_train(head='schema: https://railtoolkit.org/schema/rolling-stock.json\nschema_version: "2021.01"\n'))
case(Y + "trains-missing.yaml", "train", "trains", "a file of single vehicles without a train is not a train",
     rt_train(trains=""))
case(Y + "trains-empty.yaml", "train", "trains", "expected at least 1 element", rt_train(trains="trains: []\n"))
case(Y + "trains-not-list.yaml", "train", "trains", "expected an array", rt_train(trains="trains: t\n"))
case(Y + "train-not-object.yaml", "train", "trains[0]", "expected an object", rt_train(trains="trains: [5]\n"))
case(Y + "formation-missing.yaml", "train", "trains[0].formation", MISSING, rt_train(trains="trains:\n  - name: t\n"))
case(Y + "formation-empty.yaml", "train", "trains[0].formation", "expected at least 1 element", rt_train(formation="[]"))
case(Y + "formation-not-list.yaml", "train", "trains[0].formation", "expected an array", rt_train(formation="L"))
case(Y + "formation-unknown-id.yaml", "train", "trains[0].formation[2]", 'unknown vehicle id "X"',
     rt_train(formation="[L, W, X]"))
case(Y + "formation-number-id.yaml", "train", "trains[0].formation[1]", "expected a string", rt_train(formation="[L, 7]"))
case(Y + "formation-no-traction.yaml", "train", "trains[0].formation", 'no "traction unit" or "multiple unit"',
     rt_train(formation="[W, W]"))
case(Y + "formation-two-locos.yaml", "train", "trains[0].formation", "only one is supported",
     rt_train(formation="[L, W, L]"))
case(Y + "formation-1001.yaml", "train", "trains[0].formation", "expected at most 1000 elements",
     rt_train(formation="[L" + ", W" * 1000 + "]"))
case(Y + "vehicles-missing.yaml", "train", "vehicles", MISSING,
     RT_HEAD + "trains:\n  - name: t\n    formation: [L]\n")
case(Y + "vehicles-duplicate-id.yaml", "train", "vehicles[1].id", 'vehicle id "L" is defined twice',
     rt_train([rt_vehicles()[0], dict(rt_vehicles()[1], id="L")]))
case(Y + "vehicle-id-missing.yaml", "train", "vehicles[1].id", MISSING, rt_with(1, id=None))
case(Y + "vehicle-type-unknown.yaml", "train", "vehicles[0].vehicle_type", "expected one of", rt_with(0, vehicle_type="locomotive"))
case(Y + "vehicle-type-missing.yaml", "train", "vehicles[1].vehicle_type", MISSING, rt_with(1, vehicle_type=None))
case(Y + "length-zero.yaml", "train", "vehicles[0].length", LEN + ", was 0.0 m", rt_with(0, length="0"))
case(Y + "length-20km.yaml", "train", "vehicles[1].length", LEN + ", was 20000.0 m", rt_with(1, length="20000"))
case(Y + "length-string.yaml", "train", "vehicles[0].length", 'expected a number, found the string "long"',
     rt_with(0, length="long"))
case(Y + "length-quoted.yaml", "train", "vehicles[0].length", 'found the string "20"', rt_with(0, length='"20"'))
case(Y + "mass-missing.yaml", "train", "vehicles[1].mass", MISSING, rt_with(1, mass=None))
case(Y + "mass-negative.yaml", "train", "vehicles[1].mass", MT + ", was -20.0 t", rt_with(1, mass="-20"))
case(Y + "mass-50kg.yaml", "train", "vehicles[1].mass", MT + ", was 0.05 t", rt_with(1, mass="0.05"))
case(Y + "mass-1e30.yaml", "train", "vehicles[0].mass", MT + ", was 1.0E30 t", rt_with(0, mass="1e30", mass_traction=None))
case(Y + "mass-heavy.yaml", "train", "vehicles[0].mass", 'found the string "heavy"', rt_with(0, mass="heavy"))
case(Y + "mass-infinity.yaml", "train", "", "Malformed numeric value '.inf'", rt_with(0, mass=".inf"))
case(Y + "mass-nan.yaml", "train", "", "Malformed numeric value '.nan'", rt_with(0, mass=".nan"))
case(Y + "load-negative.yaml", "train", "vehicles[1].load_limit", "must be between 0 t and 100000 t, was -1.0 t",
     rt_with(1, load_limit="-1"))
case(Y + "load-2e5.yaml", "train", "vehicles[1].load_limit", "was 200000.0 t", rt_with(1, load_limit="200000"))
case(Y + "train-mass-over-100000t.yaml", "train", "trains[0].formation", "the train's loaded mass must be between 0.1 t"
     " and 100000 t", rt_with(1, mass="60000", load_limit="0"))
case(Y + "mass-traction-zero.yaml", "train", "vehicles[0].mass_traction", "must be > 0", rt_with(0, mass_traction="0"))
case(Y + "mass-traction-above-mass.yaml", "train", "vehicles[0].mass_traction", "must not exceed the vehicle's mass 80.0 t",
     rt_with(0, mass_traction="90"))
case(Y + "speed-limit-zero.yaml", "train", "vehicles[0].speed_limit", SPEED + ", was 0.0 km/h", rt_with(0, speed_limit="0"))
case(Y + "speed-limit-700.yaml", "train", "vehicles[1].speed_limit", SPEED + ", was 700.0 km/h", rt_with(1, speed_limit="700"))
case(Y + "speed-limit-none.yaml", "train", "trains[0]", "maxSpeed is required", rt_train(
    [dict(rt_vehicles()[0], speed_limit=None), dict(rt_vehicles()[1], speed_limit=None)]))
case(Y + "rotation-mass-0.5.yaml", "train", "vehicles[0].rotation_mass", RHO + ", was 0.5", rt_with(0, rotation_mass="0.5"))
case(Y + "rotation-mass-3.yaml", "train", "vehicles[1].rotation_mass", RHO + ", was 3.0", rt_with(1, rotation_mass="3"))
case(Y + "base-resistance-negative.yaml", "train", "vehicles[0].base_resistance", BASE, rt_with(0, base_resistance="-1"))
case(Y + "base-resistance-25.yaml", "train", "vehicles[1].base_resistance", BASE + ", was 25.0 permille",
     rt_with(1, base_resistance="25"))
case(Y + "rolling-resistance-30.yaml", "train", "vehicles[0].rolling_resistance", BASE, rt_with(0, rolling_resistance="30"))
case(Y + "air-resistance-200.yaml", "train", "vehicles[1].air_resistance", AIR + ", was 200.0 permille",
     rt_with(1, air_resistance="200"))
case(Y + "air-resistance-string.yaml", "train", "vehicles[1].air_resistance", NUM, rt_with(1, air_resistance="low"))
case(Y + "a-braking-positive.yaml", "train", "vehicles[0].a_braking", "must be < 0 (an acceleration while braking",
     rt_with(0, a_braking="0.4"))
case(Y + "a-braking-minus-10.yaml", "train", "vehicles[0].a_braking", "must be between -5.0 m/s^2 and -0.01 m/s^2",
     rt_with(0, a_braking="-10"))
case(Y + "a-braking-tiny.yaml", "train", "vehicles[0].a_braking", "was -1.0E-300 m/s^2", rt_with(0, a_braking="-1e-300"))
case(Y + "effort-missing.yaml", "train", "vehicles[0].tractive_effort", MISSING, rt_with(0, tractive_effort=None))
case(Y + "effort-empty.yaml", "train", "vehicles[0].tractive_effort", "expected at least 1 element",
     rt_with(0, tractive_effort="[]"))
case(Y + "effort-not-list.yaml", "train", "vehicles[0].tractive_effort", "expected an array",
     rt_with(0, tractive_effort="200000"))
case(Y + "effort-row-of-3.yaml", "train", "vehicles[0].tractive_effort[1]", "expected an array of 2 elements, found 3",
     rt_with(0, tractive_effort="[[0, 200000], [50, 150000, 1], [100, 100000]]"))
case(Y + "effort-unsorted.yaml", "train", "vehicles[0].tractive_effort[2][0]",
     "speeds must increase strictly: 100.0 km/h follows 120.0 km/h",
     rt_with(0, tractive_effort="[[0, 200000], [120, 150000], [100, 100000]]"))
case(Y + "effort-speed-700.yaml", "train", "vehicles[0].tractive_effort[2][0]", "must be between 0 km/h and 600 km/h",
     rt_with(0, tractive_effort="[[0, 200000], [50, 150000], [700, 100000]]"))
case(Y + "effort-force-negative.yaml", "train", "vehicles[0].tractive_effort[1][1]", "must be between 0 N and 10000000 N",
     rt_with(0, tractive_effort="[[0, 200000], [50, -150000], [100, 100000]]"))
case(Y + "effort-force-2e7.yaml", "train", "vehicles[0].tractive_effort[0][1]", "was 2.0E7 N",
     rt_with(0, tractive_effort="[[0, 2.0e+7], [50, 150000], [100, 100000]]"))
case(Y + "effort-above-weight.yaml", "train", "vehicles[0].tractive_effort[0][1]", "exceeds the train's weight",
     rt_with(0, tractive_effort="[[0, 5000000], [50, 150000], [100, 100000]]"))
case(Y + "effort-10001-rows.yaml", "train", "vehicles[0].tractive_effort", "expected at most 10000 elements",
     rt_with(0, tractive_effort="\n" + "\n".join("      - [%d, 1000]" % i for i in range(10001))))
case(Y + "syntax-error.yaml", "train", "", "YAML syntax error at line", RT_HEAD + "trains: [ {name: t\nvehicles: x: y\n")
case(Y + "tab-indent.yaml", "train", "", "YAML syntax error", rt_train().replace("    formation", "\tformation"))
case(Y + "duplicate-key.yaml", "train", "", "Duplicate field 'mass'", rt_with(0, length="20\n    mass: 81"))
case(Y + "two-documents.yaml", "train", "", "Trailing token", rt_train() + "---\n" + rt_train())
case(Y + "line-too-long.yaml", "train", "", "line 3 is longer than 16384 characters",
     RT_HEAD + "# " + "x" * 20000 + "\n" + rt_train()[len(RT_HEAD):])
case(Y + "nested-too-deep.yaml", "train", "", "nesting depth (65) exceeds the maximum allowed (64)",
     rt_train() + "extra: " + "[" * 80 + "]" * 80 + "\n")
case(Y + "not-utf8.yaml", "train", "", "not UTF-8 text", rt_train().replace("loco", "lo\udcffco").encode("utf-8",
     "surrogateescape"))
case(Y + "empty.yaml", "train", "", "the file is empty", "# nothing but a comment\n")
case(Y + "list-root.yaml", "train", "", "the file holds an array, not an object", "- a\n- b\n")
case(Y + "scalar-root.yaml", "train", "", "not an object", "just words\n")
case(Y + "billion-laughs.yaml", "train", "", "not a recognised data file",
     "a: &a [x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
     "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]\nd: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]\n")
case(Y + "number-200-digits.yaml", "train", "", "Number value length (200) exceeds the maximum allowed (100)",
     rt_with(0, length="2" * 200))

# ---------------------------------------------------------------------------------------------------
# trains, OSRD rolling stock (standard_train.json: 850 t)
O = "trains/osrd/"
case(O + "mass-missing.json", "train", "mass", MISSING, ov(["mass"], DELETE))
case(O + "mass-negative.json", "train", "mass", M + ", was -850000.0 kg", ov(["mass"], -850000))
case(O + "mass-1e30.json", "train", "mass", M + ", was 1.0E30 kg", ov(["mass"], 1e30))
case(O + "mass-string.json", "train", "mass", 'found the string "850 t"', ov(["mass"], "850 t"))
case(O + "length-zero.json", "train", "length", LEN + ", was 0.0 m", ov(["length"], 0))
case(O + "length-20km.json", "train", "length", LEN, ov(["length"], 20000))
case(O + "max-speed-zero.json", "train", "max_speed", "must be between 0.277777777778 m/s and 166.666666667 m/s, was 0.0",
     ov(["max_speed"], 0))
case(O + "max-speed-200.json", "train", "max_speed", "was 200.0 m/s", ov(["max_speed"], 200))
case(O + "max-speed-missing.json", "train", "max_speed", MISSING, ov(["max_speed"], DELETE))
case(O + "inertia-0.9.json", "train", "inertia_coefficient", RHO + ", was 0.9", ov(["inertia_coefficient"], 0.9))
case(O + "inertia-1e308.json", "train", "inertia_coefficient", RHO + ", was 1.0E308", ov(["inertia_coefficient"], 1e308))
case(O + "inertia-missing.json", "train", "inertia_coefficient", MISSING, ov(["inertia_coefficient"], DELETE))
case(O + "resistance-missing.json", "train", "rolling_resistance", MISSING, ov(["rolling_resistance"], DELETE))
case(O + "resistance-type.json", "train", "rolling_resistance.type", 'expected one of "davis"',
     ov(["rolling_resistance", "type"], "polynomial"))
case(O + "davis-a-negative.json", "train", "rolling_resistance.A", "must be between 0 N and 20000000 N",
     ov(["rolling_resistance", "A"], -1))
case(O + "davis-b-1e6.json", "train", "rolling_resistance.B", "must be between -400000 N s/m and 400000 N s/m",
     ov(["rolling_resistance", "B"], 1e6))
case(O + "davis-c-negative.json", "train", "rolling_resistance.C", "must be between 0 N s^2/m^2",
     ov(["rolling_resistance", "C"], -13))
case(O + "davis-c-1e5.json", "train", "rolling_resistance.C", "was 100000.0 N s^2/m^2", ov(["rolling_resistance", "C"], 1e5))
case(O + "davis-a-missing.json", "train", "rolling_resistance.A", MISSING, ov(["rolling_resistance", "A"], DELETE))
case(O + "gamma-missing.json", "train", "gamma", MISSING, ov(["gamma"], DELETE))
case(O + "gamma-type.json", "train", "gamma.type", 'expected one of "CONST", "MAX", found "STEPPED"',
     ov(["gamma", "type"], "STEPPED"))
case(O + "gamma-zero.json", "train", "gamma.value", DEC + ", was 0.0 m/s^2", ov(["gamma", "value"], 0))
case(O + "gamma-10.json", "train", "gamma.value", DEC + ", was 10.0 m/s^2", ov(["gamma", "value"], 10))
case(O + "gamma-1e-300.json", "train", "gamma.value", "was 1.0E-300 m/s^2", ov(["gamma", "value"], 1e-300))
EC = ["effort_curves"]
CURVE = EC + ["modes", "thermal", "default_curve"]
case(O + "effort-curves-missing.json", "train", "", "not a recognised data file",
     o(lambda d: [d.pop("effort_curves"), d.pop("railjson_version")]))
case(O + "effort-curves-missing-2.json", "train", "effort_curves", MISSING, ov(EC, DELETE))
case(O + "default-mode-missing.json", "train", "effort_curves.default_mode", MISSING, ov(EC + ["default_mode"], DELETE))
case(O + "default-mode-unknown.json", "train", "effort_curves.default_mode", 'no mode "diesel" in effort_curves.modes',
     ov(EC + ["default_mode"], "diesel"))
case(O + "default-curve-missing.json", "train", "effort_curves.modes.thermal.default_curve", MISSING,
     ov(CURVE, DELETE))
case(O + "speeds-unsorted.json", "train", "effort_curves.modes.thermal.default_curve.speeds[1]", "increase strictly",
     ov(CURVE + ["speeds"], [50, 10]))
case(O + "speed-200.json", "train", "effort_curves.modes.thermal.default_curve.speeds[1]",
     "must be between 0 m/s and 166.666666667 m/s, was 200.0 m/s", ov(CURVE + ["speeds"], [0, 200]))
case(O + "effort-negative.json", "train", "effort_curves.modes.thermal.default_curve.max_efforts[0]",
     "must be between 0 N and 10000000 N", ov(CURVE + ["max_efforts"], [-450000, 180000]))
case(O + "effort-above-weight.json", "train", "effort_curves.modes.thermal.default_curve.max_efforts[0]",
     "exceeds the train's weight", ov(CURVE + ["max_efforts"], [9e6, 180000]))
case(O + "efforts-length.json", "train", "effort_curves.modes.thermal.default_curve.max_efforts",
     "has 1 values but speeds has 2", ov(CURVE + ["max_efforts"], [450000]))
case(O + "speeds-empty.json", "train", "effort_curves.modes.thermal.default_curve.speeds", "expected at least 1 element",
     o(lambda d: setv(d, CURVE, {"speeds": [], "max_efforts": []})))
case(O + "only-version.json", "train", "mass", MISSING, {"railjson_version": "3.2"})

# ---------------------------------------------------------------------------------------------------
# routes, our JSON format (sections 0-2000-5000-6000-10000 m; stop at 6000 m)
R = "routes/json/"
S0 = ["sections", 0]
S1 = ["sections", 1]
case(R + "format-version-2.json", "route", "format", "unknown format", rv(["format"], "traindyn-route/2"))
case(R + "format-train.json", "route", "format", "TrainDyn train file, not a route", rv(["format"], "traindyn-train/1"))
case(R + "format-missing.json", "route", "", "not a recognised data file", rv(["format"], DELETE))
case(R + "osrd-given-as-route.json", "route", "railjson_version", "OSRD rolling-stock file, not a route", OSRD)
case(R + "unknown-top-field.json", "route", "signals", "unknown field", rv(["signals"], []))
case(R + "sections-missing.json", "route", "sections", MISSING, rv(["sections"], DELETE))
case(R + "sections-empty.json", "route", "sections", "expected at least 1 element", rv(["sections"], []))
case(R + "sections-object.json", "route", "sections", "expected an array", rv(["sections"], {"startM": 0}))
case(R + "section-number.json", "route", "sections[1]", "expected an object", rv(S1, 7))
case(R + "section-unknown-field.json", "route", "sections[1].radiusM", "unknown field", rv(S1 + ["radiusM"], 800))
case(R + "start-missing.json", "route", "sections[0].startM", MISSING, rv(S0 + ["startM"], DELETE))
case(R + "start-string.json", "route", "sections[0].startM", NUM, rv(S0 + ["startM"], "0"))
case(R + "start-minus-2e7.json", "route", "sections[0].startM", POS + ", was -2.0E7 m", rv(S0 + ["startM"], -2e7))
case(R + "end-missing.json", "route", "sections[0].endM", MISSING, rv(S0 + ["endM"], DELETE))
case(R + "end-1e17.json", "route", "sections[3].endM", POS + ", was 1.0E17 m", rv(["sections", 3, "endM"], 1e17))
case(R + "end-before-start.json", "route", "sections[0].endM", "must be greater than startM 0.0 m, was -5.0 m",
     rv(S0 + ["endM"], -5))
case(R + "end-equals-start.json", "route", "sections[0].endM", "must be greater than startM", rv(S0 + ["endM"], 0))
case(R + "section-1mm.json", "route", "sections[0].endM", "makes the section 0.001 m long; a section must be between"
     " 0.01 m and 10000000 m", r(lambda d: [setv(d, S0 + ["endM"], 0.001), setv(d, S1 + ["startM"], 0.001)]))
case(R + "gap.json", "route", "sections[2].startM", "must equal the previous section's endM 5000.0 m",
     rv(["sections", 2, "startM"], 5100))
case(R + "overlap.json", "route", "sections[2].startM", "must equal the previous section's endM",
     rv(["sections", 2, "startM"], 4900))
case(R + "route-over-10000km.json", "route", "sections[1].endM", "makes the route 1.8E7 m long; a route must be between"
     " 0.01 m and 10000000 m", rv(["sections"], [{"startM": -9e6, "endM": 0, "speedLimitKmh": 100},
                                                 {"startM": 0, "endM": 9e6, "speedLimitKmh": 100}]))
case(R + "limit-missing.json", "route", "sections[0].speedLimitKmh", MISSING, rv(S0 + ["speedLimitKmh"], DELETE))
case(R + "limit-zero.json", "route", "sections[0].speedLimitKmh", SPEED + ", was 0.0 km/h", rv(S0 + ["speedLimitKmh"], 0))
case(R + "limit-half.json", "route", "sections[2].speedLimitKmh", SPEED + ", was 0.5 km/h",
     rv(["sections", 2, "speedLimitKmh"], 0.5))
case(R + "limit-1e-9.json", "route", "sections[0].speedLimitKmh", SPEED + ", was 1.0E-9 km/h",
     rv(S0 + ["speedLimitKmh"], 1e-9))
case(R + "limit-1e-320.json", "route", "sections[0].speedLimitKmh", "was 1.0E-320 km/h", rv(S0 + ["speedLimitKmh"], 1e-320))
case(R + "limit-700.json", "route", "sections[1].speedLimitKmh", SPEED + ", was 700.0 km/h", rv(S1 + ["speedLimitKmh"], 700))
case(R + "limit-array.json", "route", "sections[0].speedLimitKmh", "expected a number, found an array",
     rv(S0 + ["speedLimitKmh"], [80]))
case(R + "gradient-200.json", "route", "sections[1].gradientPermille",
     "must be between -150 permille and 150 permille, was 200.0 permille", rv(S1 + ["gradientPermille"], 200))
case(R + "gradient-minus-1e6.json", "route", "sections[1].gradientPermille", "was -1000000.0 permille",
     rv(S1 + ["gradientPermille"], -1e6))
case(R + "gradient-string.json", "route", "sections[1].gradientPermille", NUM, rv(S1 + ["gradientPermille"], "5"))
case(R + "curve-negative.json", "route", "sections[1].curveRadiusM", "must be >= 0, was -800.0",
     rv(S1 + ["curveRadiusM"], -800))
case(R + "curve-half-metre.json", "route", "sections[1].curveRadiusM", "must be between 1 m and 1000000 m, was 0.5 m",
     rv(S1 + ["curveRadiusM"], 0.5))
case(R + "curve-25m.json", "route", "sections[1].curveRadiusM", "curve radius must be", rv(S1 + ["curveRadiusM"], 25))
case(R + "curve-2e6.json", "route", "sections[1].curveRadiusM", "was 2000000.0 m", rv(S1 + ["curveRadiusM"], 2e6))
case(R + "tunnel-unknown.json", "route", "sections[2].tunnel", 'expected one of "none", "single-track", "double-track"',
     rv(["sections", 2, "tunnel"], "tube"))
case(R + "tunnel-boolean.json", "route", "sections[2].tunnel", "expected a string", rv(["sections", 2, "tunnel"], True))
case(R + "stops-object.json", "route", "stops", "expected an array", rv(["stops"], {"name": "Halt"}))
case(R + "stop-name-missing.json", "route", "stops[0].name", MISSING, rv(["stops", 0, "name"], DELETE))
case(R + "stop-position-missing.json", "route", "stops[0].positionM", MISSING, rv(["stops", 0, "positionM"], DELETE))
case(R + "stop-at-start.json", "route", "stops[0].positionM", "must lie in the route (0.0 m, 10000.0 m], was 0.0 m",
     rv(["stops", 0, "positionM"], 0))
case(R + "stop-beyond-end.json", "route", "stops[0].positionM", "must lie in the route", rv(["stops", 0, "positionM"], 12000))
case(R + "stop-dwell-negative.json", "route", "stops[0].dwellS", "must be between 0 s and 86400 s, was -1.0 s",
     rv(["stops", 0, "dwellS"], -1))
case(R + "stop-dwell-1e300.json", "route", "stops[0].dwellS", "was 1.0E300 s", rv(["stops", 0, "dwellS"], 1e300))
case(R + "stop-twice.json", "route", "stops[1].positionM", 'stop "Halt" is already at 6000.0 m',
     rv(["stops"], [{"name": "Halt", "positionM": 6000, "dwellS": 10}, {"name": "Again", "positionM": 6000, "dwellS": 20}]))
case(R + "stop-unknown-field.json", "route", "stops[0].platform", "unknown field", rv(["stops", 0, "platform"], 2))
case(R + "poi-outside.json", "route", "pointsOfInterest[0].positionM", "must lie on the route [0.0 m, 10000.0 m], was"
     " 1.0E300 m", rv(["pointsOfInterest", 0, "positionM"], 1e300))
case(R + "poi-before-start.json", "route", "pointsOfInterest[1].positionM", "must lie on the route",
     rv(["pointsOfInterest", 1, "positionM"], -1))
case(R + "poi-measured-middle.json", "route", "pointsOfInterest[0].measuredAt", 'expected one of "front", "rear"',
     rv(["pointsOfInterest", 0, "measuredAt"], "middle"))
case(R + "poi-name-missing.json", "route", "pointsOfInterest[0].name", MISSING, rv(["pointsOfInterest", 0, "name"], DELETE))
case(R + "poi-unknown-field.json", "route", "pointsOfInterest[0].side", "unknown field",
     rv(["pointsOfInterest", 0, "side"], "left"))
GOOD_ROUTE_TEXT = json.dumps(ROUTE, indent=1) + "\n"
case(R + "duplicate-key.json", "route", "", "Duplicate field 'name'",
     GOOD_ROUTE_TEXT.replace('"name": "Example line",', '"name": "a", "name": "b",'))
case(R + "syntax-error.json", "route", "", "JSON syntax error at line 1", '{"format": "traindyn-route/1", "sections": [}')
case(R + "trailing-text.json", "route", "", "Unrecognized token 'end'", GOOD_ROUTE_TEXT + "end\n")
case(R + "trailing-array.json", "route", "", "Trailing token", GOOD_ROUTE_TEXT + "[]\n")
case(R + "nested-too-deep.json", "route", "", "nesting depth", '{"format": "traindyn-route/1", "sections": '
     + "[" * 70 + "]" * 70 + "}\n")

# ---------------------------------------------------------------------------------------------------
# routes, railtoolkit running-path YAML (rows 0, 2000, 5000, 10000 m)
P = "routes/railtoolkit/"
CS = "paths[0].characteristic_sections"
case(P + "schema-rolling-stock.yaml", "route", "schema", "railtoolkit rolling-stock file, not a route", rt_train())
case(P + "schema-unknown.yaml", "route", "schema", "unknown schema",
     rt_path(head='schema: https://example.org/path.json\nschema_version: "2022.05"\n'))
case(P + "schema-version.yaml", "route", "schema_version", "only version", rt_path(
    head='schema: https://railtoolkit.org/schema/running-path.json\nschema_version: 2023.01\n'))
case(P + "paths-missing.yaml", "route", "paths", MISSING, rt_path(paths=""))
case(P + "paths-empty.yaml", "route", "paths", "expected at least 1 element", rt_path(paths="paths: []\n"))
case(P + "paths-not-list.yaml", "route", "paths", "expected an array", rt_path(paths="paths: p\n"))
case(P + "sections-missing.yaml", "route", CS, MISSING, rt_path(paths="paths:\n  - name: p\n"))
case(P + "one-row.yaml", "route", CS, "expected at least 2 elements, found 1", rt_path(rows=["[0, 100, 0]"]))
case(P + "row-of-2.yaml", "route", CS + "[1]", "expected an array of 3 elements, found 2", rt_path(rows_with(1, "[2000, 120]")))
case(P + "row-not-list.yaml", "route", CS + "[1]", "expected an array", rt_path(rows_with(1, "2000")))
case(P + "station-string.yaml", "route", CS + "[1][0]", NUM, rt_path(rows_with(1, "[km2, 120, 5]")))
case(P + "station-1e17.yaml", "route", CS + "[3][0]", POS + ", was 1.0E17 m", rt_path(rows_with(3, "[1.0e+17, 100, 0]")))
case(P + "stations-unsorted.yaml", "route", CS + "[2][0]", "stations must increase strictly: 1500.0 m follows 2000.0 m",
     rt_path(rows_with(2, "[1500, 100, -2]")))
case(P + "stations-duplicate.yaml", "route", CS + "[2][0]", "increase strictly", rt_path(rows_with(2, "[2000, 100, -2]")))
case(P + "section-1mm.yaml", "route", CS + "[1][0]", "the section from 0.0 m to 0.001 m is 0.001 m long",
     rt_path(rows_with(1, "[0.001, 120, 5]")))
case(P + "path-over-10000km.yaml", "route", CS + "[2][0]", "the path is 1.8E7 m long", rt_path(
    rows=["[-9000000, 100, 0]", "[0, 100, 0]", "[9000000, 100, 0]"], pois=[]))
case(P + "limit-zero.yaml", "route", CS + "[1][1]", SPEED + ", was 0.0 km/h", rt_path(rows_with(1, "[2000, 0, 5]")))
case(P + "limit-negative.yaml", "route", CS + "[0][1]", SPEED, rt_path(rows_with(0, "[0, -80, 0]")))
case(P + "limit-700.yaml", "route", CS + "[1][1]", "was 700.0 km/h", rt_path(rows_with(1, "[2000, 700, 5]")))
case(P + "limit-last-row.yaml", "route", CS + "[3][1]", SPEED, rt_path(rows_with(3, "[10000, 0, 0]")))
case(P + "limit-fast.yaml", "route", CS + "[0][1]", 'expected a number, found the string "fast"',
     rt_path(rows_with(0, "[0, fast, 0]")))
case(P + "resistance-200.yaml", "route", CS + "[1][2]", "must be between -150 permille and 150 permille, was 200.0",
     rt_path(rows_with(1, "[2000, 120, 200]")))
case(P + "poi-outside.yaml", "route", "paths[0].points_of_interest[0][0]", "must lie on the path [0.0 m, 10000.0 m],"
     " was 20000.0 m", rt_path(pois=["[20000, far away, front]"]))
case(P + "poi-measure-middle.yaml", "route", "paths[0].points_of_interest[0][2]", 'expected one of "front", "rear"',
     rt_path(pois=["[1000, signal, middle]"]))
case(P + "poi-row-of-2.yaml", "route", "paths[0].points_of_interest[0]", "expected an array of 3 elements",
     rt_path(pois=["[1000, signal]"]))
case(P + "poi-not-list.yaml", "route", "paths[0].points_of_interest", "expected an array",
     rt_path().replace("    points_of_interest:\n      - [1000, signal, front]\n      - [6000, platform end, rear]\n",
                       "    points_of_interest: none\n"))
case(P + "syntax-error.yaml", "route", "", "YAML syntax error", rt_path().replace("      - [0, 100, 0]", "      - [0, 100, 0"))
case(P + "tab-indent.yaml", "route", "", "YAML syntax error", rt_path().replace("  - name: p", "\t- name: p"))
case(P + "duplicate-key.yaml", "route", "", "Duplicate field 'schema'", rt_path() + "schema: again\n")
case(P + "line-too-long.yaml", "route", "", "line 7 is longer than 16384 characters",
     rt_path(pois=["[1000, " + "s" * 17000 + ", front]"]))
case(P + "two-documents.yaml", "route", "", "Trailing token", rt_path() + "---\n" + rt_path())
case(P + "empty.yaml", "route", "", "the file is empty", "\n")

# ---------------------------------------------------------------------------------------------------
# the case study's scenario file (examples/data/scenario.json; read by `traindyn example --scenario`)
C = "scenarios/"
case(C + "array.json", "scenario", "", "a scenario is a JSON object", [1, 2])
case(C + "unknown-field.json", "scenario", "dwellA", "unknown field; known fields:", sv(["dwellA"], 60))
case(C + "syntax-error.json", "scenario", "", "JSON syntax error at line", '{"seed": 1,, "durationS": 100}')
case(C + "duplicate-key.json", "scenario", "", "Duplicate field 'seed'", '{"seed": 1, "seed": 2}')
case(C + "empty.json", "scenario", "", "the file is empty", "")
case(C + "trailing.json", "scenario", "", "Trailing token", '{"seed": 1} {"seed": 2}')
case(C + "yaml.json", "scenario", "", "JSON syntax error", "seed: 1\ndurationS: 100\n")
case(C + "not-utf8.json", "scenario", "", "not UTF-8 text", b'{"description": "\xff\xfe"}')
case(C + "seed-fraction.json", "scenario", "seed", "expected a whole number, found 1.5", sv(["seed"], 1.5))
case(C + "seed-string.json", "scenario", "seed", "expected a whole number", sv(["seed"], "42"))
case(C + "seed-huge.json", "scenario", "seed", "expected a whole number", '{"seed": 123456789012345678901234567890}')
case(C + "duration-zero.json", "scenario", "durationS", "must be between 1 s and 86400 s, was 0.0 s", sv(["durationS"], 0))
case(C + "duration-week.json", "scenario", "durationS", "must be between 1 s and 86400 s, was 604800.0 s",
     sv(["durationS"], 604800))
case(C + "duration-1e300.json", "scenario", "durationS", "was 1.0E300 s", sv(["durationS"], 1e300))
case(C + "duration-string.json", "scenario", "durationS", 'expected a number, found "long"', sv(["durationS"], "long"))
case(C + "arrivals-negative.json", "scenario", "arrivalsUntilS", "must be between 0 s and 9000 s, was -1.0 s",
     sv(["arrivalsUntilS"], -1))
case(C + "arrivals-after-end.json", "scenario", "arrivalsUntilS", "must be between 0 s and 9000 s, was 9001.0 s",
     sv(["arrivalsUntilS"], 9001))
case(C + "interarrival-10s.json", "scenario", "interarrivalMinS", "must be between 60 s and 86400 s, was 10.0 s",
     sv(["interarrivalMinS"], 10))
case(C + "interarrival-1e-9.json", "scenario", "interarrivalMinS", "was 1.0E-9 s", sv(["interarrivalMinS"], 1e-9))
case(C + "interarrival-max-huge.json", "scenario", "interarrivalMaxS", "must be between 60 s and 86400 s",
     sv(["interarrivalMaxS"], 1e6))
case(C + "interarrival-max-below-min.json", "scenario", "interarrivalMaxS", "400.0 s is less than interarrivalMinS (500.0 s)",
     s(lambda d: d.update(interarrivalMinS=500, interarrivalMaxS=400)))
case(C + "weight-negative.json", "scenario", "weightFreight", "must be between 0 and 1000, was -1.0", sv(["weightFreight"], -1))
case(C + "weight-2000.json", "scenario", "weightRegional", "was 2000.0", sv(["weightRegional"], 2000))
case(C + "weights-zero.json", "scenario", "weightRegional", "the three weights add up to 0",
     s(lambda d: d.update(weightRegional=0, weightIntercity=0, weightFreight=0)))
case(C + "entry-speed-zero.json", "scenario", "entrySpeedKmh", SPEED + ", was 0.0 km/h", sv(["entrySpeedKmh"], 0))
case(C + "line-speed-700.json", "scenario", "lineSpeedKmh", SPEED + ", was 700.0 km/h", sv(["lineSpeedKmh"], 700))
case(C + "line-speed-boolean.json", "scenario", "lineSpeedKmh", "expected a number, found true", sv(["lineSpeedKmh"], True))
case(C + "dwell-negative.json", "scenario", "dwellStationAS", "must be between 0 s and 86400 s, was -60.0 s",
     sv(["dwellStationAS"], -60))
case(C + "dwell-1e6.json", "scenario", "dwellRegionalS", "was 1000000.0 s", sv(["dwellRegionalS"], 1e6))
case(C + "period-0.01.json", "scenario", "calculationPeriodS", "must be between 0.1 s and 60 s, was 0.01 s",
     sv(["calculationPeriodS"], 0.01))
case(C + "period-1e-9.json", "scenario", "calculationPeriodS", "was 1.0E-9 s", sv(["calculationPeriodS"], 1e-9))
case(C + "period-100.json", "scenario", "calculationPeriodS", "was 100.0 s", sv(["calculationPeriodS"], 100))
case(C + "too-many-cycles.json", "scenario", "calculationPeriodS", "makes 172800 calculation cycles, more than the 100000"
     " allowed", s(lambda d: d.update(durationS=86400, arrivalsUntilS=80000, calculationPeriodS=0.5)))
case(C + "snapshots-not-array.json", "scenario", "snapshotTimesS", "expected an array of times in s",
     sv(["snapshotTimesS"], 1200))
case(C + "snapshot-after-end.json", "scenario", "snapshotTimesS[1]", "expected a time in s between 0 and durationS (9000.0)",
     sv(["snapshotTimesS"], [1200, 9500]))
case(C + "snapshot-negative.json", "scenario", "snapshotTimesS[0]", "between 0 and durationS", sv(["snapshotTimesS"], [-1]))
case(C + "snapshot-string.json", "scenario", "snapshotTimesS[0]", "between 0 and durationS", sv(["snapshotTimesS"], ["noon"]))
case(C + "snapshots-101.json", "scenario", "snapshotTimesS", "expected at most 100 times, found 101",
     sv(["snapshotTimesS"], list(range(0, 101 * 60, 60))))
case(C + "acceleration-zero.json", "scenario", "constantAccelerationMps2", DEC + ", was 0.0 m/s^2",
     sv(["constantAccelerationMps2"], 0))
case(C + "acceleration-10.json", "scenario", "constantAccelerationMps2", "was 10.0 m/s^2", sv(["constantAccelerationMps2"], 10))
case(C + "deceleration-tiny.json", "scenario", "constantDecelerationMps2", "was 0.001 m/s^2",
     sv(["constantDecelerationMps2"], 0.001))
case(C + "nested-too-deep.json", "scenario", "", "nesting depth", '{"description": ' + "[" * 70 + "]" * 70 + "}")

# ---------------------------------------------------------------------------------------------------
# command-line options ({train}, {route}, {out} and {scenario} stand for good files and a fresh output directory)
A = "options/"
RT = "runtime --train {train} --path {route} --out {out}"
case(A + "unknown-last", "args", "--bogus", "unknown option --bogus (traindyn runtime --help lists its options)",
     args=RT + " --bogus")
case(A + "unknown-with-value", "args", "--fast", "unknown option --fast", args=RT + " --fast yes")
case(A + "unknown-first", "args", "--frobnicate", "unknown option --frobnicate (options follow a command) (traindyn --help"
     " lists the commands)", args="--frobnicate")
case(A + "unknown-command", "args", "frobnicate", "unknown command 'frobnicate' (traindyn --help lists the commands)",
     args="frobnicate --train {train}")
case(A + "unexpected-argument", "args", "stray", "unexpected argument 'stray'", args=RT + " stray")
case(A + "train-missing", "args", "--train", "--train is required", args="runtime --path {route} --out {out}")
case(A + "path-missing", "args", "--path", "--path is required", args="runtime --train {train} --out {out}")
case(A + "train-no-value", "args", "--train", "--train needs a value", args="runtime --path {route} --out {out} --train")
case(A + "train-twice", "args", "--train", "--train is given twice", args=RT + " --train {train}")
case(A + "out-no-value", "args", "--out", "--out needs a value", args="runtime --train {train} --path {route} --out --json")
case(A + "out-is-a-file", "args", "--out", "is not a directory", args="runtime --train {train} --path {route} --out {train}")
case(A + "step-zero", "args", "--step", "--step must be between 0.01 s and 60 s, was 0.0 s", args=RT + " --step 0")
case(A + "step-negative", "args", "--step", "was -1.0 s", args=RT + " --step -1")
case(A + "step-1e-320", "args", "--step", "was 1.0E-320 s", args=RT + " --step 1e-320")
case(A + "step-1e-6", "args", "--step", "was 1.0E-6 s", args=RT + " --step 1e-6")
case(A + "step-61", "args", "--step", "was 61.0 s", args=RT + " --step 61")
case(A + "step-nan", "args", "--step", "was NaN s", args=RT + " --step NaN")
case(A + "step-infinity", "args", "--step", "was Infinity s", args=RT + " --step Infinity")
case(A + "step-word", "args", "--step", "--step must be a number of seconds, was 'fast'", args=RT + " --step fast")
case(A + "integrator-unknown", "args", "--integrator", "--integrator must be exact, rk4, euler or dp, was 'rk45'",
     args=RT + " --integrator rk45")
case(A + "mass-model-unknown", "args", "--mass-model", "--mass-model must be point or strip, was 'heavy'",
     args=RT + " --mass-model heavy")
case(A + "example-unknown", "args", "--frobnicate", "unknown option --frobnicate", args="example --frobnicate --out {out}")
case(A + "example-unknown-last", "args", "--speed", "unknown option --speed", args="example --out {out} --speed")
case(A + "example-seed-word", "args", "--seed", "--seed expects a number, got 'x'", args="example --seed x --out {out}")
case(A + "example-duration-negative", "args", "--duration", "--duration must be between 1 s and 86400 s, was -5.0 s",
     args="example --duration -5 --out {out}")
case(A + "example-duration-week", "args", "--duration", "was 604800.0 s", args="example --duration 604800 --out {out}")
case(A + "example-scenario-no-value", "args", "--scenario", "--scenario needs a value", args="example --out {out} --scenario")

# ---------------------------------------------------------------------------------------------------
# networks and timetables (`traindyn simulate`): good/network.json is examples/data/passing-loop.network.json,
# good/timetable.json two trains of good/train.json crossing at its loop; each case changes one thing.
TIMETABLE = {
    "format": "traindyn-timetable/1",
    "name": "Corpus: one crossing",
    "trainTypes": [{"id": "freight", "trainFile": "train.json"}],
    "perturbations": {
        "entryDelay": {"share": 0.5, "distribution": {"type": "exponential", "meanS": 60}},
        "dwellExtension": {"share": 0.5, "distribution": {"type": "log-normal", "scale": 3.0, "shape": 0.5}}},
    "trains": [
        {"id": "E1", "type": "freight",
         "entry": {"station": "West", "platform": "1", "direction": "forward", "time": "6:00:00"},
         "path": [{"station": "Loop", "platform": "main", "pass": "6:12:00"},
                  {"station": "East", "platform": "1", "arrival": "6:25:00"}]},
        {"id": "W1", "type": "freight",
         "entry": {"station": "East", "platform": "2", "direction": "backward", "time": "5:45:00"},
         "path": [{"station": "Loop", "platform": "siding", "arrival": "6:00:00", "departure": "6:15:00", "minDwellS": 30},
                  {"station": "West", "platform": "2", "arrival": "6:30:00"}],
         "exit": {"track": "west out"}}]}
# The last point of W1 is a stop followed by an exit: its arrival at West has a departure too.
TIMETABLE["trains"][1]["path"][1]["departure"] = "6:31:00"
LONG_TRAIN = copy.deepcopy(TRAIN)
LONG_TRAIN["name"] = "A train of 900 m"
LONG_TRAIN["vehicles"] = [TRAIN["vehicles"][0], dict(TRAIN["vehicles"][1], lengthM=880.0)]
write("good/network.json", json.dumps(NETWORK, indent=1) + "\n")
write("good/timetable.json", json.dumps(TIMETABLE, indent=1) + "\n")
write("good/long-train.json", json.dumps(LONG_TRAIN, indent=1) + "\n")


def n(f):
    d = copy.deepcopy(NETWORK)
    f(d)
    return d


def nv(path, value):
    return n(lambda d: setv(d, path, value))


def tt(f):
    d = copy.deepcopy(TIMETABLE)
    d["trainTypes"][0]["trainFile"] = "../good/train.json"
    f(d)
    return d


def tv(path, value):
    return tt(lambda d: setv(d, path, value))


def add(listpath, item):
    def f(d):
        cur = d
        for k in listpath:
            cur = cur[k]
        cur.append(item)
    return f


def ends(t, e):
    return {"track": t, "end": e}


N = "networks/"
case(N + "format-route.json", "network", "format", 'expected "traindyn-network/1", found "traindyn-route/1" (a route file)',
     nv(["format"], "traindyn-route/1"))
case(N + "format-missing.json", "network", "format", "required field is missing", n(lambda d: d.pop("format")))
case(N + "unknown-field.json", "network", "trackz", "unknown field", nv(["trackz"], []))
case(N + "array-root.json", "network", "", "expected an object, found an array", [NETWORK])
case(N + "not-json.json", "network", "", "JSON syntax error at line 1, column 1", "tracks: [west in]\n")
case(N + "no-tracks.json", "network", "tracks", "expected at least 1 element, found 0", nv(["tracks"], []))
case(N + "track-twice.json", "network", "tracks[1].id", 'track "west in" is given twice', nv(["tracks", 1, "id"], "west in"))
case(N + "track-id-blank.json", "network", "tracks[0].id", "must not be blank", nv(["tracks", 0, "id"], " "))
case(N + "track-one-point.json", "network", "tracks[0].points", "expected at least 2 elements, found 1",
     nv(["tracks", 0, "points"], [[0, 0]]))
case(N + "point-three-numbers.json", "network", "tracks[0].points[1]", "expected an array of 2 elements, found 3",
     nv(["tracks", 0, "points", 1], [1000, 0, 5]))
case(N + "point-string.json", "network", "tracks[0].points[1][0]", 'expected a number, found the string "1000"',
     nv(["tracks", 0, "points", 1, 0], "1000"))
case(N + "point-far-away.json", "network", "tracks[0].points[1][0]", "must be between -10000000 m and 10000000 m, was 1.0E8 m",
     nv(["tracks", 0, "points", 1, 0], 1e8))
case(N + "track-zero-length.json", "network", "tracks[0].points", "a polyline must have a length > 0 m",
     nv(["tracks", 0, "points"], [[5, 5], [5, 5]]))
case(N + "track-speed-zero.json", "network", "tracks[0].speedLimitKmh", "must be between 1 km/h and 600 km/h, was 0.0 km/h",
     nv(["tracks", 0, "speedLimitKmh"], 0))
case(N + "curve-fraction.json", "network", "tracks[2].features.curveRadiusM", "must be a whole number of metres",
     nv(["tracks", 2, "features"], {"curveRadiusM": 1200.5}))
case(N + "curve-tight.json", "network", "tracks[2].features.curveRadiusM", "curve radius must be finite and > 30.0 m",
     nv(["tracks", 2, "features"], {"curveRadiusM": 20}))
case(N + "gradient-steep.json", "network", "tracks[2].features.gradientPermille",
     "must be between -150 permille and 150 permille, was 200.0 permille", nv(["tracks", 2, "features"], {"gradientPermille": 200}))
case(N + "tunnel-unknown.json", "network", "tracks[2].features.tunnel",
     'expected one of "none", "single-track", "double-track", found "double"', nv(["tracks", 2, "features"], {"tunnel": "double"}))
case(N + "feature-unknown.json", "network", "tracks[2].features.radius", "unknown field",
     nv(["tracks", 2, "features"], {"radius": 800}))
case(N + "switch-kind-unknown.json", "network", "switches[0].kind", 'expected one of "joint", "turnout"',
     nv(["switches", 0, "kind"], "wye"))
case(N + "switch-leg-to-nothing.json", "network", "switches[0].branches[1].track", 'no track "nowhere" in this network',
     nv(["switches", 0, "branches", 1, "track"], "nowhere"))
case(N + "switch-end-middle.json", "network", "switches[0].toe.end", 'expected one of "start", "end", found "middle"',
     nv(["switches", 0, "toe", "end"], "middle"))
case(N + "switch-end-taken.json", "network", "switches[4]", 'which switch "west throat" joins already',
     n(add(["switches"], {"id": "extra", "kind": "joint", "ends": [ends("west in", "end"), ends("east out", "end")]})))
case(N + "turnout-one-branch.json", "network", "switches[0].branches", "a turnout needs two or more branches besides its toe, found 1",
     nv(["switches", 0, "branches"], [ends("west in", "end")]))
case(N + "joint-three-ends.json", "network", "switches[4].ends", "a joint joins exactly 2 track ends, found 3",
     n(add(["switches"], {"id": "extra", "kind": "joint", "ends": [ends("west in", "start"), ends("west out", "start"),
                                                                   ends("east out", "end")]})))
case(N + "switch-twice.json", "network", "switches[1].id", 'switch "west throat" is given twice',
     nv(["switches", 1, "id"], "west throat"))
case(N + "switch-end-listed-twice.json", "network", "switches[0].branches", "lists track end",
     nv(["switches", 0, "branches"], [ends("west in", "end"), ends("west in", "end")]))
case(N + "crossing-without-b2.json", "network", "switches[4].b2", "required field is missing",
     n(add(["switches"], {"id": "diamond", "kind": "crossing", "a1": ends("west in", "start"), "b1": ends("east out", "end"),
                          "a2": ends("west out", "start")})))
case(N + "signal-off-its-track.json", "network", "signals[0].offsetM", 'signal "W1" at 1500.0 m is off track "west in"',
     nv(["signals", 0, "offsetM"], 1500))
case(N + "signal-unknown-track.json", "network", "signals[0].track", 'no track "west inn" in this network',
     nv(["signals", 0, "track"], "west inn"))
case(N + "signal-direction.json", "network", "signals[0].direction", 'expected one of "forward", "backward", found "east"',
     nv(["signals", 0, "direction"], "east"))
case(N + "signal-twice.json", "network", "signals[1].id", 'signal "W1" is given twice', nv(["signals", 1, "id"], "W1"))
case(N + "station-twice.json", "network", "stations[1].id", 'station "West" is given twice', nv(["stations", 1, "id"], "West"))
case(N + "station-no-platform.json", "network", "stations[0].platforms", "expected at least 1 element, found 0",
     nv(["stations", 0, "platforms"], []))
case(N + "station-no-chainage.json", "network", "stations[0].chainageM", "required field is missing",
     n(lambda d: d["stations"][0].pop("chainageM")))
case(N + "platform-unknown-track.json", "network", "stations[0].platforms[0].track", 'no track "platform 9" in this network',
     nv(["stations", 0, "platforms", 0, "track"], "platform 9"))
case(N + "platform-stop-off-track.json", "network", "stations[0].platforms[0].forwardStopM", 'is off track "west in"',
     nv(["stations", 0, "platforms", 0, "forwardStopM"], 1200))
case(N + "platform-without-stop.json", "network", "stations[0].platforms[0]", "a platform needs forwardStopM, backwardStopM or both",
     n(lambda d: d["stations"][0]["platforms"][0].pop("forwardStopM")))
case(N + "platform-twice.json", "network", "stations[0].platforms[1].id", 'station "West" has platform "1" twice',
     nv(["stations", 0, "platforms", 1, "id"], "1"))
case(N + "track-use-unknown.json", "network", "tracks[3].use",
     'track "loop main": expected "through" (the main track, for trains running through) or "stopping"',
     nv(["tracks", 3, "use"], "express"))
case(N + "track-use-number.json", "network", "tracks[3].use", "expected a string, found", nv(["tracks", 3, "use"], 1))
case(N + "track-use-upper-case.json", "network", "tracks[4].use", 'track "loop siding": expected "through"',
     nv(["tracks", 4, "use"], "STOPPING"))
case(N + "timetable-as-network.json", "network", "format", "(a timetable file)", TIMETABLE)

T = "timetables/"
case(T + "format-network.json", "timetable", "format", 'expected "traindyn-timetable/1", found "traindyn-network/1" (a network file)',
     NETWORK)
case(T + "unknown-field.json", "timetable", "trainz", "unknown field", tv(["trainz"], []))
case(T + "no-trains.json", "timetable", "trains", "required field is missing", tt(lambda d: d.pop("trains")))
case(T + "unknown-station.json", "timetable", "trains[0].path[0].station", 'no station "Middle" in the network',
     tv(["trains", 0, "path", 0, "station"], "Middle"))
case(T + "unknown-platform.json", "timetable", "trains[0].path[0].platform", 'station "Loop" has no platform "3"',
     tv(["trains", 0, "path", 0, "platform"], "3"))
case(T + "platform-not-said.json", "timetable", "trains[0].path[0]", 'station "Loop" has 2 platforms: say which',
     tt(lambda d: d["trains"][0]["path"][0].pop("platform")))
case(T + "departure-before-arrival.json", "timetable", "trains[1].path[0].departure", "5:59:00 is before the arrival 6:00:00",
     tv(["trains", 1, "path", 0, "departure"], "5:59:00"))
case(T + "arrival-before-entry.json", "timetable", "trains[1].path[0].arrival", "5:40:00 is before the entry (5:45:00)",
     tv(["trains", 1, "path", 0, "arrival"], "5:40:00"))
case(T + "arrival-before-departure.json", "timetable", "trains[1].path[1].arrival",
     "6:10:00 is before the departure from Loop (6:15:00)", tv(["trains", 1, "path", 1, "arrival"], "6:10:00"))
case(T + "dwell-longer-than-stop.json", "timetable", "trains[1].path[0].minDwellS", "is longer than the planned stop",
     tv(["trains", 1, "path", 0, "minDwellS"], 1200))
case(T + "dwell-negative.json", "timetable", "trains[1].path[0].minDwellS", "must be between 0 s and 86400 s, was -30.0 s",
     tv(["trains", 1, "path", 0, "minDwellS"], -30))
case(T + "train-file-missing.json", "timetable", "trainTypes[0].trainFile", "cannot read the file: it does not exist",
     tv(["trainTypes", 0, "trainFile"], "../good/no-such-train.json"))
case(T + "train-file-is-a-route.json", "timetable", "trainTypes[0].trainFile", "not a train",
     tv(["trainTypes", 0, "trainFile"], "../good/route.json"))
case(T + "train-file-bad.json", "timetable", "trainTypes[0].trainFile", "vehicles[0].massKg: expected a number",
     tv(["trainTypes", 0, "trainFile"], "../trains/json/mass-string.json"))
case(T + "train-twice.json", "timetable", "trains[1].id", 'train "E1" is given twice', tv(["trains", 1, "id"], "E1"))
case(T + "type-unknown.json", "timetable", "trains[0].type", 'no train type "express" in trainTypes',
     tv(["trains", 0, "type"], "express"))
case(T + "type-and-file.json", "timetable", "trains[0]", "not both", tv(["trains", 0, "trainFile"], "../good/train.json"))
case(T + "type-nor-file.json", "timetable", "trains[0]", "not neither", tt(lambda d: d["trains"][0].pop("type")))
case(T + "type-twice.json", "timetable", "trainTypes[1].id", 'train type "freight" is given twice',
     tt(add(["trainTypes"], {"id": "freight", "trainFile": "../good/train.json"})))
case(T + "entry-track-unknown.json", "timetable", "trains[0].entry.track", 'no track "west" in the network',
     tv(["trains", 0, "entry"], {"track": "west", "offsetM": 900, "direction": "forward", "time": "6:00:00"}))
case(T + "entry-off-track.json", "timetable", "trains[0].entry.offsetM", '1900.0 m is off track "west in"',
     tv(["trains", 0, "entry"], {"track": "west in", "offsetM": 1900, "direction": "forward", "time": "6:00:00"}))
case(T + "entry-does-not-fit.json", "timetable", "trains[0].entry", 'does not fit on track "west in" behind its entry',
     tv(["trains", 0, "entry"], {"track": "west in", "offsetM": 30, "direction": "forward", "time": "6:00:00"}))
case(T + "entry-direction.json", "timetable", "trains[0].entry.direction", 'expected one of "forward", "backward", found "east"',
     tv(["trains", 0, "entry", "direction"], "east"))
case(T + "entry-station-and-track.json", "timetable", "trains[0].entry", "not both",
     tv(["trains", 0, "entry", "track"], "west in"))
case(T + "entry-platform-wrong-way.json", "timetable", "trains[0].entry.platform",
     'platform "1" has no stop for trains running backward', tv(["trains", 0, "entry", "direction"], "backward"))
case(T + "path-empty.json", "timetable", "trains[0].path", "expected at least 1 element, found 0", tv(["trains", 0, "path"], []))
case(T + "platform-wrong-way.json", "timetable", "trains[0].path[1].platform", "has no stop for trains running forward",
     tv(["trains", 0, "path", 1, "platform"], "2"))
case(T + "station-behind.json", "timetable", "trains[0].path[1].platform", "cannot get there from its previous point",
     tv(["trains", 0, "path", 1], {"station": "West", "platform": "2", "arrival": "6:25:00"}))
case(T + "train-too-long-for-platform.json", "timetable", "trains[1].path[0].platform",
     'does not fit on platform "siding": only 798.8 m', tt(lambda d: (d["trainTypes"].append(
         {"id": "long", "trainFile": "../good/long-train.json"}), d["trains"][1].__setitem__("type", "long"))))
case(T + "pass-with-arrival.json", "timetable", "trains[0].path[0].pass", "a pass has one time",
     tv(["trains", 0, "path", 0, "arrival"], "6:11:00"))
case(T + "time-no-clock.json", "timetable", "trains[0].entry.time", '"25:61" is no clock time',
     tv(["trains", 0, "entry", "time"], "25:61"))
case(T + "time-word.json", "timetable", "trains[0].entry.time", 'expected seconds or a clock time H:MM[:SS], found "soon"',
     tv(["trains", 0, "entry", "time"], "soon"))
case(T + "time-three-days.json", "timetable", "trains[0].entry.time", "must lie within two days of model time 0",
     tv(["trains", 0, "entry", "time"], 259200))
case(T + "exit-unknown.json", "timetable", "trains[1].exit.track", 'no track "west gone" in the network',
     tv(["trains", 1, "exit", "track"], "west gone"))
case(T + "exit-unreachable.json", "timetable", "trains[1].exit.track", "cannot get there from its last point",
     tv(["trains", 1, "exit", "track"], "east out"))
case(T + "last-stop-departure.json", "timetable", "trains[0].path[1].departure", "its last stop has no departure",
     tv(["trains", 0, "path", 1, "departure"], "6:26:00"))
case(T + "distribution-unknown.json", "timetable", "perturbations.entryDelay.distribution.type",
     'expected one of "exponential", "log-normal", "empirical", "uniform", "fixed", found "gamma"',
     tv(["perturbations", "entryDelay", "distribution"], {"type": "gamma", "meanS": 60}))
case(T + "exponential-mean-negative.json", "timetable", "perturbations.entryDelay.distribution.meanS",
     "exponential: meanS must be > 0", tv(["perturbations", "entryDelay", "distribution", "meanS"], -60))
case(T + "log-normal-shape-zero.json", "timetable", "perturbations.dwellExtension.distribution.shape",
     "log-normal: shape must be > 0", tv(["perturbations", "dwellExtension", "distribution", "shape"], 0))
case(T + "empirical-one-value.json", "timetable", "perturbations.entryDelay.distribution.valuesS",
     "empirical: valuesS needs at least 2 values, found 1",
     tv(["perturbations", "entryDelay", "distribution"], {"type": "empirical", "valuesS": [60]}))
case(T + "empirical-negative.json", "timetable", "perturbations.entryDelay.distribution.valuesS[1]",
     "must be between 0 s and 86400 s, was -5.0 s",
     tv(["perturbations", "entryDelay", "distribution"], {"type": "empirical", "valuesS": [0, -5, 60]}))
case(T + "uniform-upside-down.json", "timetable", "perturbations.entryDelay.distribution.upperS",
     "uniform: need 0 <= lowerS < upperS <= 86400 s, were 60.0 and 30.0",
     tv(["perturbations", "entryDelay", "distribution"], {"type": "uniform", "lowerS": 60, "upperS": 30}))
case(T + "share-above-one.json", "timetable", "perturbations.entryDelay.share", "must be between 0 and 1, was 1.5",
     tv(["perturbations", "entryDelay", "share"], 1.5))
case(T + "perturbed-station-unknown.json", "timetable", "perturbations.dwellExtension.stations[0]",
     'no station "Middle" in the network', tv(["perturbations", "dwellExtension", "stations"], ["Middle"]))
case(T + "perturbed-type-unknown.json", "timetable", "perturbations.entryDelay.trainTypes[0]",
     'no train type "express" in trainTypes', tv(["perturbations", "entryDelay", "trainTypes"], ["express"]))
case(T + "entry-delay-stations.json", "timetable", "perturbations.entryDelay.stations", "unknown field",
     tv(["perturbations", "entryDelay", "stations"], ["Loop"]))
case(T + "performance-factor-three.json", "timetable", "trainTypes[0].performanceFactor", "must be between 0.1 and 2, was 3.0",
     tv(["trainTypes", 0, "performanceFactor"], 3))
case(T + "priority-fraction.json", "timetable", "trainTypes[0].priority", "must be a whole number",
     tv(["trainTypes", 0, "priority"], 1.5))
case(T + "priority-string.json", "timetable", "trains[0].priority", 'expected a number, found the string "high"',
     tv(["trains", 0, "priority"], "high"))
case(T + "priority-too-high.json", "timetable", "trains[1].priority", "must lie between -1000 and 1000, was 5000",
     tv(["trains", 1, "priority"], 5000))
case(T + "priority-too-low.json", "timetable", "trainTypes[0].priority", "must lie between -1000 and 1000, was -1001",
     tv(["trainTypes", 0, "priority"], -1001))
case(T + "priority-huge.json", "timetable", "trains[0].priority", "must be a whole number (at most 9e15 in size)",
     tv(["trains", 0, "priority"], 1e300))
case(T + "period-zero.json", "timetable", "calculationPeriodS", "must be between 0.1 s and 60 s, was 0.0 s",
     tv(["calculationPeriodS"], 0))
case(T + "trajectory-period-fraction.json", "timetable", "trajectoryPeriodS", "must be a whole multiple of calculationPeriodS",
     tv(["trajectoryPeriodS"], 1.5))
case(T + "seed-fraction.json", "timetable", "seed", "must be a whole number", tv(["seed"], 1.5))
case(T + "end-before-plan.json", "timetable", "endTime", "is 6:20:00, before the last planned time 6:31:00",
     tv(["endTime"], "6:20:00"))
case(T + "array-root.json", "timetable", "", "expected an object, found an array", [TIMETABLE])

# ---------------------------------------------------------------------------------------------------
# railML infrastructures (`traindyn network FILE --out DIR`, role infrastructure; with --recover, role
# infrastructure-recover): good/network-3.2.xml and good/network-2.4.xml are the small synthetic networks of
# core's RailmlReaderTest; each case changes one thing in one of them.
RML = "core/src/test/resources/org/traindyn/io/railml/"
RML3 = open(RML + "small-3.2.xml", encoding="utf-8").read()
RML2 = open(RML + "small-2.4.xml", encoding="utf-8").read()
write("good/network-3.2.xml", RML3)
write("good/network-2.4.xml", RML2)
I = "infrastructures/"
R3 = "/railML/infrastructure[@id='is']"
F3 = R3 + "/functionalInfrastructure"
AFI = "/railML/interlocking/assetsForInterlockings/assetsForInterlocking[@id='afi']"
R2 = "/railml/infrastructure[@id='inf']/tracks"


def swap(text, old, new):
    assert text.count(old) >= 1, old
    return text.replace(old, new, 1)


def r3(old, new):
    return swap(RML3, old, new)


def r2(old, new):
    return swap(RML2, old, new)


NE_A = R3 + "/topology/netElements/netElement[@id='ne_a']"
case(I + "3-length-negative.xml", "infrastructure", NE_A + "/@length", "must be between 0.01 m and",
     r3('id="ne_a" length="1000.0"', 'id="ne_a" length="-5"'))
case(I + "3-length-word.xml", "infrastructure", NE_A + "/@length", 'expected a finite number, found "long"',
     r3('id="ne_a" length="1000.0"', 'id="ne_a" length="long"'))
case(I + "3-length-infinite.xml", "infrastructure", NE_A + "/@length", 'expected a finite number, found "INF"',
     r3('id="ne_a" length="1000.0"', 'id="ne_a" length="INF"'))
NR_AB = R3 + "/topology/netRelations/netRelation[@id='nr_ab']"
case(I + "3-relation-to-nothing.xml", "infrastructure", NR_AB + "/elementA/@ref",
     'refers to "ne_zz", which nothing in this file is', r3('<elementA ref="ne_a"/><elementB ref="ne_b"/>',
                                                             '<elementA ref="ne_zz"/><elementB ref="ne_b"/>'))
case(I + "3-relation-to-a-signal.xml", "infrastructure", NR_AB + "/elementB/@ref",
     'refers to "sig1", which is a <signalIS>', r3('<elementA ref="ne_a"/><elementB ref="ne_b"/>',
                                                    '<elementA ref="ne_a"/><elementB ref="sig1"/>'))
case(I + "3-relation-position-two.xml", "infrastructure", NR_AB + "/@positionOnA", 'expected one of 0, 1, found "2"',
     r3('id="nr_ab" navigability="Both" positionOnA="1"', 'id="nr_ab" navigability="Both" positionOnA="2"'))
case(I + "3-relation-navigability.xml", "infrastructure", NR_AB + "/@navigability",
     'expected one of None, Both, AB, BA, found "Sometimes"', r3('id="nr_ab" navigability="Both"',
                                                                  'id="nr_ab" navigability="Sometimes"'))
case(I + "3-relation-to-itself.xml", "infrastructure", NR_AB, "joins the end of track 'ne_a' to itself",
     r3('positionOnA="1" positionOnB="0"><elementA ref="ne_a"/><elementB ref="ne_b"/>',
        'positionOnA="1" positionOnB="1"><elementA ref="ne_a"/><elementB ref="ne_a"/>'))
SW1 = F3 + "/switchesIS/switchIS[@id='sw1']"
case(I + "3-junction-triangle.xml", "infrastructure", SW1,
     "form no joint, turnout, crossing or slip: 3 track ends, 3 legs", r3('id="nr_bc" navigability="None"',
                                                                          'id="nr_bc" navigability="Both"'))
case(I + "3-switch-type-unknown.xml", "infrastructure", SW1 + "/@type", 'unknown switch type "fancySwitch"',
     r3('id="sw1" type="ordinarySwitch"', 'id="sw1" type="fancySwitch"'))
case(I + "3-switch-type-other-kind.xml", "infrastructure", SW1,
     "switch 'sw1' is declared a double slip, but the tracks at it are joined as a turnout",
     r3('id="sw1" type="ordinarySwitch"', 'id="sw1" type="doubleSwitchCrossing"'))
case(I + "3-switch-branch-to-nothing.xml", "infrastructure", SW1 + "/leftBranch/@netRelationRef",
     'refers to "nr_zz", which nothing in this file is', r3('<leftBranch netRelationRef="nr_ac"/>',
                                                             '<leftBranch netRelationRef="nr_zz"/>'))
case(I + "3-switch-inside-element.xml", "infrastructure", SW1 + "/spotLocation[@id='sw1_s']/@pos",
     "a switch stands where net elements meet", r3('id="sw1_s" netElementRef="ne_a" pos="1000.0"',
                                                   'id="sw1_s" netElementRef="ne_a" pos="500.0"'))
SIG1 = F3 + "/signalsIS/signalIS[@id='sig1']/spotLocation[@id='sig1_s']"
case(I + "3-signal-beyond-element.xml", "infrastructure", SIG1 + "/@pos",
     "1900.0 m lies beyond net element 'ne_a', which is 1000.0 m long", r3('netElementRef="ne_a" pos="900.0"',
                                                                          'netElementRef="ne_a" pos="1900.0"'))
case(I + "3-signal-on-nothing.xml", "infrastructure", SIG1 + "/@netElementRef",
     'refers to "ne_zz", which nothing in this file is', r3('id="sig1_s" netElementRef="ne_a"',
                                                             'id="sig1_s" netElementRef="ne_zz"'))
case(I + "3-signal-on-aggregate.xml", "infrastructure", SIG1 + "/@netElementRef",
     'refers to net element "ne_macro", which aggregates others', r3('id="sig1_s" netElementRef="ne_a"',
                                                                      'id="sig1_s" netElementRef="ne_macro"'))
case(I + "3-signal-both-directions.xml", "infrastructure", SIG1 + "/@applicationDirection",
     "a block signal is for one direction of travel", r3('pos="900.0" applicationDirection="normal"',
                                                         'pos="900.0" applicationDirection="both"'))
case(I + "3-signal-direction-word.xml", "infrastructure", SIG1 + "/@applicationDirection",
     'expected one of normal, reverse, both, found "sideways"', r3('pos="900.0" applicationDirection="normal"',
                                                                    'pos="900.0" applicationDirection="sideways"'))
SPS1 = F3 + "/speeds/speedSection[@id='sps1']"
case(I + "3-speed-zero.xml", "infrastructure", SPS1 + "/@maxSpeed", "must be between 1 km/h and 600 km/h",
     r3('id="sps1" maxSpeed="100.0"', 'id="sps1" maxSpeed="0"'))
case(I + "3-speed-missing.xml", "infrastructure", SPS1 + "/@maxSpeed", "required attribute is missing",
     r3('id="sps1" maxSpeed="100.0"', 'id="sps1"'))
case(I + "3-speed-profile-to-nothing.xml", "infrastructure", SPS1 + "/validForSpeedProfile/@ref",
     'refers to "spp_zz", which nothing in this file is', r3('<validForSpeedProfile ref="spp_basic"/>',
                                                              '<validForSpeedProfile ref="spp_zz"/>'))
case(I + "3-speed-beyond-element.xml", "infrastructure",
     SPS1 + "/linearLocation[@id='sps1_l']/associatedNetElement/@posEnd",
     "1500.0 m lies beyond net element 'ne_a', which is 1000.0 m long",
     r3('posBegin="0.0" posEnd="1000.0"/></linearLocation>\n          <validForSpeedProfile ref="spp_basic"/>',
        'posBegin="0.0" posEnd="1500.0"/></linearLocation>\n          <validForSpeedProfile ref="spp_basic"/>'))
case(I + "3-speed-profile-influence.xml", "infrastructure",
     "/railML/common[@id='co']/speedProfiles/speedProfile[@id='spp_temp']/@influence",
     'expected one of increasing, decreasing, found "sometimes"', r3('influence="decreasing"', 'influence="sometimes"'))
GRC1 = R3 + "/geometry/gradientCurves/gradientCurve[@id='grc1']"
case(I + "3-gradient-steep.xml", "infrastructure", GRC1 + "/@gradient", "must be between -150 permille and 150",
     r3('gradient="5.0"', 'gradient="200"'))
case(I + "3-gradient-on-nothing.xml", "infrastructure",
     GRC1 + "/linearLocation[@id='grc1_l']/associatedNetElement/@netElementRef",
     'refers to "ne_zz", which nothing in this file is',
     r3('<associatedNetElement netElementRef="ne_a" keepsOrientation="true" posBegin="0.0" posEnd="500.0"/>',
        '<associatedNetElement netElementRef="ne_zz" keepsOrientation="true" posBegin="0.0" posEnd="500.0"/>'))
OP1 = F3 + "/operationalPoints/operationalPoint[@id='op1']/opEquipment"
case(I + "3-platform-to-nothing.xml", "infrastructure", OP1 + "/ownsPlatform/@ref",
     'refers to "ple_zz", which nothing in this file is', r3('<ownsPlatform ref="ple1"/>', '<ownsPlatform ref="ple_zz"/>'))
case(I + "3-owned-signal-is-a-track.xml", "infrastructure", OP1 + "/ownsSignal/@ref",
     'refers to "ne_b", which is a <netElement>', r3('<ownsSignal ref="sig3"/>', '<ownsSignal ref="ne_b"/>'))
RT1 = AFI + "/routes/route[@id='rt1']"
case(I + "3-route-entry-to-nothing.xml", "infrastructure", RT1 + "/routeEntry[@id='rt1_en']/refersTo/@ref",
     'refers to "il_zz", which nothing in this file is', r3('<refersTo ref="il1"/></routeEntry>',
                                                             '<refersTo ref="il_zz"/></routeEntry>'))
case(I + "3-route-exit-stop-post.xml", "infrastructure", RT1 + "/routeExit[@id='rt1_ex']/refersTo/@ref",
     "refers to signal 'stp1', which is no block signal", r3('<signalIL id="il2"><refersTo ref="sig2"/>',
                                                            '<signalIL id="il2"><refersTo ref="stp1"/>'))
case(I + "3-route-switch-to-nothing.xml", "infrastructure", RT1 + "/facingSwitchInPosition/refersToSwitch/@ref",
     'refers to "swIL_zz", which nothing in this file is', r3('<refersToSwitch ref="swIL1"/>',
                                                               '<refersToSwitch ref="swIL_zz"/>'))
case(I + "3-route-without-a-way.xml", "infrastructure", RT1,
     "route 'rt1' leads from signal 'sig3' to signal 'sig2', but no way leads from the one to the other",
     r3('<signalIL id="il1"><refersTo ref="sig1"/>', '<signalIL id="il1"><refersTo ref="sig3"/>'))
case(I + "3-id-twice.xml", "infrastructure", F3 + "/signalsIS/signalIS[@id='sig2']/@id",
     'id "sig2" is given twice: <signalIS> on line', r3('<signalIS id="sig3">', '<signalIS id="sig2">'))
case(I + "3-version-3.3.xml", "infrastructure", "/railML/@version", "railML 3.3 is not read",
     r3('version="3.2">', 'version="3.3">'))
case(I + "3-no-infrastructure.xml", "infrastructure", "/railML", "this railML file has no <infrastructure>",
     '<?xml version="1.0"?>\n<railML xmlns="https://www.railml.org/schemas/3.2" version="3.2"><common id="co"/></railML>\n')
case(I + "3-no-net-elements.xml", "infrastructure", R3 + "/topology", "the topology has no <netElements>",
     '<?xml version="1.0"?>\n<railML xmlns="https://www.railml.org/schemas/3.2" version="3.2"><infrastructure id="is">'
     '<topology/></infrastructure></railML>\n')
case(I + "3-truncated.xml", "infrastructure", "", "XML syntax error", RML3[:len(RML3) // 2])
case(I + "3-external-entity.xml", "infrastructure", "", "XML syntax error",
     '<?xml version="1.0"?>\n<!DOCTYPE railML [<!ENTITY x SYSTEM "file:///etc/passwd">]>\n'
     '<railML xmlns="https://www.railml.org/schemas/3.2" version="3.2"><infrastructure id="&x;"/></railML>\n')
case(I + "not-railml.xml", "infrastructure", "/svg", "an XML file, but not railML",
     '<?xml version="1.0"?>\n<svg xmlns="http://www.w3.org/2000/svg"/>\n')
case(I + "not-a-network.json", "infrastructure", "format", "(a train file)", json.dumps(TRAIN, indent=1) + "\n")
TB = R2 + "/track[@id='tr_b']"
TA = R2 + "/track[@id='tr_a']"
C_A_END = TA + "/trackTopology/trackEnd[@id='te_a']/connection[@id='c_a_end']/@ref"
case(I + "2-connection-to-nothing.xml", "infrastructure", C_A_END, 'refers to "c_zz", which nothing in this file is',
     r2('<connection id="c_a_end" ref="c_b_begin"/>', '<connection id="c_a_end" ref="c_zz"/>'))
case(I + "2-connection-to-a-track.xml", "infrastructure", C_A_END, 'refers to "tr_b", which is a <track>',
     r2('<connection id="c_a_end" ref="c_b_begin"/>', '<connection id="c_a_end" ref="tr_b"/>'))
case(I + "2-connection-not-paired.xml", "infrastructure",
     TB + "/trackTopology/trackEnd[@id='te_b']/connection[@id='c_b_end']/@ref",
     "connection 'c_b_end' refers to 'c_d_begin', but 'c_d_begin' refers to 'c_a_end'",
     r2('<connection id="c_d_begin" ref="c_b_end"/>', '<connection id="c_d_begin" ref="c_a_end"/>'))
case(I + "2-connection-paired-twice.xml", "infrastructure-recover",
     TB + "/trackTopology/trackEnd[@id='te_b']/connection[@id='c_b_end']/@ref",
     "which pairs it with no connection that has one meaning",
     r2('<connection id="c_d_begin" ref="c_b_end"/>', '<connection id="c_d_begin" ref="c_a_end"/>'))
SW2 = TB + "/trackTopology/connections/switch[@id='sw1']"
case(I + "2-switch-type-unknown.xml", "infrastructure", SW2 + "/@type", 'unknown switch type "spiralSwitch"',
     r2('id="sw1" pos="0.0" type="ordinarySwitch"', 'id="sw1" pos="0.0" type="spiralSwitch"'))
case(I + "2-switch-orientation.xml", "infrastructure", SW2 + "/connection[@id='c_sw_c']/@orientation",
     "say whether the branch leaves (outgoing) or joins (incoming)", r2('orientation="outgoing"',
                                                                        'orientation="rightAngled"'))
case(I + "2-switch-inside-track.xml", "infrastructure", SW2 + "/@pos", "a switch at 250.0 m inside track 'tr_b'",
     r2('id="sw1" pos="0.0"', 'id="sw1" pos="250.0"'))
case(I + "2-switch-branch-to-nothing.xml", "infrastructure", SW2 + "/connection[@id='c_sw_c']/@ref",
     'refers to "c_zz", which nothing in this file is', r2('ref="c_c_begin" orientation="outgoing"',
                                                            'ref="c_zz" orientation="outgoing"'))
case(I + "2-track-without-length.xml", "infrastructure", TA + "/trackTopology/trackEnd[@id='te_a']/@pos",
     "the track would be 0.0 m long", r2('<trackEnd id="te_a" pos="1000.0"', '<trackEnd id="te_a" pos="0.0"'))
TOPO_C = RML2[RML2.index('<trackTopology>', RML2.index('id="tr_c"')):RML2.index('</trackTopology>',
                                                                                   RML2.index('id="tr_c"')) + 16]
case(I + "2-track-without-topology.xml", "infrastructure", R2 + "/track[@id='tr_c']/trackTopology",
     "required element is missing", r2(TOPO_C, ''))
SIG2_1 = TA + "/ocsElements/signals/signal[@id='sig1']"
case(I + "2-signal-beyond-track.xml", "infrastructure", SIG2_1 + "/@pos",
     "1900.0 m lies beyond track 'tr_a', which is 1000.0 m long", r2('id="sig1" pos="900.0"', 'id="sig1" pos="1900.0"'))
case(I + "2-signal-beyond-track-at-switch.xml", "infrastructure-recover", SIG2_1 + "/@pos",
     "and runs on into switch 'sw1', where more than one track follows",
     r2('id="sig1" pos="900.0"', 'id="sig1" pos="1100.0" absPos="1100.0"'))
case(I + "2-signal-beyond-track-absPos.xml", "infrastructure-recover",
     TB + "/ocsElements/signals/signal[@id='sig3']/@pos", "and its absPos does not place it on the track that follows",
     r2('id="sig3" pos="50.0"', 'id="sig3" pos="550.0" absPos="2000.0"'))
case(I + "2-signal-both-directions.xml", "infrastructure", SIG2_1 + "/@dir",
     "a block signal is for one direction of travel: give up or down", r2('id="sig1" pos="900.0" dir="up"',
                                                                          'id="sig1" pos="900.0" dir="both"'))
case(I + "2-signal-direction-word.xml", "infrastructure", SIG2_1 + "/@dir",
     'expected up, down, both, unknown or none, found "north"', r2('id="sig1" pos="900.0" dir="up"',
                                                                    'id="sig1" pos="900.0" dir="north"'))
SC1 = TA + "/trackElements/speedChanges/speedChange[@id='sc1']"
case(I + "2-speed-word.xml", "infrastructure", SC1 + "/@vMax", 'expected a finite number, found "fast"',
     r2('id="sc1" pos="0.0" dir="up" vMax="100"', 'id="sc1" pos="0.0" dir="up" vMax="fast"'))
case(I + "2-speed-profile-to-nothing.xml", "infrastructure", SC1 + "/@profileRef",
     'refers to "prof_zz", which nothing in this file is', r2('vMax="100" profileRef="prof_basic"',
                                                               'vMax="100" profileRef="prof_zz"'))
case(I + "2-speed-profile-is-a-track.xml", "infrastructure", SC1 + "/@profileRef",
     'refers to "tr_b", which is a <track>', r2('vMax="100" profileRef="prof_basic"', 'vMax="100" profileRef="tr_b"'))
case(I + "2-gradient-steep.xml", "infrastructure",
     TA + "/trackElements/gradientChanges/gradientChange[@id='gc1']/@slope", "must be between -150 permille and 150",
     r2('id="gc1" pos="0.0" slope="5.0"', 'id="gc1" pos="0.0" slope="300"'))
PE1 = TB + "/trackElements/platformEdges/platformEdge[@id='ple1']"
case(I + "2-platform-to-nothing.xml", "infrastructure", PE1 + "/@ocpRef",
     'refers to "op_zz", which nothing in this file is', r2('length="200.0" ocpRef="op1"', 'length="200.0" ocpRef="op_zz"'))
case(I + "2-platform-beyond-track.xml", "infrastructure", PE1 + "/@length",
     "the platform edge runs from 250.0 m to 650.0 m, beyond track 'tr_b'", r2('length="200.0"', 'length="400.0"'))
case(I + "2-stop-post-is-a-track.xml", "infrastructure", TB + "/ocsElements/stopPosts/stopPost[@id='stp1']/@ocpRef",
     'refers to "tr_a", which is a <track>', r2('dir="up" ocpRef="op1"', 'dir="up" ocpRef="tr_a"'))
case(I + "2-version-2.9.xml", "infrastructure", "/railml/@version", 'not a railML file that is read',
     r2('version="2.4">', 'version="2.9">'))
case(I + "2-speed-profile-influence.xml", "infrastructure",
     "/railml/infrastructure[@id='inf']/speedProfiles/speedProfile[@id='prof_temp']/@influence",
     'expected one of increasing, decreasing, found "upwards"', r2('influence="decreasing"', 'influence="upwards"'))

SIM = "simulate --network {network} --timetable {timetable} --out {out}"
case(A + "simulate-network-missing", "args", "--network", "--network is required", args="simulate --timetable {timetable}")
case(A + "simulate-timetable-missing", "args", "--timetable", "--timetable is required", args="simulate --network {network}")
case(A + "simulate-replications-zero", "args", "--replications", "--replications must be between 1 and 10000, was 0",
     args=SIM + " --replications 0")
case(A + "simulate-replications-word", "args", "--replications", "--replications must be a whole number, was 'many'",
     args=SIM + " --replications many")
case(A + "simulate-seed-word", "args", "--seed", "--seed must be a whole number, was 'x'", args=SIM + " --seed x")
case(A + "simulate-threads-zero", "args", "--threads", "--threads must be between 1 and 256, was 0", args=SIM + " --threads 0")
case(A + "simulate-out-is-a-file", "args", "--out", "is not a directory",
     args="simulate --network {network} --timetable {timetable} --out {train}")
case(A + "simulate-unknown", "args", "--speed", "unknown option --speed (traindyn simulate --help lists its options)",
     args=SIM + " --speed 3")
case(A + "simulate-dispatching-unknown", "args", "--dispatching",
     "--dispatching must be first-come-first-served, priorities or reservation-only, was 'fifo'",
     args=SIM + " --dispatching fifo")
case(A + "simulate-dispatching-no-value", "args", "--dispatching", "--dispatching needs a value",
     args=SIM + " --dispatching")
case(A + "simulate-hold-alone", "args", "--hold",
     "--hold goes with --dispatching priorities only (the dispatching is first-come-first-served)",
     args=SIM + " --hold 60")
case(A + "simulate-hold-reservation-only", "args", "--hold", "(the dispatching is reservation-only)",
     args=SIM + " --dispatching reservation-only --hold 60")
case(A + "simulate-hold-negative", "args", "--hold", "--hold must be a finite number of seconds >= 0, was -5.0",
     args=SIM + " --dispatching priorities --hold -5")
case(A + "simulate-hold-nan", "args", "--hold", "--hold must be a finite number of seconds >= 0, was NaN",
     args=SIM + " --dispatching priorities --hold NaN")
case(A + "simulate-hold-infinity", "args", "--hold", "was Infinity", args=SIM + " --dispatching priorities --hold Infinity")
case(A + "simulate-hold-word", "args", "--hold", "--hold must be a number of seconds, was 'long'",
     args=SIM + " --dispatching priorities --hold long")

# ---------------------------------------------------------------------------------------------------
# OSRD railjson infrastructure and train schedules (`traindyn simulate`): good/osrd-infra.json is the synthetic
# railjson of core's tests (tracks A, B, C with slopes, curves, speed sections, electrification; every switch type),
# good/osrd-schedules.json two trains on it, good/osrd-stock.json their rolling stock ("test_dual_mode").
OSRD_DIR = os.path.join("core", "src", "test", "resources", "org", "traindyn", "io", "osrd")
OSRD_INFRA = json.load(open(os.path.join(OSRD_DIR, "synthetic_infra.json"), encoding="utf-8"))
OSRD_SCHEDULES = json.load(open(os.path.join(OSRD_DIR, "synthetic_schedules.json"), encoding="utf-8"))
OSRD_STOCK = json.load(open(os.path.join(OSRD_DIR, "test_dual_mode.json"), encoding="utf-8"))
for d in ["osrd-networks", "osrd-timetables"]:
    shutil.rmtree(os.path.join(ROOT, d), ignore_errors=True)
write("good/osrd-infra.json", json.dumps(OSRD_INFRA, indent=1) + "\n")
write("good/osrd-schedules.json", json.dumps(OSRD_SCHEDULES, indent=1) + "\n")
write("good/osrd-stock.json", json.dumps(OSRD_STOCK, indent=1) + "\n")


def oi(f):
    d = copy.deepcopy(OSRD_INFRA)
    f(d)
    return d


def oiv(path, value):
    return oi(lambda d: setv(d, path, value))


def os_(f):
    d = copy.deepcopy(OSRD_SCHEDULES)
    f(d)
    return d


def osv(path, value):
    return os_(lambda d: setv(d, path, value))


ON = "osrd-networks/"
case(ON + "version-2.json", "osrd-network", "version", "railjson version \"2.3\" is not read; this reader reads 3.4.x",
     oiv(["version"], "2.3"))
case(ON + "version-number.json", "osrd-network", "version", "expected a string, found the number 3.4",
     oiv(["version"], 3.4))
case(ON + "tracks-missing.json", "osrd-network", "format", "required field is missing",
     oi(lambda d: d.pop("track_sections")))
case(ON + "tracks-empty.json", "osrd-network", "track_sections", "expected at least 1 element, found 0",
     oiv(["track_sections"], []))
case(ON + "track-id-twice.json", "osrd-network", "track_sections[1].id", "track section \"A\" is given twice",
     oiv(["track_sections", 1, "id"], "A"))
case(ON + "track-length-zero.json", "osrd-network", "track_sections[0].length", "was 0.0 m",
     oiv(["track_sections", 0, "length"], 0))
case(ON + "track-length-string.json", "osrd-network", "track_sections[0].length", "expected a number, found the string",
     oiv(["track_sections", 0, "length"], "2000"))
case(ON + "geo-point.json", "osrd-network", "track_sections[0].geo.type", "expected a GeoJSON \"LineString\"",
     oiv(["track_sections", 0, "geo", "type"], "Point"))
case(ON + "geo-one-point.json", "osrd-network", "track_sections[0].geo.coordinates",
     "expected at least 2 elements, found 1", oiv(["track_sections", 0, "geo", "coordinates"], [[1000.0, 0.0]]))
case(ON + "geo-coordinate-string.json", "osrd-network", "track_sections[0].geo.coordinates[1][0]",
     "expected a number, found the string", oiv(["track_sections", 0, "geo", "coordinates", 1, 0], "3000"))
case(ON + "slope-beyond-track.json", "osrd-network", "track_sections[0].slopes[0].end",
     "2500.0 m is beyond the ends of track section \"A\", which is 2000.0 m long",
     oiv(["track_sections", 0, "slopes", 0, "end"], 2500.0))
case(ON + "slope-reversed.json", "osrd-network", "track_sections[0].slopes[0].end",
     "the range ends at 400.0 m, before its begin at 500.0 m", oiv(["track_sections", 0, "slopes", 0, "end"], 400.0))
case(ON + "slopes-overlap.json", "osrd-network", "track_sections[0].slopes[1].begin",
     "slope from 800.0 m overlaps the slope before it, which ends at 1000.0 m",
     oi(lambda d: d["track_sections"][0]["slopes"].append({"gradient": -2.0, "begin": 800.0, "end": 1200.0})))
case(ON + "gradient-200.json", "osrd-network", "track_sections[0].slopes[0].gradient", "was 200.0 permille",
     oiv(["track_sections", 0, "slopes", 0, "gradient"], 200.0))
case(ON + "curve-radius-20.json", "osrd-network", "track_sections[0].curves[0].radius",
     "curve radius must be finite and > 30.0 m", oiv(["track_sections", 0, "curves", 0, "radius"], 20.0))
case(ON + "curves-overlap.json", "osrd-network", "track_sections[0].curves[1].begin", "overlaps the curve before it",
     oi(lambda d: d["track_sections"][0]["curves"].append({"radius": 900.0, "begin": 1400.0, "end": 1600.0})))
case(ON + "switch-type-unknown.json", "osrd-network", "switches[0].switch_type",
     "unknown switch type \"three_way\" (known: link, point_switch, crossing, single_slip_switch, double_slip_switch,"
     " y_switch)", oiv(["switches", 0, "switch_type"], "three_way"))
case(ON + "switch-track-dangling.json", "osrd-network", "switches[0].ports.B1.track",
     "no track section \"Z\" in this infrastructure", oiv(["switches", 0, "ports", "B1", "track"], "Z"))
case(ON + "switch-port-missing.json", "osrd-network", "switches[0].ports.B2",
     "required port of switch type \"point_switch\" is missing", oi(lambda d: d["switches"][0]["ports"].pop("B2")))
case(ON + "switch-port-unknown.json", "osrd-network", "switches[0].ports.C",
     "switch type \"point_switch\" has no port \"C\" (ports: A, B1, B2)",
     oiv(["switches", 0, "ports", "C"], {"endpoint": "BEGIN", "track": "J"}))
case(ON + "switch-endpoint-middle.json", "osrd-network", "switches[0].ports.A.endpoint",
     "expected one of \"BEGIN\", \"END\", found \"MIDDLE\"", oiv(["switches", 0, "ports", "A", "endpoint"], "MIDDLE"))
case(ON + "switch-end-joined-twice.json", "osrd-network", "switches[1].ports.A",
     "the BEGIN of track section \"C\" is joined by switch \"P1\" already",
     oiv(["switches", 1, "ports", "A"], {"endpoint": "BEGIN", "track": "C"}))
case(ON + "switch-ports-same-end.json", "osrd-network", "switches[0].ports.B2",
     "ports \"B1\" and \"B2\" both join the BEGIN of track section \"B\"",
     oiv(["switches", 0, "ports", "B2"], {"endpoint": "BEGIN", "track": "B"}))
case(ON + "switch-id-twice.json", "osrd-network", "switches[1].id", "switch \"P1\" is given twice",
     oiv(["switches", 1, "id"], "P1"))
case(ON + "extended-type-triangle.json", "osrd-network", "extended_switch_types[0]",
     "switch type \"y_switch\" (3 ports, 3 legs) is none of the kinds this library has",
     oiv(["extended_switch_types", 0, "groups", "THIRD"], [{"src": "L", "dst": "R"}]))
case(ON + "extended-type-port-unknown.json", "osrd-network", "extended_switch_types[0].groups.LEFT[0].dst",
     "no port \"Q\" in this switch type (ports: T, L, R)", oiv(["extended_switch_types", 0, "groups", "LEFT", 0, "dst"], "Q"))
case(ON + "extended-type-builtin.json", "osrd-network", "extended_switch_types[0].id",
     "switch type \"link\" is built into OSRD already", oiv(["extended_switch_types", 0, "id"], "link"))
case(ON + "signal-beyond-track.json", "osrd-network", "signals[0].position",
     "2500.0 m is beyond the ends of track section \"A\"", oiv(["signals", 0, "position"], 2500.0))
case(ON + "signal-track-dangling.json", "osrd-network", "signals[1].track", "no track section \"BB\"",
     oiv(["signals", 1, "track"], "BB"))
case(ON + "signal-direction-both.json", "osrd-network", "signals[0].direction",
     "expected one of \"START_TO_STOP\", \"STOP_TO_START\", found \"BOTH\"", oiv(["signals", 0, "direction"], "BOTH"))
case(ON + "signal-id-twice.json", "osrd-network", "signals[1].id", "signal \"SA\" is given twice",
     oiv(["signals", 1, "id"], "SA"))
case(ON + "detector-negative.json", "osrd-network", "detectors[0].position",
     "-5.0 m is beyond the ends of track section \"A\"", oiv(["detectors", 0, "position"], -5.0))
case(ON + "buffer-stop-dangling.json", "osrd-network", "buffer_stops[1].track", "no track section \"Q\"",
     oiv(["buffer_stops", 1, "track"], "Q"))
case(ON + "speed-limit-zero.json", "osrd-network", "speed_sections[0].speed_limit", "was 0.0 m/s",
     oiv(["speed_sections", 0, "speed_limit"], 0.0))
case(ON + "speed-range-beyond-track.json", "osrd-network", "speed_sections[0].track_ranges[1].end",
     "1600.0 m is beyond the ends of track section \"B\", which is 1500.0 m long",
     oiv(["speed_sections", 0, "track_ranges", 1, "end"], 1600.0))
case(ON + "speed-range-track-dangling.json", "osrd-network", "speed_sections[1].track_ranges[0].track",
     "no track section \"BX\"", oiv(["speed_sections", 1, "track_ranges", 0, "track"], "BX"))
case(ON + "speed-direction-up.json", "osrd-network", "speed_sections[1].track_ranges[0].applicable_directions",
     "expected one of \"BOTH\", \"START_TO_STOP\", \"STOP_TO_START\", found \"UP\"",
     oiv(["speed_sections", 1, "track_ranges", 0, "applicable_directions"], "UP"))
case(ON + "speed-tag-string.json", "osrd-network", "speed_sections[0].speed_limit_by_tag.FRET",
     "expected a number, found the string \"25\"", oiv(["speed_sections", 0, "speed_limit_by_tag", "FRET"], "25"))
case(ON + "electrification-overlap.json", "osrd-network", "electrifications[1].track_ranges[0]",
     "track section \"A\" from 500.0 m to 1500.0 m is electrified already (25000V from 0.0 m to 1000.0 m)",
     oi(lambda d: d["electrifications"].append({"id": "e15", "voltage": "1500V", "track_ranges": [
         {"track": "A", "begin": 500.0, "end": 1500.0, "applicable_directions": "BOTH"}]})))
case(ON + "op-part-dangling.json", "osrd-network", "operational_points[1].parts[1].track", "no track section \"CC\"",
     oiv(["operational_points", 1, "parts", 1, "track"], "CC"))
case(ON + "op-part-beyond-track.json", "osrd-network", "operational_points[0].parts[0].position",
     "2100.0 m is beyond the ends of track section \"A\"", oiv(["operational_points", 0, "parts", 0, "position"], 2100.0))
case(ON + "op-no-parts.json", "osrd-network", "operational_points[0].parts", "expected at least 1 element, found 0",
     oiv(["operational_points", 0, "parts"], []))
case(ON + "op-id-twice.json", "osrd-network", "operational_points[1].id", "operational point \"Alpha\" is given twice",
     oiv(["operational_points", 1, "id"], "Alpha"))
case(ON + "op-uic-fraction.json", "osrd-network", "operational_points[0].extensions.identifier.uic",
     "a UIC code is a whole number >= 0, was 11.5", oiv(["operational_points", 0, "extensions", "identifier", "uic"], 11.5))

OT = "osrd-timetables/"
case(OT + "empty.json", "osrd-timetable", "", "expected at least 1 element, found 0", [])
case(OT + "train-name-missing.json", "osrd-timetable", "[0].train_name", "required field is missing",
     os_(lambda d: d[0].pop("train_name")))
case(OT + "train-name-twice.json", "osrd-timetable", "[1].train_name", "train \"tagged\" is given twice",
     osv([1, "train_name"], "tagged"))
case(OT + "rolling-stock-unknown.json", "osrd-timetable", "[0].rolling_stock_name",
     "no rolling stock named \"nope\" in", osv([0, "rolling_stock_name"], "nope"))
case(OT + "start-time-words.json", "osrd-timetable", "[0].start_time", "expected an ISO 8601 date and time",
     osv([0, "start_time"], "yesterday"))
case(OT + "start-time-no-offset.json", "osrd-timetable", "[0].start_time",
     "expected an ISO 8601 date and time with its offset", osv([0, "start_time"], "2024-01-10T06:00:00"))
case(OT + "start-three-days-later.json", "osrd-timetable", "[1].start_time", "a timetable spans two days at most",
     osv([1, "start_time"], "2024-01-13T07:00:00+01:00"))
case(OT + "path-one-item.json", "osrd-timetable", "[1].path", "expected at least 2 elements, found 1",
     os_(lambda d: d[1]["path"].pop()))
case(OT + "path-all-but-one-deleted.json", "osrd-timetable", "[1].path",
     "a path needs at least two items that are not deleted, found 1", osv([1, "path", 1, "deleted"], True))
case(OT + "item-two-places.json", "osrd-timetable", "[0].path[0]", "a path item names one place", 
     osv([0, "path", 0, "trigram"], "ALP"))
case(OT + "item-no-place.json", "osrd-timetable", "[1].path[1]", "this one gives 0",
     os_(lambda d: d[1]["path"][1].pop("operational_point")))
case(OT + "item-id-twice.json", "osrd-timetable", "[0].path[1].id", "path item \"a\" is given twice",
     osv([0, "path", 1, "id"], "a"))
case(OT + "uic-unknown.json", "osrd-timetable", "[0].path[0].uic",
     "no operational point with UIC 99 and secondary code BV in the network", osv([0, "path", 0, "uic"], 99))
case(OT + "uic-secondary-code.json", "osrd-timetable", "[0].path[0].uic",
     "no operational point with UIC 11 and secondary code XX", osv([0, "path", 0, "secondary_code"], "XX"))
case(OT + "trigram-unknown.json", "osrd-timetable", "[0].path[2].trigram", "no operational point with trigram GAM",
     osv([0, "path", 2, "trigram"], "GAM"))
case(OT + "operational-point-unknown.json", "osrd-timetable", "[1].path[1].operational_point",
     "no operational point \"Gamma\" in the network", osv([1, "path", 1, "operational_point"], "Gamma"))
case(OT + "track-unknown.json", "osrd-timetable", "[0].path[1].track", "no track section \"Z\" in the network",
     osv([0, "path", 1, "track"], "Z"))
case(OT + "offset-beyond-track.json", "osrd-timetable", "[0].path[1].offset",
     "1600000 mm is not on track \"B\", which is 1500.0 m long", osv([0, "path", 1, "offset"], 1600000))
case(OT + "offset-in-metres.json", "osrd-timetable", "[0].path[1].offset", "whole millimetres",
     osv([0, "path", 1, "offset"], 600.5))
case(OT + "schedule-at-unknown.json", "osrd-timetable", "[0].schedule[0].at",
     "no path item \"zzz\" in this train's path", osv([0, "schedule", 0, "at"], "zzz"))
case(OT + "schedule-twice.json", "osrd-timetable", "[0].schedule[1].at", "path item \"mid\" is scheduled twice",
     os_(lambda d: d[0]["schedule"].append(dict(d[0]["schedule"][0]))))
case(OT + "stop-for-words.json", "osrd-timetable", "[0].schedule[0].stop_for",
     "expected an ISO 8601 duration (PT120S, P0D), found \"2 minutes\"", osv([0, "schedule", 0, "stop_for"], "2 minutes"))
case(OT + "stop-for-negative.json", "osrd-timetable", "[0].schedule[0].stop_for", "PT-60S is -60.0 s",
     osv([0, "schedule", 0, "stop_for"], "PT-60S"))
case(OT + "stop-for-three-days.json", "osrd-timetable", "[0].schedule[0].stop_for", "P3D is 259200.0 s",
     osv([0, "schedule", 0, "stop_for"], "P3D"))
case(OT + "arrival-at-the-start.json", "osrd-timetable", "[1].schedule[1].arrival",
     "the first path item is where the train starts: it has no arrival",
     os_(lambda d: d[1]["schedule"].append({"at": "a", "arrival": "PT1M", "stop_for": None})))
case(OT + "margin-unit.json", "osrd-timetable", "[0].margins.values[0]",
     "expected a running-time supplement as \"5%\" or \"3min/100km\", found \"5 seconds\"",
     osv([0, "margins", "values", 0], "5 seconds"))
case(OT + "margin-150-percent.json", "osrd-timetable", "[0].margins.values[0]",
     "a supplement of 150.0 % is more than the running time itself", osv([0, "margins", "values", 0], "150%"))
case(OT + "margin-values-count.json", "osrd-timetable", "[0].margins.values",
     "1 boundaries cut the path into 2 parts: give one value each, found 3",
     os_(lambda d: d[0]["margins"]["values"].append("1%")))
case(OT + "margin-boundary-first.json", "osrd-timetable", "[0].margins.boundaries[0]",
     "a boundary is a path item after the first", osv([0, "margins", "boundaries", 0], "a"))
case(OT + "initial-speed-above-max.json", "osrd-timetable", "[1].initial_speed",
     "50.0 m/s is above the rolling stock's maximum speed", osv([1, "initial_speed"], 50.0))
case(OT + "initial-speed-negative.json", "osrd-timetable", "[1].initial_speed", "was -1.0 m/s",
     osv([1, "initial_speed"], -1.0))
case(OT + "speed-limit-tag-blank.json", "osrd-timetable", "[0].speed_limit_tag", "must not be blank",
     osv([0, "speed_limit_tag"], " "))
case(OT + "unreachable.json", "osrd-timetable", "[1].path[1]",
     "train \"untagged\" cannot get to path item \"b\" (X2@50) from path item \"a\" (Alpha town), running on without"
     " turning back", os_(lambda d: (d[1]["path"].__setitem__(1, {"id": "b", "track": "X2", "offset": 50000}),
                                     d[1].__setitem__("schedule", []))))
case(OT + "train-fits-nowhere.json", "osrd-timetable", "[1].path[0]",
     "train \"untagged\" (200.0 m long) fits on no track behind its head",
     os_(lambda d: d[1]["path"].__setitem__(0, {"id": "a", "track": "X2", "offset": 50000})))
case(OT + "schedule-not-a-list.json", "osrd-timetable", "[0].schedule", "expected an array, found an object",
     osv([0, "schedule"], {"at": "mid"}))
case(A + "simulate-rolling-stock-not-a-folder", "args", "--rolling-stock", "is not a directory",
     args="simulate --network {network} --timetable {timetable} --rolling-stock {train}")
case(A + "simulate-rolling-stock-no-value", "args", "--rolling-stock", "--rolling-stock needs a value",
     args="simulate --network {network} --timetable {timetable} --rolling-stock")

with open(os.path.join(ROOT, "cases.tsv"), "w", encoding="utf-8", newline="\n") as f:
    f.write("# Malformed-input corpus: one case a line, tab-separated (see README.md):\n")
    f.write("# case\trole\tfield\treason\targs\n")
    for line in cases:
        f.write(line + "\n")
print("%d cases" % len(cases))
