"""ALIS-WC: the learned scheduling policy (attention actor-critic, imitation then PPO)."""
