# robosoccer play --config configs/match.yaml (robosoccer.config.MatchConfig), here at its defaults.
# The command's flags (--duels, --striker, ...) and --set key.path=value override what is here.
striker: rspso_striker   # aims with RSPSO at the point the keeper reaches last, kicks with the learned kick
keeper: keeper_learned   # the best learned keeper (policies/keeper_learned.npz)
duels: 5
seed: 0                  # duel i has seed + i
env:                     # PenaltyEnvConfig, see configs/penalty.yaml; skill mode comes with the policies
  max_cycles: 900
