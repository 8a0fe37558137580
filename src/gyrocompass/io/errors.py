"""The one error type of scenario files: a single line naming the file and the key."""

from __future__ import annotations

import re

from gyrocompass.model import InputError

#: Control characters (C0, DEL, C1): printed raw, they act on the terminal.
CONTROL_CHARACTERS = re.compile(r"[\x00-\x1f\x7f-\x9f]")


def printable(text: str) -> str:
    """``text`` with its control characters (terminal escapes, newlines) written as
    Python escapes (``\\x1b``), so that printing it cannot act on the terminal."""
    return CONTROL_CHARACTERS.sub(lambda m: repr(m.group())[1:-1], text)


class ScenarioError(InputError):
    """A scenario file (or a command-line quantity) cannot be read.

    The message is one line of at most a few hundred characters (``detail`` is cut to
    :attr:`MAX_DETAIL`), ``"<source>: <key>: <what is wrong>"``, e.g.
    ``examples/x.toml: base.speed: expected a speed (length/time), got '100 kg'``;
    ``source`` and ``key`` are left out when unknown.

    Parameters
    ----------
    detail
        What is wrong, including the value received.
    key
        Dotted path of the offending key (``base.legs[1].rate``), or None.
    source
        The file (or other origin) that was read, or None.
    """

    #: Longest ``detail`` kept, characters: a quoted value is cut, never a screenful.
    MAX_DETAIL = 400

    def __init__(self, detail: str, *, key: str | None = None, source: str | None = None) -> None:
        one_line = " ".join(detail.split())  # one line, whatever the cause said
        if len(one_line) > self.MAX_DETAIL:
            one_line = one_line[: self.MAX_DETAIL - 3] + "..."
        self.detail = one_line
        self.key = key
        self.source = source
        # A key or a file name comes from the user as typed: shown, never acted on.
        shown = (None if x is None else printable(x) for x in (source, key))
        super().__init__(": ".join(p for p in (*shown, printable(self.detail)) if p))

    def with_source(self, source: str | None) -> ScenarioError:
        """The same error, attributed to ``source``."""
        return ScenarioError(self.detail, key=self.key, source=source)
