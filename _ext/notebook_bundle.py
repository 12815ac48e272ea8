"""The archive a reader takes away: ``rotors-notebooks.zip`` at the top of the built book.

It holds, in one folder ``rotors-notebooks/``: every chapter's exported notebook (the files the
download menus offer), the package as a wheel, a ``requirements.txt`` with the exact pins the
notebooks need (a subset of the repository's ``requirements.txt``) and a ``README.md`` with the
two commands that set it up in a fresh virtual environment. Figures travel inside the notebooks
(as cell attachments), so the folder needs nothing else.

The wheel is built with ``python -m pip wheel --no-deps`` from a copy of the package's files
(so the repository gets no ``build/`` folder), and kept under ``_build/wheel/<digest>/`` of the
repository: a build rebuilds it only when the package's files changed.
"""

from __future__ import annotations

import functools
import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
import tomllib
import zipfile
from importlib.metadata import PackageNotFoundError, distribution, packages_distributions
from pathlib import Path

from packaging.markers import default_environment
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

FOLDER = "rotors-notebooks"
#: What the wheel is built from, relative to the repository root.
PACKAGE_FILES = ("pyproject.toml", "LICENSE", "src")
#: Besides the notebooks' own imports: the extras the note names, and JupyterLab to open them.
RUNNER = ("jupyterlab",)


@functools.cache
def modules_by_distribution() -> dict[str, list[str]]:
    """The installed distributions that provide each top-level module. Scanning every
    installed file takes about a second, and the environment does not change during a build,
    so it is scanned once (the pages' exports would scan it once each)."""
    return dict(packages_distributions())


def package_digest(root: Path) -> str:
    """A digest of the files the wheel is built from (source files only, no caches)."""
    digest = hashlib.sha256()
    for name in PACKAGE_FILES:
        path = root / name
        files = sorted(p for p in path.rglob("*") if p.is_file()) if path.is_dir() else [path]
        for file in files:
            if "__pycache__" in file.parts or file.suffix == ".pyc" or ".egg-info" in str(file):
                continue
            digest.update(str(file.relative_to(root)).encode() + b"\0" + file.read_bytes())
    return digest.hexdigest()[:16]


def build_wheel(root: Path) -> Path:
    """The package's wheel, built once per version of its files."""
    cache = root / "_build" / "wheel" / package_digest(root)
    wheels = sorted(cache.glob("*.whl"))
    if wheels:
        return wheels[0]
    with tempfile.TemporaryDirectory() as work:
        copy = Path(work, "rotors")
        for name in PACKAGE_FILES:
            source, target = root / name, copy / name
            if source.is_dir():
                shutil.copytree(source, target, ignore=shutil.ignore_patterns(
                    "__pycache__", "*.pyc", "*.egg-info"))
            else:
                target.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(source, target)
        out = Path(work, "wheel")
        subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet",
                        "--disable-pip-version-check", "-w", str(out), str(copy)],
                       check=True, capture_output=True, text=True)
        (wheel,) = out.glob("*.whl")
        cache.mkdir(parents=True, exist_ok=True)
        partial = cache / (wheel.name + ".part")
        shutil.copy2(wheel, partial)
        os.replace(partial, cache / wheel.name)  # atomic: a parallel build sees all or nothing
    return cache / wheel.name


def pins(requirements: Path) -> dict[str, str]:
    """The exact pins of a requirements file, by canonical name: ``{"numpy": "numpy==2.4.6"}``."""
    found: dict[str, str] = {}
    for line in requirements.read_text(encoding="utf-8").splitlines():
        line = line.split("#", 1)[0].strip()
        if line and not line.startswith("-") and "==" in line:
            found[canonicalize_name(line.split("==", 1)[0])] = line
    return found


def package_requirements(root: Path, extra: str) -> list[Requirement]:
    """The package's requirements with ``extra`` (``book``), self-references expanded."""
    project = tomllib.loads((root / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    name = canonicalize_name(project["name"])
    extras = project.get("optional-dependencies", {})
    wanted, seen, result = [extra], set(), [Requirement(r) for r in project["dependencies"]]
    while wanted:
        current = wanted.pop()
        if current in seen:
            continue
        seen.add(current)
        for text in extras.get(current, []):
            requirement = Requirement(text)
            if canonicalize_name(requirement.name) == name:
                wanted.extend(requirement.extras)
            else:
                result.append(requirement)
    return result


def extra_modules(root: Path, extra: str = "book") -> list[str]:
    """The top-level modules of what the package's ``extra`` installs (``matplotlib``, ``PIL``,
    ...), as installed here: what a notebook needs beyond the modules it imports itself."""
    by_module = modules_by_distribution()
    modules: list[str] = []
    for requirement in package_requirements(root, extra):
        name = canonicalize_name(requirement.name)
        provided = sorted(module for module, dists in by_module.items()
                          if name in {canonicalize_name(d) for d in dists})
        # the module named as the distribution (sympy, not isympy); else all (pillow: PIL)
        modules += [m for m in provided if canonicalize_name(m) == name] or provided
    return list(dict.fromkeys(modules))


def closure(roots: list[Requirement]) -> list[str]:
    """The canonical names of ``roots`` and of everything they need, as installed here,
    with the requirements of the extras asked for (``jsonschema[format-nongpl]``)."""
    environment = default_environment()
    names: list[str] = []
    seen: set[tuple[str, str]] = set()
    todo = [(requirement, "") for requirement in roots]
    while todo:
        requirement, wanted_by = todo.pop()
        if requirement.marker and not requirement.marker.evaluate(
                environment | {"extra": wanted_by}):
            continue
        name = canonicalize_name(requirement.name)
        if name not in names:
            names.append(name)
        for extra in ("", *sorted(requirement.extras)):
            if (name, extra) in seen:
                continue
            seen.add((name, extra))
            try:
                requires = distribution(name).requires or []
            except PackageNotFoundError as error:
                raise RuntimeError(f"{name} is needed by the notebooks but not installed") \
                    from error
            for text in requires:
                needed = Requirement(text)
                # the base requirements once (extra ""), an extra's own only for that extra
                if extra and not (needed.marker and "extra" in str(needed.marker)):
                    continue
                todo.append((needed, extra))
    return sorted(names)


def bundle_requirements(root: Path, modules: list[str]) -> list[str]:
    """The pinned lines (from ``requirements.txt``) of what the notebooks need: the modules
    they import, the package's ``book`` extra and JupyterLab, with all their dependencies."""
    by_module = modules_by_distribution()
    roots = package_requirements(root, "book") + [Requirement(name) for name in RUNNER]
    package = canonicalize_name("rotors")
    for module in modules:
        for dist in by_module.get(module, []):
            if canonicalize_name(dist) != package:
                roots.append(Requirement(dist))
    pinned = pins(root / "requirements.txt")
    names = closure(roots)
    unpinned = [name for name in names if name not in pinned]
    if unpinned:
        raise RuntimeError(f"requirements.txt pins none of {unpinned}, which the notebooks need")
    return [pinned[name] for name in names]


def readme(wheel: str, notebooks: list[str], install: str) -> str:
    """The bundle's README: what is in it, and the two commands."""
    listing = "\n".join(f"- `{name}`" for name in notebooks)
    return f"""# Rotors: the notebooks

Every chapter of the book *Rotors: 3D rotation, from complex numbers to quaternions* as a
Jupyter notebook, with the package the chapters import, `rotors`, as a wheel (`{wheel}`), and
`requirements.txt`, the exact versions of everything else they need (the book was built and
checked with these).

## Set it up

In this folder, with Python 3.11 or later:

```bash
python3 -m venv .venv
.venv/bin/{install}
```

(On Windows: `py -m venv .venv`, then `.venv\\Scripts\\{install}`.) Then open the notebooks with
`.venv/bin/jupyter lab` and run them from the top; each one runs on its own.

## The notebooks

{listing}

Theorems, exercises and figures carry the numbers they have in the book, and each reference
links to its page and anchor in the book.
"""


def write_bundle(target: Path, notebooks: list[Path], wheel: Path, requirements: list[str],
                 install: str) -> Path:
    """Write the archive ``target``: the same bytes for the same files (fixed dates, order)."""
    files: list[tuple[str, bytes]] = [
        ("README.md", readme(wheel.name, [p.name for p in notebooks], install).encode()),
        ("requirements.txt", ("\n".join(requirements) + "\n").encode()),
        (wheel.name, wheel.read_bytes()),
    ] + [(path.name, path.read_bytes()) for path in notebooks]
    target.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(target, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for name, data in files:
            info = zipfile.ZipInfo(f"{FOLDER}/{name}", date_time=(2026, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            archive.writestr(info, data)
    return target

