"""(scan, command, crashed) from random driving in the SLAM-like training worlds."""
import os, sys, numpy as np
sys.path.insert(0, 'build/python')  # run from the repository root
import hrlnav
N = int(sys.argv[1]); out = sys.argv[2]
rng = np.random.default_rng(5)
env = hrlnav.NavEnv(scenario='training-slam-wide', seed=int(sys.argv[3]), skill='goal-oriented', map_path=[os.environ.get('HRLNAV_MAP_PATH', '.')])
scans = np.zeros((N, 512), np.float32); acts = np.zeros((N, 2), np.float32); vel = np.zeros((N, 2), np.float32)
crash = np.zeros(N, np.uint8)
obs, _ = env.reset(); a = np.array([0.3, 0.0], np.float32); hold = 0
for i in range(N):
    if hold == 0:
        a = np.array([rng.uniform(0, .5) if rng.random() > .2 else .5, rng.uniform(-.64, .64)], np.float32); hold = rng.integers(1, 8)
    hold -= 1
    scans[i] = obs[:512]; vel[i] = obs[512:514]; acts[i] = a
    obs, r, term, trunc, info = env.step(a)
    crash[i] = bool(info.get('crash'))
    if term or trunc:
        obs, _ = env.reset()
np.savez_compressed(out, scans=scans, acts=acts, vel=vel, crash=crash)
print(out, N, 'crash share', crash.mean())
