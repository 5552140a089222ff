"""Tests of what RL users ask of ShieldWrapper beyond masking: monitor mode, per-rule counters,
labelling every action in one call, MultiDiscrete spaces, the mask function for ActionMasker and
its check of the outer action space, Gymnasium's checker, and the errors."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from gymnasium.spaces import Discrete, MultiDiscrete  # noqa: E402
from gymnasium.utils.env_checker import check_env  # noqa: E402
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from ltlshield import Shield, ShieldError  # noqa: E402
from ltlshield.counters import RuleCounts  # noqa: E402
from ltlshield.gym import BlockedActionError, ShieldWrapper, mask_fn  # noqa: E402
from tests.test_gym import LetterEnv, letter  # noqa: E402

RULES = {"no-a": "G !a", "b-then-c": "G(b -> X c)"}


def letters(env: LetterEnv) -> list[list[str]]:
    return [letter(env, a) for a in range(env.action_space.start, env.action_space.start + 8)]


def run(env: ShieldWrapper, actions: list[int], seed: int = 0) -> list[dict]:
    """Reset, take ``actions`` (resetting after each end), return every info."""
    _, info = env.reset(seed=seed)
    infos = [info]
    for action in actions:
        _, _, terminated, truncated, info = env.step(action)
        infos.append(info)
        if terminated or truncated:
            _, info = env.reset()
            infos.append(info)
    return infos


def test_monitor_mode_changes_no_action_masks_none_and_counts_what_enforcing_would_do():
    """In monitor mode every action runs as asked, the mask is all true, and the counters say
    how many actions the shield blocked and which rules were violated."""
    env = ShieldWrapper(LetterEnv(horizon=4), RULES, letter, mode="monitor")
    assert env.mode == "monitor"
    infos = run(env, [1, 2, 0, 0])  # a (violates no-a), b, then not c (violates b-then-c)
    assert all(info["action_mask"].all() for info in infos)
    assert [i["shield"]["replaced"] for i in infos[1:5]] == [None] * 4
    assert [i["shield"]["violated"] for i in infos[1:5]] == [("no-a",), (), ("b-then-c",), ()]
    end = infos[4]["shield"]
    assert end["episode"]["no-a"].violated == 1 and end["episode"]["b-then-c"].violated == 1
    # blocked: the 4 actions with a at each of the 5 states before no-a died at step 1, then the
    # ones b-then-c blocks after b (those without c)
    assert end["episode"]["no-a"].blocked == 4
    assert end["episode"]["b-then-c"].blocked == 4
    assert end["total"] == end["episode"]


def test_enforce_mode_replaces_counts_per_rule_and_totals_add_up_over_episodes():
    """Enforcing, a blocked action taken anyway is replaced and counted against the rules that
    block it; totals are the sum of the episodes."""
    env = ShieldWrapper(LetterEnv(horizon=2), RULES, letter)
    infos = run(env, [1, 3, 1, 0])  # two episodes of two steps
    replaced = [i["shield"]["replaced"] for i in infos if "replaced" in i["shield"]]
    assert sum(r is not None for r in replaced) == 3
    assert all(r is None or (r[0] in (1, 3) and r[1] % 2 == 0) for r in replaced)
    ends = [i["shield"] for i in infos if "episode" in i["shield"]]
    assert len(ends) == 2
    first, second = ends
    assert first["episode"]["no-a"].replaced == 2 and second["episode"]["no-a"].replaced == 1
    assert all(c.violated == 0 for end in ends for c in end["episode"].values())
    for rule in RULES:
        assert second["total"][rule] == first["episode"][rule] + second["episode"][rule]
    now = env.counts()  # run() reset after the second episode: the third has begun
    assert now["total"] == {r: second["total"][r] + now["episode"][r] for r in RULES}


def test_counts_follow_the_shields_decisions_on_random_play():
    """Over random play in both modes, a rule's blocked count is the number of (step, action)
    pairs, at the states where an action is chosen, whose check names it; enforcing leaves every
    rule unviolated."""
    for mode in ("enforce", "monitor"):
        env = ShieldWrapper(LetterEnv(horizon=6), RULES, letter, mode=mode)
        reference = Shield(RULES)
        rng = np.random.default_rng(1)
        env.reset(seed=1)
        expected = dict.fromkeys(RULES, 0)
        for _ in range(6):
            for event in letters(env.unwrapped):
                for cid in reference.check(event).blocked_by:
                    expected[cid] += 1
            action = int(rng.integers(8))
            _, _, _, truncated, info = env.step(action)
            replaced = info["shield"]["replaced"]
            executed = action if replaced is None else replaced[1]
            reference.step(letter(env.unwrapped, executed))
        assert truncated  # the state the episode ends in chooses no action: not counted
        assert {cid: c.blocked for cid, c in info["shield"]["episode"].items()} == expected
        if mode == "enforce":
            assert all(c.violated == 0 for c in info["shield"]["episode"].values())


def test_labels_in_one_call_give_the_same_masks_as_label_per_action():
    """labels(env), every action at once, and label(env, action) give identical episodes."""
    one = ShieldWrapper(LetterEnv(), RULES, letter)
    all_at_once = ShieldWrapper(LetterEnv(), RULES, labels=letters)
    for env in (one, all_at_once):
        env.reset(seed=3)
    rng = np.random.default_rng(3)
    for _ in range(8):
        assert one.action_masks().tolist() == all_at_once.action_masks().tolist()
        action = int(rng.choice(np.flatnonzero(one.action_masks())))
        one.step(action)
        all_at_once.step(action)


def test_full_info_has_blocked_violations_and_verdicts_and_counts_has_only_the_step():
    lean = ShieldWrapper(LetterEnv(), RULES, letter)
    full = ShieldWrapper(LetterEnv(), RULES, letter, info="full")
    _, info = lean.reset(seed=0)
    assert set(info["shield"]) == {"replaced", "violated"}
    _, info = full.reset(seed=0)
    assert set(info["shield"]) == {"replaced", "violated", "blocked", "violations", "verdicts"}
    assert info["shield"]["blocked"] == full.blocked() == {a: ("no-a",) for a in (1, 3, 5, 7)}


class PairEnv(gymnasium.Env):
    """Two robots each pick a cell 0..2: the action (i, j); the event names both cells."""

    metadata = {"render_modes": []}  # noqa: RUF012

    def __init__(self) -> None:
        self.action_space = MultiDiscrete([3, 3])
        self.observation_space = Discrete(5)
        self.t = 0

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.t = 0
        return 0, {}

    def step(self, action):
        assert isinstance(action, np.ndarray) and action.shape == (2,)
        self.t += 1
        return self.t, 0.0, False, self.t >= 4, {}


def pair_label(env: PairEnv, action: tuple[int, int]) -> list[str]:
    i, j = action
    return [f"at(r1,{i})", f"at(r2,{j})"]


PAIR_RULES = ["G !(at(r1,0) & at(r2,0))", "G !(at(r1,1) & at(r2,2))"]


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**16))
def test_multidiscrete_masks_per_dimension_never_combine_into_a_blocked_action(seed):
    """Sampling each dimension from its own mask never gives a joint action the shield blocks:
    the per-dimension masks are a box inside the allowed set, in sb3-contrib's flat form and in
    the tuple form MultiDiscrete.sample takes."""
    env = ShieldWrapper(PairEnv(), PAIR_RULES, pair_label)
    reference = Shield(PAIR_RULES)
    _, info = env.reset(seed=seed)
    assert isinstance(info["action_mask"], tuple) and len(info["action_mask"]) == 2
    flat = env.action_masks()
    assert flat.shape == (6,)
    assert flat.tolist() == np.concatenate(info["action_mask"]).astype(bool).tolist()
    env.action_space.seed(seed)
    for _ in range(20):
        action = env.action_space.sample(mask=info["action_mask"])
        assert reference.allows(pair_label(env.unwrapped, tuple(action.tolist())))
    box = [np.flatnonzero(m).tolist() for m in info["action_mask"]]
    assert len(box[0]) * len(box[1]) == 4  # the largest box inside the 7 allowed pairs


def test_multidiscrete_blocked_joint_action_is_replaced_with_a_tuple():
    env = ShieldWrapper(PairEnv(), PAIR_RULES, pair_label)
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.array([0, 0]))
    requested, executed = info["shield"]["replaced"]
    assert requested == (0, 0) and executed != (0, 0) and len(executed) == 2
    assert env.shield.violations == ()
    strict = ShieldWrapper(PairEnv(), PAIR_RULES, pair_label, on_blocked_action="raise")
    strict.reset(seed=0)
    with pytest.raises(BlockedActionError, match=r"^action \(1, 2\) is blocked by clauses \(1,\)"):
        strict.step(np.array([1, 2]))


def test_multidiscrete_too_many_joint_actions_or_more_dimensions_is_refused():
    env = PairEnv()
    env.action_space = MultiDiscrete([100, 100])
    with pytest.raises(ValueError, match=r"has 10000 joint actions, more than the 4096"):
        ShieldWrapper(env, PAIR_RULES, pair_label)
    env.action_space = MultiDiscrete([[2, 2], [2, 2]])
    with pytest.raises(TypeError, match=r"must be one-dimensional"):
        ShieldWrapper(env, PAIR_RULES, pair_label)


class ThreeActions(gymnasium.ActionWrapper):
    """An outer wrapper that offers 3 of the 8 actions: it changes the action space."""

    def __init__(self, env):
        super().__init__(env)
        self.action_space = Discrete(3)

    def action(self, action):
        return int(action)


def test_mask_fn_returns_the_mask_and_refuses_a_stack_that_changed_the_action_space():
    """mask_fn(env) reaches the shield through outer wrappers that keep the action space, and
    says what to do when one between changed it (the case that breaks MaskablePPO)."""
    env = ShieldWrapper(LetterEnv(), RULES, letter)
    outer = gymnasium.wrappers.RecordEpisodeStatistics(env)
    outer.reset(seed=0)
    assert mask_fn(outer).tolist() == env.action_masks().tolist() == [True, False] * 4
    changed = ThreeActions(env)
    with pytest.raises(ShieldError, match=r"ThreeActions changed the action space; put Shield"):
        mask_fn(changed)
    with pytest.raises(ShieldError, match=r"^no ShieldWrapper in"):
        mask_fn(LetterEnv())


def test_action_masker_with_mask_fn_trains_maskable_ppo():
    """sb3-contrib's ActionMasker(env, mask_fn) gives MaskablePPO the shield's masks."""
    pytest.importorskip("sb3_contrib")
    from sb3_contrib import MaskablePPO
    from sb3_contrib.common.wrappers import ActionMasker

    env = ShieldWrapper(LetterEnv(), RULES, letter, on_all_blocked="warn")
    model = MaskablePPO("MlpPolicy", ActionMasker(env, mask_fn), n_steps=32, batch_size=16)
    model.learn(64)
    assert env.counts()["total"]["no-a"].violated == 0


def test_a_registered_env_wrapped_passes_gymnasiums_checker_and_records_its_arguments():
    """check_env re-creates a registered env from its spec, which needs RecordConstructorArgs."""

    def hole(env, action):
        row, col = divmod(int(env.s), env.ncol)
        row, col = [(row, col - 1), (row + 1, col), (row, col + 1), (row - 1, col)][action]
        row, col = min(max(row, 0), env.nrow - 1), min(max(col, 0), env.ncol - 1)
        return "hole" if env.desc[row, col] == b"H" else ""

    env = ShieldWrapper(gymnasium.make("FrozenLake-v1", is_slippery=False), ["G !hole"], hole)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        check_env(env)
    (spec,) = [w for w in env.spec.additional_wrappers if w.name == "ShieldWrapper"]
    assert spec.kwargs["clauses"] == ["G !hole"] and spec.kwargs["mode"] == "enforce"


def test_an_error_in_label_names_the_action_being_labelled():
    def broken(env, action):
        if action == 5:
            raise KeyError("no cell")
        return ""

    env = ShieldWrapper(LetterEnv(), RULES, broken)
    with pytest.raises(KeyError) as caught:
        env.reset(seed=0)
    assert any("labelling action 5 of Discrete(8)" in note for note in caught.value.__notes__)
    env = ShieldWrapper(LetterEnv(), RULES, labels=lambda env: 1 / 0)
    with pytest.raises(ZeroDivisionError) as caught:
        env.reset(seed=0)
    assert any("raised by labels(env)" in note for note in caught.value.__notes__)
    env = ShieldWrapper(LetterEnv(), RULES, labels=lambda env: ["a"] * 3)
    with pytest.raises(ValueError, match=r"^labels\(env\) gave 3 events for the 8 actions"):
        env.reset(seed=0)


@pytest.mark.parametrize("when", ["reset", "step"])
def test_after_labels_raised_no_mask_is_trusted_until_the_next_reset(when):
    """When labels raise in a reset or a step, mid-episode, the wrapper knows no mask: step(),
    action_masks() and blocked() say to call reset() (and work again after it)."""
    fail = []

    def labels(env):
        if fail:
            raise RuntimeError("the label's own bug")
        return letters(env)

    env = ShieldWrapper(LetterEnv(horizon=6), RULES, labels=labels)
    env.reset(seed=0)
    env.step(0)
    fail.append(True)
    with pytest.raises(RuntimeError, match="own bug"):
        env.reset() if when == "reset" else env.step(0)
    for call in (lambda: env.step(0), env.action_masks, env.blocked):
        with pytest.raises(ShieldError, match=r"^call reset\(\) before"):
            call()
    fail.clear()
    env.reset()
    env.step(0)


def test_step_after_the_episode_ended_without_reset_is_an_error():
    env = ShieldWrapper(LetterEnv(horizon=1), RULES, letter)
    env.reset(seed=0)
    env.step(0)
    with pytest.raises(ShieldError, match=r"^the episode was truncated after step 1; call reset"):
        env.step(0)
    env.reset()
    env.step(0)  # fine again


@pytest.mark.parametrize(
    ("kwargs", "error", "message"),
    [
        ({"mode": "log"}, ValueError, "mode must be 'enforce' or 'monitor', got 'log'"),
        ({"info": "all"}, ValueError, "info must be 'counts' or 'full', got 'all'"),
        ({"labels": letters}, TypeError, "give exactly one of label(env, action)"),
        ({"label": None}, TypeError, "give exactly one of label(env, action)"),
        ({"label": None, "labels": 3}, TypeError, "labels must be callable as labels(env), got 3"),
    ],
)
def test_rejects_bad_new_options(kwargs, error, message):
    kwargs = {"label": letter, **kwargs}
    label = kwargs.pop("label")
    with pytest.raises(error) as caught:
        ShieldWrapper(LetterEnv(), RULES, label, **kwargs)
    assert str(caught.value).startswith(message)


def test_counts_come_back_as_immutable_values():
    env = ShieldWrapper(LetterEnv(), RULES, letter)
    env.reset(seed=0)
    counts = env.counts()["episode"]["no-a"]
    assert counts == RuleCounts(blocked=4)
    with pytest.raises(AttributeError):
        counts.blocked = 0  # type: ignore[misc]


def _texts(env: LetterEnv) -> tuple[str, ...]:
    return tuple(", ".join(atoms) for atoms in letters(env))


_INTERNED: dict[tuple[str, ...], tuple[str, ...]] = {}
_IN_PLACE: list[str] = []


def _interned(env: LetterEnv) -> tuple[str, ...]:
    """The same tuple object for the same events (the wrapper skips hashing it again)."""
    texts = _texts(env)
    return _INTERNED.setdefault(texts, texts)


def _in_place(env: LetterEnv) -> list[str]:
    """One list object, rewritten at every call."""
    _IN_PLACE[:] = _texts(env)
    return _IN_PLACE


LABEL_FORMS = {
    "label, lists of atoms (unhashable: no memo)": {"label": letter},
    "labels, new tuples of texts": {"labels": _texts},
    "labels, one tuple object per content": {"labels": _interned},
    "labels, one list rewritten in place": {"labels": _in_place},
}


@pytest.mark.parametrize("form", LABEL_FORMS)
@settings(max_examples=40, deadline=None)
@given(st.lists(st.integers(0, 7), min_size=1, max_size=30), st.booleans())
def test_memoised_masks_are_the_masks_the_shield_gives_now(form, actions, monitor):
    """The wrapper reuses the masks of labels it saw under the same shield revision; after any
    sequence of steps its mask, blocked actions and info mask are what a fresh query of the
    shield gives, and the counters count blocked actions at every step, memoised or not,
    whatever form the labels come in."""
    shield = Shield(RULES)
    env = ShieldWrapper(
        LetterEnv(horizon=6),
        shield,
        mode="monitor" if monitor else "enforce",
        **LABEL_FORMS[form],
    )
    env.reset(seed=1)
    expected = dict.fromkeys(RULES, 0)

    def count_blocked() -> np.ndarray:
        events = letters(env.unwrapped)
        allowed = shield.mask(events)
        for i in np.flatnonzero(~allowed):
            for cid in shield.check(events[i]).blocked_by:
                expected[cid] += 1
        return allowed

    for action in actions:
        allowed = count_blocked()
        assert np.array_equal(env.action_masks(), allowed | monitor)
        assert set(env.blocked()) == {a for a, ok in enumerate(allowed) if not ok}
        _, _, terminated, truncated, info = env.step(action)
        assert np.array_equal(info["action_mask"], env.action_masks().astype(np.int8))
        if terminated or truncated:  # the next episode starts in a state memoised before
            env.reset()
            expected = dict.fromkeys(RULES, 0)
    count_blocked()  # the state reached counts its blocked actions too
    assert {c: n.blocked for c, n in env.counts()["episode"].items()} == expected


def test_revision_changes_exactly_when_an_answer_may_change():
    """Shield.revision stays put over steps that move no monitor and changes after a step that
    moves one, a reset after such a step, a restore, and a clause added or removed."""
    shield = Shield({"no-a": "G !a"})
    shield.step("b")  # the first event moves the monitor out of its initial state
    r0 = shield.revision
    shield.step("b")
    shield.step("c")
    assert shield.revision == r0
    snap = shield.snapshot()
    shield.step("a")
    r1 = shield.revision
    assert r1 != r0
    shield.restore(snap)
    assert shield.revision != r1
    r2 = shield.revision
    shield.add("G !c", id="no-c")
    assert shield.revision != r2
    r3 = shield.revision
    shield.reset()
    r4 = shield.revision
    assert r4 != r3
    shield.reset()  # nothing moved since the last reset: every answer is the same
    assert shield.revision == r4
    shield.step("b")
    shield.reset()
    assert shield.revision != r4


def test_once_every_verdict_is_final_no_action_is_labelled_and_none_is_blocked():
    """After ``!b U a`` is met for good (a happened), no event can block or change anything:
    the wrapper stops calling label, masks nothing, and records the empty event; before, it
    labels every action at every step."""
    calls = []

    def counting(env, action):
        calls.append(action)
        return letter(env, action)

    env = ShieldWrapper(LetterEnv(horizon=6), {"a-first": "!b U a"}, counting)
    env.reset(seed=0)
    assert len(calls) == 8 and not env.action_masks().all()  # b is blocked until a
    env.step(1)  # a: the clause is permanently satisfied
    assert env.shield.verdicts()["a-first"].final
    labelled = len(calls)
    for action in (2, 3, 0):
        *_, info = env.step(action)
        assert info["action_mask"].all() and env.blocked() == {}
    assert len(calls) == labelled
    assert env.shield.steps == 4 and env.shield.violations == ()
