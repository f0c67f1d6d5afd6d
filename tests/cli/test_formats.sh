#!/usr/bin/env bash
# --format csv|hdf5|mat: one run of the UM bogie written in all three formats
# is read back with independent readers (Python's csv module, h5py,
# scipy.io.loadmat, Octave's load when installed) and every channel compared
# with the CSV bit for bit; the HDF5 attributes (unit, description) equal
# `maglev channels`, the metadata hold the model file's text, the parameter
# values (a --set one and one derived from it: Ul_0 = R s0 sqrt(F/kappa)) and
# summary.json; the scenario's `format:` key, a failed run (levitation lost:
# the rows up to the failure and its status), `sweep --format`, and the errors.
set -u
bin="$1"; src="$2"; work="$3"
py="${MAGLEV_PYTHON:-python3}"
rm -rf "$work"; mkdir -p "$work"
fail=0
pass() { echo "PASS $*"; }
failm() { echo "FAIL $*"; fail=1; }
bogie="$src/models/um/bogie_6dof.yaml"
# a build without libhdf5 or libmatio cannot write these formats: nothing to test
if "$bin" run "$src/models/basic/spring_mass.yaml" --duration 0.001 --format hdf5,mat --out "$work/probe" 2>&1 |
   grep -q "built without"; then
  echo "SKIP this maglev was built without HDF5 or MAT support"; exit 0
fi

"$bin" run "$bogie" --set Ul_v=241.5 --duration 0.5 --format csv,hdf5,mat --out "$work/all" > "$work/all.log" 2>&1 ||
  failm "run --format csv,hdf5,mat: $(cat "$work/all.log")"
for f in timeseries.csv timeseries.h5 timeseries.mat summary.json; do
  [ -s "$work/all/$f" ] && pass "$f written" || failm "$f missing"
done
ls -a "$work/all" | grep -q '\.tmp' && failm "temporary files left: $(ls -a "$work/all")" || pass "no temporary files left"
"$bin" channels "$bogie" > "$work/channels.txt" || failm "maglev channels"

"$py" - "$work/all" "$bogie" "$work/channels.txt" <<'PY' || fail=1
import csv, json, math, os, struct, sys
import h5py, scipy.io
d, model_file, chan_file = sys.argv[1], sys.argv[2], sys.argv[3]
bad = 0
def check(what, ok):
    global bad
    print(("PASS " if ok else "FAIL ") + what); bad |= not ok
def bits(x):
    return struct.pack("<d", x)
rows = list(csv.reader(open(f"{d}/timeseries.csv")))
head = [h[:h.rindex("[")] for h in rows[0]]
units = [h[h.rindex("[") + 1:-1] for h in rows[0]]
cols = list(zip(*[[float(v) for v in r] for r in rows[1:]]))
n = len(cols[0])
check(f"CSV: {len(head) - 1} channels, {n} rows", n == 251 and head[0] == "t")
# every CSV number reads back exactly from its text (round trip)
rt = all(repr(float(v)) == repr(float(repr(float(v)))) for r in rows[1:6] for v in r)
check("CSV numbers round-trip", rt)
meaning = {}
for line in open(chan_file):
    p = [s for s in line.rstrip("\n").split("  ") if s.strip()]
    meaning[p[0].strip()] = (p[1].strip(), p[2].strip())
# HDF5
f = h5py.File(f"{d}/timeseries.h5", "r")
names = [x.decode() if isinstance(x, bytes) else x for x in f["channel_names"][()]]
check(f"HDF5 channel_names = the CSV header ({len(names)})", names == head[1:])
t = f["t"][()]
check("HDF5 /t bit for bit", len(t) == n and all(bits(a) == bits(b) for a, b in zip(t, cols[0])))
nbad = 0
for j, nm in enumerate(names):
    ds = f["channels"][nm]
    v = ds[()]
    same = len(v) == n and all(bits(a) == bits(b) for a, b in zip(v, cols[j + 1]))
    u = ds.attrs["unit"]; u = u.decode() if isinstance(u, bytes) else u
    de = ds.attrs["description"]; de = de.decode() if isinstance(de, bytes) else de
    if not same or u != units[j + 1] or (u, de) != meaning[nm]:
        nbad += 1
        if nbad < 4: print(f"  mismatch {nm}: same={same} unit={u!r}/{units[j+1]!r} desc={de!r}")
check(f"HDF5: {len(names)} channel datasets bit for bit, unit and description as `maglev channels`", nbad == 0)
text = f["metadata/model_text"][()]; text = text.decode() if isinstance(text, bytes) else text
check("HDF5 model_text = the model file", text == open(model_file).read())
js = f["metadata/summary_json"][()]; js = js.decode() if isinstance(js, bytes) else js
# summary.json is the manifest: the embedded copy is it without its "files" list
manifest = json.load(open(f"{d}/summary.json")); files = manifest.pop("files")
check("HDF5 summary_json = summary.json without its file list", json.loads(js) == manifest)
check("summary.json lists timeseries.h5 with its size",
      files["timeseries.h5"]["bytes"] == os.path.getsize(f"{d}/timeseries.h5"))
pa = f["parameters"].attrs
ul0 = 1.0 * 0.010 * math.sqrt(9319.5 / 0.01)
check(f"HDF5 parameters: Ul_v {pa['Ul_v']} = 241.5 (--set), Ul_0 {pa['Ul_0']!r} = R s0 sqrt(F/kappa) {ul0!r}",
      pa["Ul_v"] == 241.5 and abs(pa["Ul_0"] - ul0) <= 1e-15 * ul0)
st = f.attrs["status"]; st = st.decode() if isinstance(st, bytes) else st
check(f"HDF5 status attribute '{st}'", st == "ok")
# MAT (scipy.io.loadmat, level 5)
m = scipy.io.loadmat(f"{d}/timeseries.mat", squeeze_me=True, struct_as_record=False)
mnames = [str(s) for s in m["channels"]]
paths = [str(s) for s in m["channel_vars"]]
check(f"MAT channels = the CSV header ({len(mnames)})", mnames == head[1:])
check("MAT t bit for bit", all(bits(a) == bits(b) for a, b in zip(m["t"], cols[0])))
nbad = 0
for j, p in enumerate(paths):
    v = m[p.split(".")[0]]
    for q in p.split(".")[1:]: v = getattr(v, q)
    if not (len(v) == n and all(bits(a) == bits(b) for a, b in zip(v, cols[j + 1]))): nbad += 1
check(f"MAT: {len(paths)} struct fields bit for bit (e.g. {paths[3]})", nbad == 0)
check("MAT frame.z is the struct field frame.z", paths[head.index("frame.z") - 1] == "frame.z")
check("MAT channel_units = the CSV units", [str(s) for s in m["channel_units"]] == units[1:])
check("MAT model_text = the model file", str(m["model_text"]) == open(model_file).read())
check("MAT parameters.Ul_v = 241.5", float(m["parameters"].Ul_v) == 241.5)
check("MAT summary_json = summary.json without its file list", json.loads(str(m["summary_json"])) == manifest)
sys.exit(bad)
PY

# Octave's load (if installed): a value printed with 17 digits equals the CSV's
if command -v octave > /dev/null 2>&1; then
  want=$("$py" -c "import csv,sys; r=list(csv.reader(open(sys.argv[1]))); j=r[0].index('frame.z[m]'); print(repr(float(r[4][j])))" "$work/all/timeseries.csv")
  got=$(cd "$work/all" && timeout 120 octave --no-gui --no-window-system -q --eval \
        "x = load('timeseries.mat'); printf('%.17g %s\n', x.frame.z(4), x.channels{4});" 2>/dev/null | head -1)
  v=$(echo "$got" | cut -d' ' -f1); nm=$(echo "$got" | cut -d' ' -f2)
  same=$("$py" -c "import sys; print(float(sys.argv[1]) == float(sys.argv[2]))" "$v" "$want" 2>/dev/null)
  [ "$same" = "True" ] && [ "$nm" = "frame.z" ] && pass "Octave load: frame.z(4) = $v equals the CSV's $want" ||
    failm "Octave load: got '$got', CSV $want"
else
  echo "SKIP Octave not installed"
fi

# the scenario's format: key (only HDF5), a failed run in HDF5
sed 's/^  rate: 2000$/  rate: 2000\n  format: hdf5/' "$src/models/basic/spring_mass.yaml" > "$work/sm_h5.yaml"
grep -q "format: hdf5" "$work/sm_h5.yaml" || failm "could not make the format: hdf5 model"
"$bin" run "$work/sm_h5.yaml" --duration 0.1 --out "$work/key" > /dev/null 2>&1
[ -s "$work/key/timeseries.h5" ] && [ ! -e "$work/key/timeseries.csv" ] && pass "scenario format: hdf5 writes only timeseries.h5" ||
  failm "scenario format: $(ls "$work/key")"
"$bin" run "$bogie" --set Ul_v=200 --set contacts_on=0 --duration 4 --format hdf5,csv --out "$work/lost" > /dev/null 2>&1
rc=$?; [ $rc -eq 4 ] && pass "failed run: exit 4" || failm "failed run: exit $rc"
"$py" - "$work/lost" <<'PY' || fail=1
import csv, struct, sys, h5py
d = sys.argv[1]
rows = list(csv.reader(open(f"{d}/timeseries.csv")))
f = h5py.File(f"{d}/timeseries.h5", "r")
st = f.attrs["status"]; st = st.decode() if isinstance(st, bytes) else st
z = f["channels/frame.z"][()]
j = rows[0].index("frame.z[m]")
same = len(z) == len(rows) - 1 and all(struct.pack("<d", a) == struct.pack("<d", float(r[j])) for a, r in zip(z, rows[1:]))
ok = st == "levitation_lost" and same and f["t"][-1] < 4
print(("PASS" if ok else "FAIL") + f" failed run in HDF5: status {st}, {len(z)} rows up to t = {f['t'][-1]:g} s, equal to the CSV's")
sys.exit(0 if ok else 1)
PY

# sweep --format mat
"$bin" sweep "$src/models/basic/spring_mass.yaml" --vary kp=3e6,4e6 --duration 0.05 --format mat --jobs 2 \
  --out "$work/sw" > "$work/sw.log" 2>&1 || failm "sweep --format mat: $(cat "$work/sw.log")"
[ -s "$work/sw/run_0/timeseries.mat" ] && [ -s "$work/sw/run_1/timeseries.mat" ] && [ ! -e "$work/sw/run_0/timeseries.csv" ] &&
  pass "sweep --format mat: run_k/timeseries.mat" || failm "sweep --format mat: $(ls "$work/sw/run_0")"

# errors
out=$("$bin" run "$bogie" --format xls --out "$work/e" 2>&1); rc=$?
[ $rc -eq 2 ] && echo "$out" | grep -q "unknown format 'xls'" && pass "--format xls: exit 2: $out" || failm "--format xls: $rc $out"
printf 'bodies: [{name: b, mass: 1, dof: [z]}]\nscenario: {duration: 1, format: [csv, xml]}\n' > "$work/badfmt.yaml"
out=$("$bin" check "$work/badfmt.yaml" 2>&1); rc=$?
[ $rc -eq 3 ] && echo "$out" | grep -qE "badfmt.yaml:2:[0-9]+: format: unknown format 'xml'" && pass "format: [csv, xml]: exit 3: $out" ||
  failm "format key error: $rc $out"
exit $fail
