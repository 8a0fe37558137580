"""``gyrocompass stream`` in real processes: the sentences read from a real UDP socket
on 127.0.0.1 by an independent parser (pynmea2), against the simulation at the same
times; the rate against the clock; stops, and bad addresses."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pynmea2
import pytest

import gyrocompass
from gyrocompass.io import load_scenario
from nmea_sentences import THS

ROOT = Path(__file__).resolve().parents[2]
VOYAGE = str(ROOT / "examples" / "voyage.toml")
MAIN = [sys.executable, "-m", "gyrocompass.cli.main", "stream"]
# Bounds for a loaded two-core machine; a run that needs them has hung.
START = 120.0

assert THS  # registers the THS sentence with pynmea2


def _receiver() -> socket.socket:
    rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rx.bind(("127.0.0.1", 0))
    rx.settimeout(START)
    return rx


def _receive(rx: socket.socket, proc: subprocess.Popen[str], n: int) -> list[tuple[float, str]]:
    got: list[tuple[float, str]] = []
    while len(got) < n:
        try:
            data = rx.recv(65536)
        except TimeoutError:
            proc.kill()
            pytest.fail(f"{len(got)} of {n} datagrams arrived: {proc.communicate()}")
        got.append((time.monotonic(), data.decode("ascii")))
    return got


def test_every_sentence_parses_and_carries_the_simulated_heading() -> None:
    rate, duration = 2.0, 300.0  # the whole voyage: steady run, turn, speed-up
    with _receiver() as rx:
        port = rx.getsockname()[1]
        proc = subprocess.Popen(
            [
                *MAIN,
                VOYAGE,
                "--nmea",
                f"udp://127.0.0.1:{port}",
                "--rate",
                str(rate),
                "--duration",
                f"{duration} s",
                "--speedup",
                "0",
            ],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        n = int(duration * rate) + 1
        got = _receive(rx, proc, n)
        out, err = proc.communicate(timeout=START)
    assert proc.returncode == 0, err
    assert out == ""  # stdout is for results: the stream went to the socket
    assert f"sent {n} readings up to t = 300 s" in err

    # The same run, independently: the heading is the course plus alpha.
    scenario = load_scenario(VOYAGE)
    tr = gyrocompass.simulate(scenario, duration=duration, output_step=1.0 / rate)
    expected = np.mod(np.degrees(tr.course + tr.alpha), 360.0)
    turn = (tr.t >= 120.0) & (tr.t < 150.0)  # 3 deg/s to starboard: 180 deg/min
    speed_up = (tr.t >= 210.0) & (tr.t < 210.0 + 5 * 1852 / 3600 / 0.05)  # 15 -> 20 kn
    for k, (_, datagram) in enumerate(got):
        lines = datagram.split("\r\n")
        assert lines[-1] == ""
        hdt, ths, rot = (pynmea2.parse(line, check=True) for line in lines[:-1])
        assert (hdt.sentence_type, ths.sentence_type, rot.sentence_type) == ("HDT", "THS", "ROT")
        # Two decimals: the sentence's precision, 0.005 deg (or 360 -> 0 at the wrap).
        diff = (float(hdt.heading) - expected[k] + 180.0) % 360.0 - 180.0
        assert abs(diff) <= 0.005 + 1e-6, (k, hdt, expected[k])
        assert float(ths.heading) == float(hdt.heading)
        assert ths.mode == ("E" if turn[k] or speed_up[k] else "A")
        assert float(rot.rate_of_turn) == pytest.approx(180.0 if turn[k] else 0.0, abs=0.005)


def test_the_rate_holds_against_the_clock() -> None:
    rate, speedup, duration = 10.0, 20.0, 100.0  # 1001 readings over 5 s of wall time
    with _receiver() as rx:
        port = rx.getsockname()[1]
        proc = subprocess.Popen(
            [
                *MAIN,
                VOYAGE,
                "--nmea",
                f"udp://127.0.0.1:{port}",
                "--rate",
                str(rate),
                "--duration",
                f"{duration} s",
                "--speedup",
                str(speedup),
            ],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        got = _receive(rx, proc, int(duration * rate) + 1)
        proc.communicate(timeout=START)
    assert proc.returncode == 0
    arrivals = np.array([t for t, _ in got])
    # Each reading is due at a fixed time after the first: the mean interval holds
    # unless the last one is late by more than 5 % of the 5 s span (0.25 s).
    interval = (arrivals[-1] - arrivals[0]) / (len(arrivals) - 1)
    assert interval == pytest.approx(1.0 / (rate * speedup), rel=0.05)


def test_a_stop_signal_ends_the_stream_cleanly_and_the_file_keeps_it(tmp_path: Path) -> None:
    path = tmp_path / "gyro.nmea"
    proc = subprocess.Popen(
        [*MAIN, VOYAGE, "--nmea", f"file:{path}", "--rate", "10"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )
    err = ""
    try:
        end = time.monotonic() + START
        while not any(p.stat().st_size > 100 for p in tmp_path.iterdir()):  # readings sent
            assert proc.poll() is None and time.monotonic() < end
            time.sleep(0.05)
        os.killpg(proc.pid, signal.SIGTERM)
        _, rest = proc.communicate(timeout=START)
        err += rest
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 130, err
    assert "Traceback" not in err
    stop_lines = [line for line in err.splitlines() if "stopped" in line]
    assert len(stop_lines) == 1 and "stopped by SIGTERM; sent" in stop_lines[0]
    lines = path.read_bytes().decode("ascii").split("\r\n")
    assert lines[-1] == "" and len(lines[:-1]) % 3 == 0 and len(lines) > 3
    for line in lines[:-1]:
        pynmea2.parse(line, check=True)
    readings = len(lines[:-1]) // 3
    assert f"sent {readings} readings" in stop_lines[0]


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*MAIN, *args], capture_output=True, text=True, timeout=START)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--nmea", "udp://no-such-host.invalid:10110"], "--nmea must name a host that resolves"),
        (["--nmea", "udp://127.0.0.1:10110", "--rate", "0"], "--rate must be a number"),
        (["--nmea", "udp://127.0.0.1:10110", "--speedup", "-1"], "--speedup must be 0"),
        (["--nmea", "udp://127.0.0.1:10110", "--duration", "10 kg"], "--duration"),
        (["--nmea", "udp://127.0.0.1:10110", "--duration", "0.05 s"], "at least one reading"),
        (["--nmea", "ftp://x:1"], "--nmea must be udp://HOST:PORT"),
    ],
)
def test_bad_input_is_one_line_before_any_work(args: list[str], message: str) -> None:
    done = _run(VOYAGE, *args)
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and message in done.stderr, done.stderr


def test_an_address_that_cannot_be_bound_is_one_line() -> None:
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        address = f"tcp://127.0.0.1:{busy.getsockname()[1]}"
        done = _run(VOYAGE, "--nmea", address, "--duration", "1 s")
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1
    assert "--nmea must be an address this machine can serve on" in done.stderr


def test_a_receiver_that_goes_away_does_not_stop_a_udp_stream() -> None:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as rx:
        rx.bind(("127.0.0.1", 0))
        port = rx.getsockname()[1]
    # Nobody listens on the port any more: the datagrams are refused, the stream goes on.
    done = _run(
        VOYAGE,
        "--nmea",
        f"udp://127.0.0.1:{port}",
        "--rate",
        "10",
        "--duration",
        "20 s",
        "--speedup",
        "0",
    )
    assert done.returncode == 0, done.stderr
    assert "sent 201 readings up to t = 20 s" in done.stderr
