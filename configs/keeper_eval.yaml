# robosoccer experiment keeper_eval --config configs/keeper_eval.yaml
# keeper_rules and keeper_learned on fossel2010's 400 evaluation shots (its seed 2010: shots 2013, env
# seeds 2014), under truth, noisy and camera perception; McNemar against keeper_rules.
seed: 2010
eval_shots: 400
eval_chunk: 50
keepers: [keeper_rules, keeper_learned]
baseline: keeper_rules
perceptions: [truth, noisy, camera]
max_cycles: 240
