"""``web/library.py`` is the web layer's one call into displace: no other web module imports it."""

from __future__ import annotations

import ast
from pathlib import Path

import displace.web

WEB = Path(displace.web.__file__).parent


def displace_imports(path: Path) -> list[str]:
    """The imports of ``path`` that reach displace outside ``displace.web``."""
    found = []

    def outside(name: str) -> bool:
        return name.split(".")[0] == "displace" and name.split(".")[:2] != ["displace", "web"]

    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom):
            module = node.module or ""
            if node.level >= 2 or (node.level == 0 and outside(module)):
                found.append(f"{path.name}:{node.lineno} from {'.' * node.level}{module}")
        elif isinstance(node, ast.Import):
            found += [f"{path.name}:{node.lineno} import {a.name}" for a in node.names
                      if outside(a.name)]  # fmt: skip
    return found


def test_only_library_imports_displace():
    others = [p for p in sorted(WEB.glob("*.py")) if p.name != "library.py"]
    assert others, "the web package has modules besides library.py"
    found = [hit for p in others for hit in displace_imports(p)]
    assert not found, "call displace through web/library.py:\n" + "\n".join(found)
    assert displace_imports(WEB / "library.py")  # and library.py does
