#!/bin/bash
# The paper's four fixed skills (PAPER.md §6) of a skill family in each world, 30 episodes
# (seed 77): success, collision and timeout in %.
# usage: HRLNAV_MAP_PATH=DIR/maps eval_skills.sh FAMILY.pt OUT.csv [episodes [worlds...]]
F=$1; OUT=$2; N=${3:-30}; shift 3 2>/dev/null
WORLDS=${@:-training training-slam-wide dev-floor3 dev-house dev-indoor}
HRLNAV=${HRLNAV:-build/apps/hrlnav/hrlnav}
echo "world,skill,success,collision,timeout" > "$OUT"
for W in $WORLDS; do
  for S in goal-oriented socially-aware safe mild; do
    J=$($HRLNAV eval --agent "skill:$F:$S" --scenario "$W" --episodes "$N" --seed 77 --jobs 2 --json --quiet) || exit 1
    python3 -c "
import json,sys; d=json.loads(sys.argv[1]); s=d['success_rate']['value']; c=d['collision_rate']['value']
print('$W,$S,%.0f,%.0f,%.0f'%(100*s,100*c,100*(1-s-c)))" "$J" >> "$OUT"
  done
done
cat "$OUT"
