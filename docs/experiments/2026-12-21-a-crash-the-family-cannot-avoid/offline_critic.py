"""The phase-1 critics against the crash transitions of their own replay buffer; optionally trained
on that fixed buffer with one thing changed (offline: the actor and alpha stay as saved)."""
import argparse, math, os, sys, time, numpy as np, torch
sys.path.insert(0, os.path.dirname(__file__))
import replica
import replay_file
ap = argparse.ArgumentParser()
ap.add_argument('checkpoint'); ap.add_argument('--updates', type=int, default=0)
ap.add_argument('--crash-share', type=float, default=0.0, help='share of each batch drawn from crash transitions')
ap.add_argument('--no-arrival-credit', action='store_true'); ap.add_argument('--lr', type=float, default=3e-4)
ap.add_argument('--tau', type=float, default=5e-3); ap.add_argument('--every', type=int, default=1000)
ap.add_argument('--seed', type=int, default=0)
a = ap.parse_args()
torch.set_num_threads(2); torch.manual_seed(a.seed); rng = np.random.default_rng(a.seed)
buf = replay_file.read(a.checkpoint)
sig, feat, ach, act, rew, term, has, last, R = (buf.sig, buf.feat, buf.ach, buf.act, buf.rew, buf.term, buf.has,
                                                buf.last, buf.R)
idx = np.nonzero(has)[0]
nxt = (idx // R) * R + (idx % R + 1) % R
success = (term[idx] == 1) & (ach[nxt, 3] < 0.5)
crash_mask = (term[idx] == 1) & ~success
print(f'{len(idx)} transitions, {crash_mask.sum()} crashes, {success.sum()} arrivals')
reward = rew[idx].copy()
if a.no_arrival_credit:  # the arrival pays 15 * (1 + w_forward * 50) with the credit: take the credit back
    w_forward = (feat[idx, 6] + 0.5) * 0.2
    reward[success] -= 15 * w_forward[success] * 0.5 / 0.01
st = torch.jit.load(a.checkpoint + '/state.pt')
P = {n: p.detach().float().clone() for n, p in st.named_parameters()}
log_alpha = P['log_alpha']
critic = {n: torch.nn.Parameter(p) for n, p in P.items() if n.startswith('critic.')}
target = {n.replace('critic.', 'target_critic.'): P[n.replace('critic.', 'target_critic.')] for n in critic}

def q(W, name, s, f, ac):
    return [replica.head(W, f'{name}.m{k}_', replica.encode(W, f'{name}.m{k}_', s), torch.cat([f, ac], 1)).squeeze(1) for k in range(2)]
def policy(s, f):
    h = replica.head(P, 'actor.m0_', replica.encode(P, 'actor.m0_', s), f)
    mean, log_std = h[:, :2], h[:, 2:].clamp(-20, 2)
    u = mean + log_std.exp() * torch.randn_like(mean)
    a_ = torch.tanh(u)
    logp = (-0.5 * ((u - mean) / log_std.exp()) ** 2 - log_std - 0.5 * math.log(2 * math.pi)).sum(1) - torch.log(1 - a_ ** 2 + 1e-6).sum(1)
    return a_, logp
def batch(rows_):
    r = idx[rows_]; n = nxt[rows_]
    t = lambda x: torch.from_numpy(np.ascontiguousarray(x))
    return (t(sig[r]).float(), t(feat[r]), t(act[r]), t(reward[rows_]), t(term[r]).float(), t(sig[n]).float(), t(feat[n]))

crash_rows = np.nonzero(crash_mask)[0]; other_rows = np.nonzero(~crash_mask & (term[idx] == 0))[0]
held_crash = rng.choice(crash_rows, min(400, len(crash_rows)), replace=False)
held_other = rng.choice(other_rows, 2000, replace=False)
train_crash = np.setdiff1d(crash_rows, held_crash)

def report(k):
    with torch.no_grad():
        s, f, ac, r, d, s2, f2 = batch(held_crash)
        qc = torch.min(*q(critic, 'critic', s, f, ac))
        s, f, ac, r2, d2, s2, f2 = batch(held_other)
        qo = torch.min(*q(critic, 'critic', s, f, ac))
        a2, lp = policy(s2, f2)
        y = r2 + 0.99 * (torch.min(*q(target, 'target_critic', s2, f2, a2)) - log_alpha.exp() * lp)
        sc, fc, acc, rc, _, _, _ = batch(held_crash)
        stop = acc.clone(); stop[:, 0] = -1.0  # v = 0, the same turn
        q_stop = torch.min(*q(critic, 'critic', sc, fc, stop))
        # the crash's successor state is the pose before it (put back): a stop there is a real option
    err = (qc - r).abs()
    print(f'    crashes: Q(stop, same turn) - Q(crashing command) mean {(q_stop - qc).mean():.1f}, '
          f'stop rated higher in {(q_stop > qc).float().mean() * 100:.0f} %')
    print(f'update {k:6d}: held-out crashes |Q - r| median {err.median():.1f} mean {err.mean():.1f}, Q {qc.mean():.1f} '
          f'(their r {r.mean():.2f}); other transitions: Q {qo.mean():.1f} +- {qo.std():.1f}, |TD error| {(qo - y).abs().mean():.2f}', flush=True)

report(0)
opt = torch.optim.Adam(list(critic.values()), lr=a.lr)
t0 = time.time()
for k in range(1, a.updates + 1):
    n_crash = int(round(256 * a.crash_share)) if a.crash_share else 0
    rows_ = np.concatenate([rng.integers(0, len(idx), 256 - n_crash), rng.choice(train_crash, n_crash)])
    s, f, ac, r, d, s2, f2 = batch(rows_)
    with torch.no_grad():
        a2, lp = policy(s2, f2)
        y = r + 0.99 * (1 - d) * (torch.min(*q(target, 'target_critic', s2, f2, a2)) - log_alpha.exp() * lp)
    q1, q2 = q(critic, 'critic', s, f, ac)
    loss = ((q1 - y) ** 2).mean() + ((q2 - y) ** 2).mean()
    opt.zero_grad(); loss.backward(); opt.step()
    with torch.no_grad():
        for n, p in critic.items():
            tn = n.replace('critic.', 'target_critic.'); target[tn].mul_(1 - a.tau).add_(a.tau * p.detach())
    if k % a.every == 0:
        print(f'  {(time.time() - t0) / k * 1000:.0f} ms/update', end=' '); report(k)

if a.updates == 0:
    # Q along the last ten steps before the buffer's crashes, against the discounted return actually received.
    rows_of = idx  # buffer row of each transition
    pos = {int(r): i for i, r in enumerate(rows_of)}
    late = crash_rows[(rows_of[crash_rows] % R) > 0.75 * (rows_of % R).max()]
    print(f"{len(late)} crashes in the last quarter of the run")
    sel = rng.choice(late, min(400, len(late)), replace=False)
    table = {k: [] for k in range(1, 11)}
    for c in sel:
        row = int(rows_of[c]); stream, a0 = divmod(row, R)
        G = 0.0
        for k in range(1, 11):
            rr = stream * R + (a0 - k + 1) % R
            if rr not in pos or last[rr] != last[row]: break
            i = pos[rr]; G = reward[i] + 0.99 * G if k > 1 else reward[i]
            table[k].append((i, G))
    print('steps before the crash | Q of the command taken | discounted return to the crash | Q(stop) - Q(taken) | n')
    for k, items in table.items():
        ii = np.array([x[0] for x in items]); g = np.array([x[1] for x in items])
        with torch.no_grad():
            s, f, ac, r, d, _, _ = batch(ii)
            qa = torch.min(*q(critic, 'critic', s, f, ac)); stop = ac.clone(); stop[:, 0] = -1
            qs = torch.min(*q(critic, 'critic', s, f, stop))
        print(f'{k:2d} | {qa.mean():6.1f} | {g.mean():6.1f} | {(qs - qa).mean():+.1f} | {len(ii)}')
