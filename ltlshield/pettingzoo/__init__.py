"""Shield a PettingZoo multi-agent environment (the optional ``pettingzoo`` extra).

One shield judges one trace over all agents' events:

- :class:`ShieldAECWrapper` (agents act in turn): each step of the acting agent records its
  event; the mask of the agent about to act is exact.
- :class:`ShieldParallelWrapper` (agents act at once): each parallel step records the union of
  the agents' events; each agent's mask is its side of a box of joint actions whose every
  combination the shield allows (safe, not always all that is allowed).

Both take ``label(env, agent, action) -> event`` or ``labels(env, agent) -> events``, put masks
where PettingZoo puts them (ANDed into the observation's ``"action_mask"`` where there is one,
else in ``info["action_mask"]``), and replace or refuse blocked actions (``mode="enforce"``) or
only count them (``mode="monitor"``); see :mod:`ltlshield.pettingzoo.aec` and
:mod:`ltlshield.pettingzoo.parallel`.
"""

from __future__ import annotations

try:
    import pettingzoo  # noqa: F401
except ImportError as err:  # the optional extra is missing
    raise ImportError(
        "ltlshield.pettingzoo needs PettingZoo, an optional extra: pip install '.[pettingzoo]' "
        "in the ltlshield checkout (or pip install 'pettingzoo>=1.24,<2')"
    ) from err

from ltlshield.pettingzoo.aec import ShieldAECWrapper
from ltlshield.pettingzoo.parallel import ShieldParallelWrapper

__all__ = ["ShieldAECWrapper", "ShieldParallelWrapper"]
