"""Could the goal-oriented skill have escaped its crashes? Each crash episode is replayed to k steps
before the crash, then driven on another way: is there still a crash within the next k + 20 steps?"""
import os, sys
from collections import Counter
import torch
sys.path.insert(0, os.path.dirname(__file__))
import replica as R
torch.set_num_threads(1)
P = R.load(sys.argv[1]); EPISODES = int(sys.argv[2]); SK = R.SKILLS['goal-oriented']
actor = lambda obs: R.command(R.actor_output(P, obs, SK))
def policy_capped(cap): return lambda obs, t: (min(actor(obs)[0], cap), actor(obs)[1])
DRIVERS = {'policy': lambda o, t: actor(o), 'policy, v <= 0.25': policy_capped(.25), 'policy, v <= 0.1': policy_capped(.1),
           'stop': lambda o, t: (0.0, 0.0), 'turn in place left': lambda o, t: (0.0, .64), 'turn in place right': lambda o, t: (0.0, -.64)}
summary = {k: Counter() for k in (3, 6, 10, 15)}
for ep in range(EPISODES):
    cmds, info = R.drive(P, ep)
    if not info.get('crash'): continue
    line = [f'episode {ep} crash at step {len(cmds)}:']
    for k in summary:
        if len(cmds) <= k: continue
        res = {n: R.replay_then(ep, cmds[:-k], d, k + 20) for n, d in DRIVERS.items()}
        escaped = [n for n, x in res.items() if x != 'crash']
        summary[k]['crashes'] += 1
        for n in escaped: summary[k][n] += 1
        summary[k]['any'] += bool(escaped)
        line.append(f'k={k}: ' + ','.join(f'{n}={x}' for n, x in res.items()))
    print(' '.join(line), flush=True)
for k, c in summary.items():
    print(f'{k:2d} steps before: of {c["crashes"]} crashes, avoided for the next {k}+20 steps by: ' +
          ', '.join(f'{n} {c[n]}' for n in DRIVERS) + f'; by any {c["any"]}')
