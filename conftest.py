"""Doctest collection: skip modules whose optional extra is not installed."""

import importlib.util

collect_ignore = []
if importlib.util.find_spec("gymnasium") is None:
    collect_ignore.append("ltlshield/gym.py")
if importlib.util.find_spec("stable_baselines3") is None:
    collect_ignore.append("ltlshield/sb3.py")
if importlib.util.find_spec("pettingzoo") is None:
    collect_ignore.append("ltlshield/pettingzoo")
