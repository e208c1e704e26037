# robosoccer shootout --config configs/shootout.yaml (robosoccer.config.ShootoutConfig), at its defaults.
# Side A shoots first in every round; both kicks of a round start from the same set piece.
a: {striker: rspso_striker, keeper: keeper_learned}
b: {striker: striker_scripted, keeper: keeper_rules}
seed: 0
rounds: 5          # best of 5 kicks each ...
max_rounds: 20     # ... then sudden death; still level after 20 rounds in all: a draw
env:
  max_cycles: 900
