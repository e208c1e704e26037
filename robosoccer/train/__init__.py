"""Training loops and experiments (they drive the envs; the algorithms live in ``robosoccer.learning``)."""
