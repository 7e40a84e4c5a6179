"""A float32 replica of a phase-1 checkpoint's networks (the paper's architecture and input
encoding), shared by the scripts beside it. Run them from the repository root."""
import os, sys, numpy as np, torch
sys.path.insert(0, 'build/python')
import hrlnav  # noqa: E402

SKILLS = {'goal-oriented': [0, .2, .1, 0, 0], 'safe': [.2, 0, 0, .1, .1], 'mild': [.1, .1, .1, .2, 0],
          'socially-aware': [.1, 0, 0, .1, .2]}


def load(path):
    """The checkpoint's (or policy file's) parameters by name, float32."""
    return {n: p.detach().float() for n, p in torch.jit.load(path).named_parameters()}


def encode(W, pre, scan):
    """The scan encoder of member `pre` (e.g. 'actor.m0_') on encoded scans [N, 512]."""
    x = scan.view(scan.shape[0], 1, -1)
    x = torch.relu(torch.nn.functional.conv1d(x, W[pre + 'conv1_w'], W[pre + 'conv1_b'], stride=2, padding=1))
    x = torch.relu(torch.nn.functional.conv1d(x, W[pre + 'conv2_w'], W[pre + 'conv2_b'], stride=2, padding=1))
    return torch.relu(x.reshape(x.shape[0], -1) @ W[pre + 'enc_w'] + W[pre + 'enc_b'])


def head(W, pre, e, extra):
    h = torch.relu(torch.cat([e, extra], 1) @ W[pre + 'hid_w'] + W[pre + 'hid_b'])
    return h @ W[pre + 'out_w'] + W[pre + 'out_b']


def scan_input(obs):
    """One observation (as NavEnv returns it) to the encoded scan [1, 512]."""
    return torch.tensor(np.minimum(obs[:512], 6.0) / 6.0 - .5, dtype=torch.float32)[None]


def features(obs, skill):
    """Goal polar, last command and skill vector, encoded as ObservationEncoding does [1, 9]."""
    v, w, d, a = obs[512:516]
    f = [min(d, 20) / 20 - .5, a, np.clip(v / .5, 0, 1) - .5, np.clip((w + .64) / 1.28, 0, 1) - .5]
    return torch.tensor([f + [x / .2 - .5 for x in skill]], dtype=torch.float32)


def actor_output(P, obs, skill):
    """The actor's output for one observation: pre-tanh means (2), then log-stds (2)."""
    with torch.no_grad():
        return head(P, 'actor.m0_', encode(P, 'actor.m0_', scan_input(obs)), features(obs, skill))[0]


def command(mean):
    """The deterministic command (v, w) of pre-tanh means, as agents drive."""
    m = torch.tanh(mean[:2]).numpy()
    return float((m[0] + 1) / 2 * .5), float(m[1] * .64)


def q_min(P, obs, skill, v, w):
    """min(Q1, Q2) of the command (v, w) in the observation's state."""
    a = torch.tensor([[2 * v / .5 - 1, w / .64]], dtype=torch.float32)
    f = torch.cat([features(obs, skill), a], 1)
    s = scan_input(obs)
    with torch.no_grad():
        return min(head(P, f'critic.m{k}_', encode(P, f'critic.m{k}_', s), f).item() for k in range(2))


def env(seed, skill='goal-oriented'):
    return hrlnav.NavEnv(scenario='training-slam-wide', seed=seed, skill=skill,
                         map_path=[os.environ.get('HRLNAV_MAP_PATH', '.')])


def env_at(ep, seed=77, skill='goal-oriented'):
    """A fresh environment at the start of its episode `ep` after reset(seed)."""
    e = env(seed, skill)
    obs, _ = e.reset(seed=seed)
    for _ in range(ep):
        obs, _ = e.reset()
    return e, obs


def replay_then(ep, prefix, driver, horizon):
    """Episode `ep` replayed through the commands `prefix`, then driven by driver(obs, t) for
    `horizon` steps: 'crash', 'arrive', 'end' (time limit), 'ok' (none) or 'ended early'."""
    e, obs = env_at(ep)
    for cmd in prefix:
        obs, r, term, trunc, info = e.step(np.array(cmd, np.float32))
        if term or trunc:
            return 'ended early'
    for t in range(horizon):
        obs, r, term, trunc, info = e.step(np.array(driver(obs, t), np.float32))
        if info.get('crash'):
            return 'crash'
        if info.get('success'):
            return 'arrive'
        if term or trunc:
            return 'end'
    return 'ok'


def drive(P, ep, skill='goal-oriented'):
    """Episode `ep` driven by the actor's mean: its commands and final info."""
    e, obs = env_at(ep, skill=skill)
    cmds = []
    for _ in range(1000):
        c = command(actor_output(P, obs, SKILLS[skill]))
        cmds.append(c)
        obs, r, term, trunc, info = e.step(np.array(c, np.float32))
        if term or trunc:
            break
    return cmds, info
