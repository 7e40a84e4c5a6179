#!/bin/bash
# usage: eval_paper.sh HIGH LOW OUTDIR [episodes]  -> OUTDIR/<world>/ eval folders + OUTDIR/summary.csv
H=$1; L=$2; O=$3; N=${4:-30}
HRLNAV=${HRLNAV:-/work/main/build/apps/hrlnav/hrlnav}; export HRLNAV_MAP_PATH=${HRLNAV_MAP_PATH:-/work/shared/maps} OPENBLAS_CORETYPE=Haswell
mkdir -p $O; echo "world,success,collision,weights mean/std/at_bound%" > $O/summary.csv
for W in paper-corridor paper-building paper-mall; do
  $HRLNAV eval --agent hrl:$H:$L --scenario $W --episodes $N --seed 77 --jobs 2 --out $O/$W --quiet > /dev/null
  python3 -c "
import json,sys; d=json.load(open('$O/$W/summary.json')); e=d.get('explanation',{})
w=' '.join('%s=%.3f/%.3f/%.0f'%(k[:5],v['mean'],v['std'],100*v.get('at_bound_share',-1)) for k,v in e.items())
print('$W,%.0f,%.0f,%s'%(100*d['success_rate']['value'],100*d['collision_rate']['value'],w))" >> $O/summary.csv
done
cat $O/summary.csv
