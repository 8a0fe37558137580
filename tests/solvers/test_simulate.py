"""simulate(): the output grid, overrides, and the interrupted and failed paths."""

from __future__ import annotations

import importlib
import math
import signal
import threading
import tracemalloc
from dataclasses import replace
from typing import Any

import numpy as np
import pytest

from gyrocompass.model import InitialState, InputError, Scenario
from gyrocompass.solvers import simulate

# The package exports the function under the module's name; fetch the module itself.
simulate_module = importlib.import_module("gyrocompass.solvers.simulate")


def test_grid_and_bookkeeping(paper_scenario: Scenario) -> None:
    tr = simulate(paper_scenario, duration=0.0105, output_step=1e-3)
    assert tr.completed and tr.status == "completed"
    # Samples every output step from 0, and the duration itself as the last sample.
    np.testing.assert_allclose(tr.t[:11], np.arange(11) * 1e-3, rtol=0, atol=1e-18)
    assert tr.t[-1] == 0.0105 and len(tr.t) == 12
    assert tr.t_reached == 0.0105
    assert tr.steps > 0 and tr.wall_time > 0 and tr.setup_time >= 0
    assert tr.final_state[2] == tr.alpha_rate[-1]
    assert tr.states().shape == (12, 4)
    # The steady system carries the ship's constant state as columns.
    base = paper_scenario.base
    assert np.all(tr.latitude == base.latitude) and np.all(tr.speed == base.speed)
    assert tr.scenario.simulation.duration == 0.0105 and tr.solver == "taylor"
    assert tr.states()[0].tolist() == list(paper_scenario.initial.as_tuple())


def test_default_output_step(paper_scenario: Scenario) -> None:
    """Short runs resolve the nutation (0.1 ms, ~17 samples per 1.7 ms period)."""
    tr = simulate(paper_scenario, duration=0.002)
    assert len(tr.t) == 21


@pytest.mark.parametrize(
    ("override", "field"),
    [
        ({"solver": "rk4"}, "simulation.solver"),
        ({"tolerance": 1e-20}, "simulation.tolerance"),
        ({"duration": -1.0}, "simulation.duration"),
        ({"output_step": 2.0, "duration": 1.0}, "simulation.output_step"),
    ],
)
def test_overrides_are_validated(
    paper_scenario: Scenario, override: dict[str, Any], field: str
) -> None:
    with pytest.raises(InputError, match=field):
        simulate(paper_scenario, **override)


class _Stop:
    """A progress callback that presses Ctrl-C on its n-th call."""

    def __init__(self, n: int) -> None:
        self.n, self.calls = n, []

    def __call__(self, t: float, t_end: float) -> None:
        self.calls.append((t, t_end))
        if len(self.calls) == self.n:
            raise KeyboardInterrupt


class _StopAfter:
    """A sink that asks the run to stop after its n-th chunk (as the command line does
    when the CSV cannot be written), recording what it received."""

    def __init__(self, n: int) -> None:
        self.n, self.event, self.t, self.rows = n, threading.Event(), [], []

    def __call__(self, t: np.ndarray, rows: np.ndarray) -> None:
        self.t.append(t.copy())
        self.rows.append(rows.copy())
        if len(self.t) == self.n:
            self.event.set()


@pytest.mark.parametrize("solver", ["taylor", "dop853"])
def test_stop_keeps_every_sample_so_far(paper_scenario: Scenario, solver: str) -> None:
    chunk = simulate_module.CHUNK
    step = 1e-5
    duration = 3 * chunk * step  # 3 chunks
    full = simulate(paper_scenario, duration=duration, output_step=step, solver=solver)
    sink = _StopAfter(2)
    tr = simulate(
        paper_scenario, duration=duration, output_step=step, solver=solver, sink=sink,
        stop=sink.event,
    )  # fmt: skip
    assert tr.status == "interrupted" and not tr.completed
    assert tr.message.startswith("interrupted by the user; stopped at t = ")
    # The stop is seen at the end of the second chunk: its samples are all kept.  Same
    # integrator, same steps (one solver through the segment, whatever the chunks): the
    # kept samples are those of the full run, bit for bit.
    assert len(tr.t) >= 2 * chunk
    np.testing.assert_array_equal(tr.states()[: 2 * chunk], full.states()[: 2 * chunk])
    assert tr.t_reached == tr.t[-1] and tr.n_samples == len(tr.t)
    # What the sink received is what the trajectory holds.
    np.testing.assert_array_equal(np.concatenate(sink.t), tr.t)
    np.testing.assert_array_equal(np.concatenate(sink.rows)[:, :4], tr.states())


def test_a_progress_callback_can_interrupt(paper_scenario: Scenario) -> None:
    """A KeyboardInterrupt from the progress callback (between chunks) keeps the chunks."""
    chunk = simulate_module.CHUNK
    duration, step = 3 * chunk * 1e-5, 1e-5
    full = simulate(paper_scenario, duration=duration, output_step=step)
    stop = _Stop(1)
    tr = simulate(paper_scenario, duration=duration, output_step=step, progress=stop)
    assert tr.status == "interrupted" and len(tr.t) >= 1
    n = len(tr.t) - 1  # the last sample may be the state where the integrator stopped
    np.testing.assert_array_equal(tr.states()[:n], full.states()[:n])
    assert tr.t_reached == tr.t[-1] < duration


@pytest.mark.parametrize("solver", ["taylor", "dop853"])
def test_a_signal_stops_within_one_output_step(
    paper_scenario: Scenario, monkeypatch: pytest.MonkeyPatch, solver: str
) -> None:
    """With one output step of 1000 s, a stop signal still ends the run at once (at the
    end of the block of steps under way, where the progress report that raised it was
    made), and the state there is kept as the last sample: it is the state a run to
    that time ends in."""
    monkeypatch.setattr(simulate_module, "PROGRESS_INTERVAL", 0.0)
    sent = []

    def progress(t: float, t_end: float) -> None:
        if t > 0.01 and not sent:  # mid-way through the first output step
            sent.append(t)
            signal.raise_signal(signal.SIGUSR1)

    tr = simulate(
        paper_scenario, duration=1000.0, output_step=1000.0, solver=solver, tolerance=1e-12,
        progress=progress, stop_signals=(signal.SIGUSR1,),
    )  # fmt: skip
    assert tr.status == "interrupted" and tr.stop_signal == signal.SIGUSR1
    assert tr.message.startswith("interrupted by SIGUSR1; stopped at t = ")
    assert len(tr.t) == 2 and tr.t[0] == 0.0
    # The progress report comes between two blocks of heyoka's steps (SciPy: two
    # steps), and the signal it raised stops the run there, before the next block.
    assert tr.t[1] == tr.t_reached == sent[0]
    # The stop state is where a run to that time ends (tolerance 1e-12 per step over a
    # few hundred steps: 1e-8 of the state's scale is far above the difference).
    again = simulate(
        paper_scenario, duration=float(tr.t[1]), solver=solver, tolerance=1e-12,
        output_step=float(tr.t[1]),
    )  # fmt: skip
    scale = np.max(np.abs(again.states()), axis=0)
    assert np.all(np.abs(tr.states()[-1] - again.states()[-1]) <= 1e-8 * scale)
    # The handler was put back.
    assert signal.getsignal(signal.SIGUSR1) == signal.SIG_DFL


def test_progress_is_reported_within_long_chunks(
    paper_scenario: Scenario, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(simulate_module, "PROGRESS_INTERVAL", 0.0)
    calls: list[float] = []
    # 200 s are about 600 000 steps: some 30 blocks of steps, each followed by a report.
    simulate(
        paper_scenario, duration=200.0, output_step=200.0, progress=lambda t, _: calls.append(t)
    )
    assert len(calls) > 10 and calls == sorted(calls) and calls[-1] == 200.0


def test_kept_samples_and_statistics_with_a_sink(paper_scenario: Scenario) -> None:
    """With ``keep``, the trajectory holds every k-th sample and the last; the counts and
    extremes cover every sample, which the sink received."""
    full = simulate(paper_scenario, duration=0.1, output_step=1e-5)
    got: list[np.ndarray] = []
    tr = simulate(
        paper_scenario, duration=0.1, output_step=1e-5, keep=1000,
        sink=lambda t, rows: got.append(np.column_stack([t, rows])),
    )  # fmt: skip
    assert tr.stride == 11 and tr.n_samples == 10_001 == len(full.t)
    np.testing.assert_array_equal(tr.t[:-1], full.t[::11])
    assert tr.t[-1] == full.t[-1]
    assert tr.max_abs_alpha == full.max_abs_alpha == np.max(np.abs(full.alpha))
    assert tr.max_abs_beta == full.max_abs_beta
    streamed = np.concatenate(got)
    np.testing.assert_array_equal(streamed[:, 0], full.t)
    np.testing.assert_array_equal(streamed[:, 1:5], full.states())


def test_memory_stays_bounded_with_a_sink(paper_scenario: Scenario) -> None:
    """One million samples through a sink: the peak of the traced allocations stays a
    small fraction of the 56 MB the samples take (7 float64 columns), since they are
    handed on a chunk at a time and never gathered."""
    count = [0]

    def sink(t: np.ndarray, rows: np.ndarray) -> None:
        count[0] += len(t)

    simulate(paper_scenario, duration=0.001, output_step=1e-5)  # compile outside the trace
    tracemalloc.start()
    try:
        tr = simulate(paper_scenario, duration=10.0, output_step=1e-5, keep=1000, sink=sink)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert tr.completed and count[0] == tr.n_samples == 1_000_001
    assert peak < 5e6, peak  # a chunk is 2000 x 7 x 8 B = 112 kB


def test_progress_is_reported_per_chunk(
    paper_scenario: Scenario, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(simulate_module, "PROGRESS_INTERVAL", math.inf)  # chunk ends only
    calls: list[tuple[float, float]] = []
    simulate(
        paper_scenario,
        duration=0.05,
        output_step=1e-5,
        progress=lambda t, t_end: calls.append((t, t_end)),
    )
    times = [c[0] for c in calls]
    assert len(calls) == math.ceil(5001 / simulate_module.CHUNK)
    assert times == sorted(times) and times[-1] == pytest.approx(0.05)


class _Failing:
    """Wraps a real stepper; its second ``sample`` fails half-way through the chunk, the
    way heyoka does on a non-finite state (finite rows, then the error).  ``stuck``: its
    time stays where the chunk began, as SciPy's does when solve_ivp fails."""

    def __init__(self, inner: Any, stuck: bool) -> None:
        self._inner, self.calls, self.stuck = inner, 0, stuck
        self._chunk_start: float | None = None

    def __getattr__(self, name: str) -> Any:
        return getattr(self._inner, name)

    @property
    def time(self) -> float:
        if self._chunk_start is not None:
            return self._chunk_start
        return float(self._inner.time)

    def sample(self, grid: np.ndarray, keep_going: Any = None) -> tuple[np.ndarray, str | None]:
        self.calls += 1
        if self.calls < 2:
            return self._inner.sample(grid, keep_going)
        if self.stuck:
            self._chunk_start = float(self._inner.time)
        out, _ = self._inner.sample(grid[: len(grid) // 2], keep_going)
        bad = np.full((1, out.shape[1]), np.nan)
        return np.vstack([out, bad]), "heyoka stopped with outcome err_nf_state"


@pytest.mark.parametrize("stuck", [False, True], ids=["heyoka-like", "scipy-like"])
def test_failure_keeps_the_finite_samples(
    paper_scenario: Scenario, monkeypatch: pytest.MonkeyPatch, stuck: bool
) -> None:
    real = simulate_module._stepper
    monkeypatch.setattr(simulate_module, "_stepper", lambda *a: _Failing(real(*a), stuck))
    chunk = simulate_module.CHUNK
    tr = simulate(paper_scenario, duration=3 * chunk * 1e-5, output_step=1e-5)
    assert tr.status == "failed"
    assert "err_nf_state" in tr.message and "stopped at t = " in tr.message
    assert len(tr.t) == chunk + chunk // 2  # the NaN row is dropped
    assert np.all(np.isfinite(tr.states()))
    # The last time at which the solution is known, whatever the stepper's own clock says.
    assert tr.t_reached == pytest.approx(tr.t[-1], rel=1e-15)


@pytest.mark.parametrize("solver", ["taylor", "dop853", "radau"])
def test_a_solution_that_overflows_fails_cleanly(paper_scenario: Scenario, solver: str) -> None:
    """Rates of 1e200 rad/s overflow at once: every solver reports a failure at t = 0
    (no exception, no samples, a finite t_reached)."""
    sc = replace(paper_scenario, initial=InitialState(alpha_rate=1e200, beta_rate=1e200))
    tr = simulate(sc, duration=0.01, solver=solver, tolerance=1e-12)
    assert tr.status == "failed", tr.message
    assert tr.t_reached == 0.0 and len(tr.t) == 0
    assert "stopped at t = 0 s" in tr.message


def test_reused_integrators_give_identical_results(paper_scenario: Scenario) -> None:
    """Compiled integrators are reused between runs (after a failure too): results do not
    depend on what ran before."""
    first = simulate(paper_scenario, duration=0.01, tolerance=1e-13)
    bad = replace(paper_scenario, initial=InitialState(alpha_rate=1e200))
    assert simulate(bad, duration=0.01, tolerance=1e-13).status == "failed"
    again = simulate(paper_scenario, duration=0.01, tolerance=1e-13)
    np.testing.assert_array_equal(again.states(), first.states())
    assert again.steps == first.steps


def test_a_simulation_inside_a_progress_callback(paper_scenario: Scenario) -> None:
    """Nested runs of the same system get their own integrator."""
    inner: list[int] = []

    def progress(t: float, t_end: float) -> None:
        inner.append(len(simulate(paper_scenario, duration=0.005, tolerance=1e-13).t))

    plain = simulate(paper_scenario, duration=0.05, output_step=1e-5, tolerance=1e-13)
    outer = simulate(
        paper_scenario, duration=0.05, output_step=1e-5, tolerance=1e-13, progress=progress
    )
    assert inner == [51] * len(inner) and len(inner) == 3
    np.testing.assert_array_equal(outer.states(), plain.states())
