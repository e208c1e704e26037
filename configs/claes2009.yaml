# robosoccer experiment claes2009 --workers 2
# The paper's whole grid (section 5, Table 1): 2 algorithms x 3 selections x alpha {0.9, 0.5} x
# gamma {0.9, 0.5} x constant / decreasing alpha = 48 cells, 3 runs of 400 episodes each.
seed: 2009
runs: 3
episodes: 400
algorithms: [q_learning, sarsa]
selections: [epsilon_soft, epsilon_greedy, softmax]
alphas: [0.9, 0.5]
gammas: [0.9, 0.5]
schedules: [decreasing, constant]
moving_average: 30
warmup_band: 0.1
confidence: 0.9
