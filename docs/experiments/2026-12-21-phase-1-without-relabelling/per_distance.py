"""Crashes per 100 m driven and arrivals per 100 m, per ten epochs, from a saved phase-1 buffer whose
rows carry the achieved pose (any run with her_ratio set). 625 transitions a stream make one epoch
(5000 steps over 8 environments). Run from the repository root with Debian's python3-numpy:
    /usr/bin/python3 docs/experiments/2026-12-21-phase-1-without-relabelling/per_distance.py runs/RUN/checkpoint/NNNNNN
"""
import sys, numpy as np
sys.path.insert(0, 'docs/experiments/2026-12-21-a-crash-the-family-cannot-avoid')
import replay_file
b = replay_file.read(sys.argv[1]); R, S = b.R, b.S
per_epoch = 625
out = {}
for s in range(S):
    rows = np.arange(s * R, s * R + R)
    has = b.has[rows].astype(bool)
    rows = rows[has]
    if len(rows) == 0: continue
    epoch = np.arange(len(rows)) // per_epoch          # transitions in time order
    step = np.linalg.norm(b.ach[rows + 1, :2] - b.ach[rows, :2], axis=1)
    term = b.term[rows].astype(bool)
    arrive = term & (b.ach[rows + 1, 3] < 0.5)
    crash = term & ~arrive
    for e in np.unique(epoch // 10):
        m = epoch // 10 == e
        d, c, a, n = out.get(e, (0, 0, 0, 0))
        out[e] = (d + step[m].sum(), c + crash[m].sum(), a + arrive[m].sum(), n + m.sum())
for e in sorted(out):
    d, c, a, n = out[e]
    print('epochs %3d-%3d: %6.0f m driven, %.3f m/step, crashes per 100 m %.2f, arrivals per 100 m %.2f' % (10*e+1, 10*e+10, d, d/n, 100*c/d, 100*a/d))
