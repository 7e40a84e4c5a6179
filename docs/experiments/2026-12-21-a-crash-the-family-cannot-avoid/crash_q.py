"""What the critics of a phase-1 checkpoint think just before the goal-oriented skill crashes."""
import os, sys, math, numpy as np, torch
sys.path.insert(0, 'build/python')  # run from the repository root
import hrlnav
torch.set_num_threads(1)
CK = sys.argv[1]; SKILL = sys.argv[2] if len(sys.argv) > 2 else 'goal-oriented'
EPISODES = int(sys.argv[3]) if len(sys.argv) > 3 else 30
st = torch.jit.load(CK)
P = {n: p.detach().float() for n, p in st.named_parameters()}
SK = {'goal-oriented': [0, .2, .1, 0, 0], 'safe': [.2, 0, 0, .1, .1], 'mild': [.1, .1, .1, .2, 0],
      'socially-aware': [.1, 0, 0, .1, .2]}[SKILL]

def enc(pre, scan):
    x = scan.view(scan.shape[0], 1, -1)
    x = torch.relu(torch.nn.functional.conv1d(x, P[pre + 'conv1_w'], P[pre + 'conv1_b'], stride=2, padding=1))
    x = torch.relu(torch.nn.functional.conv1d(x, P[pre + 'conv2_w'], P[pre + 'conv2_b'], stride=2, padding=1))
    return torch.relu(x.reshape(x.shape[0], -1) @ P[pre + 'enc_w'] + P[pre + 'enc_b'])

def head(pre, e, extra):
    h = torch.relu(torch.cat([e, extra], 1) @ P[pre + 'hid_w'] + P[pre + 'hid_b'])
    return h @ P[pre + 'out_w'] + P[pre + 'out_b']

def features(obs):
    v, w, d, a = obs[512:516]
    f = [min(d, 20) / 20 - .5, a, np.clip(v / .5, 0, 1) - .5, np.clip((w + .64) / 1.28, 0, 1) - .5]
    f += [x / .2 - .5 for x in SK]
    return torch.tensor([f], dtype=torch.float32)

def scan_in(obs):
    return torch.tensor(np.minimum(obs[:512], 6.0) / 6.0 - .5, dtype=torch.float32)[None]

def actor(obs):
    out = head('actor.m0_', enc('actor.m0_', scan_in(obs)), features(obs))
    return out[0, :2]

CANDIDATES = {'policy': None, 'stop': (0.0, None), 'half': (0.25, None), 'slow-left': (0.1, .64),
              'slow-right': (0.1, -.64), 'full-left': (0.5, .64), 'full-right': (0.5, -.64)}

def q_of(obs, v, w):
    a = torch.tensor([[2 * v / .5 - 1, w / .64]], dtype=torch.float32)
    f = torch.cat([features(obs), a], 1)
    s = scan_in(obs)
    return min(head(f'critic.m{k}_', enc(f'critic.m{k}_', s), f).item() for k in range(2))

env = hrlnav.NavEnv(scenario='training-slam-wide', seed=77, skill=SKILL, map_path=[os.environ.get('HRLNAV_MAP_PATH', '.')])
last = []  # per crash: (Q of the crashing command, Q of stopping, best alternative's name)
outcomes = {}
for ep in range(EPISODES):
    obs, info = env.reset(seed=77 + ep) if ep == 0 else env.reset()
    hist = []
    for t in range(1000):
        with torch.no_grad():
            mean = actor(obs)
        a = torch.tanh(mean).numpy()
        v, w = (a[0] + 1) / 2 * .5, a[1] * .64
        hist.append((obs.copy(), v, w, mean.numpy().copy()))
        obs, r, term, trunc, info = env.step(np.array([v, w], dtype=np.float32))
        if term or trunc:
            break
    out = 'success' if info.get('success') else ('crash' if info.get('crash') else 'timeout')
    outcomes[out] = outcomes.get(out, 0) + 1
    if out == 'crash':
        print(f'episode {ep}: crash at step {t}')
        for k in range(max(0, len(hist) - 8), len(hist)):
            o, v, w, m = hist[k]
            with torch.no_grad():
                qs = {n: q_of(o, *((v, w) if c is None else (c[0], w if c[1] is None else c[1]))) for n, c in CANDIDATES.items()}
            best = max(qs, key=qs.get)
            if k == len(hist) - 1:
                last.append((qs['policy'], qs['stop'], best))
            print(f'  t-{len(hist)-k:2d} v {v:.2f} w {w:+.2f} pre-tanh ({m[0]:+.2f},{m[1]:+.2f}) min scan {o[:512].min():.2f} '
                  + ' '.join(f'{n} {q:6.1f}' for n, q in qs.items()) + f'  best {best}')
print(outcomes)
if last:
    q = np.array([x[0] for x in last]); stop = np.array([x[1] for x in last])
    print(f'{len(last)} crashes; the step before: Q of the crashing command median {np.median(q):.1f} '
          f'(range {q.min():.1f} to {q.max():.1f}); rated above stopping in {(q > stop).sum()}; '
          f'best of the seven candidates: ' + ', '.join(f'{n} {sum(1 for x in last if x[2] == n)}' for n in CANDIDATES))
