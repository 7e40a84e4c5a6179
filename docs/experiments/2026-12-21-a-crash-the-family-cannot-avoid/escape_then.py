"""After an escape, does the goal-oriented skill get through? Each crash episode is replayed to k steps
before the crash, driven out of it (slowly, or stopping and turning towards the goal), then handed
back to the policy for the rest of 400 steps."""
import os, sys
from collections import Counter
import torch
sys.path.insert(0, os.path.dirname(__file__))
import replica as R
torch.set_num_threads(1)
P = R.load(sys.argv[1]); EPISODES = int(sys.argv[2]); SK = R.SKILLS['goal-oriented']
actor = lambda obs: R.command(R.actor_output(P, obs, SK))
def slow_then_policy(steps):
    return lambda obs, t: (min(actor(obs)[0], .1), actor(obs)[1]) if t < steps else actor(obs)
def toward_goal(obs, t):
    a = obs[515]
    if t < 5: return (0.0, 0.0)
    if abs(a) > 0.5: return (0.0, .64 if a > 0 else -.64)
    return actor(obs)
summary = {k: Counter() for k in (6, 10, 15)}
for ep in range(EPISODES):
    cmds, info = R.drive(P, ep)
    if not info.get('crash'): continue
    line = [f'episode {ep} crash at step {len(cmds)}:']
    for k in summary:
        if len(cmds) <= k: continue
        res = {'slow': R.replay_then(ep, cmds[:-k], slow_then_policy(k + 5), 400),
               'turn': R.replay_then(ep, cmds[:-k], toward_goal, 400)}
        summary[k]['crashes'] += 1
        for n, x in res.items(): summary[k][n + ' ' + x] += 1
        line.append(f'k={k}: ' + ','.join(f'{n}={x}' for n, x in res.items()))
    print(' '.join(line), flush=True)
for k, c in summary.items():
    print(f'{k:2d} steps before, then 400 steps: ' + ', '.join(f'{n} {v}' for n, v in sorted(c.items())))
