"""A phase-2 run's own steps: the discounted return that followed each step (reward -1 a step,
-1 - crash cost at a crash, discount GAMMA, default 0.99), by the skill chosen and the goal distance,
over the steps of the second half of the run whose episode ended within the buffer's data.

    /usr/bin/python3 skill_returns.py runs/high_slam_wide_full/checkpoint/000081 [GAMMA]
"""
import os, sys, numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', '2026-12-21-a-crash-the-family-cannot-avoid'))
import replay_file  # noqa: E402
buf = replay_file.read(sys.argv[1])
gamma = float(sys.argv[2]) if len(sys.argv) > 2 else 0.99
R, S = buf.R, buf.S
rew, term, has = np.array(buf.rew), np.array(buf.term), np.array(buf.has)
written = buf.streams[:, 1]
rows = len(has)
nxt = (np.arange(rows) // R) * R + (np.arange(rows) % R + 1) % R
pos = np.arange(rows) % R
late = pos >= (np.minimum(written, R)[np.arange(rows) // R] // 2)  # each stream's second half
idx = np.nonzero((has == 1) & late)[0]
crash = rew < -1.5
g = np.zeros(len(idx)); disc = np.ones(len(idx)); cur = idx.copy(); alive = np.ones(len(idx), bool)
ended = np.zeros(len(idx), bool); crashed = np.zeros(len(idx), bool); steps = np.zeros(len(idx))
for k in range(3000):
    g += np.where(alive, disc * rew[cur], 0.0)
    crashed |= alive & crash[cur]
    steps += alive
    ended |= alive & (term[cur] == 1)
    alive &= term[cur] == 0
    nx = nxt[cur]
    alive &= has[nx] == 1
    cur = np.where(alive, nx, cur)
    disc *= gamma
    if not alive.any():
        break
w = (np.clip(buf.act[idx], -1, 1) + 1) / 2 * 0.2  # crash, progress, forward, rotation, discomfort
dist = (buf.feat[idx, 0] + 0.5) * 20
minr = (buf.sig[idx].astype(np.float32).min(axis=1) + 0.5) * 6
m_end = ended
print(f"{m_end.sum()} steps of the second half whose episode ended in the data; "
      f"{crashed[m_end].mean():.2f} of them in episodes that crashed")
for dname, dm in (("goal < 5 m", dist < 5), ("goal 5-12 m", (dist >= 5) & (dist < 12)), ("goal >= 12 m", dist >= 12)):
    for cname, cm in (("nearest return < 1.2 m", minr < 1.2), ("nearest return >= 1.2 m", minr >= 1.2)):
        print(f"{dname}, {cname}:")
        for lo, hi in ((0, 0.05), (0.05, 0.1), (0.1, 0.15), (0.15, 0.201)):
            m = m_end & dm & cm & (w[:, 2] >= lo) & (w[:, 2] < hi)
            if m.sum() < 50:
                continue
            print(f"  forward weight {lo:.2f}-{hi:.2f}: return {g[m].mean():7.1f}, episode crashed {crashed[m].mean():.2f}, "
                  f"steps to its end {np.median(steps[m]):5.0f} ({m.sum()} steps)")
