"""Print the mutation score of the last `make mutants` run: killed / total, per module.

Reads the result files mutmut 3 leaves next to the mutated copies (mutants/src/rotors/*.py.meta)
and classifies each mutant with mutmut's own table of exit codes. A timeout counts as killed
(the mutant broke the code badly enough to hang a test); everything else that was not killed
(survived, no tests, suspicious, not checked) counts against the score.

Usage: python tests/mutation_score.py [--min PERCENT]   (exit status 1 below PERCENT)
       python tests/mutation_score.py --retest    (before a run: survivors are tested again)

mutmut keeps every verdict between runs and tests only new or changed mutants, so a survivor
that a new test now kills would stay "survived"; `make mutants` therefore marks the survivors
of the last run as not checked before it runs mutmut again. It also deletes mutmut's map from
functions to the tests that call them (mutants/mutmut-stats.json): mutmut extends that map
only with the tests that are new since it was made, so a function added or moved later (a
helper split out of a tested function, a new private module) is mapped to the new tests alone,
and its mutants "survive" tests that kill them but are never run on them. Without the file
mutmut maps every test afresh (a few minutes); the verdicts of killed mutants are kept.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from pathlib import Path

from mutmut.stats import status_by_exit_code

ROOT = Path(__file__).resolve().parents[1]


def scores(mutants: Path) -> dict[str, Counter]:
    """Counter of statuses for each mutated module, by dotted module name."""
    result: dict[str, Counter] = {}
    for meta in sorted((mutants / "src").rglob("*.py.meta")):
        data = json.loads(meta.read_text())
        module = ".".join(meta.relative_to(mutants / "src").with_suffix("").with_suffix("").parts)
        result[module] = Counter(status_by_exit_code[code] for code in data["exit_code_by_key"].values())
    return result


def retest(mutants: Path) -> int:
    """Mark every mutant that was not killed as not checked, and drop the stale test map (see above)."""
    (mutants / "mutmut-stats.json").unlink(missing_ok=True)
    count = 0
    for meta in sorted((mutants / "src").rglob("*.py.meta")):
        data = json.loads(meta.read_text())
        codes = data["exit_code_by_key"]
        for key, code in codes.items():
            if code is not None and status_by_exit_code[code] not in ("killed", "timeout"):
                codes[key] = None
                count += 1
        meta.write_text(json.dumps(data, indent=4))
    return count


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--min", type=float, default=0.0, help="fail below this percentage killed")
    parser.add_argument("--mutants", type=Path, default=ROOT / "mutants")
    parser.add_argument("--retest", action="store_true", help="mark the survivors of the last run as not checked")
    args = parser.parse_args()
    if args.retest:
        print(f"{retest(args.mutants)} mutants not killed last time will be tested again")
        return 0
    table = scores(args.mutants)
    if not table:
        print("no mutmut results found: run `make mutants` first", file=sys.stderr)
        return 1
    print(f"{'module':<22}{'killed':>8}{'total':>7}{'score':>8}   not killed")
    total = Counter()
    for module, counts in table.items():
        if not counts:
            continue  # a module with nothing to mutate (rotors.__init__)
        total += counts
        killed, n = counts["killed"] + counts["timeout"], sum(counts.values())
        rest = ", ".join(f"{k} {v}" for k, v in sorted(counts.items()) if k not in ("killed", "timeout"))
        print(f"{module:<22}{killed:>8}{n:>7}{100 * killed / max(n, 1):>7.1f}%   {rest}")
    killed, n = total["killed"] + total["timeout"], sum(total.values())
    score = 100 * killed / max(n, 1)
    print(f"{'all':<22}{killed:>8}{n:>7}{score:>7.1f}%")
    return 0 if score >= args.min else 1


if __name__ == "__main__":
    sys.exit(main())
