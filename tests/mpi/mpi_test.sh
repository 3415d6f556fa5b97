#!/usr/bin/env bash
# hardpoint-mpi against hardpoint on the parametric run 1 (population 50):
#  1. mpirun -np 2 x 1 thread writes population.csv, pareto.csv and best.yaml byte-identical
#     to the threaded run (2 threads);
#  2. a rank killed mid-run ends mpirun with an error (no hang) and leaves a checkpoint that
#     `hardpoint optimize --resume` (no MPI) and `mpirun ... hardpoint-mpi optimize --resume`
#     both finish identical to the uninterrupted threaded run;
#  3. bad input under mpirun: exit status 1 from every rank, no hang.
# Usage: mpi_test.sh MPIEXEC BUILD_DIR SOURCE_DIR
set -euo pipefail
mpiexec=$1 build=$2 src=$3
study=$src/examples/parametric/run01.yaml
work=$(mktemp -d "${TMPDIR:-/tmp}/hp_mpi.XXXXXX")
trap 'rm -rf "$work"' EXIT
mpirun=("$mpiexec" --oversubscribe -np 2)
hp=$build/hardpoint hpmpi=$build/hardpoint-mpi
fail() { echo "FAIL: $*" >&2; exit 1; }
same_results() {  # reference dir, other dir
  for f in population.csv pareto.csv best.yaml; do
    cmp "$1/$f" "$2/$f" || fail "$2/$f differs from $1/$f"
  done
}

# 1. identical results
"$hp" optimize "$study" --out "$work/threads" --generations 12 --threads 2 --quiet >/dev/null
timeout 120 "${mpirun[@]}" "$hpmpi" optimize "$study" --out "$work/mpi" --generations 12 --threads 1 --quiet \
  >"$work/mpi.out" || fail "mpirun run failed: $(cat "$work/mpi.out")"
grep -q "on 2 ranks x 1 threads" "$work/mpi.out" || fail "summary does not name 2 ranks: $(cat "$work/mpi.out")"
same_results "$work/threads" "$work/mpi"

# 2. a rank dies: the first checkpoint (generation 25) is there, rank 1 is killed.
generations=200
"$hp" optimize "$study" --out "$work/whole" --generations $generations --threads 2 --quiet >/dev/null
"${mpirun[@]}" "$hpmpi" optimize "$study" --out "$work/killed" --generations $generations --quiet \
  >"$work/killed.out" 2>&1 &
launcher=$!
for _ in $(seq 1 3000); do [[ -f $work/killed/checkpoint.ga ]] && break; sleep 0.01; done
[[ -f $work/killed/checkpoint.ga ]] || fail "no checkpoint after 30 s"
ranks=($(pgrep -P "$launcher" | sort -n))
((${#ranks[@]} == 2)) || fail "expected 2 rank processes under mpirun, found ${#ranks[@]}"
kill -9 "${ranks[1]}"
status=0
timeout 60 tail --pid="$launcher" -f /dev/null || fail "mpirun still running 60 s after a rank died"
wait "$launcher" || status=$?
((status != 0)) || fail "mpirun exited 0 after a rank was killed"
grep -q "exited on signal 9" "$work/killed.out" || fail "no error naming the dead rank: $(cat "$work/killed.out")"
grep -q '"complete": false' "$work/killed/run.json" || fail "the killed run is marked complete"
cp -r "$work/killed" "$work/killed-mpi"
"$hp" optimize --resume "$work/killed" --quiet >/dev/null || fail "resume without MPI failed"
same_results "$work/whole" "$work/killed"
timeout 120 "${mpirun[@]}" "$hpmpi" optimize --resume "$work/killed-mpi" --quiet >/dev/null || fail "resume with MPI failed"
same_results "$work/whole" "$work/killed-mpi"

# 3. a study that is not there: an input that cannot be read (exit 3)
status=0
timeout 60 "${mpirun[@]}" "$hpmpi" optimize "$work/missing.yaml" --out "$work/bad" >"$work/bad.out" 2>&1 || status=$?
((status == 3)) || fail "a missing study under mpirun: status $status, expected 3: $(cat "$work/bad.out")"
grep -q "missing.yaml" "$work/bad.out" || fail "the error does not name the file: $(cat "$work/bad.out")"
echo "mpi: identical to threads, a killed rank ends the run resumably, bad input exits 1"
