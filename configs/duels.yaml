# robosoccer experiment duels --config configs/duels.yaml --workers 2
# Every striker against every shipped keeper, one match of 200 duels each on the same seeds.
strikers: [rspso_striker, striker_scripted]
keepers: [keeper_rules, keeper_q, keeper_dqn, keeper_learned]
duels: 200
seed: 0
max_cycles: 900
