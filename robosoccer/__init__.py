"""robosoccer: penalty duels between two simulated NAO humanoids in PyBullet.

Importing the package registers ``robosoccer/Kick-v0`` with Gymnasium (the env's own module is imported
only when ``gymnasium.make`` builds one). ``register_envs`` is also the package's ``gymnasium.envs``
entry point, for Gymnasium versions that load plugins by it (0.26 to 0.29; 1.x does not).
"""

__version__ = "0.1.0"

KICK_ENV_ID = "robosoccer/Kick-v0"


def register_envs() -> None:
    """Register ``robosoccer/Kick-v0`` (once)."""
    import gymnasium

    if KICK_ENV_ID not in gymnasium.registry:
        gymnasium.register(id=KICK_ENV_ID, entry_point="robosoccer.envs.kick:KickEnv")


register_envs()


def __getattr__(name: str):
    if name == "play_match":  # on first use: it imports the env and PyBullet, which ``import robosoccer`` does not
        from robosoccer.play import play_match

        return play_match
    raise AttributeError(f"module 'robosoccer' has no attribute {name!r}")


__all__ = ["KICK_ENV_ID", "play_match", "register_envs"]
