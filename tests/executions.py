"""One execution of every exported notebook, shared by the proof recorder and the archive test.

The book build (fixture ``book``) executes each chapter in a fresh kernel, and the tests that
only need its outputs read them from its jupyter-cache. Two checks need more than those
outputs, and share one more execution of each chapter (fixture ``executions``, once per test
run): the notebook the book's archive offers (``rotors-notebooks.zip``: the chapter's code
cells after a guard cell), run from the unpacked archive, outside the repository, in a fresh
kernel with the installed package, where

- every ``symbolic.is_identity`` call is recorded as it runs (where it was
  called from, whether SymPy had already built its two sides into the same expression, its
  verdict). A first cell, added to the notebook for this run only, wraps the checker in the
  kernel; a last cell prints the records and the file ``rotors`` was imported from. Neither
  is kept in the executed notebook, and a record's cell counts the chapter's code cells (the
  archive's guard cell before them is not one);
- every error and everything written to stderr is kept, for the archive test
  (``test_the_notebook_runs_from_the_unpacked_archive``).

The notebooks are executed two at a time (one kernel per core), each in a process of its own
(``python tests/executions.py NOTEBOOK OUT FOLDER``).
"""

from __future__ import annotations

import concurrent.futures
import inspect
import json
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TAG = "rotors-recorder"
MARK = "ROTORS-RECORDS "


def structural(side):
    """A side as SymPy builds it: quaternions by their components, matrices entrywise."""
    import sympy as sp
    from sympy.algebras.quaternion import Quaternion

    if isinstance(side, Quaternion):
        return ("quaternion", side.a, side.b, side.c, side.d)
    if isinstance(side, sp.MatrixBase):
        return ("matrix", side.shape, tuple(side))
    return ("expr", sp.sympify(side))


def install_recorder(structural=structural):
    """In the kernel: wrap ``rotors.symbolic.is_identity`` to record each call; return the list.

    A call's site is the innermost frame of a notebook cell (IPython's compiler maps each cell's
    file name to its execution count), as the in-process recorder of ``tests/test_chapters.py``
    found it: a call from a function defined in a cell is recorded at that function's line.
    """
    import sys

    from rotors import symbolic

    cells = get_ipython().compile._filename_map  # noqa: F821 (the kernel's IPython)
    real = symbolic.is_identity
    records = []

    def recording(lhs, rhs, *args, **kwargs):
        frame = sys._getframe(1)
        while frame is not None and frame.f_code.co_filename not in cells:
            frame = frame.f_back
        identical = structural(lhs) == structural(rhs)
        result = real(lhs, rhs, *args, **kwargs)
        site = (cells[frame.f_code.co_filename], frame.f_lineno) if frame else (None, 0)
        records.append([*site, bool(identical), bool(result)])
        return result

    symbolic.is_identity = recording
    return records


def recorder_cells():
    """The first and the last cell added for the recording run."""
    import nbformat

    first = "\n\n".join([inspect.getsource(structural), inspect.getsource(install_recorder),
                         "_rotors_records = install_recorder()\ndel structural, install_recorder"])
    last = (f"import json as _json, rotors as _rotors\n"
            f"print({MARK!r} + _json.dumps([_rotors_records, _rotors.__file__]))")
    return [nbformat.v4.new_code_cell(source, metadata={"tags": [TAG]}) for source in (first, last)]


def run_one(notebook: Path, out: Path, folder: Path, timeout: int = 300, skip: int = 1) -> dict:
    """Execute one notebook with the recorder in a fresh kernel working in ``folder``; its
    first ``skip`` code cells (the archive's guard) are not the chapter's."""
    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError

    nb = nbformat.read(notebook, as_version=4)
    first, last = recorder_cells()
    nb.cells = [first, *nb.cells, last]
    start = time.perf_counter()
    failure = None
    try:
        NotebookClient(nb, timeout=timeout, kernel_name="python3",
                       resources={"metadata": {"path": str(folder)}}).execute()
    except CellExecutionError as error:
        failure = str(error)[-3000:]
    seconds = time.perf_counter() - start
    printed = "".join(o.get("text", "") for o in nb.cells[-1].get("outputs", []))
    raw, imported = json.loads(printed.split(MARK, 1)[1]) if MARK in printed else (None, None)
    nb.cells = [cell for cell in nb.cells if TAG not in cell.metadata.get("tags", [])]
    code = [cell for cell in nb.cells if cell.cell_type == "code"]
    index_of = {cell.execution_count: i - skip for i, cell in enumerate(code)
                if cell.execution_count and i >= skip}
    records = None if raw is None else [
        {"cell": index_of.get(count), "line": line, "identical": identical, "result": result}
        for count, line, identical, result in raw]
    errors = [output for cell in code for output in cell.get("outputs", [])
              if output.output_type == "error"
              or (output.output_type == "stream" and output.name == "stderr")]
    nbformat.write(nb, out)
    return {"notebook": str(out), "records": records, "failure": failure, "seconds": seconds,
            "errors": errors, "rotors": imported}


def execute_chapters(folder: Path, unpacked: Path, jobs: int | None = None) -> dict:
    """Execute every notebook of the unpacked archive ``unpacked`` once, ``jobs`` at a time
    (one per core), each in a fresh kernel working in that folder, outside the repository:
    ``{stem: {"notebook", "records", "failure", "seconds", "errors", "rotors"}}``."""
    executed = folder / "executed"
    executed.mkdir(parents=True, exist_ok=True)
    notebooks = sorted(unpacked.glob("*.ipynb"), key=lambda p: p.stat().st_size, reverse=True)
    jobs = jobs or int(os.environ.get("ROTORS_BOOK_JOBS") or os.cpu_count() or 1)

    def run(notebook: Path) -> tuple[str, dict]:
        out = executed / notebook.name
        proc = subprocess.run([sys.executable, __file__, str(notebook), str(out), str(unpacked)],
                              cwd=unpacked, capture_output=True, text=True)
        if proc.returncode != 0:
            return notebook.stem, {"notebook": None, "records": None, "seconds": None,
                                   "errors": None, "rotors": None,
                                   "failure": (proc.stdout + proc.stderr)[-3000:]}
        return notebook.stem, json.loads(proc.stdout.strip().splitlines()[-1])

    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        return dict(pool.map(run, notebooks))


if __name__ == "__main__":
    notebook, out, folder = (Path(arg) for arg in sys.argv[1:4])
    print(json.dumps(run_one(notebook, out, folder)))
