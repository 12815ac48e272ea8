"""Time every symbolic proof in the book: each `is_identity` call the chapters make.

Runs the code cells of every chapter in the table of contents (IPython magics skipped) with
`rotors.symbolic.is_identity` wrapped by a timer, and prints each call's time and verdict,
slowest first, against the design's budget of 2 s a proof. Run with ``make bench``.
"""

from __future__ import annotations

import contextlib
import io
import time
from pathlib import Path

import jupytext
import yaml

from rotors import symbolic

ROOT = Path(__file__).resolve().parents[1]
BUDGET = 2.0


def chapters() -> list[Path]:
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = [c["file"] for part in toc.get("parts", []) for c in part["chapters"]]
    return [ROOT / f"{f}.md" for f in files]


def main() -> None:
    records: list[tuple[float, str, bool]] = []
    original = symbolic.is_identity
    for path in chapters():
        def timed(lhs, rhs, *, unit=(), _chapter=path.stem):
            start = time.perf_counter()
            verdict = original(lhs, rhs, unit=unit)
            records.append((time.perf_counter() - start, _chapter, verdict))
            return verdict

        symbolic.is_identity = timed
        try:
            namespace: dict = {"__name__": f"chapter_{path.stem}"}
            for cell in jupytext.read(path).cells:
                if cell.cell_type == "code":
                    code = "\n".join(l for l in cell.source.splitlines() if not l.lstrip().startswith("%"))
                    with contextlib.redirect_stdout(io.StringIO()):  # the chapter's own prints
                        exec(compile(code, str(path), "exec"), namespace)  # noqa: S102 - the book's code
        finally:
            symbolic.is_identity = original
    records.sort(reverse=True)
    print(f"{len(records)} is_identity calls in {len(chapters())} chapter(s); budget {BUDGET:g} s each")
    for seconds, chapter, verdict in records:
        flag = "ok" if seconds <= BUDGET else "OVER BUDGET"
        print(f"  {seconds * 1e3:8.1f} ms  {chapter:20} -> {verdict!s:5}  [{flag}]")
    print(f"slowest {records[0][0]:.3f} s, total {sum(r[0] for r in records):.3f} s" if records else "no proofs found")


if __name__ == "__main__":
    main()
