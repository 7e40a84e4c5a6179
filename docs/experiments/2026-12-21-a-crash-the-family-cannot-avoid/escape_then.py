"""After an escape, does the goal-oriented skill get through? Each crash episode is replayed to k steps
before the crash, driven out of it (slowly, or stopping and turning towards the goal), then handed
back to the policy for the rest of 400 steps."""
import os, sys, math, numpy as np, torch
sys.path.insert(0, 'build/python')  # run from the repository root
import hrlnav
torch.set_num_threads(1)
CK = sys.argv[1]; EPISODES = int(sys.argv[2])
P = {n: p.detach().float() for n, p in torch.jit.load(CK).named_parameters()}
SK = [0, .2, .1, 0, 0]
def actor(obs):
    x = torch.tensor(np.minimum(obs[:512], 6.0) / 6.0 - .5, dtype=torch.float32)[None, None]
    x = torch.relu(torch.nn.functional.conv1d(x, P['actor.m0_conv1_w'], P['actor.m0_conv1_b'], stride=2, padding=1))
    x = torch.relu(torch.nn.functional.conv1d(x, P['actor.m0_conv2_w'], P['actor.m0_conv2_b'], stride=2, padding=1))
    e = torch.relu(x.reshape(1, -1) @ P['actor.m0_enc_w'] + P['actor.m0_enc_b'])
    v, w, d, a = obs[512:516]
    f = torch.tensor([[min(d, 20) / 20 - .5, a, np.clip(v / .5, 0, 1) - .5, np.clip((w + .64) / 1.28, 0, 1) - .5]
                      + [x / .2 - .5 for x in SK]], dtype=torch.float32)
    h = torch.relu(torch.cat([e, f], 1) @ P['actor.m0_hid_w'] + P['actor.m0_hid_b']) @ P['actor.m0_out_w'] + P['actor.m0_out_b']
    m = torch.tanh(h[0, :2]).numpy()
    return float((m[0] + 1) / 2 * .5), float(m[1] * .64)
def env_at(ep):
    env = hrlnav.NavEnv(scenario='training-slam-wide', seed=77, skill='goal-oriented', map_path=[os.environ.get('HRLNAV_MAP_PATH', '.')])
    obs, _ = env.reset(seed=77)
    for _ in range(ep): obs, _ = env.reset()
    return env, obs
def run(ep, prefix, driver, horizon):
    env, obs = env_at(ep)
    for cmd in prefix:
        obs, r, term, trunc, info = env.step(np.array(cmd, np.float32))
        if term or trunc: return 'ended early'
    for t in range(horizon):
        obs, r, term, trunc, info = env.step(np.array(driver(obs, t), np.float32))
        if info.get('crash'): return 'crash'
        if info.get('success'): return 'arrive'
        if term or trunc: return 'end'
    return 'ok'
def policy_capped(cap): return lambda obs, t: (min(actor(obs)[0], cap), actor(obs)[1])
def then_policy(first, steps):
    return lambda obs, t: first(obs, t) if t < steps else actor(obs)
DRIVERS = {'policy': lambda o, t: actor(o), 'policy, v <= 0.25': policy_capped(.25), 'policy, v <= 0.1': policy_capped(.1),
           'stop': lambda o, t: (0.0, 0.0), 'turn in place left': lambda o, t: (0.0, .64), 'turn in place right': lambda o, t: (0.0, -.64)}
from collections import Counter
def toward_goal(obs, t):
    a = obs[515]
    if t < 5: return (0.0, 0.0)
    if abs(a) > 0.5: return (0.0, .64 if a > 0 else -.64)
    return actor(obs)
summary = {k: Counter() for k in (6, 10, 15)}
for ep in range(EPISODES):
    env, obs = env_at(ep); cmds = []
    for t in range(1000):
        c = actor(obs); cmds.append(c)
        obs, r, term, trunc, info = env.step(np.array(c, np.float32))
        if term or trunc: break
    if not info.get('crash'): continue
    line = [f'episode {ep} crash at step {len(cmds)}:']
    for k in summary:
        if len(cmds) <= k: continue
        slow = then_policy(policy_capped(.1), k + 5)
        res = {'slow': run(ep, cmds[:-k], slow, 400), 'turn': run(ep, cmds[:-k], toward_goal, 400)}
        summary[k]['crashes'] += 1
        for n, x in res.items(): summary[k][n + ' ' + x] += 1
        line.append(f'k={k}: ' + ','.join(f'{n}={x}' for n, x in res.items()))
    print(' '.join(line), flush=True)
for k, c in summary.items():
    print(f'{k:2d} steps before, then 400 steps: ' + ', '.join(f'{n} {v}' for n, v in sorted(c.items())))
