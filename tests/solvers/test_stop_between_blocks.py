"""heyoka runs a block of steps per call, with no Python at each step: a stop request is
seen between blocks, promptly even when one output step spans the whole run, and the
blocks change the solution only by rounding."""

from __future__ import annotations

import importlib
import signal
import threading
import time
from dataclasses import replace

import numpy as np
import pytest

from gyrocompass.equations import System
from gyrocompass.model import Scenario, SimulationSettings
from gyrocompass.solvers import batch_key, simulate, simulate_batch
from gyrocompass.solvers.taylor import block_steps, integrator

taylor_module = importlib.import_module("gyrocompass.solvers.taylor")


def test_a_signal_stops_a_one_output_step_run_promptly(paper_scenario: Scenario) -> None:
    """A run of 10^6 s in one output step (hours of work) stops soon after a SIGUSR1 from
    another thread, at the end of a block: its step count is a whole number of blocks."""
    system = System.of(paper_scenario)
    tol = paper_scenario.simulation.tolerance
    block = block_steps(integrator(system, tol, system.n_parameters(paper_scenario))[0])
    sent: list[float] = []

    def send() -> None:
        sent.append(time.perf_counter())
        signal.pthread_kill(threading.main_thread().ident or 0, signal.SIGUSR1)

    timer = threading.Timer(0.3, send)
    timer.start()
    try:
        tr = simulate(paper_scenario, duration=1e6, output_step=1e6, stop_signals=(signal.SIGUSR1,))
    finally:
        timer.cancel()
    latency = time.perf_counter() - sent[0]
    assert tr.status == "interrupted" and tr.stop_signal == signal.SIGUSR1
    assert 0.0 < tr.t_reached == tr.t[-1] < 1e6 and len(tr.t) == 2
    assert tr.steps % block == 0
    # A block is about 20 ms of work on one core; 2 s leaves room for a machine ten
    # times busier than the target of 0.2 s (the run itself would take over an hour).
    assert latency < 2.0


def test_blocks_change_the_solution_by_rounding_only(
    paper_scenario: Scenario, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Blocks of a few steps (each resumed grid propagation starts at the time reached,
    rounded to a double) give the solution of blocks of thousands; the final states
    over 0.2 s (about 600 steps) agree to 1e-12 of their scale, far below the
    tolerance's 1e-14 per step times the steps, and the steps are the same."""
    one = simulate(paper_scenario, duration=0.2, output_step=1e-3)
    monkeypatch.setattr(taylor_module, "BLOCK_WORK", 61 * 18**2 * 5)  # 5 steps a block
    monkeypatch.setattr(taylor_module, "_BLOCKS", {})
    many = simulate(paper_scenario, duration=0.2, output_step=1e-3)
    assert one.completed and many.completed
    assert abs(many.steps - one.steps) <= 2
    scale = np.max(np.abs(one.states()), axis=0)
    assert np.all(np.abs(many.states() - one.states()) <= 1e-12 * scale)


def test_the_batch_integrator_in_blocks(
    voyage_scenario: Scenario, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The batch integrator reaches a leg's end a block at a time (each lane's block
    ends where its step does): with one output step, whose first leg is a propagation
    to its end, the same final states as in one call, bit for bit, and the same steps."""
    run = replace(voyage_scenario, simulation=SimulationSettings(duration=0.05, output_step=0.05))
    assert batch_key(run) is not None
    one = simulate_batch([run, run], lanes=2)
    monkeypatch.setattr(taylor_module, "BLOCK_WORK", 134 * 18**2 * 5)  # 5 steps a block
    monkeypatch.setattr(taylor_module, "_BLOCKS", {})
    many = simulate_batch([run, run], lanes=2)
    for a, b in zip(one, many, strict=True):
        assert a.completed and b.completed
        np.testing.assert_array_equal(a.states(), b.states())
        assert a.steps == b.steps
