"""The certification suite with the averaged model where its rule holds, against the
exact model throughout: wall time per clause, and the verdicts side by side.

Run from the repository root::

    python benchmarks/certify_suite.py                        # examples/certify.toml, a821
    python benchmarks/certify_suite.py SCENARIO.toml --standard iso22090
    python benchmarks/certify_suite.py --auto-only            # no exact baseline

Both suites run in this process on the same instrument, ``model="auto"`` first, then
``model="exact"`` (the suite as it ran before the averaged model was used).  The table
gives each clause's wall time, the model it used and its measured value under each;
the target is the whole ``auto`` suite within 5 minutes on one core.
"""

from __future__ import annotations

import argparse
import sys

from gyrocompass.analysis.marine.certification import Certification, Options, certify
from gyrocompass.io import load_scenario


def _suite(path: str, key: str, model: str) -> Certification:
    cert = certify(load_scenario(path), key, options=Options(model=model))
    if cert.stopped:
        sys.exit(f"the {model} suite stopped: {cert.stopped}")
    return cert


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="examples/certify.toml")
    parser.add_argument("--standard", default="a821")
    parser.add_argument("--auto-only", action="store_true", help="skip the exact baseline")
    args = parser.parse_args()
    runs = {"auto": _suite(args.scenario, args.standard, "auto")}
    if not args.auto_only:
        runs["exact"] = _suite(args.scenario, args.standard, "exact")
    print(f"{args.scenario}, {runs['auto'].standard.title}")
    head = f"{'clause':<16}" + "".join(
        f" | {name + ' model':<22} {'wall s':>8} {'measured':>10}" for name in runs
    )
    print(head)
    print("-" * len(head))
    for i, clause in enumerate(runs["auto"].clauses):
        row = f"{clause.key:<16}"
        for cert in runs.values():
            c = cert.clauses[i]
            row += f" | {c.model:<22} {c.wall_time:>8.1f} {c.measured:>7.4g} {c.unit:<2}"
        print(row)
    total = f"{'total':<16}"
    for cert in runs.values():
        verdict = "PASS" if cert.passed else "FAIL"
        total += f" | {verdict:<22} {cert.wall_time:>8.1f} {'':>10}"
    print(total)
    if "exact" in runs:
        ratio = runs["exact"].wall_time / runs["auto"].wall_time
        print(f"exact / auto wall time: {ratio:.1f}")


if __name__ == "__main__":
    main()
