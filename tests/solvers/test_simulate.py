"""simulate(): the output grid, overrides, and the interrupted and failed paths."""

from __future__ import annotations

import importlib
import math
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


@pytest.mark.parametrize("solver", ["taylor", "dop853"])
def test_interrupt_keeps_the_samples_so_far(paper_scenario: Scenario, solver: str) -> None:
    chunk = simulate_module.CHUNK
    step = 1e-5
    duration = 3 * chunk * step  # 3 chunks
    full = simulate(paper_scenario, duration=duration, output_step=step, solver=solver)
    stop = _Stop(2)
    tr = simulate(paper_scenario, duration=duration, output_step=step, solver=solver, progress=stop)
    assert tr.status == "interrupted" and not tr.completed
    assert "interrupted" in tr.message and "stopped at t = " in tr.message
    assert len(tr.t) == 2 * chunk
    # The integrator stopped at the last sample of the second chunk.
    assert tr.t_reached == pytest.approx(tr.t[-1], rel=1e-15)
    assert stop.calls[-1] == (tr.t_reached, pytest.approx(duration))
    # Same integrator, same grid: the kept samples are those of the full run.
    np.testing.assert_array_equal(tr.states(), full.states()[: 2 * chunk])


def test_progress_is_reported_per_chunk(paper_scenario: Scenario) -> None:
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

    def sample(self, grid: np.ndarray) -> tuple[np.ndarray, str | None]:
        self.calls += 1
        if self.calls < 2:
            return self._inner.sample(grid)
        if self.stuck:
            self._chunk_start = float(self._inner.time)
        out, _ = self._inner.sample(grid[: len(grid) // 2])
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
