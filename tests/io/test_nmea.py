"""The NMEA 0183 sentences and their targets, read back by an independent parser
(pynmea2)."""

from __future__ import annotations

import errno
import socket
from pathlib import Path

import numpy as np
import pynmea2
import pytest

from full_disk import fill_disk
from gyrocompass.io import nmea
from gyrocompass.model import InputError
from nmea_sentences import THS  # noqa: F401 - pynmea2 parses THS once it is defined


def test_the_checksum_of_a_published_sentence() -> None:
    # "$GPHDT,274.07,T*03" is the HDT example of gpsd's NMEA 0183 reference (Raymond,
    # "NMEA Revealed"): its checksum by the standard's rule, and ours with our talker.
    assert nmea.checksum("GPHDT,274.07,T") == "03"
    assert nmea.hdt(274.07) == "$HEHDT,274.07,T*19\r\n"


def test_every_sentence_parses_with_its_checksum_and_values() -> None:
    rng = np.random.default_rng(1)
    for heading, rate in zip(rng.uniform(0, 360, 200), rng.uniform(-400, 400, 200), strict=True):
        for text, field, value in (
            (nmea.hdt(heading), "heading", heading),
            (nmea.ths(heading, "E"), "heading", heading),
            (nmea.rot(rate), "rate_of_turn", rate),
        ):
            assert text.endswith("\r\n")
            msg = pynmea2.parse(text.strip(), check=True)  # raises on a bad checksum
            assert msg.talker == "HE"
            # Two decimals: within half of 0.01 of the value sent.
            assert abs(float(getattr(msg, field)) - value) <= 0.005 + 1e-9


def test_a_heading_that_rounds_to_360_is_sent_as_zero() -> None:
    assert pynmea2.parse(nmea.hdt(359.996).strip()).heading == 0.0
    assert nmea.hdt(-0.5).startswith("$HEHDT,359.50,T")
    assert nmea.rot(-0.001).startswith("$HEROT,0.00,A")  # not "-0.00"
    assert nmea.rot(-12.345).startswith("$HEROT,-12.35,A") or nmea.rot(-12.345).startswith(
        "$HEROT,-12.34,A"
    )


def test_the_three_sentences_of_one_reading() -> None:
    text = nmea.gyro_sentences(np.radians(90.0), np.radians(1.0), "A")
    kinds = [pynmea2.parse(line, check=True).sentence_type for line in text.split("\r\n")[:-1]]
    assert kinds == ["HDT", "THS", "ROT"]
    assert pynmea2.parse(text.split("\r\n")[2]).rate_of_turn == "60.00"  # 1 deg/s


def test_a_ths_mode_outside_the_standard_is_refused() -> None:
    with pytest.raises(ValueError, match="mode must be one of A, E, M, S, V"):
        nmea.ths(10.0, "X")


@pytest.mark.parametrize(
    ("address", "rule"),
    [
        ("127.0.0.1:10110", "must be udp://HOST:PORT"),
        ("udp://127.0.0.1", "with a port from 1 to 65535"),
        ("udp://127.0.0.1:0", "with a port from 1 to 65535"),
        ("tcp://127.0.0.1:70000", "must have a port from 1 to 65535"),
        ("udp://127.0.0.1:10110/x", "nothing after the port"),
        ("file:", "must name a file"),
        ("udp://no-such-host.invalid:10110", "must name a host that resolves"),
    ],
)
def test_a_bad_address_names_the_option_the_rule_and_the_value(address: str, rule: str) -> None:
    with pytest.raises(InputError, match=rule) as err:
        nmea.open_target(address)
    assert str(err.value).startswith("--nmea ")
    assert repr(address) in str(err.value)


def test_udp_without_a_receiver_goes_on() -> None:
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    probe.bind(("127.0.0.1", 0))
    port = probe.getsockname()[1]
    probe.close()  # nobody listens there now: the kernel answers "port unreachable"
    target = nmea.open_target(f"udp://127.0.0.1:{port}")
    for _ in range(20):
        target.send(nmea.hdt(1.0))
    target.close()


def test_udp_datagrams_arrive_one_per_reading() -> None:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as rx:
        rx.bind(("127.0.0.1", 0))
        rx.settimeout(5.0)
        target = nmea.open_target(f"udp://127.0.0.1:{rx.getsockname()[1]}")
        target.send(nmea.gyro_sentences(0.5, 0.0, "A"))
        target.close()
        data = rx.recv(4096).decode("ascii")
    assert data == nmea.gyro_sentences(0.5, 0.0, "A")


def test_a_tcp_server_serves_clients_and_drops_those_that_go() -> None:
    probe = socket.socket()
    probe.bind(("127.0.0.1", 0))
    port = probe.getsockname()[1]
    probe.close()
    server = nmea.open_target(f"tcp://127.0.0.1:{port}")
    try:
        first = socket.create_connection(("127.0.0.1", port), timeout=5.0)
        server.send(nmea.hdt(1.0))
        assert first.recv(100) == nmea.hdt(1.0).encode()
        first.close()
        second = socket.create_connection(("127.0.0.1", port), timeout=5.0)
        for k in range(50):  # the gone client is dropped on a failed send; no error here
            server.send(nmea.hdt(float(k)))
        got = b""
        while got.count(b"\n") < 50:
            got += second.recv(65536)
        second.close()
        assert got.decode().splitlines()[-1] == nmea.hdt(49.0).strip()
    finally:
        server.close()


def test_a_tcp_address_in_use_is_refused_before_any_work() -> None:
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        with pytest.raises(InputError, match="must be an address this machine can serve on"):
            nmea.open_target(f"tcp://127.0.0.1:{busy.getsockname()[1]}")


def test_a_file_appears_whole_when_closed(tmp_path: Path) -> None:
    path = tmp_path / "gyro.nmea"
    target = nmea.open_target(f"file:{path}")
    target.send(nmea.hdt(1.0))
    assert not path.exists()  # written beside it until the stream ends
    target.close()
    assert path.read_bytes() == nmea.hdt(1.0).encode()


def test_a_full_disk_keeps_the_whole_readings(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    reading = nmea.gyro_sentences(1.0, 0.0, "A")
    fill_disk(monkeypatch, room=2 * len(reading) + 10)  # two readings and a part
    path = tmp_path / "gyro.nmea"
    target = nmea.open_target(f"file:{path}")
    target.send(reading)
    target.send(reading)
    with pytest.raises(OSError) as err:
        target.send(reading)
    assert err.value.errno == errno.ENOSPC
    target.close()
    assert path.read_bytes() == 2 * reading.encode()


def test_a_file_in_a_missing_directory_is_refused(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="--nmea must name a file in a directory that exists"):
        nmea.open_target(f"file:{tmp_path / 'no' / 'x.nmea'}")
