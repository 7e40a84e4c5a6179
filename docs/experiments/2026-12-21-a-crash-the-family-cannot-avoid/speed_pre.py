"""How fast does the goal-oriented skill want to go, by distance to the nearest return: the actor's
pre-tanh speed mean and log-std over whole episodes of training-slam-wide."""
import os, sys, numpy as np, torch
sys.path.insert(0, os.path.dirname(__file__))
import replica as R
torch.set_num_threads(1)
P = R.load(sys.argv[1]); SK = R.SKILLS['goal-oriented']
env = R.env(5)
rows = []
obs, _ = env.reset(seed=5)
for ep in range(int(sys.argv[2])):
    for t in range(1000):
        h = R.actor_output(P, obs, SK).numpy()
        rows.append((h[0], h[2], obs[:512].min(), obs[514]))
        obs, r, term, trunc, info = env.step(np.array(R.command(torch.from_numpy(h)), np.float32))
        if term or trunc: break
    obs, _ = env.reset()
a = np.array(rows)
for lo, hi in [(0, 1.0), (1.0, 1.5), (1.5, 3), (3, 99)]:
    s = a[(a[:, 2] >= lo) & (a[:, 2] < hi)]
    if len(s): print(f'nearest return {lo}-{hi} m: {len(s)} steps, speed pre-tanh mean median {np.median(s[:,0]):.2f} '
                     f'(10th pct {np.percentile(s[:,0],10):.2f}), |tanh| > 0.98: {np.mean(np.abs(np.tanh(s[:,0]))>0.98)*100:.0f} %, '
                     f'speed log-std median {np.median(s[:,1]):.2f}')
