"""The learned policy: masked factorised heads, batching, checkpoints, the method, training."""

from __future__ import annotations

import json

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from robosched.aliswc.data import StateBuffer, obs_batch  # noqa: E402
from robosched.aliswc.expert import (  # noqa: E402
    Demonstration,
    expert_demonstration,
    lookahead_label,
    training_seeds,
)
from robosched.aliswc.model import (  # noqa: E402
    ActorCritic,
    ModelConfig,
    action_log_prob,
    masked_log_probs,
    split_action,
    split_mask,
)
from robosched.aliswc.policy import (  # noqa: E402
    AliswcPolicy,
    CheckpointError,
    load_checkpoint,
    save_checkpoint,
    with_hint,
)
from robosched.env import RoboschedEnv  # noqa: E402
from robosched.generate import generate_instance, tier_seeds  # noqa: E402
from robosched.run import run_episode  # noqa: E402
from robosched.sim import Simulator  # noqa: E402

SMALL = ModelConfig(d_model=16, heads=2, layers=1, ff=32)


def _model(seed: int = 0) -> ActorCritic:
    torch.manual_seed(seed)
    return ActorCritic(SMALL).eval()


def _states(n_episodes: int = 1) -> tuple[StateBuffer, list[dict[str, np.ndarray]]]:
    """Choice states of greedy-ish episodes on tier-1 instances (first allowed action)."""
    buf, obs_list = StateBuffer(SMALL), []
    for j, s in enumerate(training_seeds(123, n_episodes)):
        tier = "1" if j % 2 == 0 else "2"  # two sizes: batches are cut to the larger
        env = RoboschedEnv(instance=generate_instance(s, tier), invalid_action="raise")
        obs, _ = env.reset()
        done = False
        while not done:
            allowed = np.flatnonzero(obs["action_mask"])
            a = int(allowed[-1])
            if len(allowed) > 1:
                obs = with_hint(env, obs)
                buf.add(obs, a, episode=j)
                obs_list.append(obs)
            obs, _, done, _, _ = env.step(a)
    return buf, obs_list


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_masked_actions_have_probability_zero_and_the_rest_sum_to_one(data):
    """Over random flat masks, every allowed flat action has log-probability > -inf, every
    masked one probability 0, and the allowed ones' probabilities sum to 1."""
    _buf, obs_list = _STATES
    i = data.draw(st.integers(0, len(obs_list) - 1))
    obs = dict(obs_list[i])
    n = SMALL.num_actions
    real = np.flatnonzero(obs["action_mask"])
    # any non-empty subset of a real state's allowed actions is a mask the heads must respect
    keep = data.draw(st.lists(st.sampled_from(list(real)), min_size=1, unique=True))
    mask = np.zeros(n, dtype=np.int8)
    mask[keep] = 1
    obs["action_mask"] = mask
    b = obs_batch(obs, SMALL)
    model = _model(data.draw(st.integers(0, 3)))
    with torch.no_grad():
        logp = masked_log_probs(model(*b.inputs())[:3], b.mask)
        t = int(obs["task_valid"].sum())
        probs = []
        for a in range(n):
            if a >= SMALL.max_depots + t and a < SMALL.max_nodes:
                continue  # task rows cut from the batch: never allowed
            act = split_action(torch.tensor([a]), SMALL)
            probs.append((a, float(action_log_prob(logp, act).exp())))
    total = sum(p for a, p in probs if mask[a])
    assert total == pytest.approx(1.0, abs=1e-5)
    assert all(p < 1e-12 for a, p in probs if not mask[a])


def test_cutting_padding_rows_does_not_change_the_outputs():
    """A state evaluated at the env's full padding and cut to its instance's rows gives the same
    logits on the real rows and the same value (padding is masked)."""
    _buf, obs_list = _STATES
    obs = obs_list[3]
    model = _model()
    f = torch.from_numpy
    full = (
        f(obs["robots"][None]),
        f(obs["depots"][None]),
        f(obs["tasks"][None]),
        f(obs["global"][None]),
        f(obs["robot_valid"][None]),
        f(obs["depot_valid"][None]),
        f(obs["task_valid"][None]),
        obs_batch(obs, SMALL).ego,
        f(obs["hint"][None]),
    )
    cut = obs_batch(obs, SMALL)
    with torch.no_grad():
        a = model(*full)
        b = model(*cut.inputs())
    t = int(obs["task_valid"].sum())
    assert torch.allclose(a[0], b[0], atol=1e-5)
    assert torch.allclose(a[1][:, : SMALL.max_depots + t], b[1], atol=1e-5)
    assert torch.allclose(a[2], b[2], atol=1e-5)
    assert torch.allclose(a[3], b[3], atol=1e-5)


def test_a_batch_gives_each_state_the_same_outputs_as_alone():
    """Batching states of different sizes (cut to the largest) is the same as one at a time
    (the buffer stores row blocks in float16: the lone state is rounded the same way)."""
    buf, obs_list = _STATES
    model = _model()
    idx = np.array([0, 5, len(obs_list) - 1])
    assert len({int(r) for r in buf["rows"][idx, 2]}) == 2  # two instance sizes
    batch, _ = buf.batch(idx)

    def rounded(obs):
        return {
            k: v.astype(np.float16).astype(np.float32)
            if k in ("robots", "depots", "tasks", "hint")
            else v
            for k, v in obs.items()
        }

    with torch.no_grad():
        together = model(*batch.inputs())
        for j, i in enumerate(idx):
            alone = model(*obs_batch(rounded(obs_list[i]), SMALL).inputs())
            assert torch.allclose(together[3][j], alone[3][0], atol=1e-5)
            assert torch.allclose(together[2][j], alone[2][0], atol=1e-5)


def test_split_mask_matches_the_flat_layout():
    """op is allowed iff some action of its block is; dest and cargo are the flat slices."""
    flat = torch.zeros(2, SMALL.num_actions, dtype=torch.bool)
    flat[0, 3] = flat[0, SMALL.max_nodes + 2] = True
    flat[1, -1] = True
    m = split_mask(flat, SMALL)
    assert m.op.tolist() == [[True, True, False], [False, False, True]]
    assert m.dest[0, 3] and m.cargo[0, 2] and not m.dest[1].any()


def test_the_policy_never_breaks_a_clause_and_finishes_every_task():
    """Even an untrained network, through the masks and the shield, completes a tier-1 episode
    with clauses and satisfies every clause (the env raises on an action outside the mask)."""
    inst = generate_instance(tier_seeds()[0], "1", ltl=True)
    res = AliswcPolicy(_model(), greedy=False, seed=1).play(inst)
    assert res.success and res.ltl_satisfaction_rate == 1.0


def test_checkpoint_round_trip_and_clear_errors(tmp_path):
    model = _model(3)
    stem = save_checkpoint(tmp_path / "m", model, {"note": "x"})
    loaded, meta = load_checkpoint(stem.with_suffix(".safetensors"))
    assert meta["note"] == "x" and meta["model"]["d_model"] == 16
    for k, v in model.state_dict().items():
        assert torch.equal(v, loaded.state_dict()[k])
    with pytest.raises(CheckpointError, match="missing"):
        load_checkpoint(tmp_path / "nothing")
    meta_file = stem.with_suffix(".json")
    meta_file.write_text(json.dumps({"model": {**SMALL.to_dict(), "d_model": 32}}))
    with pytest.raises(CheckpointError, match="does not fit"):
        load_checkpoint(stem)


def test_model_config_rejects_bad_sizes():
    with pytest.raises(ValueError, match="multiple of heads"):
        ModelConfig(d_model=10, heads=4)
    with pytest.raises(ValueError, match="positive"):
        ModelConfig(layers=0)


def test_expert_trace_replays_to_the_rollout_makespan_and_beats_its_base():
    """A demonstration's actions, replayed in a fresh simulator, give the makespan it recorded,
    which is never worse than greedy+'s."""
    s = training_seeds(77, 1)[0]
    d = expert_demonstration(s, tier="1")
    assert d.makespan <= d.base_makespan + 1e-9
    sim = Simulator(generate_instance(s, "1"))
    sim.reset()
    for a in d.actions:
        sim.step(a)
    assert sim.done and sim.result().makespan == pytest.approx(d.makespan)
    assert Demonstration.from_json(d.to_json()) == d


def test_lookahead_label_is_allowed_and_leaves_the_state_alone():
    sim = Simulator(generate_instance(training_seeds(5, 1)[0], "1"))
    r = sim.reset()
    for _ in range(20):
        r = sim.step(sim.mask.actions()[0])
    before = (sim.time, sim.decisions, sim.tasks_done, sim.robot)
    a = lookahead_label(sim, r)
    assert a in sim.mask
    assert (sim.time, sim.decisions, sim.tasks_done, sim.robot) == before


def test_training_seeds_skip_the_tier_seeds():
    first = tier_seeds()[0]
    assert first not in training_seeds(first - 2, 5)
    assert len(training_seeds(first - 2, 5)) == 5


def _tiny(tmp_path, **kw):
    from robosched.aliswc.train import TrainConfig

    base = dict(
        run_dir=str(tmp_path / "run"),
        tier="1",
        workers=1,
        envs=2,
        threads=1,
        demos=2,
        bc_epochs=1,
        dagger_rounds=1,
        dagger_episodes=1,
        ppo_updates=1,
        ppo_steps=32,
        eval_episodes=1,
        checkpoint_every=1,
        d_model=16,
        heads=2,
        layers=1,
        ff=32,
        batch_size=64,
        minibatch=64,
        search_generations=1,
        search_pairs=1,
        search_elite=1,
        search_instances=2,
        search_valid=2,
    )
    base.update(kw)
    return TrainConfig(**base)


def test_training_runs_every_phase_and_resume_continues_where_it_stopped(tmp_path):
    """Demos, BC, DAgger, PPO and the scorer search run for real on tier-1 instances; the
    checkpoint keeps the constants validation picked and plays an episode; a resumed run with
    more PPO updates continues from the last one without collecting the demonstrations
    again."""
    from robosched.aliswc.train import train

    stem = train(_tiny(tmp_path))
    state = json.loads((tmp_path / "run" / "state.json").read_text())
    assert state["phase"] == "done" and state["ppo_update"] == 1
    phases = ["demos", "bc", "dagger", "ppo", "search", "search"]
    assert [h["phase"] for h in state["history"]] == phases
    search = state["search"]
    assert search["generation"] == 1 and len(search["valid_ratios"]) == 3  # defaults, 2 means
    assert search["valid_ratios"][search["picked"]] == min(search["valid_ratios"])
    assert (tmp_path / "run" / "after_dagger.safetensors").exists()
    assert state["history"][3]["transitions"] >= 32
    model, meta = load_checkpoint(stem)
    assert meta["ppo_update"] == 1
    assert dict(model.cfg.scorer) == search["constants"]
    res = AliswcPolicy(model).play(generate_instance(tier_seeds()[1], "1", ltl=True))
    assert res.success and res.ltl_satisfaction_rate == 1.0
    assert (tmp_path / "run" / "tb").is_dir()
    demos_before = (tmp_path / "run" / "demos.jsonl").read_text()

    train(_tiny(tmp_path, resume=True, ppo_updates=2))
    state = json.loads((tmp_path / "run" / "state.json").read_text())
    assert state["ppo_update"] == 2 and state["phase"] == "done"
    assert [h["phase"] for h in state["history"]][-2:] == ["ppo", "search"]  # re-picked
    assert (tmp_path / "run" / "demos.jsonl").read_text() == demos_before

    pytest.importorskip("matplotlib")
    from robosched.aliswc.report import plot_runs

    png = plot_runs([tmp_path / "run", tmp_path / "run"], tmp_path / "curves.png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    png = plot_runs([tmp_path / "run"], tmp_path / "by_checkpoint.png", x="checkpoint")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(ValueError, match="checkpoint"):
        plot_runs([tmp_path / "run"], tmp_path / "x.png", x="steps")

    from robosched.aliswc.report import main as report

    run, out = str(tmp_path / "run"), tmp_path / "fig6.png"
    assert report(["--arm", "shaped", run, run, "--arm", "sparse", run, "--out", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(SystemExit):
        report(["--arm", "shaped", "--out", str(out)])  # an arm without runs


class _Rollout(dict):
    """The arrays ``gae`` reads and writes, without a StateBuffer."""

    def __len__(self) -> int:
        return len(self["episode"])


@settings(max_examples=40, deadline=None)
@given(
    lengths=st.lists(st.integers(1, 6), min_size=1, max_size=4),
    gamma=st.sampled_from([1.0, 0.9]),
    lam=st.sampled_from([0.95, 0.5, 0.0]),
    data=st.data(),
)
def test_gae_is_the_discounted_sum_of_td_errors_within_each_episode(lengths, gamma, lam, data):
    """adv[t] = sum_k (gamma lam)^k delta[t+k] over the rest of t's episode, with
    delta[t] = r[t] + gamma V[t+1] - V[t] and V = 0 after an episode's last state."""
    from robosched.aliswc.training.ppo import gae

    n = sum(lengths)
    floats = st.floats(-5, 5, allow_nan=False, width=32)
    rew = np.array(data.draw(st.lists(floats, min_size=n, max_size=n)), dtype=np.float32)
    val = np.array(data.draw(st.lists(floats, min_size=n, max_size=n)), dtype=np.float32)
    episode = np.repeat(np.arange(len(lengths)), lengths).astype(np.int32)
    buf = _Rollout(episode=episode, ret=rew, value=val, adv=np.zeros(n, np.float32))
    gae(buf, gamma, lam)
    start = 0
    for length in lengths:
        r, v = rew[start : start + length].astype(float), val[start : start + length].astype(float)
        nxt = np.append(v[1:], 0.0)
        delta = r + gamma * nxt - v
        for t in range(length):
            want = sum((gamma * lam) ** k * delta[t + k] for k in range(length - t))
            assert buf["adv"][start + t] == pytest.approx(want, rel=1e-4, abs=1e-4)
        start += length


def test_a_ppo_update_moves_probability_towards_positive_advantages():
    """One-state episodes, rewarded +1 on one instance and -1 on another: after an update (four
    epochs), the actions rewarded +1 have gained log-probability and those rewarded -1 have
    lost it (the sign of the clipped policy gradient)."""
    from types import SimpleNamespace

    from robosched.aliswc.data import policy_outputs
    from robosched.aliswc.train import TrainConfig
    from robosched.aliswc.training.ppo import ppo_update

    buf, _ = _states(2)
    model = _model(1)
    idx = np.arange(len(buf))
    with torch.no_grad():
        logp, action, value = policy_outputs(model, buf, idx)
        old = action_log_prob(logp, action).numpy().copy()
    good = buf["episode"] == 0
    assert 0 < good.sum() < len(buf)
    buf["logp"][:] = old
    buf["value"][:] = value.numpy()
    buf["episode"][:] = idx
    buf["ret"][:] = np.where(good, 1.0, -1.0)
    cfg = TrainConfig(epochs=4, minibatch=64, ent_coef=0.0)
    run = SimpleNamespace(cfg=cfg, state={"ret_mean": 0.0, "ret_std": 1.0})
    opt = torch.optim.Adam(model.parameters(), lr=1e-3)
    ppo_update(model, opt, buf, run, np.random.default_rng(0))
    with torch.no_grad():
        logp, action, _ = policy_outputs(model, buf, idx)
        gain = action_log_prob(logp, action).numpy() - old
    assert gain[good].mean() > 0 > gain[~good].mean()


@pytest.mark.parametrize("which", ["DEFAULT_CHECKPOINT", "HINTED_CHECKPOINT"])
def test_the_shipped_checkpoints_load_and_record_how_they_were_made(which):
    """The package ships two checkpoints within the 20 MB limit, each with its command, seed
    and wall time, and each plays a tier-2 episode with clauses to success."""
    from robosched.aliswc import policy

    stem = getattr(policy, which)
    model, meta = load_checkpoint(stem)
    assert stem.with_suffix(".safetensors").stat().st_size < 20e6
    assert meta["provenance"]["command"].startswith("python -m robosched.aliswc.train")
    assert meta["provenance"]["seed"] == 0
    assert meta["provenance"]["wall_seconds"]["total"] <= 2 * 3600
    inst = generate_instance(tier_seeds()[2], "2", ltl=True)
    res = AliswcPolicy(model).play(inst)
    assert res.success and res.ltl_satisfaction_rate == 1.0


def test_the_shipped_hinted_policy_plays_its_hint_scorers_episodes():
    """The shipped hinted network follows the scorer its checkpoint names (the constants the
    scorer search picked): on tier seeds, with clauses, its episodes are that scorer's own."""
    from robosched.aliswc.policy import HINTED_CHECKPOINT, load_network
    from robosched.methods.greedyplus import GreedyPlus

    net, meta = load_network(HINTED_CHECKPOINT)
    scorer = GreedyPlus(**meta["model"]["scorer"])
    policy = AliswcPolicy(net)
    for seed in tier_seeds()[:3]:
        inst = generate_instance(seed, "1", ltl=True)
        assert policy.play(inst).makespan == run_episode(inst, scorer).makespan, seed


def test_aliswc_is_a_registered_method():
    from robosched.methods import get_method
    from robosched.sim import Params

    res = get_method("aliswc").solve(
        generate_instance(tier_seeds()[0], "1", ltl=True), params=Params(), seed=None, budget=None
    )
    assert res.success and res.ltl_satisfaction_rate == 1.0 and res.solve_time > 0


def test_resuming_a_run_that_is_not_there_exits_2_and_says_so(tmp_path, capsys):
    from robosched.aliswc.train import main

    assert main(["--run-dir", str(tmp_path / "none"), "--resume", "--workers", "1"]) == 2
    assert "no run to resume" in capsys.readouterr().err


def test_demos_0_starts_ppo_from_a_random_network(tmp_path):
    """``--demos 0`` skips demonstrations, labels, BC and DAgger: the history holds PPO
    updates only, with finite losses; the return scale is the first batch's (finite, not the
    default 1); the checkpoint is written and plays an episode; resuming adds updates."""
    from robosched.aliswc.train import main

    run_dir = tmp_path / "run"
    argv = ["--run-dir", str(run_dir), "--demos", "0", "--hint", "none", "--tier", "1"]
    argv += ["--workers", "1", "--envs", "2", "--threads", "1", "--ppo-steps", "32"]
    argv += ["--eval-episodes", "1", "--checkpoint-every", "1", "--d-model", "16"]
    argv += ["--heads", "2", "--layers", "1", "--ff", "32", "--minibatch", "64"]
    assert main([*argv, "--ppo-updates", "2"]) == 0
    state = json.loads((run_dir / "state.json").read_text())
    assert state["phase"] == "done" and state["ppo_update"] == 2
    assert [h["phase"] for h in state["history"]] == ["ppo", "ppo"]
    for h in state["history"]:
        for key in ("policy_loss", "value_loss", "entropy", "ret", "ratio_greedy_plus"):
            assert np.isfinite(h[key]), (key, h)
    assert np.isfinite(state["ret_mean"]) and state["ret_mean"] != 0.0
    assert np.isfinite(state["ret_std"]) and state["ret_std"] > 0
    assert "ret_fresh" not in state
    for name in ("bc_states.npz", "demos.jsonl", "after_bc.safetensors"):
        assert not (run_dir / name).exists()
    model, meta = load_checkpoint(run_dir / "latest")
    assert meta["ppo_update"] == 2 and model.cfg.hint == "none"
    assert AliswcPolicy(model).play(generate_instance(tier_seeds()[0], "1")).success
    assert main([*argv, "--ppo-updates", "3", "--resume"]) == 0
    state = json.loads((run_dir / "state.json").read_text())
    assert state["ppo_update"] == 3 and len(state["history"]) == 3


def test_train_config_is_the_command_line():
    from robosched.aliswc.train import TrainConfig

    cfg = TrainConfig.from_argv(["--run-dir", "x", "--shaping", "0", "--tier", "1", "--resume"])
    assert (cfg.run_dir, cfg.shaping, cfg.tier, cfg.resume) == ("x", 0.0, "1", True)
    with pytest.raises(TypeError):
        TrainConfig("x")  # type: ignore[misc]  # keyword-only
    with pytest.raises(TypeError):
        TrainConfig(ray="local")  # type: ignore[call-arg]  # an unknown option
    with pytest.raises(ValueError, match="--demos must be >= 0"):
        TrainConfig(demos=-1)
    with pytest.raises(ValueError, match="--tier"):
        TrainConfig(tier="stress")
    with pytest.raises(ValueError, match="dagger-fraction"):
        TrainConfig(dagger_fraction=0)
    with pytest.raises(ValueError, match="--lr"):
        TrainConfig(lr=-1.0)
    assert TrainConfig().search_generations == 20  # the shipped recipe searches the scorer
    with pytest.raises(SystemExit) as exit_:  # the command line: exit 2 with the message
        TrainConfig.from_argv(["--search-generations", "2", "--search-elite", "50"])
    assert exit_.value.code == 2
    with pytest.raises(ValueError, match="search-elite"):
        TrainConfig(search_generations=2, search_pairs=1, search_elite=5)


_STATES = _states(2)


def test_deviate_below_one_leaves_greedy_plus_first_choice_and_stays_allowed():
    """With ``deviate`` near 0 the policy takes a hinted candidate other than greedy+'s first
    choice whenever there is one; every decision stays inside the mask (the env raises)."""
    _, obs_list = _STATES
    model = _model()
    plain, leave = AliswcPolicy(model), AliswcPolicy(model, deviate=1e-6)
    moved = 0
    for obs in obs_list[:40]:
        hinted = np.flatnonzero(obs["hint"] > 0)
        a = leave.decide(obs)[0]
        assert obs["action_mask"][a] and obs["hint"][a] > 0
        if len(hinted) > 1:
            assert obs["hint"][a] < 1.0
            moved += 1
        assert obs["action_mask"][plain.decide(obs)[0]]
    assert moved > 0
    with pytest.raises(ValueError, match="deviate"):
        AliswcPolicy(model, deviate=0)


def test_hint_kinds_mark_greedy_plus_top_three():
    """Both kinds give greedy+'s own choice 1 and only its top three anything; ``rank`` gives
    1/2 and 1/3 to the next two, ``margin`` at most 1/2 (a tie with the first choice)."""
    from robosched.aliswc.hints import action_hints
    from robosched.methods.greedyplus import GreedyPlus

    env = RoboschedEnv(instance=generate_instance(training_seeds(9, 1)[0], "2"))
    env.reset()
    seen = 0
    for _ in range(200):
        mask = env.sim.mask
        if len(mask.actions()) > 2:
            kw = dict(max_depots=env.max_depots, max_tasks=env.max_tasks)
            rank = action_hints(env.sim, env.robot, mask, **kw)
            margin = action_hints(env.sim, env.robot, mask, kind="margin", **kw)
            first = env.encode_action(GreedyPlus()(env.sim, env.robot, mask))
            assert rank[first] == margin[first] == 1.0
            assert sorted(rank[rank > 0].tolist()) == pytest.approx([1 / 3, 0.5, 1.0])
            assert np.count_nonzero(margin) <= 3 and margin.max() == 1.0
            assert np.all(margin[np.arange(len(margin)) != first] <= 0.5)
            seen += 1
        allowed = np.flatnonzero(env.action_masks())
        _, _, done, _, _ = env.step(int(allowed[0]))
        if done:
            break
    assert seen > 5
    assert not action_hints(env.sim, env.robot, env.sim.mask, kind="none", **kw).any()
    with pytest.raises(ValueError, match="kind"):
        action_hints(env.sim, 0, env.sim.mask, kind="x", **kw)
    with pytest.raises(ValueError, match="hint"):
        ModelConfig(hint="x")
