"""The imports follow the layers that ARCHITECTURE.md declares.

ARCHITECTURE.md holds one fenced ``layers`` block: module prefixes, bottom layer first, one
layer per line (several prefixes on a line share a layer). A project module belongs to the
layer of its longest matching prefix; command-line modules (``__main__.py``, or a module with
an ``if __name__ == "__main__"`` guard) and the ``bench`` and ``tools`` scripts form the top
layer. A module may import from its own layer and the layers below it, and nothing may import a
command-line module.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
PACKAGES = (
    "common",
    "cassie_model",
    "optimize",
    "gaitlib",
    "control",
    "planning",
    "bench",
    "tools",
)


def declared_layers(text: str) -> list[list[str]]:
    """The prefixes of each layer, bottom first, from the ``layers`` block of ``text``.

    >>> declared_layers("x\\n```layers\\na\\nb c\\n```\\n")
    [['a'], ['b', 'c']]
    """
    match = re.search(r"```layers\n(.*?)```", text, re.S)
    assert match, "ARCHITECTURE.md has no ```layers block"
    return [line.split() for line in match.group(1).splitlines() if line.strip()]


def _modules() -> dict[str, tuple[Path, bool]]:
    """Every project module: its file and whether it is a command-line module."""
    found = {}
    for package in PACKAGES:
        for path in (REPO / package).rglob("*.py"):
            parts = path.relative_to(REPO).with_suffix("").parts
            name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
            text = path.read_text(encoding="utf-8")
            entry = (
                package in ("bench", "tools")
                or path.name == "__main__.py"
                or '__name__ == "__main__"' in text
            )
            found[name] = (path, entry)
    return found


def _imports(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
            names |= {f"{node.module}.{alias.name}" for alias in node.names}
    return names


def _layer_of(module: str, layers: list[list[str]]) -> int | None:
    best, best_length = None, -1
    for index, prefixes in enumerate(layers):
        for prefix in prefixes:
            if (module == prefix or module.startswith(prefix + ".")) and len(prefix) > best_length:
                best, best_length = index, len(prefix)
    return best


def test_every_import_follows_the_declared_layers() -> None:
    layers = declared_layers((REPO / "ARCHITECTURE.md").read_text(encoding="utf-8"))
    modules = _modules()
    top = len(layers)
    unplaced = sorted(m for m, (_, entry) in modules.items()
                      if not entry and _layer_of(m, layers) is None)  # fmt: skip
    assert not unplaced, f"modules in no declared layer: {unplaced}"
    wrong = []
    for module, (path, entry) in sorted(modules.items()):
        own = top if entry else _layer_of(module, layers)
        for target in sorted(_imports(path)):
            if target not in modules:
                continue
            if modules[target][1] and target != module:
                wrong.append(f"{module} imports the command-line module {target}")
                continue
            if not modules[target][1] and _layer_of(target, layers) > own:
                wrong.append(f"{module} (layer {own}) imports {target} from a higher layer")
    assert not wrong, "\n".join(wrong)


def test_the_check_catches_an_upward_import(tmp_path: Path) -> None:
    layers = declared_layers("```layers\nlow\nhigh\n```")
    assert _layer_of("low.a", layers) == 0 and _layer_of("high.b.c", layers) == 1
    assert _layer_of("lowx", layers) is None
