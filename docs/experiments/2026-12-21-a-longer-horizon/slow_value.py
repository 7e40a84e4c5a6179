"""Does slowing near a wall put crashes off in a run's own data? For steps sampled from a saved
replay buffer, by the nearest return and the commanded speed, the share that crash within 1, 5, 10
and 30 steps along their episode (steps whose episode runs off the buffer's data are left out).

    /usr/bin/python3 slow_value.py runs/low_slam_wide/checkpoint/000126
"""
import sys, numpy as np
raw = np.memmap(sys.argv[1] + '/replay.bin', dtype=np.uint8, mode='r')
version, L, D, A, G, R, S = [int(x) for x in np.frombuffer(raw[8:64], dtype=np.int64)]
off = 64 + S * 32
def take(n, dtype):
    global off
    size = n * np.dtype(dtype).itemsize; arr = np.frombuffer(raw[off:off + size], dtype=dtype); off += size; return arr
rows = R * S
sig = take(rows * L, np.float16).reshape(rows, L); feat = take(rows * D, np.float32).reshape(rows, D)
ach = take(rows * G, np.float32).reshape(rows, G); act = take(rows * A, np.float32).reshape(rows, A)
rew = take(rows, np.float32); term = take(rows, np.uint8); has = take(rows, np.uint8); last = take(rows, np.int64)
nxt_all = (np.arange(rows) // R) * R + (np.arange(rows) % R + 1) % R
crash_row = (term == 1) & (ach[nxt_all, 3] >= 0.5) & (has == 1)
idx = np.nonzero(has)[0]
rng = np.random.default_rng(0); idx = rng.choice(idx, size=min(len(idx), 300000), replace=False)
minr = (sig[idx].astype(np.float32).min(axis=1) + 0.5) * 6
v = (act[idx, 0] + 1) / 2 * 0.5
skill = (feat[idx, 4:9] + 0.5) * 0.2  # crash, progress, forward, rotation, discomfort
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
