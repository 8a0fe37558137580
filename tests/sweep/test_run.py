"""Running sweeps in this process: the rows, the Parquet dataset, resuming, failures."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest

from gyrocompass import InputError, equilibrium, modes, simulate
from gyrocompass.io import load_scenario
from gyrocompass.sweep import (
    OUTPUTS,
    Column,
    Output,
    load_sweep,
    parse_sweep,
    read_sweep,
    register_output,
    select,
    sweep,
)
from paper_variants import scenario as paper_variant
from sweep_files import PAPER


def test_rows_hold_the_outputs_of_the_scenario_each_point_describes(
    grid_file: Path, tmp_path: Path
) -> None:
    run = sweep(grid_file, tmp_path / "out", serial=True)
    assert (run.status, run.total, run.computed, run.resumed, run.failed) == (
        "completed",
        12,
        12,
        0,
        0,
    )
    table = read_sweep(tmp_path / "out")
    assert table.complete and list(table.frame["index"]) == list(range(12))
    # Point 6 = 40 deg, 180 deg; the scenario rebuilt from model objects, not the sweep.
    row = table.frame.iloc[6]
    sc = paper_variant(latitude=40.0, course=180.0, acceleration=(1.0, 1.0, 0.0))
    eq, mo = equilibrium(sc), modes(sc)
    # The loader's deg -> rad and math.radians may differ in the last bit; the outputs
    # are smooth in the inputs, so they agree to a few ulps.
    assert row["equilibrium.alpha"] == pytest.approx(eq.alpha, rel=1e-12)
    assert row["equilibrium.beta"] == pytest.approx(eq.beta, rel=1e-12)
    assert row["modes.nutation_frequency"] == pytest.approx(mo.nutation_frequency, rel=1e-12)
    assert row["modes.stable"] == mo.stable
    assert row["base.latitude"] == pytest.approx(math.radians(40.0), rel=1e-15)
    assert pd.isna(row["error"]) and pd.isna(row["warnings"])


def test_the_dataset_opens_in_pandas_pyarrow_and_xarray_with_units(
    grid_file: Path, tmp_path: Path
) -> None:
    out = tmp_path / "out"
    sweep(grid_file, out, serial=True)
    table = read_sweep(out)
    plain = pd.read_parquet(out).sort_values("index").reset_index(drop=True)
    pd.testing.assert_frame_equal(plain, table.frame)
    schema = pq.read_schema(next(out.glob("part-*.parquet")))
    unit = {f.name: (f.metadata or {}).get(b"unit", b"").decode() for f in schema}
    assert unit["base.latitude"] == "rad" and unit["modes.nutation_frequency"] == "Hz"
    assert table.units == {k: v for k, v in unit.items() if k in table.units}
    ds = table.to_xarray()
    assert ds["equilibrium.alpha"].dims == ("base.latitude", "base.course")
    assert ds["equilibrium.alpha"].attrs["units"] == "rad"
    assert float(ds["equilibrium.alpha"][1, 2]) == table.frame["equilibrium.alpha"][6]


def test_an_interrupted_sweep_resumes_where_it_stopped(grid_file: Path, tmp_path: Path) -> None:
    whole = tmp_path / "whole"
    sweep(grid_file, whole, serial=True)
    out = tmp_path / "out"
    seen: list[int] = []

    def stop_after_two_chunks(done: int, total: int) -> None:
        seen.append(done)
        if len(seen) == 2:
            raise KeyboardInterrupt

    first = sweep(grid_file, out, serial=True, on_chunk=stop_after_two_chunks)
    assert (first.status, first.computed) == ("interrupted", 4)
    assert "run the same sweep again to resume" in first.message
    assert len(read_sweep(out).frame) == 4
    second = sweep(grid_file, out, serial=True)
    assert (second.status, second.resumed, second.computed) == ("completed", 4, 8)
    pd.testing.assert_frame_equal(read_sweep(out).frame, read_sweep(whole).frame)
    # A finished sweep run again computes nothing.
    third = sweep(grid_file, out, serial=True)
    assert (third.resumed, third.computed) == (12, 0)


def test_a_directory_holding_another_sweep_is_refused(grid_file: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    sweep(grid_file, out, serial=True)
    grid_file.write_text(grid_file.read_text().replace("num = 3", "num = 4"))
    with pytest.raises(InputError, match="holds the results of a different sweep"):
        sweep(grid_file, out, serial=True)
    (tmp_path / "other").mkdir()
    (tmp_path / "other" / "notes.txt").write_text("x")
    with pytest.raises(InputError, match="is not a sweep's results directory"):
        sweep(grid_file, tmp_path / "other", serial=True)
    # A file in the directory's place (it was a NotADirectoryError traceback).
    with pytest.raises(InputError, match="is a file; the results need a directory"):
        sweep(grid_file, tmp_path / "other" / "notes.txt", serial=True)


def test_a_failed_scenario_is_a_row_with_its_error(tmp_path: Path) -> None:
    # Draws of beta0 beyond the loader's 80 deg limit: those scenarios are invalid, the
    # others are computed.  The mean is checked before the sweep; the draws are not.
    text = f"""
scenario = {PAPER!r}
outputs = ["equilibrium.beta"]
samples = 12
seed = 3
[random]
"initial.beta" = {{ distribution = "normal", mean = "0 deg", std = "70 deg" }}
"""
    run = sweep(parse_sweep(text), tmp_path / "out", serial=True)
    frame = read_sweep(tmp_path / "out").frame
    bad = np.abs(np.degrees(frame["initial.beta"])) >= 80.0
    assert run.status == "completed" and 0 < bad.sum() < len(frame)
    assert run.failed == bad.sum()
    assert (
        frame.loc[bad, "error"]
        .str.startswith("scenario: initial.beta: must satisfy |beta| < 80 deg")
        .all()
    )
    assert frame.loc[bad, "equilibrium.beta"].isna().all()
    assert (
        frame.loc[~bad, "error"].isna().all() and frame.loc[~bad, "equilibrium.beta"].notna().all()
    )


def test_simulate_output_is_the_run_of_the_point(tmp_path: Path) -> None:
    text = f"""
scenario = {PAPER!r}
outputs = ["simulate"]
[grid]
"simulation.duration" = ["0.02 s"]
"initial.alpha_rate" = ["0.01 rad/s", "0.02 rad/s"]
"""
    # One by one (no batch), each row is the scalar run of its scenario, bit for bit
    # (the batch form is compared with it in test_batch_sweep.py).
    sweep(parse_sweep(text), tmp_path / "out", serial=True, batch=False)
    row = read_sweep(tmp_path / "out").frame.iloc[1]
    base = load_scenario(PAPER)
    sc = replace(
        base,
        initial=replace(base.initial, alpha_rate=0.02),
        simulation=replace(base.simulation, duration=0.02),
    )
    tr = simulate(sc)
    assert row["simulate.max_abs_alpha"] == float(np.max(np.abs(tr.alpha)))
    assert row["simulate.max_abs_beta"] == float(np.max(np.abs(tr.beta)))
    assert (row["simulate.alpha"], row["simulate.beta_rate"]) == (
        tr.final_state[0],
        tr.final_state[3],
    )
    assert row["simulate.steps"] == tr.steps


def test_a_new_output_is_one_registration(tmp_path: Path, grid_file: Path) -> None:
    def momentum(sc):  # type: ignore[no-untyped-def]
        return {"h": sc.instrument.angular_momentum}

    register_output(
        Output("momentum", "kinetic moment", (Column("h", "kg*m**2/s", "H = J0 n"),), momentum)
    )
    try:
        assert select(["momentum"]).names() == ["momentum.h"]
        text = grid_file.read_text().replace('outputs = ["', 'outputs = ["momentum", "')
        (tmp_path / "m.toml").write_text(text)
        sweep(load_sweep(tmp_path / "m.toml"), tmp_path / "out", serial=True)
        table = read_sweep(tmp_path / "out")
        assert table.units["momentum.h"] == "kg*m**2/s"
        assert (table.frame["momentum.h"] > 0).all()
    finally:
        del OUTPUTS["momentum"]


def test_the_swept_value_reaches_the_physics(tmp_path: Path) -> None:
    # The nutation frequency is H/(2 pi J_e) less terms of the order of the Earth rate
    # (modes.py: omega_n = H/J_e - 2P, P ~ 1e-4 rad/s against ~3.6e3 rad/s), and H is
    # proportional to the spin: doubling the spin doubles it to ~1e-7.
    text = f"""
scenario = {PAPER!r}
outputs = ["modes.nutation_frequency"]
[grid]
"rotor.spin" = ["10000 rpm", "20000 rpm", "40000 rpm"]
"""
    sweep(parse_sweep(text), tmp_path / "out", serial=True)
    f = read_sweep(tmp_path / "out").frame["modes.nutation_frequency"].to_numpy()
    assert f[1] / f[0] == pytest.approx(2.0, rel=1e-6)
    assert f[2] / f[0] == pytest.approx(4.0, rel=1e-6)
    inst = load_scenario(PAPER).instrument
    h_over_je = inst.angular_momentum / inst.equatorial_inertia
    assert f[1] == pytest.approx(h_over_je / (2 * math.pi), rel=1e-6)
