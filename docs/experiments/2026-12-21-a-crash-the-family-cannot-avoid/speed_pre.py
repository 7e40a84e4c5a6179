import os, sys, numpy as np, torch
sys.path.insert(0, 'build/python')
import hrlnav
torch.set_num_threads(1)
P = {n: p.detach().float() for n, p in torch.jit.load(sys.argv[1]).named_parameters()}
SK = [0, .2, .1, 0, 0]
def pre(obs):
    x = torch.tensor(np.minimum(obs[:512], 6.0) / 6.0 - .5, dtype=torch.float32)[None, None]
    x = torch.relu(torch.nn.functional.conv1d(x, P['actor.m0_conv1_w'], P['actor.m0_conv1_b'], stride=2, padding=1))
    x = torch.relu(torch.nn.functional.conv1d(x, P['actor.m0_conv2_w'], P['actor.m0_conv2_b'], stride=2, padding=1))
    e = torch.relu(x.reshape(1, -1) @ P['actor.m0_enc_w'] + P['actor.m0_enc_b'])
    v, w, d, a = obs[512:516]
    f = torch.tensor([[min(d, 20) / 20 - .5, a, np.clip(v / .5, 0, 1) - .5, np.clip((w + .64) / 1.28, 0, 1) - .5]
                      + [x / .2 - .5 for x in SK]], dtype=torch.float32)
    h = torch.relu(torch.cat([e, f], 1) @ P['actor.m0_hid_w'] + P['actor.m0_hid_b']) @ P['actor.m0_out_w'] + P['actor.m0_out_b']
    return h[0].detach().numpy()
env = hrlnav.NavEnv(scenario='training-slam-wide', seed=5, skill='goal-oriented')
rows = []
obs, _ = env.reset(seed=5)
for ep in range(int(sys.argv[2])):
    for t in range(1000):
        h = pre(obs); m = np.tanh(h[:2])
        rows.append((h[0], h[2], obs[:512].min(), obs[514]))
        obs, r, term, trunc, info = env.step(np.array([(m[0] + 1) / 4, m[1] * .64], np.float32))
        if term or trunc: break
    obs, _ = env.reset()
a = np.array(rows)
for lo, hi in [(0, 1.0), (1.0, 1.5), (1.5, 3), (3, 99)]:
    s = a[(a[:, 2] >= lo) & (a[:, 2] < hi)]
    if len(s): print(f'nearest return {lo}-{hi} m: {len(s)} steps, speed pre-tanh mean median {np.median(s[:,0]):.2f} '
                     f'(10th pct {np.percentile(s[:,0],10):.2f}), |tanh| > 0.98: {np.mean(np.abs(np.tanh(s[:,0]))>0.98)*100:.0f} %, '
                     f'speed log-std median {np.median(s[:,1]):.2f}')
