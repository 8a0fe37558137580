"""
Certification over the envelope of IMO A.821
============================================

:func:`gyrocompass.analysis.marine.envelope.certify_envelope` judges every performance
clause of a standard (IMO A.424, A.821 or ISO 22090-1) over the standard's envelope:
run-ups from twelve switch-on azimuths at every latitude from 0° to the top one in 10°
steps, stops and speed-ups on four courses, 180° turns from four courses to both sides.
Each clause's verdict is that of its worst case, which its conditions name.
:func:`~gyrocompass.analysis.marine.certification.certify` (``gyrocompass certify
--quick``) runs each clause at one point of the envelope instead: a quick run, not a
certification.

``examples/certify-small.toml`` is a real gyrocompass's slow dynamics (Schuler-tuned at
45°, damped in tilt, with a nutation damper) on a small rotor spun at 10 rad/s, so that
the envelope runs in seconds.  The quick run passes every clause; the envelope does not:
78 of its 96 run-ups never settle within 6 h (the first of them at the equator from a
switch-on azimuth of +20°), and at 70° a stop from 70 kn and a 180° turn at 20°/s leave
errors far beyond their limits (a fixed design cannot pass both ends of the envelope,
:doc:`/certification`).  The table
names each clause's worst case; the figure draws every turn and every speed change over
latitude (grey dots), the worst of them at each latitude (orange), the case the quick
run ran (blue: the turn from north to starboard, the stop on course north) against the
limit (red dashes), and the quick run's single point (the black star) at 45°, where the
manoeuvres pass.

The envelope here is reduced in one place to keep the example short: the rolling clause
(whose scans of roll periods are nearly all of the envelope's time) is judged at 0°, 40°
and 70° instead of at all eight latitudes.  ``gyrocompass certify
examples/certify-small.toml`` judges the whole envelope (about 20 s), and
``gyrocompass certify examples/certify.toml --report out/cert`` the full-size
instrument (the paper's rotor, about a minute).
"""

# %%
# The quick run: one point per clause
# -----------------------------------
import math

import matplotlib.pyplot as plt
import pandas as pd
from _examples import EXAMPLES  # the project's examples/ folder

from gyrocompass.analysis.marine.certification import certify
from gyrocompass.analysis.marine.envelope import Envelope, certify_envelope
from gyrocompass.analysis.marine.standards import standard
from gyrocompass.io import load_scenario

instrument = load_scenario(EXAMPLES / "certify-small.toml")
quick = certify(instrument, "a821")
print(f"quick run: {'PASS' if quick.passed else 'FAIL'} ({quick.wall_time:.1f} s)")
for clause in quick.clauses:
    print(f"  {clause.key:14s} {clause.measured:8.3f} {clause.unit:3s} {clause.verdict}")

# %%
# The envelope
# ------------
# Every clause over the whole envelope of A.821 (latitudes 0-70°), but the rolling
# clause at three latitudes; each call returns a
# :class:`~gyrocompass.analysis.marine.certification.Certification` whose ``envelope``
# holds every case of every clause.
a821 = standard("a821")
whole = Envelope.whole(a821)
others = [key for key in a821.limits() if key != "rolling"]
over_envelope = certify_envelope(instrument, "a821", envelope=whole, clauses=others)
rolling = certify_envelope(
    instrument,
    "a821",
    envelope=Envelope(latitudes=tuple(math.radians(x) for x in (0.0, 40.0, 70.0))),
    clauses=["rolling"],
)
clauses = {c.key: c for c in (*over_envelope.clauses, *rolling.clauses)}
tables = {t.key: t for t in (*over_envelope.envelope, *rolling.envelope)}
passed = all(c.verdict == "pass" for c in clauses.values())
print(
    f"envelope: {'PASS' if passed else 'FAIL'} "
    f"({over_envelope.wall_time + rolling.wall_time:.1f} s, "
    f"{sum(len(t.cases) for t in tables.values())} cases)"
)

# %%
# Each clause at its worst case
# -----------------------------
# The envelope's table (what ``gyrocompass certify`` prints), with the quick run's value
# beside it.
rows = []
for key in a821.limits():
    table, clause = tables[key], clauses[key]
    worst = table.worst_case
    rows.append(
        {
            "clause": key,
            "cases": len(table.cases),
            "fail": sum(case.verdict == "fail" for case in table.cases),
            # A run-up that never settles has no finite settling time.
            "worst": worst.measured if math.isfinite(worst.measured) else "never",
            "limit": worst.limit,
            "unit": worst.unit,
            "at": f"{math.degrees(worst.latitude):.0f}°, {worst.case}",
            "verdict": clause.verdict,
            "quick run": next(q.measured for q in quick.clauses if q.key == key),
        }
    )
print(pd.DataFrame(rows).to_string(index=False, float_format=lambda x: f"{x:.4g}"))

# %%
# The manoeuvres over latitude
# ----------------------------
# Every case of the two manoeuvre clauses (dots: each starting course and side), the
# worst of them at each latitude, the case the quick run ran at every latitude, the
# limit (red dashes) and the quick run's point.  A turn to port from 000 mirrors one to
# starboard from 180, so the worst turn is the same case on either side.
quick_case = {"course_change": "turn to starboard from 000", "speed_change": "stop on course 000"}
fig, axes = plt.subplots(1, 2, figsize=(10, 4), layout="constrained", sharex=True)
for ax, (key, case) in zip(axes, quick_case.items(), strict=True):
    cases = tables[key].cases
    lats = sorted({c.latitude for c in cases})
    degrees = [math.degrees(x) for x in lats]
    ax.plot(
        [math.degrees(c.latitude) for c in cases],
        [c.measured for c in cases],
        ".",
        color="tab:grey",
        alpha=0.6,
        label="every case",
    )
    ax.plot(
        degrees,
        [max(c.measured for c in cases if c.latitude == x) for x in lats],
        "-",
        color="tab:orange",
        label="the worst case",
    )
    ax.plot(
        degrees,
        [next(c.measured for c in cases if c.latitude == x and c.case == case) for x in lats],
        "-",
        color="tab:blue",
        label=case,
    )
    ax.axhline(cases[0].limit, color="tab:red", ls="--", lw=1.0, label="A.821 limit")
    point = next(q for q in quick.clauses if q.key == key)
    ax.plot(math.degrees(instrument.base.latitude), point.measured, "k*", ms=11, label="quick run")
    ax.set_xlabel("latitude, deg")
    ax.set_ylabel("heading error after it, deg")
    ax.set_title(clauses[key].title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
plt.show()
