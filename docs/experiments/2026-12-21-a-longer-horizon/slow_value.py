"""Does slowing near a wall put crashes off in a run's own data? For steps sampled from a saved
replay buffer, by the nearest return and the commanded speed, the share that crash within 1, 5, 10
and 30 steps along their episode (steps whose episode runs off the buffer's data are left out).

    /usr/bin/python3 slow_value.py runs/low_slam_wide/checkpoint/000126
"""
import os, sys, numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '2026-12-21-a-crash-the-family-cannot-avoid'))
import replay_file  # noqa: E402
buf = replay_file.read(sys.argv[1])
sig, ach, act, term, has, R = buf.sig, buf.ach, buf.act, buf.term, buf.has, buf.R
rows = len(has)
nxt_all = (np.arange(rows) // R) * R + (np.arange(rows) % R + 1) % R
crash_row = (term == 1) & (ach[nxt_all, 3] >= 0.5) & (has == 1)
idx = np.nonzero(has)[0]
rng = np.random.default_rng(0); idx = rng.choice(idx, size=min(len(idx), 300000), replace=False)
minr = (sig[idx].astype(np.float32).min(axis=1) + 0.5) * 6
v = (act[idx, 0] + 1) / 2 * 0.5
K = 30
cur = idx.copy(); alive = np.ones(len(idx), bool); known = np.ones(len(idx), bool)
crashed_by = np.full(len(idx), 10**9)
for k in range(K):
    c = alive & crash_row[cur]
    crashed_by[c] = k
    alive &= ~(term[cur] == 1)
    nx = nxt_all[cur]
    known &= ~(alive & (has[nx] == 0))  # ran off the stream's data: unknown
    alive &= has[nx] == 1
    cur = np.where(alive, nx, cur)
for lo, hi in ((0.7, 0.9), (0.9, 1.2)):
    print(f"nearest return {lo}-{hi} m")
    for vlo, vhi in ((0, 0.1), (0.1, 0.25), (0.25, 0.4), (0.4, 0.51)):
        m = (minr >= lo) & (minr < hi) & (v >= vlo) & (v < vhi) & known
        if m.sum() < 30: continue
        print(f"  v {vlo:.2f}-{vhi:.2f}: {m.sum():6d} steps; crash within 1/5/10/30 steps: " +
              " ".join(f"{np.mean(crashed_by[m] < k)*100:5.1f}" for k in (1, 5, 10, 30)) + " %")
