"""The certification suite with the averaged model where its rule holds, against the
exact model throughout: wall time per clause, and the verdicts side by side.

Run from the repository root::

    python benchmarks/certify_suite.py                        # examples/certify.toml, a821
    python benchmarks/certify_suite.py SCENARIO.toml --standard iso22090
    python benchmarks/certify_suite.py --auto-only            # no exact baseline
    python benchmarks/certify_suite.py --envelope             # the whole envelope


Both suites run in this process on the same instrument, ``model="auto"`` first, then
``model="exact"`` (the suite as it ran before the averaged model was used).  The table
gives each clause's wall time, the model it used and its measured value under each;
the target is the whole ``auto`` suite within 5 minutes on one core.  With
``--envelope`` it runs the standard's whole envelope instead (``gyrocompass certify``
without ``--quick``) and prints each clause's cases, its worst case, and the wall and
CPU time with the load average before and after (the target: 2 minutes on 2 cores).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time

from gyrocompass.analysis.marine.certification import Certification, Options, certify
from gyrocompass.analysis.marine.envelope import certify_envelope
from gyrocompass.io import load_scenario


def _suite(path: str, key: str, model: str) -> Certification:
    cert = certify(load_scenario(path), key, options=Options(model=model))
    if cert.stopped:
        sys.exit(f"the {model} suite stopped: {cert.stopped}")
    return cert


def _envelope(path: str, key: str, compensation: str) -> None:
    load = os.getloadavg()
    cpu = time.process_time()
    cert = certify_envelope(load_scenario(path), key, compensation=compensation)
    cpu = time.process_time() - cpu
    if cert.stopped:
        sys.exit(f"the envelope stopped: {cert.stopped}")
    print(f"{path}, {cert.standard.title}, whole envelope, compensation {compensation}")
    print(f"{'clause':<16} {'cases':>5} {'fail':>5} {'worst':>10}  at")
    for clause, table in zip(cert.clauses, cert.envelope, strict=True):
        w = table.worst_case
        failed = sum(c.verdict == "fail" for c in table.cases)
        value = f"{clause.measured:.4g}" if math.isfinite(clause.measured) else "never"
        print(
            f"{clause.key:<16} {len(table.cases):>5} {failed:>5} {value:>10}  "
            f"{math.degrees(w.latitude):g} deg, {w.case}"
        )
    verdict = "PASS" if cert.passed else "FAIL"
    after = os.getloadavg()
    print(
        f"{verdict}: wall {cert.wall_time:.1f} s, CPU {cpu:.1f} s; load average "
        f"{load[0]:.1f} before, {after[0]:.1f} after"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="examples/certify.toml")
    parser.add_argument("--standard", default="a821")
    parser.add_argument("--auto-only", action="store_true", help="skip the exact baseline")
    parser.add_argument("--envelope", action="store_true", help="the whole envelope")
    parser.add_argument("--compensation", default="none", help="with --envelope")
    args = parser.parse_args()
    if args.envelope:
        _envelope(args.scenario, args.standard, args.compensation)
        return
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
