"""The library's imports: numpy alone, the three parts of the package apart.

``import rotors`` (and its library modules) must not load the checker's or the book's
dependencies, ``__all__`` must list what ``import rotors`` provides, and the import graph of
``src/rotors`` has three blocks (the library, the checker ``rotors.symbolic``, the book's code
``rotors.book``) with arrows only from the checker and the book into the library.
"""

from __future__ import annotations

import ast
import json
import subprocess
import sys
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[2] / "src"
PACKAGE = SRC / "rotors"
HEAVY = ("sympy", "mpmath", "matplotlib", "PIL", "scipy")
LIBRARY_IMPORTS = ("import rotors, rotors.quaternion, rotors.planar, rotors.rodrigues",
                   "from rotors import *", "from rotors.quaternion import *",
                   "from rotors.planar import *", "from rotors.rodrigues import *")


def run(code: str) -> object:
    """Run ``code`` in a fresh interpreter on this source tree; return what it prints as JSON."""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         env={"PYTHONPATH": str(SRC), "PATH": "/usr/bin:/bin"})
    return json.loads(out.stdout)


@pytest.mark.parametrize("statement", LIBRARY_IMPORTS)
def test_the_library_loads_neither_the_checker_nor_the_figures(statement):
    loaded = run(f"import sys, json\n{statement}\n"
                 f"print(json.dumps(sorted(m for m in sys.modules if m.split('.')[0] in {HEAVY!r})))")
    assert loaded == []


@pytest.mark.parametrize("statement", LIBRARY_IMPORTS)
def test_the_library_loads_no_part_but_its_own(statement):
    loaded = run(f"import sys, json\n{statement}\n"
                 "print(json.dumps(sorted(m for m in sys.modules if m.startswith(('rotors.symbolic', 'rotors.book')))))")
    assert loaded == []


def test_all_is_what_import_rotors_provides():
    public, star, listed = run(
        "import json, rotors\n"
        # (MutantDict: the name mutmut's trampoline adds to every module it mutates)
        "public = sorted(n for n in vars(rotors) if not n.startswith('_') and n != 'MutantDict')\n"
        "namespace = {}\nexec('from rotors import *', namespace)\n"
        "star = sorted(n for n in namespace if n != '__builtins__')\n"
        "print(json.dumps([public, star, sorted(rotors.__all__)]))")
    assert public == star == listed == sorted(["planar", "rodrigues", "quaternion", "GimbalLockWarning"])


@pytest.mark.parametrize("module", ["rotors.quaternion", "rotors.planar", "rotors.rodrigues",
                                    "rotors.symbolic", "rotors.book.plotting", "rotors.book.animations",
                                    "rotors.book.compare"])
def test_every_name_in_all_exists(module):
    missing = run(f"import json, importlib\nm = importlib.import_module({module!r})\n"
                  "print(json.dumps([n for n in m.__all__ if not hasattr(m, n)]))")
    assert missing == []


# --- the import graph ---------------------------------------------------------------------

def module_name(path: Path) -> str:
    parts = path.relative_to(SRC).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def block(module: str) -> str:
    """The part of the package a module of rotors belongs to."""
    for part in ("symbolic", "book"):
        if module == f"rotors.{part}" or module.startswith(f"rotors.{part}."):
            return part
    return "library"


def imported(path: Path) -> set[str]:
    """Every module ``path`` imports (relative imports resolved), at any depth in the file."""
    name = module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = package
            for _ in range(node.level - 1):
                base = base.rpartition(".")[0]
            target = node.module or ""
            if node.level:
                target = f"{base}.{target}" if target else base
            found.add(target)
            # `from . import planar` imports the module rotors.planar
            found.update(f"{target}.{alias.name}" for alias in node.names
                         if (SRC / Path(*f"{target}.{alias.name}".split("."))).with_suffix(".py").exists()
                         or (SRC / Path(*f"{target}.{alias.name}".split("."))).is_dir())
    return found


GRAPH = {module_name(p): imported(p) for p in sorted(PACKAGE.rglob("*.py"))}


def test_the_import_graph_has_three_blocks_with_arrows_only_into_the_library():
    arrows = {(block(a), block(b)) for a, targets in GRAPH.items() for b in targets
              if b.split(".")[0] == "rotors" and block(a) != block(b)}
    assert arrows <= {("book", "library"), ("symbolic", "library")}, arrows
    assert ("book", "library") in arrows  # the figures draw with the library
    assert {block(m) for m in GRAPH} == {"library", "symbolic", "book"}


# the trampoline that mutmut writes into every module it mutates (under `make mutants` only)
MUTATION_TOOL = ("mutmut",)


def test_the_library_imports_numpy_and_the_standard_library_only():
    outside = {(a, b) for a, targets in GRAPH.items() if block(a) == "library" for b in targets
               if b.split(".")[0] not in ("rotors", "numpy", *MUTATION_TOOL)
               and b.split(".")[0] not in sys.stdlib_module_names}
    assert outside == set()


def test_the_checker_needs_sympy_and_mpmath_only():
    outside = {(a, b) for a, targets in GRAPH.items() if block(a) == "symbolic" for b in targets
               if b.split(".")[0] not in ("rotors", "numpy", "sympy", "mpmath", *MUTATION_TOOL)
               and b.split(".")[0] not in sys.stdlib_module_names}
    assert outside == set()
