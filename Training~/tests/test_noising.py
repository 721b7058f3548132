"""The denoiser's training inputs (noising.py), against the sampler they imitate."""
import torch

from egomdm_train.config import load_config, resolve_path
from egomdm_train.diffusion import Schedule, ddim_sample, ddim_taus
from egomdm_train.noising import denoiser_inputs, own_estimate_inputs, sampler_timesteps

torch.set_num_threads(1)


class _FixedEstimate(torch.nn.Module):
    """A denoiser stand-in whose x0 estimate depends on the context only, so every DDIM call returns it."""

    def __init__(self, x0_hat):
        super().__init__()
        self.x0_hat = x0_hat
        self.calls = []

    def denoise(self, x_t, t, ctx):
        self.calls.append((x_t.clone(), t.clone()))
        return self.x0_hat + 0.0 * ctx.sum(-1, keepdim=True)


def test_own_estimate_inputs_are_what_the_sampler_feeds_its_later_calls():
    g = torch.Generator().manual_seed(4)
    eps = torch.randn((3, 7, 125), generator=g)
    ctx = torch.randn((3, 7, 16), generator=g)
    stub = _FixedEstimate(torch.randn((3, 7, 125), generator=g))
    seen = []

    def record(x, t):
        seen.append((int(t.flatten()[0]), x.clone()))
        return stub.denoise(x, t, ctx)

    ddim_sample(record, eps, 5)   # the independent reference: the sampler's own chain
    taus = ddim_taus(5)
    assert [tau for tau, _ in seen] == taus[::-1]
    schedule = Schedule()
    data_noised = torch.zeros_like(eps)
    for tau, x_seen in seen:
        t = torch.full((3, 7), tau, dtype=torch.long)
        own = own_estimate_inputs(stub, schedule, data_noised, t, eps, ctx, 1.0)
        torch.testing.assert_close(own, x_seen, rtol=0, atol=2e-5)
        x_in, t_in = stub.calls[-1]      # the estimate is the first call's: from the noise, at T - 1
        assert torch.equal(x_in, eps) and bool((t_in == 999).all()) and t_in.shape == (3, 7, 1)
    torch.testing.assert_close(seen[0][1], eps)  # the first call sees the noise itself


def test_own_estimate_share_picks_whole_windows_and_zero_is_off():
    g = torch.Generator().manual_seed(5)
    eps, x_t = torch.randn((64, 5, 125), generator=g), torch.randn((64, 5, 125), generator=g)
    stub = _FixedEstimate(torch.randn((64, 5, 125), generator=g))
    t = torch.full((64, 5), 300, dtype=torch.long)
    ctx = torch.zeros((64, 5, 4))
    assert own_estimate_inputs(stub, Schedule(), x_t, t, eps, ctx, 0.0) is x_t
    torch.manual_seed(0)
    out = own_estimate_inputs(stub, Schedule(), x_t, t, eps, ctx, 0.5)
    kept = (out == x_t).flatten(1).all(1)
    replaced = (out != x_t).flatten(1).all(1)
    assert bool((kept | replaced).all())                  # a window is either noised from the data or not at all
    assert 16 < int(replaced.sum()) < 48                  # about half of 64


def test_sampler_timesteps_move_whole_windows_to_the_samplers_steps():
    g = torch.Generator().manual_seed(8)
    t = torch.randint(0, 1000, (4000, 6), generator=g)
    assert sampler_timesteps(t, 0.0, 5) is t
    torch.manual_seed(1)
    every = sampler_timesteps(t, 1.0, 5)
    assert bool((every == every[:, :1]).all())             # one step per window, as the sampler runs a frame
    values, counts = torch.unique(every[:, 0], return_counts=True)
    assert values.tolist() == ddim_taus(5)                 # 199, 399, 599, 799, 999 and nothing else
    assert int(counts.min()) > 700 and int(counts.max()) < 900   # each about 4000 / 5 (sd ~25)
    torch.manual_seed(2)
    half = sampler_timesteps(t, 0.5, 10)
    moved = (half != t).any(1)
    assert bool((half[~moved] == t[~moved]).all())
    on_taus = torch.isin(half[:, 0], torch.tensor(ddim_taus(10))) & (half == half[:, :1]).all(1)
    assert bool(on_taus[moved].all())
    assert 1850 < int(on_taus.sum()) < 2250                # about half (a few unmoved rows land there too)


def test_denoiser_inputs_follow_the_config():
    cfg = load_config(resolve_path("Training~/configs/tiny.json"), {"sampler_t": 1.0})
    g = torch.Generator().manual_seed(9)
    x0n = torch.randn((40, 6, 125), generator=g)
    stub = _FixedEstimate(torch.zeros_like(x0n))
    x_t, t = denoiser_inputs(stub, Schedule(), x0n, torch.zeros((40, 6, 4)), cfg)
    assert x_t.shape == x0n.shape and t.shape == (40, 6) and t.dtype == torch.long
    assert bool((t == t[:, :1]).all())                     # shared_t = 1: one step per window
    assert set(t[:, 0].tolist()) <= set(ddim_taus(5))
    ab = Schedule().alphabar[t].unsqueeze(-1)              # the noise implied by x_t is standard normal
    eps = (x_t - ab.sqrt() * x0n) / (1 - ab).sqrt()
    assert abs(float(eps.mean())) < 0.02 and abs(float(eps.std()) - 1.0) < 0.02
    assert not stub.calls                                  # own_estimate off: the model is not asked
