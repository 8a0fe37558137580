"""Scenario files (TOML, quantities with units read by pint) and export of results.

pint is used here and in the command line only: everything returned is in SI units and
radians.  The names are imported on first use, so that a command that reads no scenario
file (``gyrocompass paper``) does not load pint.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from gyrocompass._lazy import lazy_exports

if TYPE_CHECKING:
    from gyrocompass._files import atomic_write_bytes, atomic_write_text
    from gyrocompass.io.errors import ScenarioError
    from gyrocompass.io.export import (
        CSV_COLUMNS,
        STATE_ORDER,
        to_json,
        trajectory_summary,
        trajectory_table,
        write_csv,
        write_summary_json,
    )
    from gyrocompass.io.scenario import load_scenario, parse_scenario
    from gyrocompass.io.scenario_writer import scenario_to_dict, scenario_to_toml
    from gyrocompass.io.units import KINDS, Kind, QuantityKind, format_quantity, parse_quantity

_LAZY = {
    "atomic_write_bytes": "gyrocompass._files",
    "atomic_write_text": "gyrocompass._files",
    "ScenarioError": "gyrocompass.io.errors",
    **dict.fromkeys(
        (
            "CSV_COLUMNS",
            "STATE_ORDER",
            "to_json",
            "trajectory_summary",
            "trajectory_table",
            "write_csv",
            "write_summary_json",
        ),
        "gyrocompass.io.export",
    ),
    **dict.fromkeys(("load_scenario", "parse_scenario"), "gyrocompass.io.scenario"),
    **dict.fromkeys(("scenario_to_dict", "scenario_to_toml"), "gyrocompass.io.scenario_writer"),
    **dict.fromkeys(
        ("KINDS", "Kind", "QuantityKind", "format_quantity", "parse_quantity"),
        "gyrocompass.io.units",
    ),
}


__getattr__, __dir__ = lazy_exports(__name__, _LAZY)


__all__ = [
    "CSV_COLUMNS",
    "KINDS",
    "STATE_ORDER",
    "Kind",
    "QuantityKind",
    "ScenarioError",
    "atomic_write_bytes",
    "atomic_write_text",
    "format_quantity",
    "load_scenario",
    "parse_quantity",
    "parse_scenario",
    "scenario_to_dict",
    "scenario_to_toml",
    "to_json",
    "trajectory_summary",
    "trajectory_table",
    "write_csv",
    "write_summary_json",
]
