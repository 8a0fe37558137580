"""The NMEA 0183 sentences that pynmea2, the independent parser the tests read the
stream with, does not know: THS (true heading and mode, IEC 61162-1)."""

import pynmea2


class THS(pynmea2.TalkerSentence):  # type: ignore[misc]
    """THS: true heading, degrees, and the mode indicator (A, E, M, S, V)."""

    fields = (("True heading", "heading", float), ("Mode indicator", "mode"))
