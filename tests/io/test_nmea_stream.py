"""The stream's engine with targets that record or fail: what is sent, in what order,
and how the stream ends."""

from __future__ import annotations

import errno
import threading
from pathlib import Path

import pytest

from gyrocompass.io import load_scenario
from gyrocompass.io.nmea_stream import stream_nmea

VOYAGE = Path(__file__).resolve().parents[2] / "examples" / "voyage.toml"


class Recorder:
    address = "test:"

    def __init__(self, fail_after: int | None = None, stop: threading.Event | None = None):
        self.sent: list[str] = []
        self.fail_after, self.stop = fail_after, stop

    def send(self, text: str) -> None:
        if self.fail_after is not None and len(self.sent) >= self.fail_after:
            raise OSError(errno.ENOSPC, "No space left on device")
        self.sent.append(text)
        if self.stop is not None and len(self.sent) == 5:
            self.stop.set()

    def close(self) -> None:
        pass


def test_every_reading_is_sent_once_in_order() -> None:
    target = Recorder()
    end = stream_nmea(load_scenario(VOYAGE), target, rate=2.0, duration=10.0, speedup=0.0)
    assert (end.status, end.readings, end.t_reached) == ("completed", 21, 10.0)
    assert len(target.sent) == 21
    kinds = [[line[3:6] for line in r.split("\r\n")[:-1]] for r in target.sent]
    assert kinds == [["HDT", "THS", "ROT"]] * 21
    assert target.sent[0].startswith("$HEHDT,30.00,T")  # course 30 deg, alpha 0 at the start


def test_the_simulator_mode_marks_every_reading() -> None:
    target = Recorder()
    stream_nmea(
        load_scenario(VOYAGE), target, rate=1.0, duration=5.0, speedup=0.0, mode="simulator"
    )
    assert all(",S*" in r.split("\r\n")[1] for r in target.sent)


def test_a_target_that_fails_ends_the_stream_as_failed_with_what_was_sent() -> None:
    target = Recorder(fail_after=7)
    end = stream_nmea(load_scenario(VOYAGE), target, rate=1.0, duration=100.0, speedup=0.0)
    assert (end.status, end.readings, end.t_reached) == ("failed", 7, 6.0)
    assert "could not take a reading (No space left on device)" in end.message


def test_a_stop_ends_the_stream_as_interrupted_after_the_reading_under_way() -> None:
    stop = threading.Event()
    target = Recorder(stop=stop)
    end = stream_nmea(
        load_scenario(VOYAGE), target, rate=1.0, duration=100.0, speedup=0.0, stop=stop
    )
    assert (end.status, end.readings) == ("interrupted", 5)


@pytest.mark.parametrize("speedup", [50.0])
def test_a_paced_stream_is_never_ahead_of_its_schedule(speedup: float) -> None:
    import time

    times: list[float] = []

    class Clocked(Recorder):
        def send(self, text: str) -> None:
            times.append(time.monotonic())
            super().send(text)

    end = stream_nmea(load_scenario(VOYAGE), Clocked(), rate=5.0, duration=4.0, speedup=speedup)
    assert end.status == "completed" and end.readings == 21
    # Reading k is due k / (rate * speedup) s after the first: never sent before that
    # (lateness depends on the machine's load; earliness would be a bug).
    for k, t in enumerate(times):
        assert t - times[0] >= k / (5.0 * speedup) - 1e-3


def test_a_completed_stream_leaves_the_callers_stop_alone() -> None:
    # The command line passes its process-wide stop: a stream that ends by itself must
    # not mark a stop under way (a later signal would then be taken as part of it).
    stop = threading.Event()
    end = stream_nmea(
        load_scenario(VOYAGE), Recorder(), rate=1.0, duration=3.0, speedup=0.0, stop=stop
    )
    assert end.status == "completed" and not stop.is_set()
