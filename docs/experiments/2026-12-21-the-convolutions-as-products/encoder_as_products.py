"""The paper encoder's two convolutions as plain matrix products, against oneDNN's
convolutions, forward and backward at batch 256 (docs/experiments/2026-12-21-the-convolutions-as-products.md).

Channels-last: conv1 is one product of 6-wide windows (5 taps and a constant 1 for the
bias; padded rows all zero so that they stay exactly 0 after the ReLU); conv2 reads its
3-tap windows straight out of conv1's output as two products, one over (2j, 2j+1) pairs
(64 contiguous values) and one over row 2j+2, without an im2col copy; the dense weight is
permuted to the (position, channel) order. Prints the largest difference from the
reference encoder, then two timings of each.

    OPENBLAS_CORETYPE=Haswell /usr/bin/python3 encoder_as_products.py [bfloat16|float32]
"""
import sys
import time

import torch
import torch.nn.functional as F
torch.set_num_threads(2)
B, L, C, H = 256, 512, 32, 256
dt = torch.bfloat16 if len(sys.argv) < 2 else getattr(torch, sys.argv[1])
torch.manual_seed(0)
w1 = (torch.randn(C, 1, 5) * 0.3).requires_grad_(); b1 = (torch.randn(C) * 0.1).requires_grad_()
w2 = (torch.randn(C, C, 3) * 0.1).requires_grad_(); b2 = (torch.randn(C) * 0.1).requires_grad_()
we = (torch.randn(C * 128, H) * 0.02).requires_grad_(); be = torch.zeros(H, requires_grad=True)
x = torch.rand(B, L)
params = [w1, b1, w2, b2, we, be]

def ref():
    c = lambda t: t.to(dt)
    h1 = F.conv1d(c(x).view(B, 1, L), c(w1), c(b1), stride=2, padding=1).relu_()
    h2 = F.conv1d(h1, c(w2), c(b2), stride=2, padding=1).relu_()
    return torch.addmm(c(be), h2.reshape(B, -1), c(we)).relu_().float()

# im2col index for conv1, channels-last, 260 rows per sample (rows 0 and 256..259 zero)
R = 260
idx = torch.full((R, 6), 515, dtype=torch.long)
for r in range(1, 256):
    j = r - 1
    idx[r, :5] = torch.arange(2 * j, 2 * j + 5)
    idx[r, 5] = 514
def mine():
    c = lambda t: t.to(dt)
    xe = torch.cat([F.pad(x, (1, 1)), torch.ones(B, 1), torch.zeros(B, 1)], 1).to(dt)  # [B, 516]
    X1 = xe[:, idx]                                            # [B, 260, 6]
    W1 = torch.cat([w1.view(C, 5).t(), b1.view(1, C)], 0)      # [6, C]
    h1p = (X1.view(B * R, 6) @ c(W1)).relu_()                   # [B*260, C], pad rows exactly 0
    flat = h1p.view(B * R // 2, 2 * C)                         # pairs (2j, 2j+1)
    A1 = flat[:-1]
    A2 = h1p.view(-1).narrow(0, 2 * C, (B * R // 2 - 1) * 2 * C).view(-1, 2 * C)[:, :C]  # row 2j+2
    W2a = w2.permute(2, 1, 0)[:2].reshape(2 * C, C)            # taps 0,1: [(tap, cin), cout]
    W2b = w2.permute(2, 1, 0)[2]                               # tap 2: [cin, cout]
    y = torch.addmm(c(b2), A1, c(W2a)).addmm_(A2, c(W2b)).relu_()   # [B*130-1, C]
    y = F.pad(y, (0, 0, 0, 1)).view(B, R // 2, C)[:, :128]      # [B, 128, C] (row stride 130*C)
    Wp = we.view(C, 128, H).permute(1, 0, 2).reshape(128 * C, H)  # dense weight in (position, channel) order
    return torch.addmm(c(be), y.reshape(B, 128 * C), c(Wp)).relu_().float()

with torch.no_grad():
    a, b = ref(), mine()
    print("max rel diff", ((a - b).abs().max() / a.abs().max()).item())
def bench(f, n=30):
    for _ in range(3):
        out = f(); out.square().sum().backward()
    t0 = time.perf_counter()
    for _ in range(n):
        for p in params: p.grad = None
        out = f(); out.square().sum().backward()
    return (time.perf_counter() - t0) / n * 1e3
for i in range(2):
    print(dt, "oneDNN conv fwd+bwd ms", round(bench(ref), 2), " gemm formulation", round(bench(mine), 2))
