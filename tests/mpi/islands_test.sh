#!/usr/bin/env bash
# Islands through the whole run (CTest mpi_islands), on the parametric run 1 (population 50):
#  1. islands: {count: 1} writes the run directory of the same study without islands;
#  2. 4 islands on 1 process x 1 and 2 threads, and under mpirun on 2 ranks x 1 and 2 threads and
#     4 ranks x 1 thread, write the same run directory (every file; from run.json and
#     summary.json only the threads, ranks and clock differ, from the tables and the
#     checkpoint only the elapsed seconds), with islands.csv and migrations.csv;
#  3. the same run stopped at generation 5 (Python's progress callback) and resumed on 2 and
#     on 4 ranks ends with that directory;
#  4. a rank that reads another study (mpirun's MPMD form: rank 1 given another file) is
#     refused on every rank with exit status 1, the message naming the rank; nothing written.
# Usage: islands_test.sh MPIEXEC BUILD_DIR SOURCE_DIR PYTHON
set -euo pipefail
mpiexec=$1 build=$2 src=$3 python=$4
work=$(mktemp -d "${TMPDIR:-/tmp}/hp_islands.XXXXXX")
trap 'rm -rf "$work"' EXIT
hp=$build/hardpoint hpmpi=$build/hardpoint-mpi
fail() { echo "FAIL: $*" >&2; exit 1; }
mpirun() { timeout 120 "$mpiexec" --oversubscribe "$@"; }

# The study with its model by absolute path, with or without an islands line.
study() {  # FILE [ISLANDS]
  sed -e "s|^model: model.yaml|model: $src/examples/parametric/model.yaml|" "$src/examples/parametric/run01.yaml" >"$1"
  if [[ -n ${2:-} ]]; then echo "  islands: $2" >>"$1"; fi
}
# Every file of two run directories equal but for what says where and how fast it ran.
same_dir() {  # reference other
  "$python" - "$1" "$2" <<'PY' || fail "$2 differs from $1"
import json, os, sys
a, b = sys.argv[1:]
def norm(path):
    name = os.path.basename(path)
    text = open(path, encoding="utf-8").read()
    if name in ("run.json", "summary.json"):
        j = json.loads(text)
        for key in ("study_file", "threads", "ranks", "wall_seconds", "evaluations_per_second", "convergence_seconds"):
            j.pop(key, None)
        j.get("overrides", {}).pop("threads", None)
        return json.dumps(j, sort_keys=True, indent=1)
    if name == "checkpoint.ga":  # a row's last number is its elapsed seconds; the checksums and the
        # islands' sizes cover them; "problem" is the study file's fingerprint (1. compares two files)
        lines = [" ".join(l.split()[:-1]) if l.startswith("row ") else l for l in text.splitlines()]
        return "\n".join(l for l in lines if not l.startswith(("checksum", "island ", "problem ")))
    if name.endswith(".csv"):
        rows = [l.split(",") for l in text.splitlines()]
        if rows and "elapsed_s" in rows[0]:
            c = rows[0].index("elapsed_s")
            return "\n".join(",".join(r[:c] + r[c + 1:]) for r in rows)
    return text
names = lambda d: sorted(os.path.relpath(os.path.join(r, f), d) for r, _, fs in os.walk(d) for f in fs if f != ".lock")
if names(a) != names(b):
    sys.exit(f"files: {names(a)} against {names(b)}")
for n in names(a):
    if norm(os.path.join(a, n)) != norm(os.path.join(b, n)):
        sys.exit(f"{n} differs")
PY
}

# 1. one island is the plain run
study "$work/plain.yaml"
study "$work/one.yaml" "{count: 1}"
"$hp" optimize "$work/plain.yaml" --out "$work/plain" --generations 10 --threads 1 --quiet >/dev/null
"$hp" optimize "$work/one.yaml" --out "$work/one" --generations 10 --threads 1 --quiet >/dev/null
cp "$work/one/study.yaml" "$work/plain/study.yaml.one" && mv "$work/plain/study.yaml.one" "$work/plain/study.yaml"
same_dir "$work/plain" "$work/one"

# 2. four islands anywhere
study "$work/four.yaml" "{count: 4, migration_interval: 3, migrants: 2, topology: ring}"
run=(optimize "$work/four.yaml" --generations 10 --quiet)
"$hp" "${run[@]}" --out "$work/t1" --threads 1 >/dev/null
[[ -s $work/t1/islands.csv && -s $work/t1/migrations.csv ]] || fail "no islands.csv or migrations.csv"
grep -q '"ranks": 1' "$work/t1/run.json" || fail "run.json does not record 1 rank"
"$hp" "${run[@]}" --out "$work/t2" --threads 2 >/dev/null
same_dir "$work/t1" "$work/t2"
for shape in "2 1" "2 2" "4 1"; do
  read -r ranks threads <<<"$shape"
  mpirun -np "$ranks" "$hpmpi" "${run[@]}" --out "$work/r$ranks-$threads" --threads "$threads" >"$work/out" ||
    fail "mpirun -np $ranks: $(cat "$work/out")"
  grep -q "4 islands on $ranks ranks x $threads threads" "$work/out" || fail "summary line: $(cat "$work/out")"
  grep -q "\"ranks\": $ranks" "$work/r$ranks-$threads/summary.json" || fail "summary.json does not record $ranks ranks"
  same_dir "$work/t1" "$work/r$ranks-$threads"
done

# 3. stopped, then resumed on other rank counts
for ranks in 2 4; do
  PYTHONPATH=$build/python "$python" - "$work/four.yaml" "$work/stopped$ranks" <<'PY'
import sys, warnings
import hardpoint
s = hardpoint.optimize(sys.argv[1], out=sys.argv[2], generations=10, threads=1,
                       progress=lambda row: row["generation"] < 5)
assert not s["complete"] and s["generations"] < 10, s
PY
  mpirun -np "$ranks" "$hpmpi" optimize --resume "$work/stopped$ranks" --quiet >"$work/out" ||
    fail "resume on $ranks ranks: $(cat "$work/out")"
  same_dir "$work/t1" "$work/stopped$ranks"
done

# 4. another study on rank 1
sed 's/^name: Parametric study run 1/name: Parametric study run 1 (edited)/' "$work/four.yaml" >"$work/other.yaml"
status=0
mpirun -np 1 "$hpmpi" optimize "$work/four.yaml" --out "$work/mixed" --quiet : \
  -np 1 "$hpmpi" optimize "$work/other.yaml" --out "$work/mixed" --quiet >"$work/out" 2>&1 || status=$?
((status == 1)) || fail "a rank with another study: status $status, expected 1: $(cat "$work/out")"
grep -q "MPI rank 1 does not run what rank 0 runs" "$work/out" || fail "the error does not name rank 1: $(cat "$work/out")"
[[ ! -e $work/mixed ]] || fail "a refused run wrote $work/mixed"
echo "islands: 1 island = no islands; 4 islands equal on 1-4 ranks x 1-2 threads, resumed too; another study refused"
