#!/usr/bin/env bash
# MPI evaluation over 2 local ranks: its files equal a single process's byte for byte
# (summary.json apart from its wall time), and a rank killed mid-run fails the run
# with nothing written. Usage: mpi_eval.sh HRLNAV MPIEXEC WORKDIR
set -euo pipefail
hrlnav=$1 mpiexec=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
# Root in containers and CI: OpenMPI refuses it unless told.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
args=(eval --scenario mall --agent dwa --episodes 5 --seed 11 --quiet)
"$hrlnav" "${args[@]}" --jobs 2 --out "$work/single" > /dev/null
"$mpiexec" -n 2 --oversubscribe "$hrlnav" "${args[@]}" --jobs 1 --out "$work/mpi" > "$work/mpi.log"
for f in episodes.csv trajectories.csv; do
  cmp "$work/single/$f" "$work/mpi/$f" || { echo "FAIL: $f differs"; exit 1; }
done
strip_wall() { grep -v '"wall_time_s"' "$1"; }
diff <(strip_wall "$work/single/summary.json") <(strip_wall "$work/mpi/summary.json") ||
  { echo "FAIL: summary.json differs"; exit 1; }
grep -q "5 episodes" "$work/mpi.log" || { echo "FAIL: rank 0 did not report"; cat "$work/mpi.log"; exit 1; }
[ "$(grep -c "episodes in" "$work/mpi.log")" = 1 ] || { echo "FAIL: more than one rank reported"; exit 1; }
# Rank 1 dies while the episodes run: the run fails and writes nothing.
if "$mpiexec" -n 2 --oversubscribe bash -c \
  'if [ "$OMPI_COMM_WORLD_RANK" = 1 ]; then (sleep 1; kill -9 $$) & fi; exec "$0" "$@"' \
  "$hrlnav" eval --scenario mall --agent dwa --episodes 40 --seed 11 --quiet --jobs 1 --out "$work/killed" \
  > "$work/killed.log" 2>&1; then
  echo "FAIL: a run with a killed rank succeeded"; exit 1
fi
[ ! -e "$work/killed/summary.json" ] || { echo "FAIL: a killed run wrote a summary"; exit 1; }
echo "mpi evaluation: identical to one process; a killed rank fails the run, nothing written"
