"""Replays: the file format, the recorder (an env observer), re-simulation, and the viewer."""
