#!/bin/bash
# The hierarchical agent HIGH over LOW in each world, 30 episodes (seed 77): success and
# collision in %, and per skill weight its mean / std over all steps / % of steps within 1 %
# of a bound (from summary.json's "explanation").
# usage: HRLNAV_MAP_PATH=DIR/maps [KEEP=DIR] eval_hrl.sh HIGH LOW OUT.csv [episodes [worlds...]]
# KEEP=DIR keeps each world's evaluation folder (episodes, trajectories, explanations) in DIR/WORLD.
H=$1; L=$2; OUT=$3; N=${4:-30}; shift 4 2>/dev/null
WORLDS=${@:-training-slam-wide training-slam dev-floor3 dev-house dev-indoor}
HRLNAV=${HRLNAV:-build/apps/hrlnav/hrlnav}
echo "world,success,collision,weights mean/std/at_bound%" > $OUT
for W in $WORLDS; do
  J=$($HRLNAV eval --agent hrl:$H:$L --scenario $W --episodes $N --seed 77 --jobs 2 --json --quiet ${KEEP:+--out $KEEP/$W})
  python3 -c "
import json,sys; d=json.loads(sys.argv[1]); e=d.get('explanation',{})
w=' '.join('%s=%.3f/%.3f/%.0f'%(k[:5],v['mean'],v['std'],100*v.get('at_bound_share',-1)) for k,v in e.items())
print('$W,%.0f,%.0f,%s'%(100*d['success_rate']['value'],100*d['collision_rate']['value'],w))" "$J" >> $OUT
done
cat $OUT
