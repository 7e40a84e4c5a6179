"""Monte Carlo returns of a run's own steps 0.9-1.2 m from the nearest return, by commanded speed,
under gamma 0.99 and 0.995 (the arrival credit recomputed for each), over the steps whose episode
ended within the buffer's data.

    /usr/bin/python3 slow_return.py runs/low_slam_wide/checkpoint/000126
"""
import os, sys, numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '2026-12-21-a-crash-the-family-cannot-avoid'))
import replay_file  # noqa: E402
buf = replay_file.read(sys.argv[1])
sig, feat, ach, act, R = buf.sig, buf.feat, buf.ach, buf.act, buf.R
rew, term, has = np.array(buf.rew), np.array(buf.term), np.array(buf.has)
rows = len(has)
nxt_all = (np.arange(rows) // R) * R + (np.arange(rows) % R + 1) % R
arrive = (term == 1) & (ach[nxt_all, 3] < 0.5) & (has == 1)
w_fwd_all = (feat[:, 6] + 0.5) * 0.2
idx = np.nonzero(has)[0]
rng = np.random.default_rng(0); idx = rng.choice(idx, size=min(len(idx), 300000), replace=False)
minr = (sig[idx].astype(np.float32).min(axis=1) + 0.5) * 6
v = (act[idx, 0] + 1) / 2 * 0.5
w = (feat[idx, 4:9] + 0.5) * 0.2
near = (minr >= 0.9) & (minr < 1.2)
idx, minr, v, w = idx[near], minr[near], v[near], w[near]
out = {}
for gamma in (0.99, 0.995):
    extra_credit = 15 * w_fwd_all * 0.5 * (1 / (1 - gamma) - 1 / (1 - 0.99))  # arrival credit follows gamma
    g = np.zeros(len(idx)); disc = np.ones(len(idx)); cur = idx.copy(); alive = np.ones(len(idx), bool)
    ended = np.zeros(len(idx), bool)
    for k in range(1000):
        r = rew[cur] + np.where(arrive[cur], extra_credit[cur], 0.0)
        g += np.where(alive, disc * r, 0.0)
        ended |= alive & (term[cur] == 1)
        alive &= term[cur] == 0
        nx = nxt_all[cur]
        alive &= has[nx] == 1
        cur = np.where(alive, nx, cur)
        disc *= gamma
        if not alive.any(): break
    out[gamma] = (g, ended)
for name, m0 in (("all skills", np.ones(len(idx), bool)), ("forward >= 0.1, crash < 0.05", (w[:, 2] >= 0.1) & (w[:, 0] < 0.05))):
    print(f"{name}, nearest return 0.9-1.2 m: mean discounted return (episodes that ended in the data)")
    for vlo, vhi in ((0, 0.1), (0.1, 0.25), (0.25, 0.4), (0.4, 0.51)):
        m = m0 & (v >= vlo) & (v < vhi)
        cells = []
        for gamma in (0.99, 0.995):
            g, ended = out[gamma]; mm = m & ended
            cells.append(f"gamma {gamma}: {g[mm].mean():7.1f} ({mm.sum()} steps)")
        print(f"  v {vlo:.2f}-{vhi:.2f}: " + "; ".join(cells))
