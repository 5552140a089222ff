"""The numpy forward pass computes what the torch network computes, and plays without torch."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from robosched.aliswc.data import obs_batch  # noqa: E402
from robosched.aliswc.infer import (  # noqa: E402
    NumpyActorCritic,
    masked_log_softmax,
    observation,
    weight_shapes,
)
from robosched.aliswc.model import ActorCritic, ModelConfig, masked_log_probs  # noqa: E402
from robosched.aliswc.policy import (  # noqa: E402
    DEFAULT_CHECKPOINT,
    HINTED_CHECKPOINT,
    AliswcPolicy,
    CheckpointError,
    load_checkpoint,
    load_network,
    save_checkpoint,
    with_hint,
)
from robosched.env import RoboschedEnv  # noqa: E402
from robosched.generate import generate_instance, tier_seeds  # noqa: E402

SMALL = ModelConfig(d_model=16, heads=2, layers=2, ff=32)


def _choice_states(tier: str, seed: int, limit: int) -> list[dict[str, np.ndarray]]:
    """Up to ``limit`` choice states (with hints) of an episode that takes the last allowed
    action. Tiers 1-3 have fewer depots than the padding (masked depot rows); tier 4 none."""
    env = RoboschedEnv(instance=generate_instance(seed, tier), invalid_action="raise")
    obs, _ = env.reset()
    out: list[dict[str, np.ndarray]] = []
    done = False
    while not done and len(out) < limit:
        allowed = np.flatnonzero(obs["action_mask"])
        if len(allowed) > 1:
            out.append({k: v.copy() for k, v in with_hint(env, obs).items()})
        obs, _, done, _, _ = env.step(int(allowed[-1]))
    return out


_STATES = {tier: _choice_states(tier, tier_seeds(1)[0], 25) for tier in ("1", "4")}


def _torch_outputs(model: ActorCritic, obs: dict[str, np.ndarray]) -> list[np.ndarray]:
    b = obs_batch(obs, model.cfg)
    with torch.inference_mode():
        out = model(*b.inputs())
        logp = masked_log_probs(out[:3], b.mask)
    return [t[0].numpy() for t in (*out, *logp)]


@settings(max_examples=12, deadline=None)
@given(seed=st.integers(0, 2**16), tier=st.sampled_from(["1", "4"]), i=st.integers(0, 24))
def test_numpy_forward_equals_the_torch_network_on_random_weights(seed, tier, i):
    """Logits, value and masked log-probabilities agree to 1e-3, with and without padded
    depot rows."""
    torch.manual_seed(seed)
    model = ActorCritic(SMALL).eval()
    with torch.no_grad():  # larger weights than the init, so that every layer matters
        for p in model.parameters():
            p.mul_(2.0)
    obs = _STATES[tier][i]
    want = _torch_outputs(model, obs)
    o = observation(obs, SMALL)
    op, dest, cargo, value = NumpyActorCritic.from_model(model).forward(o)
    got = [
        op,
        dest,
        cargo,
        np.float32(value),
        masked_log_softmax(op, o.op_mask),
        masked_log_softmax(dest, o.dest_mask),
        masked_log_softmax(cargo, o.cargo_mask),
    ]
    for g, w in zip(got, want, strict=True):
        # float32 in both, summed in other orders: with the doubled weights the logits reach
        # +-10 and their rounding differences reach 2e-4 (seen at seed 0 in a hypothesis run)
        np.testing.assert_allclose(g, w, atol=1e-3, rtol=1e-3)
    b = obs_batch(obs, SMALL)
    assert (b.mask.op[0].numpy() == o.op_mask).all()
    assert (b.mask.dest[0].numpy() == o.dest_mask).all()
    assert (b.mask.cargo[0].numpy() == o.cargo_mask).all()


def test_weight_shapes_name_every_weight_of_the_torch_network():
    """The numpy side knows the torch network's weights by name and shape, for any sizes."""
    for cfg in (SMALL, ModelConfig()):
        state = ActorCritic(cfg).state_dict()
        assert weight_shapes(cfg) == {k: tuple(v.shape) for k, v in state.items()}


@pytest.mark.parametrize("stem", [DEFAULT_CHECKPOINT, HINTED_CHECKPOINT], ids=["alone", "hinted"])
def test_the_shipped_checkpoints_decide_the_same_in_numpy_and_torch(stem):
    """Through a whole tier-2 episode (with clauses), every greedy decision of the numpy
    network is the torch network's argmax, for both shipped checkpoints."""
    model, _ = load_checkpoint(stem)
    net, meta = load_network(stem)
    assert net.cfg == model.cfg == ModelConfig.from_dict(meta["model"])
    policy = AliswcPolicy(net)
    inst = generate_instance(tier_seeds(1)[0], "2", ltl=True)
    env = policy.make_env(inst, skip_forced=True)
    obs, _ = env.reset(options={"instance": inst})
    done, decisions = False, 0
    while not done:
        obs = with_hint(env, obs, model.cfg.hint, scorer=model.cfg.scorer)
        action = policy.decide(obs)[0]
        lop, ldest, lcargo = _torch_outputs(model, obs)[4:]
        op = int(lop.argmax())
        want = (
            int(ldest.argmax())
            if op == 0
            else model.cfg.max_nodes + (int(lcargo.argmax()) if op == 1 else model.cfg.num_types)
        )
        assert action == want
        decisions += 1
        obs, _, done, _, info = env.step(action)
    assert info["episode"]["success"] and decisions > 50


def test_playing_the_shipped_checkpoint_needs_no_torch():
    """With torch made unimportable, the registered method plays a tier-1 episode."""
    code = (
        "import sys; sys.modules['torch'] = None\n"
        "from robosched.generate import generate_instance, tier_seeds\n"
        "from robosched.methods import get_method\n"
        "from robosched.sim import Params\n"
        "inst = generate_instance(tier_seeds(1)[0], '1', ltl=True)\n"
        "r = get_method('aliswc').solve(inst, params=Params(), seed=None, budget=None)\n"
        "assert r.success, r\n"
        "print('ok', r.makespan)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("ok")


def test_load_network_refuses_weights_that_do_not_fit(tmp_path):
    """A checkpoint whose JSON names other sizes than its weights is a CheckpointError naming
    what does not fit, as with the torch loader."""
    stem = save_checkpoint(tmp_path / "small", ActorCritic(SMALL))
    net, _ = load_network(stem)
    assert net.cfg == SMALL
    meta = json.loads(stem.with_suffix(".json").read_text())
    meta["model"]["d_model"] = 32
    stem.with_suffix(".json").write_text(json.dumps(meta))
    with pytest.raises(CheckpointError, match="does not fit"):
        load_network(stem)
    with pytest.raises(CheckpointError, match="missing"):
        load_network(tmp_path / "nothing")


def test_sampling_needs_the_torch_network():
    """A numpy network decides greedily only: sampling asks for the torch one, by name."""
    with pytest.raises(ValueError, match="load_checkpoint"):
        AliswcPolicy(NumpyActorCritic.random(SMALL), greedy=False)
    with pytest.raises(ValueError, match="threads"):
        AliswcPolicy(NumpyActorCritic.random(SMALL), threads=0)
