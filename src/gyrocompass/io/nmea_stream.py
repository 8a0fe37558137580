"""The gyrocompass on the bridge: a simulation sent, as it advances, as the NMEA 0183
sentences a gyrocompass puts out (:func:`stream_nmea`)."""

from __future__ import annotations

import math
import queue
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Literal

import numpy as np

from gyrocompass.analysis.marine.bridge import compass_readings
from gyrocompass.io.nmea import THS_MODES, Target, gyro_sentences
from gyrocompass.model import Scenario
from gyrocompass.solvers import simulate

#: Chunks of samples computed ahead of what has been sent (memory stays bounded; the
#: simulation waits when it is this far ahead).
AHEAD = 4
#: Seconds between checks of a stop while waiting.
POLL = 0.05

Mode = Literal["compass", "simulator"]


@dataclass(frozen=True)
class StreamEnd:
    """How a stream ended.

    Attributes
    ----------
    status
        ``"completed"`` (the duration was sent), ``"interrupted"`` (a stop) or
        ``"failed"`` (the simulation failed, or the target could not take a reading).
    readings
        Readings sent (each one HDT, THS and ROT sentence).
    t_reached
        Simulated time of the last reading sent, s (NaN if none).
    message
        What stopped it (empty when completed).
    max_lag
        Largest delay of a reading behind its time on the schedule, s (0 with
        ``speedup = 0``, which has no schedule).
    """

    status: Literal["completed", "interrupted", "failed"]
    readings: int
    t_reached: float
    message: str
    max_lag: float


class _Producer(threading.Thread):
    """Runs the simulation and hands its chunks of samples over a bounded queue."""

    def __init__(self, scenario: Scenario, stop: threading.Event) -> None:
        super().__init__(name="gyrocompass-nmea-simulation", daemon=True)
        self.scenario, self.stop = scenario, stop
        self.chunks: queue.Queue[tuple[np.ndarray, np.ndarray] | None] = queue.Queue(AHEAD)
        self.status, self.message = "completed", ""
        self.error: BaseException | None = None

    def _put(self, item: tuple[np.ndarray, np.ndarray] | None) -> None:
        while not self.stop.is_set():
            try:
                self.chunks.put(item, timeout=POLL)
                return
            except queue.Full:
                continue

    def run(self) -> None:
        try:
            trajectory = simulate(
                self.scenario,
                sink=lambda t, states: self._put((t.copy(), states.copy())),
                keep=1,
                stop=self.stop,
            )
            self.status, self.message = trajectory.status, trajectory.message
        except BaseException as exc:  # handed to the main thread, which reports it
            self.error, self.status = exc, "failed"
        finally:
            self._put(None)


def stream_nmea(
    scenario: Scenario,
    target: Target,
    *,
    rate: float,
    duration: float,
    speedup: float = 1.0,
    mode: Mode = "compass",
    stop: threading.Event | None = None,
    clock: Callable[[], float] = time.monotonic,
) -> StreamEnd:
    """Simulate ``scenario`` and send its gyrocompass output to ``target`` as it goes.

    Every ``1/rate`` s of simulated time one reading is sent: ``$HEHDT``, ``$HETHS`` and
    ``$HEROT`` (:func:`gyrocompass.io.nmea.gyro_sentences`) of the heading the compass
    reads, :math:`\\psi + \\alpha` (the true heading plus the compass error of the
    simulation, :func:`gyrocompass.analysis.marine.bridge.compass_readings`).

    Parameters
    ----------
    scenario
        The instrument and the voyage (its ``[simulation]`` solver and tolerance).
    target
        Where the sentences go (:func:`gyrocompass.io.nmea.open_target`).
    rate
        Readings per second of simulated time, Hz.
    duration
        Simulated time to send, s.
    speedup
        Simulated seconds per second of wall-clock time: 1 is real time; 0 sends as
        fast as the simulation runs.
    mode
        The THS mode indicator: ``"compass"`` sends ``A`` (autonomous), and ``E``
        (estimated) while a turn or a speed change is under way; ``"simulator"`` sends
        ``S`` throughout.
    stop
        Set (from another thread, or by a signal handler) to stop after the reading
        under way.
    clock
        Wall-clock time, s (monotonic): the schedule is kept against it.

    Returns
    -------
    StreamEnd
        How many readings were sent, up to what simulated time, and why it ended.  A
        ``KeyboardInterrupt`` (Ctrl-C) stops the stream the same way as ``stop``.
    """
    stop = threading.Event() if stop is None else stop
    # The simulation's own stop: set when the sending ends, however it ends, without
    # touching the caller's (a command line's process-wide stop, say).
    halt = threading.Event()
    run = replace(
        scenario, simulation=replace(scenario.simulation, duration=duration, output_step=1.0 / rate)
    )
    producer = _Producer(run, halt)
    sent = _Sent()
    # What ended the sending, if not the simulation's end: a stop, or the target.
    ended: tuple[str, str] | None = None
    producer.start()
    try:
        _send_all(run, target, producer, sent, speedup, mode, stop, clock)
    except KeyboardInterrupt:
        ended = ("interrupted", "interrupted")
    except OSError as exc:
        ended = ("failed", f"{target.address} could not take a reading ({exc.strerror or exc})")
    finally:
        halt.set()  # the simulation stops if it has not finished
        producer.join()
    if producer.error is not None:
        raise producer.error
    status, message = ended or (producer.status, producer.message)
    if status == "completed" and sent.readings < round(duration * rate) + 1:
        status, message = "interrupted", "stopped before the end"
    return StreamEnd(status, sent.readings, sent.t, message, sent.max_lag)  # type: ignore[arg-type]


class _Sent:
    """What has been sent so far."""

    def __init__(self) -> None:
        self.readings = 0
        self.t = math.nan
        self.max_lag = 0.0


def _send_all(
    scenario: Scenario,
    target: Target,
    producer: _Producer,
    sent: _Sent,
    speedup: float,
    mode: Mode,
    stop: threading.Event,
    clock: Callable[[], float],
) -> None:
    """Take the chunks as they come and send each reading at its time on the schedule."""
    start: float | None = None
    while True:
        try:
            item = producer.chunks.get(timeout=POLL)
        except queue.Empty:
            if stop.is_set():
                return
            continue
        if item is None:
            return
        t, states = item
        readings = compass_readings(scenario, t, states)
        for i in range(len(t)):
            if speedup > 0.0:
                if start is None:  # the schedule starts with the first reading
                    start = clock() - float(t[i]) / speedup
                due = start + float(t[i]) / speedup
                while (left := due - clock()) > 0.0:
                    if stop.wait(min(left, POLL)):
                        return
                sent.max_lag = max(sent.max_lag, clock() - due)
            elif stop.is_set():
                return
            letter = (
                THS_MODES["simulator"]
                if mode == "simulator"
                else THS_MODES["estimated" if readings.manoeuvring[i] else "autonomous"]
            )
            target.send(
                gyro_sentences(float(readings.heading[i]), float(readings.rate_of_turn[i]), letter)
            )
            sent.readings += 1
            sent.t = float(t[i])
