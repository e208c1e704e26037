"""The package data the build maps in from the repository's top level (see robosoccer.resources)."""
