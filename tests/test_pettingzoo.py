"""Tests of ltlshield.pettingzoo: the AEC and Parallel shield wrappers, on PettingZoo's
tic-tac-toe (AEC, masks in the observations) and cooperative pong (Parallel and AEC, masks in the
infos)."""

from __future__ import annotations

import importlib
import importlib.util
import itertools
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

from tests.scripts import script_module

pytest.importorskip("pettingzoo")
pytest.importorskip("pygame")  # the envs below draw with it

with warnings.catch_warnings():  # PettingZoo >= 1.28 prefers pettingzoo.make; 1.24 lacks it
    warnings.simplefilter("ignore", DeprecationWarning)
    from pettingzoo.butterfly import cooperative_pong_v6
    from pettingzoo.classic import tictactoe_v3

from gymnasium.spaces import Box
from pettingzoo.test import api_test, parallel_api_test
from pettingzoo.test.example_envs import generated_agents_env_action_mask_info_v0
from pettingzoo.utils.conversions import turn_based_aec_to_parallel
from pettingzoo.utils.wrappers import BaseParallelWrapper, BaseWrapper

from ltlshield import Shield, ShieldError
from ltlshield.counters import RuleCounts
from ltlshield.errors import (
    AllActionsBlockedError,
    AllActionsBlockedWarning,
    BlockedActionError,
    TraceError,
)
from ltlshield.events import as_event
from ltlshield.pettingzoo import ShieldAECWrapper, ShieldParallelWrapper

pytestmark = pytest.mark.filterwarnings("ignore::UserWarning")  # pong's render-mode notice
EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "pettingzoo_shield.py"
CELL = ("corner", "edge", "corner", "edge", "centre", "edge", "corner", "edge", "corner")
TTT = {
    "p2-no-centre": "G !mark(player_2, centre)",
    "p2-corner-first": "!mark(player_2, edge) W mark(player_2, corner)",
}
PONG = {
    "not-both-up": "G !(up(paddle_0) & up(paddle_1))",
    "no-echo-down": "G(down(paddle_0) -> X !down(paddle_1))",
}
# player_1 on the edges, player_2 in the corners: no winner, and only the centre is left
CENTRE_LAST = (1, 0, 3, 2, 5, 6, 7, 8)


def mark(env, agent, action):
    return f"mark({agent}, {CELL[action]})"


def marks(env, agent):
    return [mark(env, agent, a) for a in range(9)]


def move(env, agent):
    return ["", f"up({agent})", f"down({agent})"]


def ttt(clauses=TTT, **options) -> ShieldAECWrapper:
    return ShieldAECWrapper(tictactoe_v3.env(), clauses, mark, **options)


def pong(clauses=PONG, max_cycles=30, **options) -> ShieldParallelWrapper:
    env = cooperative_pong_v6.parallel_env(max_cycles=max_cycles)
    return ShieldParallelWrapper(env, clauses, labels=move, **options)


def legal(env: ShieldAECWrapper, agent) -> np.ndarray:
    """The env's own legality mask, read under the wrapper."""
    return env.env.observe(agent)["action_mask"].astype(bool)


def play_ttt(env: ShieldAECWrapper, seed: int, *, check=None) -> list[tuple[str, int]]:
    """One random game sampling from the observation's mask; the (agent, cell) moves made."""
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    moves = []
    for agent in env.agent_iter():
        obs, _, terminated, truncated, info = env.last()
        if terminated or truncated:
            env.step(None)
            continue
        if check is not None:
            check(env, agent, obs, info)
        action = int(rng.choice(np.flatnonzero(obs["action_mask"])))
        env.step(action)
        executed = env.infos[agent]["shield"]["replaced"]
        moves.append((agent, action if executed is None else executed[1]))
    return moves


def broken(moves: list[tuple[str, int]]) -> set[str]:
    """The rules of TTT a game's moves break, decided from the moves alone."""
    p2 = [CELL[c] for a, c in moves if a == "player_2"]
    out = {"p2-no-centre"} if "centre" in p2 else set()
    first = next((k for k in p2 if k in ("edge", "corner")), None)
    return out | ({"p2-corner-first"} if first == "edge" else set())


# -- AEC ----------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "make",
    [
        lambda: ttt(),
        lambda: ttt(mode="monitor", info="full"),
        lambda: ShieldAECWrapper(tictactoe_v3.env(), TTT, labels=marks, info="full"),
        lambda: ShieldAECWrapper(
            cooperative_pong_v6.env(max_cycles=20), PONG, labels=move, info="full"
        ),
    ],
    ids=["tictactoe", "tictactoe-monitor", "tictactoe-labels", "pong-aec"],
)
def test_aec_wrapper_passes_pettingzoo_api_test(make):
    """PettingZoo's own AEC API test passes on the wrapped envs."""
    api_test(make(), num_cycles=40)


def test_aec_observation_mask_is_the_env_legality_and_the_rules():
    """At every turn of random masked games the observation's mask is the env's legal mask ANDed
    with the shield's (asked independently), action_mask() agrees, and no info mask is added."""

    def check(env, agent, obs, info):
        rules = env.shield.mask([mark(None, agent, a) for a in range(9)])
        assert obs["action_mask"].dtype == np.int8
        assert (obs["action_mask"].astype(bool) == (legal(env, agent) & rules)).all()
        assert (env.action_mask(agent) == obs["action_mask"].astype(bool)).all()
        assert "action_mask" not in info
        other = "player_1" if agent == "player_2" else "player_2"
        assert not env.observe(other)["action_mask"].any()  # PettingZoo: others' masks are 0

    env = ttt()
    for seed in range(20):
        play_ttt(env, seed, check=check)


def test_aec_random_masked_games_never_break_a_rule():
    """Random games sampling from the observation's mask never break a rule: no violation is
    recorded, and the moves themselves keep both rules; the counters agree."""
    env = ttt()
    for seed in range(60):
        moves = play_ttt(env, seed)
        assert broken(moves) == set() and env.shield.violations == ()
    assert all(c.violated == 0 and c.replaced == 0 for c in env.counts()["total"].values())
    assert env.counts()["total"]["p2-no-centre"].blocked > 0


def test_aec_monitor_counts_exactly_the_rules_random_play_breaks():
    """In monitor mode masks are the env's own, no action changes, and the counters' violations
    equal, per rule, the games whose moves break it (more than none)."""
    env = ttt(mode="monitor")
    expected = dict.fromkeys(TTT, 0)

    def check(env, agent, obs, info):
        assert (obs["action_mask"].astype(bool) == legal(env, agent)).all()

    for seed in range(40):
        moves = play_ttt(env, seed, check=check)
        for cid in broken(moves):
            expected[cid] += 1
    total = env.counts()["total"]
    assert {cid: c.violated for cid, c in total.items()} == expected
    assert all(n > 0 for n in expected.values())
    assert all(c.replaced == 0 for c in total.values())


def test_aec_blocked_action_is_replaced_by_an_allowed_legal_one_reproducibly():
    """A blocked action taken anyway is replaced by an allowed, legal one, reported and counted;
    the same reset seed gives the same replacement."""
    executed = []
    for _ in range(2):
        env = ttt()
        env.reset(seed=3)
        env.step(0)
        mask = env.action_mask("player_2")
        env.step(4)
        requested, done = env.infos["player_2"]["shield"]["replaced"]
        assert requested == 4 and mask[done] and env.unwrapped.board.squares[4] == 0
        assert env.counts()["episode"]["p2-no-centre"] == RuleCounts(blocked=1, replaced=1)
        executed.append(done)
    assert executed[0] == executed[1]


def test_aec_blocked_action_raises_and_steps_nothing():
    """With on_blocked_action='raise' a blocked action raises, naming agent, action and rule."""
    env = ttt(on_blocked_action="raise")
    env.reset(seed=0)
    env.step(0)
    with pytest.raises(BlockedActionError) as caught:
        env.step(4)
    assert str(caught.value) == (
        "action 4 of agent 'player_2' is blocked by clauses ('p2-no-centre',); choose one where "
        "action_mask('player_2') is true"
    )
    assert (caught.value.action, caught.value.blocked_by) == (4, ("p2-no-centre",))
    assert env.agent_selection == "player_2" and env.shield.steps == 1
    assert env.unwrapped.board.squares == [1, 0, 0, 0, 0, 0, 0, 0, 0]


def test_aec_all_blocked_raises_or_warns_and_allows_all():
    """When the only free cell is the centre player_1 must not mark, 'raise' raises naming it,
    and 'warn' warns and lets player_1 mark it, which is then a violation."""
    rules = {"p1-no-centre": "G !mark(player_1, centre)"}
    env = ttt(rules)
    env.reset(seed=0)
    for cell in CENTRE_LAST[:-1]:
        env.step(cell)
    with pytest.raises(AllActionsBlockedError) as caught:
        env.step(CENTRE_LAST[-1])
    assert str(caught.value) == (
        "all 1 actions agent 'player_1' may take are blocked after step 8 (4 by "
        "('p1-no-centre',)); allow them with on_all_blocked='warn'"
    )
    assert caught.value.blocked == {4: ("p1-no-centre",)}
    with pytest.raises(ShieldError, match=r"^no mask for agent 'player_1': the last reset\(\) or"):
        env.step(4)

    env = ttt(rules, on_all_blocked="warn")
    env.reset(seed=0)
    for cell in CENTRE_LAST[:-1]:
        env.step(cell)
    with pytest.warns(AllActionsBlockedWarning, match=r"after step 8 .*; allowing all$"):
        env.step(CENTRE_LAST[-1])
    assert env.observe("player_1")["action_mask"].tolist() == [0, 0, 0, 0, 1, 0, 0, 0, 0]
    env.step(4)
    assert env.infos["player_1"]["shield"]["violated"] == ("p1-no-centre",)
    assert env.counts()["episode"]["p1-no-centre"].violated == 1


def test_aec_done_agents_record_nothing_and_the_end_reports_the_counts():
    """When every agent is done each agent's info has the episode's and total counts, their
    step(None) records nothing, stepping after the end says to reset, and reset starts a new
    episode count while the total keeps the old one."""
    env = ttt()
    env.reset(seed=0)
    for cell in (4, 0, 3, 1, 5):  # player_1 wins with the middle row (column) 3-4-5
        env.step(cell)
    steps, counts = env.shield.steps, env.counts()
    assert steps == 5 and all(env.terminations.values())
    assert not env.action_mask("player_1").any() and not env.action_mask("player_2").any()
    for agent in env.possible_agents:
        assert env.infos[agent]["shield"]["episode"] == counts["episode"]
        assert env.infos[agent]["shield"]["total"] == counts["total"]
    env.step(None)
    env.step(None)
    assert env.agents == [] and env.shield.steps == steps
    with pytest.raises(ShieldError) as caught:
        env.step(0)
    assert str(caught.value) == "the episode is over (every agent is done); call reset() first"
    assert counts["episode"]["p2-corner-first"] == RuleCounts(blocked=4)  # the free edges
    env.reset(seed=1)
    assert env.counts() == {"episode": dict.fromkeys(TTT, RuleCounts()), "total": counts["total"]}


def test_aec_full_info_names_what_blocks_the_acting_agent():
    """info='full' adds blocked (the acting agent's), violations and verdicts."""
    env = ttt(info="full")
    env.reset(seed=0)
    env.step(0)
    info = env.infos["player_2"]["shield"]
    edges = dict.fromkeys((1, 3, 5, 7), ("p2-corner-first",))
    assert info["blocked"] == {**edges, 4: ("p2-no-centre",)}
    assert info["violations"] == () and set(info["verdicts"]) == set(TTT)
    assert env.infos["player_1"]["shield"]["blocked"] == {}


def test_aec_mask_goes_into_the_info_when_observations_carry_none():
    """In AEC cooperative pong (image observations) the acting agent's mask is in its info, the
    trace interleaves the paddles' turns, and the other agent's action_mask() is what it could
    take now."""
    rules = {"answer": "G(up(paddle_0) -> X !up(paddle_1))"}
    env = ShieldAECWrapper(cooperative_pong_v6.env(max_cycles=20), rules, labels=move)
    env.reset(seed=0)
    assert env.infos["paddle_0"]["action_mask"].tolist() == [1, 1, 1]
    assert "action_mask" not in env.infos["paddle_1"]
    env.step(1)  # paddle_0 up: paddle_1, next, must not go up
    assert env.agent_selection == "paddle_1"
    assert env.infos["paddle_1"]["action_mask"].tolist() == [1, 0, 1]
    assert "action_mask" not in env.infos["paddle_0"]
    assert env.action_mask("paddle_0").tolist() == [True, True, True]
    env.step(1)
    assert env.infos["paddle_1"]["shield"]["replaced"][0] == 1 and env.shield.violations == ()
    with pytest.raises(ValueError, match=r"^agent 'nobody' is not live; the live agents are"):
        env.action_mask("nobody")
    monitor = ShieldAECWrapper(cooperative_pong_v6.env(), rules, labels=move, mode="monitor")
    monitor.reset(seed=0)
    monitor.step(1)
    assert monitor.action_mask("paddle_1").all() and monitor.action_mask("paddle_0").all()
    assert monitor.infos["paddle_1"]["action_mask"].tolist() == [1, 1, 1]
    assert monitor.counts()["episode"]["answer"].blocked == 1


def test_aec_the_envs_info_masks_are_anded_with_the_rules():
    """On PettingZoo's own test env with legality masks in the infos (one legal action per turn,
    agents made during the episode, action spaces made anew at reset), the acting agent's info
    mask is the env's ANDed with the rules', or the env's when that leaves nothing ('warn')."""
    rules = ["G !chose(0)"]
    env = ShieldAECWrapper(
        generated_agents_env_action_mask_info_v0.env(),
        rules,
        lambda env, agent, action: "chose(0)" if action == 0 else "",
        on_all_blocked="warn",
    )
    rng = np.random.default_rng(0)
    seen = {"anded": 0, "all blocked": 0}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AllActionsBlockedWarning)
        api_test(env, num_cycles=20)
        env.reset(seed=0)
        for agent in env.agent_iter(200):
            _, _, terminated, truncated, info = env.last()
            if terminated or truncated:
                env.step(None)
                continue
            own = env.env.infos[agent]["action_mask"].astype(bool)
            rule = np.arange(len(own)) != 0
            expected = own & rule if (own & rule).any() else own
            assert (info["action_mask"].astype(bool) == expected).all()
            seen["anded" if (own & rule).any() else "all blocked"] += 1
            env.step(int(rng.choice(np.flatnonzero(info["action_mask"]))))
    assert all(n > 0 for n in seen.values()) and len(env.agents) > 5  # 5 at reset


def test_aec_before_reset_and_bad_actions():
    """step() and action_mask() need reset(); a live agent's action must be in its space."""
    env = ttt()
    with pytest.raises(ShieldError, match=r"^call reset\(\) before step\(\)$"):
        env.step(0)
    with pytest.raises(ShieldError, match=r"^call reset\(\) before action_mask\(\)$"):
        env.action_mask("player_1")
    env.reset(seed=0)
    for bad in (9, None, True):
        with pytest.raises(ValueError, match=r"of agent 'player_1' is not in Discrete\(9\)$"):
            env.step(bad)
    env.step(np.int32(0))  # numpy integers are actions
    assert env.unwrapped.board.squares[0] == 1


# -- Parallel -----------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "make",
    [
        lambda: pong(),
        lambda: pong(mode="monitor", info="full"),
        lambda: ShieldParallelWrapper(
            turn_based_aec_to_parallel(tictactoe_v3.env()), TTT, mark, info="full"
        ),
    ],
    ids=["pong", "pong-monitor", "tictactoe-turn-based"],
)
def test_parallel_wrapper_passes_pettingzoo_parallel_api_test(make):
    """PettingZoo's own Parallel API test passes on the wrapped envs."""
    parallel_api_test(make(), num_cycles=40)


def allowed_joint(shield: Shield, choices: dict[str, list[int]]) -> list[bool]:
    """Whether the shield allows each combination of the paddles' choices (events built here)."""
    events = [
        frozenset().union(
            *(as_event(move(None, a)[k]) for a, k in zip(choices, combo, strict=True))
        )
        for combo in itertools.product(*choices.values())
    ]
    return [shield.allows(e) for e in events]


def check_box(env: ShieldParallelWrapper, infos) -> bool:
    """Assert the masks are a safe, maximal box; return whether it leaves out an allowed joint
    action."""
    masks = {a: infos[a]["action_mask"].astype(bool) for a in env.agents}
    assert all((env.action_mask(a) == m).all() for a, m in masks.items())
    inside = {a: np.flatnonzero(m).tolist() for a, m in masks.items()}
    assert all(allowed_joint(env.shield, inside))  # safe
    for a, m in masks.items():  # maximal
        for v in np.flatnonzero(~m).tolist():
            assert not all(allowed_joint(env.shield, {**inside, a: [*inside[a], v]}))
    every = allowed_joint(env.shield, {a: [0, 1, 2] for a in env.agents})
    return sum(every) > np.prod([len(v) for v in inside.values()])


def test_parallel_masks_sampled_independently_never_break_a_rule():
    """Each paddle samples from its own mask, independently: across seeded random episodes every
    joint action is allowed, nothing is replaced, nothing violated; the masks are a safe,
    maximal box at every step, at times (as documented) smaller than all that is allowed."""
    env = pong(max_cycles=40)
    rng = np.random.default_rng(0)
    steps = smaller = 0
    for seed in range(6):
        _, infos = env.reset(seed=seed)
        while env.agents:
            smaller += check_box(env, infos)
            actions = {
                a: int(rng.choice(np.flatnonzero(infos[a]["action_mask"]))) for a in env.agents
            }
            event = frozenset().union(*(as_event(move(None, a)[k]) for a, k in actions.items()))
            assert env.shield.allows(event)
            _, _, _, _, infos = env.step(actions)
            assert all(
                i["shield"] == {"replaced": None, "violated": ()} or "episode" in i["shield"]
                for i in infos.values()
            )
            steps += 1
    assert env.shield.violations == () and steps > 100 and smaller > 0
    assert all(c.violated == 0 and c.replaced == 0 for c in env.counts()["total"].values())


def test_parallel_blocked_joint_actions_are_replaced_inside_the_box():
    """Random unmasked joint actions: those the shield allows are stepped as is (even outside
    the masks); in those it blocks, exactly the agents outside their masks are replaced, by
    actions inside them; no rule is ever broken."""
    env = pong(max_cycles=40)
    rng = np.random.default_rng(1)
    seen = {"stepped-outside": 0, "replaced": 0}
    for seed in range(4):
        _, infos = env.reset(seed=seed)
        while env.agents:
            masks = {a: infos[a]["action_mask"].astype(bool) for a in env.agents}
            actions = {a: int(rng.integers(3)) for a in env.agents}
            event = frozenset().union(*(as_event(move(None, a)[k]) for a, k in actions.items()))
            allowed = env.shield.allows(event)
            _, _, _, _, infos = env.step(actions)
            for a, k in actions.items():
                replaced = infos[a]["shield"]["replaced"]
                if allowed or masks[a][k]:
                    assert replaced is None
                    seen["stepped-outside"] += allowed and not masks[a][k]
                else:
                    assert replaced[0] == k and masks[a][replaced[1]]
                    seen["replaced"] += 1
    assert env.shield.violations == () and all(n > 0 for n in seen.values())
    assert env.counts()["total"]["not-both-up"].replaced > 0


def test_parallel_monitor_counts_exactly_the_rules_random_play_breaks():
    """In monitor mode masks are all true, nothing is replaced, and each rule's violations are
    the episodes whose joint actions break it."""
    env = pong(max_cycles=30, mode="monitor")
    rng = np.random.default_rng(2)
    expected = dict.fromkeys(PONG, 0)
    for seed in range(5):
        _, infos = env.reset(seed=seed)
        log = []
        while env.agents:
            assert all(infos[a]["action_mask"].all() for a in env.agents)
            actions = {a: int(rng.integers(3)) for a in env.agents}
            _, _, _, _, infos = env.step(actions)
            assert all(i["shield"]["replaced"] is None for i in infos.values())
            log.append((actions["paddle_0"], actions["paddle_1"]))
        expected["not-both-up"] += any(s == (1, 1) for s in log)
        expected["no-echo-down"] += any(a[0] == 2 and b[1] == 2 for a, b in itertools.pairwise(log))
    assert {c: n.violated for c, n in env.counts()["total"].items()} == expected
    assert sum(expected.values()) > 0


def test_parallel_blocked_joint_action_raises_and_steps_nothing():
    """With on_blocked_action='raise' a blocked joint action raises, naming it and the rule."""
    env = pong(on_blocked_action="raise")
    env.reset(seed=0)
    with pytest.raises(BlockedActionError) as caught:
        env.step({"paddle_0": 1, "paddle_1": 1})
    assert str(caught.value) == (
        "the joint action {'paddle_0': 1, 'paddle_1': 1} is blocked by clauses ('not-both-up',); "
        "choose each agent's action where action_mask(agent) is true"
    )
    assert caught.value.action == {"paddle_0": 1, "paddle_1": 1}
    assert env.shield.steps == 0


def test_parallel_full_info_names_what_keeps_each_action_out_of_the_box():
    """info='full' adds, per agent, the clauses that keep each left-out action out of the box,
    and the shield's violations and verdicts; action_mask() of an agent not live is an error."""
    env = pong(info="full")
    _, infos = env.reset(seed=0)
    blocked = {a: infos[a]["shield"]["blocked"] for a in env.agents}
    assert sorted(blocked.values(), key=len) == [{}, {1: ("not-both-up",)}]
    assert all(infos[a]["shield"]["violations"] == () for a in env.agents)
    assert set(infos["paddle_0"]["shield"]["verdicts"]) == set(PONG)
    with pytest.raises(ValueError, match=r"^agent 'ghost' is not live; the live agents are \("):
        env.action_mask("ghost")


def test_parallel_refuses_more_joint_actions_than_max_joint():
    """Past max_joint joint actions, reset raises and says what to do."""
    with pytest.raises(ShieldError) as caught:
        pong(max_joint=8).reset(seed=0)
    assert str(caught.value) == (
        "the 2 acting agents have 9 joint actions (3 x 3), more than max_joint=8; raise "
        "max_joint, or shield the env's AEC version with ShieldAECWrapper, which masks one "
        "agent at a time, exactly"
    )
    pong(max_joint=9).reset(seed=0)


def test_parallel_all_blocked_raises_or_warns_and_allows_all():
    """Per-clause answers (joint=False) let paddle_0 go down into a state where no joint action
    can keep both rules: 'raise' raises with every joint action's blockers; 'warn' warns and
    allows all."""
    rules = ["G(down(paddle_0) -> X up(paddle_0))", "G(down(paddle_0) -> X !up(paddle_0))"]
    env = pong(Shield(rules, joint=False))
    env.reset(seed=0)
    with pytest.raises(AllActionsBlockedError) as caught:
        env.step({"paddle_0": 2, "paddle_1": 0})
    assert str(caught.value).startswith(
        "all 9 joint actions of ['paddle_0', 'paddle_1'] the env allows are blocked after step 1 "
        "((0, 0) by (0,), (0, 1) by (0,), (0, 2) by (0,), (1, 0) by (1,), ...)"
    )
    assert caught.value.blocked[(1, 2)] == (1,) and len(caught.value.blocked) == 9
    with pytest.raises(ShieldError) as caught:
        env.step({"paddle_0": 0, "paddle_1": 0})
    assert str(caught.value) == (
        "no masks: the last reset() or step() raised; call reset() before step()"
    )
    env.reset(seed=0)  # the raised episode's counts are an episode of their own
    assert env.counts()["total"][0].blocked == 5 and env.counts()["episode"][0].blocked == 0

    env = pong(Shield(rules, joint=False), on_all_blocked="warn")
    env.reset(seed=0)
    with pytest.warns(AllActionsBlockedWarning, match=r"; allowing all$"):
        _, _, _, _, infos = env.step({"paddle_0": 2, "paddle_1": 0})
    assert all(infos[a]["action_mask"].all() for a in env.agents)
    # every action of both paddles is left out; paddle_0's up only by clause 1, its others by 0
    counts = env.counts()["episode"]
    assert (counts[0].blocked, counts[1].blocked) == (5, 4)
    _, _, _, _, infos = env.step({"paddle_0": 0, "paddle_1": 0})
    assert infos["paddle_0"]["shield"]["violated"] == (0,)


def test_parallel_turn_based_envs_mask_the_mover_in_its_observation():
    """Tic-tac-toe made parallel: the mover's observation mask is the env's ANDed with the
    rules', the waiting player is not labelled and its (ignored) action records nothing."""
    calls = []

    def label(env, agent, action):
        calls.append(agent)
        return mark(env, agent, action)

    rules = {**TTT, "p1-no-centre": "G !mark(player_1, centre)"}
    env = ShieldParallelWrapper(turn_based_aec_to_parallel(tictactoe_v3.env()), rules, label)
    obs, infos = env.reset(seed=0)
    assert set(calls) == {"player_1"} and "action_mask" not in infos["player_1"]
    assert obs["player_1"]["action_mask"].tolist() == [1, 1, 1, 1, 0, 1, 1, 1, 1]
    assert obs["player_2"]["action_mask"].tolist() == [0] * 9
    calls.clear()
    obs, _, _, _, infos = env.step({"player_1": 0, "player_2": 4})  # player_2's 4 is ignored
    assert set(calls) == {"player_2"} and env.shield.violations == ()
    assert obs["player_2"]["action_mask"].tolist() == [0, 0, 1, 0, 0, 0, 1, 0, 1]  # corners
    assert env.action_mask("player_1").tolist() == [False] * 9


def test_parallel_episode_end_counts_and_errors():
    """The step that ends the episode reports the counts in every agent's info; stepping on says
    to reset; reset needs no agent's action and starts a new episode count."""
    env = pong(max_cycles=5)
    with pytest.raises(ShieldError, match=r"^call reset\(\) before step\(\)$"):
        env.step({})
    with pytest.raises(ShieldError, match=r"^call reset\(\) before action_mask\(\)$"):
        env.action_mask("paddle_0")
    env.reset(seed=0)
    with pytest.raises(ValueError) as caught:
        env.step({"paddle_0": 0, "ghost": 1})
    assert str(caught.value) == (
        "actions must give one action for each live agent ['paddle_0', 'paddle_1']; "
        "missing ['paddle_1'], not live ['ghost']"
    )
    with pytest.raises(ValueError, match=r"^action 3 of agent 'paddle_1' is not in Discrete\(3\)$"):
        env.step({"paddle_0": 0, "paddle_1": 3})
    infos = {}
    while env.agents:
        _, _, _, _, infos = env.step({"paddle_0": 1, "paddle_1": 1})
    counts = env.counts()
    assert counts["episode"]["not-both-up"] == RuleCounts(blocked=5, replaced=5)
    assert all(i["shield"]["episode"] == counts["episode"] for i in infos.values())
    with pytest.raises(ShieldError, match=r"^the episode is over \(every agent is done\); call"):
        env.step({"paddle_0": 0, "paddle_1": 0})
    env.reset(seed=1)
    assert env.counts()["episode"]["not-both-up"].replaced == 0
    assert env.counts()["total"]["not-both-up"].replaced == 5


# -- both ---------------------------------------------------------------------------------------

WRAPPERS = {
    "aec": lambda **kw: ShieldAECWrapper(tictactoe_v3.env(), TTT, **kw),
    "parallel": lambda **kw: ShieldParallelWrapper(
        cooperative_pong_v6.parallel_env(max_cycles=5), PONG, **kw
    ),
}
LABEL = {"aec": mark, "parallel": lambda env, agent, action: move(env, agent)[action]}
FIRST = {"aec": "player_1", "parallel": "paddle_0"}


@pytest.mark.parametrize("kind", WRAPPERS)
@pytest.mark.parametrize(
    ("kwargs", "error", "message"),
    [
        ({"mode": "shield"}, ValueError, "mode must be 'enforce' or 'monitor', got 'shield'"),
        (
            {"on_blocked_action": "stay"},
            ValueError,
            "on_blocked_action must be 'replace' or 'raise', got 'stay'",
        ),
        (
            {"on_all_blocked": "stay"},
            ValueError,
            "on_all_blocked must be 'raise' or 'warn', got 'stay'",
        ),
        ({"info": "all"}, ValueError, "info must be 'counts' or 'full', got 'all'"),
        ({"label": None}, ValueError, "needs exactly one of label(env, agent, action) and"),
        ({"labels": move}, ValueError, "needs exactly one of label(env, agent, action) and"),
        ({"label": "mark"}, TypeError, "label must be callable as label(env, agent, action)"),
        (
            {"label": None, "labels": 3},
            TypeError,
            "labels must be callable as labels(env, agent), got 3",
        ),
    ],
)
def test_bad_options_are_refused(kind, kwargs, error, message):
    """Bad options are refused with a message naming the option (and its choices)."""
    kwargs = {"label": LABEL[kind], **kwargs}
    label = kwargs.pop("label")
    with pytest.raises(error) as caught:
        WRAPPERS[kind](label=label, **kwargs)
    assert message in str(caught.value)


@pytest.mark.parametrize("bad", [0, -1, True, 2.5])
def test_bad_max_joint_is_refused(bad):
    with pytest.raises(ValueError, match=rf"^max_joint must be an int >= 1, got {bad!r}$"):
        pong(max_joint=bad)


class BoxActions(BaseWrapper):
    def action_space(self, agent):
        return Box(-1.0, 1.0, (1,))


class BoxActionsParallel(BaseParallelWrapper):
    def action_space(self, agent):
        return Box(-1.0, 1.0, (1,))


def test_non_discrete_action_spaces_are_refused():
    """An agent whose action space is not Discrete is a TypeError naming it."""
    with pytest.raises(TypeError) as caught:
        ShieldAECWrapper(BoxActions(tictactoe_v3.env()), TTT, mark)
    assert str(caught.value) == (
        "ShieldAECWrapper needs Discrete action spaces; agent 'player_1' has Box(-1.0, 1.0, (1,), "
        "float32)"
    )
    parallel = BoxActionsParallel(cooperative_pong_v6.parallel_env())
    with pytest.raises(TypeError, match=r"^ShieldParallelWrapper needs Discrete action spaces; "):
        ShieldParallelWrapper(parallel, PONG, labels=move)


@pytest.mark.parametrize("kind", WRAPPERS)
def test_label_errors_name_the_agent_and_the_action(kind):
    """An error inside label() or labels() gets a note naming the agent (and the action); a
    labels() of the wrong length, or a malformed event, is refused the same way."""
    agent = FIRST[kind]

    def label(env, agent, action):
        return {}[action]

    with pytest.raises(KeyError) as caught:
        WRAPPERS[kind](label=label).reset(seed=0)
    assert caught.value.__notes__ == [
        f"while labelling action 0 of agent {agent!r}: label(env, {agent!r}, 0)"
    ]
    with pytest.raises(TraceError) as caught:
        WRAPPERS[kind](label=lambda env, agent, action: 42).reset(seed=0)
    assert caught.value.__notes__[0].startswith(f"while labelling action 0 of agent {agent!r}")

    def labels(env, agent):
        raise RuntimeError("no board")

    with pytest.raises(RuntimeError) as caught:
        WRAPPERS[kind](labels=labels).reset(seed=0)
    assert caught.value.__notes__ == [
        f"while labelling the actions of agent {agent!r}: labels(env, {agent!r})"
    ]
    with pytest.raises(ShieldError) as caught:
        WRAPPERS[kind](labels=lambda env, agent: ["", ""]).reset(seed=0)
    assert str(caught.value).startswith(f"labels(env, {agent!r}) returned 2 events; it must")


def test_missing_pettingzoo_says_how_to_install(monkeypatch):
    """Without PettingZoo, importing ltlshield.pettingzoo says to install the extra."""
    monkeypatch.setitem(sys.modules, "pettingzoo", None)
    for name in [m for m in sys.modules if m.startswith("ltlshield.pettingzoo")]:
        monkeypatch.delitem(sys.modules, name)
    with pytest.raises(
        ImportError,
        match=r"pip install '\.\[pettingzoo\]' in the ltlshield checkout "
        r"\(or pip install 'pettingzoo>=1\.24,<2'\)$",
    ):
        importlib.import_module("ltlshield.pettingzoo")


@pytest.fixture
def example():
    with script_module(EXAMPLE, "pettingzoo_shield") as module:
        yield module


def test_example_main_runs(example, capsys):
    """The example runs, exits 0, and its shielded runs break no rule."""
    assert example.main(["--episodes", "3", "--pong-steps", "15"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "tic-tac-toe (AEC), 3 games" and lines[3].startswith("cooperative pong")
    assert lines[1].endswith("rules broken: none") and lines[4].endswith("rules broken: none")
    assert lines[1].lstrip().startswith("shielded:") and lines[2].lstrip().startswith("monitor:")
