"""Batched rollouts (robosched.aliswc.training.collect): one forward pass per step for all envs
gives each env the decisions the network makes for it alone; the stored states line up with
their actions, log-probabilities, values and rewards; the shipped methods resolve."""

from __future__ import annotations

import json

import numpy as np
import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("gymnasium")

from robosched.aliswc.config import ModelConfig  # noqa: E402
from robosched.aliswc.data import StateBuffer, obs_batch, policy_outputs  # noqa: E402
from robosched.aliswc.expert import training_seeds  # noqa: E402
from robosched.aliswc.hints import action_hints  # noqa: E402
from robosched.aliswc.model import (  # noqa: E402
    ActorCritic,
    action_log_prob,
    join_actions,
    masked_log_probs,
)
from robosched.aliswc.training.collect import (  # noqa: E402
    collect,
    flat_action,
    greedy_actions,
    make_envs,
    seed_stream,
)
from robosched.aliswc.training.config import TrainConfig  # noqa: E402
from robosched.errors import SimulationError  # noqa: E402
from robosched.generate import generate_instance, tier_seeds  # noqa: E402
from robosched.methods.greedyplus import GreedyPlus  # noqa: E402
from robosched.run import run_episode  # noqa: E402

NO_HINT = ModelConfig(d_model=16, heads=2, layers=1, ff=32, hint="none")
HINTED = ModelConfig(d_model=16, heads=2, layers=1, ff=32, hint="rank")


def _model(cfg: ModelConfig, seed: int = 0) -> ActorCritic:
    torch.manual_seed(seed)
    model = ActorCritic(cfg).eval()
    with torch.no_grad():  # larger weights than the init: decisions that depend on the input
        for p in model.parameters():
            p.mul_(3.0)
    return model


def _envs(cfg: ModelConfig, n: int, start: int = 4242, tier: str | None = "1"):
    return make_envs(cfg, envs=n, seeds=iter(training_seeds(start, 10 * n + 20)), tier=tier)


def _alone(model: ActorCritic, obs: dict[str, np.ndarray], i: int, hint: np.ndarray) -> int:
    """The network's greedy action on env ``i``'s observation as a batch of one."""
    single = {k: v[i] for k, v in obs.items()}
    single["hint"] = hint
    b = obs_batch(single, model.cfg)
    with torch.inference_mode():
        logp = masked_log_probs(model(*b.inputs())[:3], b.mask)
        heads = [lp.argmax(1) for lp in logp]
    return int(join_actions(*heads, model.cfg)[0])


@pytest.mark.parametrize("cfg", [NO_HINT, HINTED], ids=["no-hint", "hinted"])
def test_batched_greedy_decisions_are_each_envs_own(cfg):
    """Through several steps of 6 envs of two tiers' sizes (rows cut to the largest), the
    batched argmax of every env is the argmax of its observation alone, and it is allowed."""
    model = _model(cfg)
    for tier in ("1", "2"):
        envs = _envs(cfg, 6, tier=tier)
        obs, infos = envs.reset()
        for _ in range(25):
            sims = envs.sims
            hint = np.stack(
                [
                    action_hints(
                        sims[i],
                        int(infos["robot"][i]),
                        sims[i].mask,
                        max_depots=cfg.max_depots,
                        max_tasks=cfg.max_tasks,
                        kind=cfg.hint,
                    )
                    for i in range(6)
                ]
            )
            acts = greedy_actions(model, obs, hint)
            assert obs["action_mask"][np.arange(6), acts].all()
            assert acts.tolist() == [_alone(model, obs, i, hint[i]) for i in range(6)]
            obs, _, _, _, infos = envs.step(acts)


def test_ppo_rollouts_are_whole_episodes_aligned_with_their_log_probs_values_and_returns():
    """Mode "ppo": each env plays one recorded episode; the states come grouped by episode;
    the stored log-probability and value are the network's for the stored state and action
    (up to the buffer's float16 rows);
    an episode's rewards add up to its return (-makespan + shaping on success)."""
    model = _model(NO_HINT, seed=1)
    envs = _envs(NO_HINT, 4)
    got = collect(model, envs, mode="ppo", min_states=1, seed=3)
    buf = got.states
    ep = buf["episode"]
    assert len(got.results) == 4 and sorted(set(ep.tolist())) == [0, 1, 2, 3]
    assert (np.diff(ep) >= 0).all()  # grouped, in episode order
    assert got.steps >= len(buf)
    idx = np.arange(len(buf))
    with torch.no_grad():
        logp, action, value = policy_outputs(model, buf, idx)
        lp = action_log_prob(logp, action).numpy()
    assert np.allclose(lp, buf["logp"], atol=2e-2)
    assert np.allclose(value.numpy(), buf["value"], rtol=2e-2, atol=5e-2)
    assert np.abs(lp - buf["logp"]).mean() < 2e-3
    assert buf["mask"][idx, buf["action"].astype(int)].all()
    for r in got.results:
        total = float(buf["ret"][ep == r["episode"]].sum())
        expected = -r["makespan"] + 10.0 if r["success"] else None
        if expected is not None:
            assert total == pytest.approx(expected, abs=1e-3)


def test_ppo_rollouts_start_episodes_until_min_states_are_held():
    """With 2 envs and a min_states above one episode's states, more episodes than envs are
    recorded, all of them whole, and at least min_states states are held."""
    model = _model(NO_HINT)
    got = collect(model, _envs(NO_HINT, 2), mode="ppo", min_states=400, seed=0)
    assert len(got.states) >= 400 and len(got.results) > 2
    assert set(got.states["episode"].tolist()) == {r["episode"] for r in got.results}


@pytest.mark.parametrize("teacher", ["greedy+", "greedy+c"])
def test_teacher_episodes_are_the_teachers_own_with_returns_to_go(teacher: str):
    """Mode "teacher": the run's teacher (greedy+, or greedy+c: its coordination terms on)
    plays; each episode's makespan is that teacher's on that instance (run_episode), every
    stored action is allowed, and ``ret`` counts down each episode to its last reward."""
    constants = TrainConfig.from_argv(["--teacher", teacher]).teacher_constants()
    envs = _envs(NO_HINT, 3, start=777)
    got = collect(None, envs, mode="teacher", cfg=NO_HINT, episodes=5, teacher=constants)
    assert len(got.results) == 5
    for r in got.results:
        inst = generate_instance(r["seed"], "1")
        assert r["makespan"] == run_episode(inst, GreedyPlus(**dict(constants))).makespan
    buf = got.states
    assert buf["mask"][np.arange(len(buf)), buf["action"].astype(int)].all()
    for r in got.results:
        ret = buf["ret"][buf["episode"] == r["episode"]]
        if r["success"]:
            assert ret[0] == pytest.approx(-r["makespan"] + 10.0, abs=1e-3)


def test_dagger_labels_are_greedy_plus_choices_on_the_networks_states():
    """Mode "dagger": the network plays; every stored label is greedy+'s choice at that state
    (the env replayed to it), carries no return (episode -1) and a fraction keeps fewer."""
    model = _model(NO_HINT, seed=2)
    got = collect(model, _envs(NO_HINT, 3), mode="dagger", episodes=3, fraction=1.0)
    buf = got.states
    assert len(buf) > 0 and (buf["episode"] == -1).all()
    assert buf["mask"][np.arange(len(buf)), buf["action"].astype(int)].all()
    few = collect(model, _envs(NO_HINT, 3), mode="dagger", episodes=3, fraction=0.3)
    assert 0 < len(few.states) < len(buf)
    # the labels are greedy+'s: replay one network episode state by state
    envs = _envs(NO_HINT, 1)
    obs, infos = envs.reset()
    labelled = collect(model, _envs(NO_HINT, 1), mode="dagger", episodes=1).states
    teacher = GreedyPlus()
    for j in range(min(len(labelled), 30)):
        sim = envs.sims[0]
        want = flat_action(teacher(sim, int(infos["robot"][0]), sim.mask), sim.num_depots, NO_HINT)
        assert int(labelled["action"][j]) == want
        assert np.array_equal(labelled["mask"][j], obs["action_mask"][0].astype(bool))
        obs, _, done, _, infos = envs.step(
            greedy_actions(model, obs, np.zeros((1, NO_HINT.num_actions)))
        )
        if done[0]:
            break


def test_the_seed_stream_skips_the_tier_seeds_and_does_not_end():
    """Envs that step on after their recorded episode start further episodes: the stream the
    training gives them goes on past any count, never through a tier seed."""
    import itertools

    t = tier_seeds()[0]
    got = list(itertools.islice(seed_stream(t - 2), 5000))
    assert got[:4] == [t - 2, t - 1, t + 1, t + 2]
    assert not set(got) & set(tier_seeds()) and len(set(got)) == 5000


def test_collect_refuses_options_against_its_mode():
    model = _model(NO_HINT)
    envs = _envs(NO_HINT, 1)
    with pytest.raises(ValueError, match="mode"):
        collect(model, envs, mode="nope", episodes=1)
    with pytest.raises(ValueError, match="min_states"):
        collect(model, envs, mode="ppo", episodes=1)
    with pytest.raises(ValueError, match="needs a model"):
        collect(None, envs, mode="eval", episodes=1)
    with pytest.raises(ValueError, match="fraction"):
        collect(model, envs, mode="dagger", episodes=1, fraction=0)


def test_the_vector_env_draws_the_seeds_stream_and_says_when_it_runs_out():
    """``seeds``: env i's first instance is the stream's i-th seed, auto-resets take the next
    ones, and a stream that runs out is a SimulationError; a fixed instance refuses it."""
    from robosched.env import RoboschedVectorEnv

    seeds = training_seeds(99, 4)
    envs = RoboschedVectorEnv(2, tier="1", seeds=iter(seeds), skip_forced=True)
    _, infos = envs.reset()
    assert infos["instance_seed"].tolist() == seeds[:2]
    with pytest.raises(SimulationError, match="ran out"):
        for _ in range(10_000):
            _, _, _, _, infos = envs.step(np.argmax(envs.action_masks(), axis=1))
    inst = generate_instance(tier_seeds()[0], "1")
    with pytest.raises(ValueError, match="seeds"):
        RoboschedVectorEnv(1, instance=inst, seeds=iter([1]))


def test_train_config_takes_the_hint_and_the_teacher():
    cfg = TrainConfig.from_argv(["--hint", "none", "--teacher", "greedy+", "--envs", "8"])
    assert cfg.model_config().hint == "none" and cfg.teacher == "greedy+" and cfg.envs == 8
    with pytest.raises(ValueError, match="--hint"):
        TrainConfig(hint="ranks")
    with pytest.raises(ValueError, match="--teacher"):
        TrainConfig(teacher="ga")
    with pytest.raises(ValueError, match="--envs"):
        TrainConfig(envs=0)


def test_the_shipped_methods_resolve_to_the_network_alone_and_the_hinted_network():
    """``aliswc`` is the network deciding alone (its checkpoint says hint "none"),
    ``aliswc-hinted`` the network reading greedy+'s ranking (hint "rank", a searched scorer);
    both play a tier-1 episode with clauses to success."""
    from robosched.aliswc.policy import DEFAULT_CHECKPOINT, HINTED_CHECKPOINT
    from robosched.methods import get_method
    from robosched.sim import Params

    alone = json.loads(DEFAULT_CHECKPOINT.with_suffix(".json").read_text())
    hinted = json.loads(HINTED_CHECKPOINT.with_suffix(".json").read_text())
    assert alone["model"]["hint"] == "none" and alone["model"]["scorer"] == {}
    assert hinted["model"]["hint"] == "rank" and hinted["model"]["scorer"]
    inst = generate_instance(tier_seeds()[0], "1", ltl=True)
    for name in ("aliswc", "aliswc-hinted"):
        res = get_method(name).solve(inst, params=Params(), seed=None, budget=None)
        assert res.success and res.ltl_satisfaction_rate == 1.0, name


def _greedy_plus_run(tmp_path, **kw):

    base = dict(
        run_dir=str(tmp_path / "run"),
        workers=1,
        threads=1,
        hint="none",
        teacher="greedy+",
        tier="1",
        demos=4,
        envs=4,
        d_model=16,
        heads=2,
        layers=1,
        ff=32,
        bc_epochs=1,
        dagger_rounds=1,
        dagger_episodes=4,
        ppo_updates=0,
        ppo_steps=32,
        eval_episodes=2,
    )
    base.update(kw)
    return TrainConfig(**base)


def test_a_training_run_with_the_greedy_plus_teacher_uses_the_batched_rollouts(tmp_path):
    """``--teacher greedy+ --hint none``: demonstrations, BC and a DAgger round run on tier-1
    instances through the batched collector (no demos.jsonl, no scorer search), the stored
    states carry no hints, and the checkpoint reads none."""
    from robosched.aliswc.policy import load_checkpoint
    from robosched.aliswc.train import train

    stem = train(_greedy_plus_run(tmp_path))
    state = json.loads((tmp_path / "run" / "state.json").read_text())
    assert [h["phase"] for h in state["history"]] == ["demos", "bc", "dagger"]
    assert state["phase"] == "done" and state["history"][0]["episodes"] == 4
    assert state["history"][2]["labels"] > 0
    assert not (tmp_path / "run" / "demos.jsonl").exists()
    model, _ = load_checkpoint(stem)
    assert model.cfg.hint == "none"
    with np.load(tmp_path / "run" / "bc_states.npz") as z:
        buf = StateBuffer.from_arrays(model.cfg, {k: z[k] for k in z.files})
    assert len(buf) > 0 and not buf["hint"].any()


def test_dagger_clauses_plays_the_rounds_on_instances_with_clause_sets(tmp_path, monkeypatch):
    """``--dagger-clauses``: every instance DAgger's batched rounds play carries a clause set,
    and the round still labels states."""
    from robosched.aliswc.train import train
    from robosched.aliswc.training import dagger

    built = []

    def recording(*args, **kw):
        envs = make_envs(*args, **kw)
        built.append(envs)
        return envs

    monkeypatch.setattr(dagger, "make_envs", recording)
    train(_greedy_plus_run(tmp_path, dagger_clauses=True))
    state = json.loads((tmp_path / "run" / "state.json").read_text())
    assert state["history"][2]["phase"] == "dagger" and state["history"][2]["labels"] > 0
    assert built and all(inst.clauses for envs in built for inst in envs.instances)


def test_a_finished_run_resumed_with_more_dagger_rounds_and_ppo_runs_just_those(tmp_path):
    """A finished run without PPO, resumed with one more DAgger round and a PPO update (the
    batched sampled rollouts), runs just those two."""
    from dataclasses import replace

    from robosched.aliswc.train import train

    cfg = _greedy_plus_run(tmp_path)
    train(cfg)
    train(replace(cfg, resume=True, dagger_rounds=2, ppo_updates=1))
    state = json.loads((tmp_path / "run" / "state.json").read_text())
    assert [h["phase"] for h in state["history"]] == ["demos", "bc", "dagger", "dagger", "ppo"]
    assert state["history"][4]["transitions"] >= 32 and state["dagger_round"] == 2
    assert state["phase"] == "done" and state["ppo_update"] == 1
