"""A saved phase-1 replay buffer (`checkpoint/NNNNNN/replay.bin`) as memory-mapped NumPy arrays,
for the scripts here and in docs/experiments/2026-12-21-a-longer-horizon/. Layout: magic (8 bytes),
7 int64 (version, signal length L, features D, actions A, achieved G, rows per stream R, streams S),
S x 4 int64 stream states, then one array after another: signal float16 [L], features float32 [D],
achieved float32 [G], action float32 [A], reward float32, terminal uint8, has_transition uint8,
episode_last int64 per row. Version 1 holds all R rows of every stream; version 2 each stream's
first min(written, R) rows (read here into zero-filled arrays of all rows)."""
from types import SimpleNamespace

import numpy as np


def read(checkpoint_dir):
    """Fields sig, feat, ach, act, rew, term, has, last (one row per buffer row), R (rows per stream),
    S (streams) and streams [S, 4] (head, written, episode_start, transitions of each)."""
    raw = np.memmap(checkpoint_dir + '/replay.bin', dtype=np.uint8, mode='r')
    version, L, D, A, G, R, S = [int(x) for x in np.frombuffer(raw[8:64], dtype=np.int64)]
    streams = np.frombuffer(raw[64:64 + S * 32], dtype=np.int64).reshape(S, 4)
    rows, off = R * S, 64 + S * 32
    used = [R if version == 1 else min(int(written), R) for written in streams[:, 1]]

    def take(width, dtype):
        nonlocal off
        arr = np.zeros((rows, width), dtype=dtype)
        for i, n in enumerate(used):
            size = n * width * np.dtype(dtype).itemsize
            arr[i * R:i * R + n] = np.frombuffer(raw[off:off + size], dtype=dtype).reshape(n, width)
            off += size
        return arr

    sig, feat, ach, act = take(L, np.float16), take(D, np.float32), take(G, np.float32), take(A, np.float32)
    rew, term, has, last = (take(1, t)[:, 0] for t in (np.float32, np.uint8, np.uint8, np.int64))
    return SimpleNamespace(sig=sig, feat=feat, ach=ach, act=act, rew=rew, term=term, has=has, last=last, R=R, S=S,
                           streams=streams)
