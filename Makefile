# Each target creates .venv on first use from constraints.txt (the exact versions the tests run with).
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: play test bench lint clean browser

# make test runs make lint first: ruff's checks, its formatting and mypy gate the suite, in CI too.

$(STAMP): pyproject.toml constraints.txt
	python3 -m venv $(VENV)
	$(PY) -m pip install --quiet -c constraints.txt -e ".[dev]"
	touch $(STAMP)

play: $(STAMP)
	$(VENV)/bin/robosoccer play

test: lint browser
	$(PY) -m pytest -n 2 --dist loadgroup -q

# The HTML replay page is tested in headless Chromium: Debian's package, installed once when missing.
browser:
	@command -v chromium >/dev/null || { echo "installing Debian's chromium for the replay page's test"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq chromium >/dev/null; }

bench: $(STAMP)
	$(VENV)/bin/robosoccer bench

lint: $(STAMP)
	$(VENV)/bin/ruff check robosoccer tests scripts
	$(VENV)/bin/ruff format --check robosoccer tests scripts
	$(VENV)/bin/mypy

clean:
	rm -rf $(VENV)
