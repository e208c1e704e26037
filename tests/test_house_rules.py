"""The house rules of docs/architecture.md: the package's layers, checked on every import statement in
robosoccer/ (function-level ones too), so a module imports only from its own layer or the layers below;
and no module longer than MAX_LINES."""

from __future__ import annotations

import ast
from pathlib import Path

import robosoccer

PACKAGE = Path(robosoccer.__file__).parent
MAX_LINES = 400

# Bottom to top. A name is a top-level module or package of robosoccer.
LAYERS: tuple[frozenset[str], ...] = (
    frozenset({"errors", "exact", "resources", "_data"}),
    frozenset({"sim"}),  # physics only
    frozenset({"config", "spec"}),  # the settings and the duel's contract
    frozenset({"files"}),  # atomic writes, policy files and cards
    frozenset({"rules", "perception", "learning"}),
    frozenset({"agents", "envs"}),  # policies and the env: they share the spec, never each other
    frozenset({"match", "play", "single_agent", "penalty_v0", "replay"}),
    frozenset({"train", "bench", "bench_ab"}),
    frozenset({"cli"}),
)
LAYER_OF = {name: i for i, layer in enumerate(LAYERS) for name in layer}
# Siblings in one layer that must not import each other (the rule: the env is handed its
# controllers, policies read the spec).
APART = ({"agents", "envs"},)


def top_level(module: str) -> str:
    return module.split(".")[0]


def imports_of(path: Path) -> list[tuple[int, str]]:
    """(line, imported robosoccer module without the prefix) for every import in a file."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names = [node.module] if node.module != "robosoccer" else [f"robosoccer.{a.name}" for a in node.names]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        else:
            continue
        found += [(node.lineno, n.removeprefix("robosoccer.")) for n in names if n.startswith("robosoccer.")]
    return found


def owner(path: Path, package: Path) -> str:
    relative = path.relative_to(package)
    return relative.parts[0].removesuffix(".py")


def violations(package: Path = PACKAGE) -> list[str]:
    problems = []
    for path in sorted(package.rglob("*.py")):
        source = owner(path, package)
        if source == "__init__":
            continue  # the package's own __init__ exposes the public API from every layer
        for line, module in imports_of(path):
            target = top_level(module)
            where = f"{path.relative_to(package.parent)}:{line} imports robosoccer.{module}"
            if source not in LAYER_OF or target not in LAYER_OF:
                problems.append(f"{where}: {source if source not in LAYER_OF else target} has no layer")
            elif LAYER_OF[target] > LAYER_OF[source]:
                problems.append(f"{where}: {source} (layer {LAYER_OF[source]}) is below {target}")
            elif any({source, target} == pair for pair in APART):
                problems.append(f"{where}: {source} and {target} must not import each other")
    return problems


def test_every_module_has_a_layer_and_imports_only_downwards():
    assert violations() == []


def test_the_rule_catches_an_upward_import(tmp_path):
    fake = tmp_path / "robosoccer"
    (fake / "agents").mkdir(parents=True)
    (fake / "__init__.py").write_text("")
    (fake / "agents" / "bad.py").write_text("def f():\n    from robosoccer.envs.penalty import PenaltyEnv\n")
    (fake / "sim").mkdir()
    (fake / "sim" / "up.py").write_text("import robosoccer.train.runs\n")
    found = violations(fake)
    assert len(found) == 2
    assert "agents and envs must not import each other" in found[0]
    assert "sim (layer 1) is below train" in found[1]


def too_long(package: Path = PACKAGE) -> dict[str, int]:
    lengths = {str(p.relative_to(package.parent)): len(p.read_text().splitlines()) for p in package.rglob("*.py")}
    return {path: n for path, n in sorted(lengths.items()) if n > MAX_LINES}


def test_no_module_is_longer_than_the_limit(tmp_path):
    assert too_long() == {}
    (tmp_path / "robosoccer").mkdir()
    (tmp_path / "robosoccer" / "long.py").write_text("x = 1\n" * (MAX_LINES + 1))
    assert too_long(tmp_path / "robosoccer") == {"robosoccer/long.py": MAX_LINES + 1}
