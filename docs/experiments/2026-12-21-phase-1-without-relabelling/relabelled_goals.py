"""What phase-1 relabelling ("future" strategy, as ReplayBuffer::sample draws it) makes of a saved
replay buffer: 300,000 transitions drawn at random, each given a goal drawn uniformly from the poses
its episode reached later; the share that become arrivals (next pose within 0.5 m of the new goal, the
step not a crash), where those goals come from, and how close to the map they lie (nearest scan return
at the goal pose). Run from the repository root with Debian's python3-numpy:
    /usr/bin/python3 docs/experiments/2026-12-21-phase-1-without-relabelling/relabelled_goals.py runs/RUN/checkpoint/NNNNNN
"""
import sys, numpy as np
sys.path.insert(0, 'docs/experiments/2026-12-21-a-crash-the-family-cannot-avoid')
import replay_file
b = replay_file.read(sys.argv[1])
R = b.R
rng = np.random.default_rng(0)
has = np.flatnonzero(b.has)
idx = rng.choice(has, 300000, replace=False)
stream, absol = idx // R, idx % R   # no wrap: capacity not reached
assert (b.streams[:, 1] < R).all(), b.streams
last = b.last[idx]
ok = last > absol
idx, stream, absol, last = idx[ok], stream[ok], absol[ok], last[ok]
fut = rng.integers(absol + 1, last + 1)
goal_row = stream * R + fut
nxt = idx + 1
pos_next = b.ach[nxt, :2].astype(np.float64)
goal = b.ach[goal_row, :2].astype(np.float64)
d = np.linalg.norm(pos_next - goal, axis=1)
# the episode's outcome: its last row's goal distance (arrival) or terminal crash
end_row = stream * R + last
end_terminal = b.term[end_row - 1].astype(bool)
end_arrived = b.ach[end_row, 3] < 0.5
crashed_ep = end_terminal & ~end_arrived
step_crash = b.term[idx].astype(bool) & (b.ach[nxt, 3] >= 0.5)
arrive = (d < 0.5) & ~step_crash
clear = (b.sig[goal_row].astype(np.float32).min(axis=1) + 0.5) * 6.0   # nearest return at the goal pose, m
steps_to_end = last - fut
print('sampled transitions', len(idx), 'crash episodes share', crashed_ep.mean())
print('relabelled arrivals', arrive.sum(), 'share', arrive.mean())
for name, m in [('goal in a crashed episode', crashed_ep), ('goal within 10 steps of a crash', crashed_ep & (steps_to_end <= 10)),
                ('goal clearance < 0.5 m', clear < 0.5), ('goal clearance < 0.75 m', clear < 0.75), ('goal clearance < 1.0 m', clear < 1.0)]:
    print('%-34s of arrivals %.3f   of all relabels %.3f' % (name, (arrive & m).sum() / arrive.sum(), m.mean()))
print('speed at relabelled arrivals: median action[0]', np.median(b.act[idx[arrive], 0]))
print('clearance quantiles at relabelled goals', np.quantile(clear, [0.05, 0.25, 0.5]))
print('clearance quantiles at all poses', np.quantile((b.sig[idx].astype(np.float32).min(axis=1) + 0.5) * 6, [0.05, 0.25, 0.5]))
