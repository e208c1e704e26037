"""Package data: the build maps this folder into the package as robosoccer._data.configs (see robosoccer.resources)."""
