"""What the critics of a phase-1 checkpoint think just before the goal-oriented skill crashes."""
import os, sys, numpy as np, torch
sys.path.insert(0, os.path.dirname(__file__))
import replica as R
torch.set_num_threads(1)
CK = sys.argv[1]; SKILL = sys.argv[2] if len(sys.argv) > 2 else 'goal-oriented'
EPISODES = int(sys.argv[3]) if len(sys.argv) > 3 else 30
P = R.load(CK); SK = R.SKILLS[SKILL]

CANDIDATES = {'policy': None, 'stop': (0.0, None), 'half': (0.25, None), 'slow-left': (0.1, .64),
              'slow-right': (0.1, -.64), 'full-left': (0.5, .64), 'full-right': (0.5, -.64)}

env = R.env(77, SKILL)
last = []  # per crash: (Q of the crashing command, Q of stopping, best alternative's name)
outcomes = {}
for ep in range(EPISODES):
    obs, info = env.reset(seed=77 + ep) if ep == 0 else env.reset()
    hist = []
    for t in range(1000):
        mean = R.actor_output(P, obs, SK)[:2]
        v, w = R.command(mean)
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
            qs = {n: R.q_min(P, o, SK, *((v, w) if c is None else (c[0], w if c[1] is None else c[1])))
                  for n, c in CANDIDATES.items()}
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
