"""NMEA 0183 sentences of a gyrocompass, and where they are sent.

The sentences (talker ``HE``, a north-seeking gyro), as IEC 61162-1 defines them:

* ``$HEHDT,x.xx,T*hh`` -- true heading, degrees;
* ``$HETHS,x.xx,m*hh`` -- true heading with its mode indicator ``m``: ``A`` autonomous,
  ``E`` estimated (dead reckoning), ``M`` manual input, ``S`` simulator, ``V`` not valid;
* ``$HEROT,x.xx,A*hh`` -- rate of turn, degrees per minute, negative when the bow turns to
  port, ``A`` valid.

``hh`` is the checksum: the exclusive or of every character between ``$`` and ``*``, two
upper-case hexadecimal digits.  Each sentence ends with CR LF.
"""

from __future__ import annotations

import errno
import math
import os
import socket
from dataclasses import dataclass
from pathlib import Path
from typing import Literal, Protocol
from urllib.parse import urlsplit

from gyrocompass._files import AtomicFile
from gyrocompass.model import InputError

TALKER = "HE"
#: The THS mode indicators.
THS_MODES = {
    "autonomous": "A",
    "estimated": "E",
    "manual": "M",
    "simulator": "S",
    "invalid": "V",
}
#: Digits after the point: 0.01 deg of heading, 0.01 deg/min of rate of turn.
HEADING_DECIMALS = 2
RATE_DECIMALS = 2


def checksum(body: str) -> str:
    """The NMEA checksum of ``body`` (the characters between ``$`` and ``*``)."""
    value = 0
    for byte in body.encode("ascii"):
        value ^= byte
    return f"{value:02X}"


def sentence(body: str) -> str:
    """``$body*hh`` with its checksum and CR LF."""
    return f"${body}*{checksum(body)}\r\n"


def _heading(degrees: float) -> str:
    """A heading in [0, 360) to :data:`HEADING_DECIMALS` (359.996 is 0.00, not 360.00)."""
    text = f"{degrees % 360.0:.{HEADING_DECIMALS}f}"
    return f"{0.0:.{HEADING_DECIMALS}f}" if float(text) >= 360.0 else text


def hdt(heading_deg: float) -> str:
    """``$HEHDT``: true heading, degrees."""
    return sentence(f"{TALKER}HDT,{_heading(heading_deg)},T")


def ths(heading_deg: float, mode: str) -> str:
    """``$HETHS``: true heading, degrees, with its mode indicator (a letter of
    :data:`THS_MODES`)."""
    if mode not in THS_MODES.values():
        raise ValueError(f"mode must be one of {', '.join(THS_MODES.values())}; got {mode!r}")
    return sentence(f"{TALKER}THS,{_heading(heading_deg)},{mode}")


def rot(rate_deg_per_min: float) -> str:
    """``$HEROT``: rate of turn, degrees per minute (negative: bow to port), valid."""
    value = f"{rate_deg_per_min:.{RATE_DECIMALS}f}"
    if float(value) == 0.0:
        value = f"{0.0:.{RATE_DECIMALS}f}"  # no "-0.00"
    return sentence(f"{TALKER}ROT,{value},A")


def gyro_sentences(heading_rad: float, rate_rad_s: float, mode: str) -> str:
    """The three sentences of one reading: HDT, THS and ROT."""
    heading = math.degrees(heading_rad)
    return hdt(heading) + ths(heading, mode) + rot(math.degrees(rate_rad_s) * 60.0)


class Target(Protocol):
    """Where the sentences go."""

    #: The address as the user gave it.
    address: str

    def send(self, text: str) -> None:
        """Send one reading's sentences."""

    def close(self) -> None:
        """Release the socket or file (a file is put in place)."""


def _refuse(address: str, rule: str) -> InputError:
    return InputError(f"--nmea {rule}; got {address!r}")


@dataclass(frozen=True)
class Address:
    """A parsed ``--nmea`` address: ``udp://HOST:PORT``, ``tcp://HOST:PORT`` or
    ``file:PATH``."""

    scheme: Literal["udp", "tcp", "file"]
    host: str = ""
    port: int = 0
    path: str = ""


def parse_address(address: str) -> Address:
    """Parse ``address``; a malformed one raises :class:`InputError` naming ``--nmea``."""
    if address.startswith("file:"):
        path = address[len("file:") :]
        if path.startswith("//"):
            path = path[2:]
        if not path.strip():
            raise _refuse(address, "file: must name a file (file:PATH)")
        return Address("file", path=path)
    parts = urlsplit(address)
    if parts.scheme not in ("udp", "tcp"):
        raise _refuse(address, "must be udp://HOST:PORT, tcp://HOST:PORT or file:PATH")
    try:
        port = parts.port
    except ValueError:
        raise _refuse(address, "must have a port from 1 to 65535") from None
    if not parts.hostname or port is None or not 0 < port < 65536:
        raise _refuse(address, f"must be {parts.scheme}://HOST:PORT with a port from 1 to 65535")
    if parts.path not in ("", "/") or parts.query or parts.fragment:
        raise _refuse(address, f"must be {parts.scheme}://HOST:PORT with nothing after the port")
    return Address(parts.scheme, host=parts.hostname, port=port)  # type: ignore[arg-type]


def _resolve(address: str, host: str, port: int, kind: socket.SocketKind) -> tuple:
    try:
        family, _, _, _, where = socket.getaddrinfo(host, port, type=kind)[0]
    except (OSError, UnicodeError) as exc:
        detail = getattr(exc, "strerror", None) or str(exc)
        raise _refuse(address, f"must name a host that resolves ({detail})") from None
    return family, where


class UdpTarget:
    """Datagrams to ``HOST:PORT``, one per reading.  No receiver, or one that goes away,
    does not stop the stream (a datagram is sent whether or not anyone listens)."""

    def __init__(self, address: str, host: str, port: int) -> None:
        self.address = address
        family, self.where = _resolve(address, host, port, socket.SOCK_DGRAM)
        self.sock = socket.socket(family, socket.SOCK_DGRAM)
        if host in ("255.255.255.255",) or host.endswith(".255"):
            self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_BROADCAST, 1)
        # A route to the host is looked up now (connecting a datagram socket sends
        # nothing): an unreachable network is one line before any work.
        with socket.socket(family, socket.SOCK_DGRAM) as probe:
            try:
                probe.connect(self.where)
            except OSError as exc:
                self.sock.close()
                raise _refuse(address, f"must be reachable ({exc.strerror})") from None

    def send(self, text: str) -> None:
        try:
            self.sock.sendto(text.encode("ascii"), self.where)
        except OSError as exc:
            # A receiver that went away (ICMP port unreachable) or a full buffer: the
            # stream goes on, as a gyrocompass's output does with nobody listening.
            if exc.errno not in (errno.ECONNREFUSED, errno.ENOBUFS, errno.EAGAIN):
                raise

    def close(self) -> None:
        self.sock.close()


class TcpServer:
    """A server on ``HOST:PORT``: every connected client gets every reading; a client
    that goes away, or cannot keep up, is dropped and the stream goes on."""

    #: Seconds a client may keep a send waiting before it is dropped.
    SEND_TIMEOUT = 0.5

    def __init__(self, address: str, host: str, port: int) -> None:
        self.address = address
        family, where = _resolve(address, host, port, socket.SOCK_STREAM)
        self.server = socket.socket(family, socket.SOCK_STREAM)
        self.server.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            self.server.bind(where)
            self.server.listen()
        except OSError as exc:
            self.server.close()
            rule = f"must be an address this machine can serve on ({exc.strerror})"
            raise _refuse(address, rule) from None
        self.server.setblocking(False)
        self.clients: list[socket.socket] = []

    def _accept(self) -> None:
        while True:
            try:
                client, _ = self.server.accept()
            except (BlockingIOError, InterruptedError):
                return
            client.settimeout(self.SEND_TIMEOUT)
            self.clients.append(client)

    def send(self, text: str) -> None:
        self._accept()
        data = text.encode("ascii")
        for client in list(self.clients):
            try:
                client.sendall(data)
            except OSError:
                self.clients.remove(client)
                client.close()

    def close(self) -> None:
        for client in self.clients:
            client.close()
        self.server.close()


class FileTarget:
    """A file of sentences, written beside ``PATH`` and put in place when the stream
    ends (stopped or not), so that a reader never sees half of one.  Each reading is
    written to disk as it is sent; a disk that fills keeps the readings written whole
    before it (:attr:`error` says why the rest is missing)."""

    def __init__(self, address: str, path: str) -> None:
        self.address = address
        target = Path(path)
        if target.is_dir() or not target.parent.is_dir():
            raise _refuse(address, "must name a file in a directory that exists")
        try:
            self.file = AtomicFile(target, "wb")
        except OSError as exc:
            rule = f"must name a file that can be written ({exc.strerror})"
            raise _refuse(address, rule) from None
        self.written = 0  # bytes of whole readings on disk

    def send(self, text: str) -> None:
        data = text.encode("ascii")
        # "wb": a BufferedWriter; its raw file is written unbuffered, so that nothing is
        # left in a buffer to fail again at the commit.
        raw = self.file.file.raw  # type: ignore[attr-defined]
        fd = raw.fileno()
        try:
            view = memoryview(data)
            while view:
                n = raw.write(view)
                if not n:  # a file that takes nothing more is full
                    raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
                view = view[n:]
        except OSError:
            # Keep the whole readings: cut what part of this one reached the disk.
            os.ftruncate(fd, self.written)
            os.lseek(fd, self.written, os.SEEK_SET)
            raise
        self.written += len(data)

    def close(self) -> None:
        self.file.commit()


def open_target(address: str) -> UdpTarget | TcpServer | FileTarget:
    """Open the ``--nmea`` target: resolve, bind or create it before any work, so that
    an address that cannot be used is one line before the simulation starts."""
    parsed = parse_address(address)
    if parsed.scheme == "udp":
        return UdpTarget(address, parsed.host, parsed.port)
    if parsed.scheme == "tcp":
        return TcpServer(address, parsed.host, parsed.port)
    return FileTarget(address, os.fspath(parsed.path))
