"""Can the paper's scan encoder learn the crash boundary? The raw scan against the scan less the footprint."""
import os, sys, math, numpy as np, torch
torch.set_num_threads(1); torch.manual_seed(0)
tr = np.load(sys.argv[2]); te = np.load(sys.argv[3])
ang = -math.pi + np.arange(512) * 2 * math.pi / 512
c, s = np.cos(ang), np.sin(ang)
with np.errstate(divide='ignore'):
    tx = np.where(c > 0, 0.6 / np.where(c > 0, c, 1), np.where(c < 0, -0.7 / np.where(c < 0, c, 1), np.inf))
    ty = np.where(np.abs(s) > 1e-9, 0.6 / np.maximum(np.abs(s), 1e-9), np.inf)
thr = np.minimum(tx, ty).astype(np.float32)

def inputs(d, mode):
    sc = np.minimum(d['scans'], 6.0)
    x = sc / 6 - .5 if mode == 'raw' else (sc - thr) / 6 - .5
    ex = np.concatenate([np.clip(d['vel'][:, :1] / .5, 0, 1) - .5, np.clip((d['vel'][:, 1:] + .64) / 1.28, 0, 1) - .5,
                         d['acts'][:, :1] / .25 - 1, d['acts'][:, 1:] / .64], 1)
    return torch.tensor(x, dtype=torch.float32), torch.tensor(ex, dtype=torch.float32), torch.tensor(d['crash'], dtype=torch.float32)

class Net(torch.nn.Module):
    def __init__(s):
        super().__init__()
        s.c1 = torch.nn.Conv1d(1, 32, 5, 2, 1); s.c2 = torch.nn.Conv1d(32, 32, 3, 2, 1)
        s.enc = torch.nn.Linear(4096, 256); s.hid = torch.nn.Linear(260, 128); s.out = torch.nn.Linear(128, 1)
    def forward(s, x, ex):
        h = torch.relu(s.c2(torch.relu(s.c1(x[:, None]))))
        h = torch.relu(s.enc(h.flatten(1)))
        return s.out(torch.relu(s.hid(torch.cat([h, ex], 1)))).squeeze(1)

def auc(score, y):
    o = np.argsort(score); r = np.empty(len(o)); r[o] = np.arange(len(o))
    p = y > .5; n1 = p.sum(); return (r[p].sum() - n1 * (n1 - 1) / 2) / (n1 * (len(y) - n1))

steps = int(sys.argv[1])
for mode in ['raw', 'margin']:
    torch.manual_seed(0)
    X, E, Y = inputs(tr, mode); Xt, Et, Yt = inputs(te, mode)
    net = Net(); opt = torch.optim.Adam(net.parameters(), 3e-4); g = torch.Generator().manual_seed(1)
    for k in range(1, steps + 1):
        i = torch.randint(0, len(Y), (256,), generator=g)
        loss = torch.nn.functional.binary_cross_entropy_with_logits(net(X[i], E[i]), Y[i])
        opt.zero_grad(); loss.backward(); opt.step()
        if k % (steps // 3) == 0:
            with torch.no_grad():
                z = net(Xt, Et); tl = torch.nn.functional.binary_cross_entropy_with_logits(z, Yt).item()
            p = torch.sigmoid(z).numpy(); y = Yt.numpy()
            print(f'{mode:6s} step {k:5d} test log-loss {tl:.4f} (base {-(y.mean()*math.log(y.mean())+(1-y.mean())*math.log(1-y.mean())):.4f}) AUC {auc(p, y):.3f} '
                  f'crashes caught at p>0.5: {((p > .5) & (y > .5)).sum()}/{int(y.sum())}, false alarms {((p > .5) & (y < .5)).sum()}', flush=True)
