#!/usr/bin/env bash
# Training over 2 local MPI ranks: a rank killed mid-run ends the run with an error and
# leaves its last checkpoint intact, and a resume on as many ranks finishes the run.
# Usage: mpi_train.sh HRLNAV MPIEXEC WORKDIR CONFIG
set -euo pipefail
hrlnav=$1 mpiexec=$2 work=$3 config=$4
rm -rf "$work" && mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=$work/run
args=(train low --config "$config" --out "$out" --seed 2 --threads 1)
# Rank 1 is killed as soon as the run has a checkpoint.
if "$mpiexec" -n 2 --oversubscribe bash -c \
  'if [ "$OMPI_COMM_WORLD_RANK" = 1 ]; then
     (while [ ! -e "$0" ]; do sleep 0.05; done; sleep 0.3; kill -9 $$) &
   fi
   shift; exec "$@"' \
  "$out/checkpoint/CURRENT" _ "$hrlnav" "${args[@]}" > "$work/killed.log" 2>&1; then
  echo "FAIL: a run with a killed rank succeeded"; cat "$work/killed.log"; exit 1
fi
grep -qi "rank 1\|killed\|signal 9" "$work/killed.log" || { echo "FAIL: no word of the killed rank"; cat "$work/killed.log"; exit 1; }
[ -e "$out/checkpoint/CURRENT" ] || { echo "FAIL: no checkpoint"; exit 1; }
# A single process may not resume it (the buffer holds both ranks' streams)...
if "$hrlnav" "${args[@]}" --resume > "$work/alone.log" 2>&1; then
  echo "FAIL: one process resumed a two-rank run"; exit 1
fi
grep -q "state.ranks" "$work/alone.log" || { echo "FAIL: unclear refusal"; cat "$work/alone.log"; exit 1; }
# ...two ranks do, from the intact checkpoint, to the end.
"$mpiexec" -n 2 --oversubscribe "$hrlnav" "${args[@]}" --resume > "$work/resumed.log" 2>&1 ||
  { echo "FAIL: the resume failed"; cat "$work/resumed.log"; exit 1; }
grep -q "done after 40 epochs" "$work/resumed.log" || { echo "FAIL: the resume did not finish"; cat "$work/resumed.log"; exit 1; }
[ "$(grep -c "done after" "$work/resumed.log")" = 1 ] || { echo "FAIL: more than one rank reported"; exit 1; }
echo "mpi training: a killed rank ends the run, its checkpoint resumes on 2 ranks to the end"
