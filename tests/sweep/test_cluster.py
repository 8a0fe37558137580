"""A Dask cluster as a user meets it: a malformed address, a scheduler without workers,
workers that lack gyrocompass or run other code, a scheduler that dies, the local
cluster's listening addresses.  Every scheduler and worker is a real process on
127.0.0.1, killed at the end of its test; every wait has a deadline."""

from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import distributed
import psutil
import pytest

import gyrocompass
from gyrocompass import InputError
from gyrocompass.cli.main import main
from gyrocompass.sweep import (
    ClusterError,
    Column,
    Output,
    Selection,
    Sweep,
    parse_sweep,
    read_sweep,
    sweep,
)
from gyrocompass.sweep.evaluate import evaluate_checked
from gyrocompass.sweep.identity import WorkerMismatchError, identity
from sweep_files import GRID

DASK = Path(sys.executable).with_name("dask")
QUIET = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
#: Seconds a process may take to start or join on a busy machine before the test fails
#: (a bound on a hang, not a measure of speed).
START = 90.0
#: A Dask program ("worker" or "scheduler") started in a process that cannot import
#: gyrocompass.
WITHOUT_GYROCOMPASS = (
    "import sys; sys.modules['gyrocompass'] = None; "
    "from distributed.cli.dask_{0} import main; main()"
)


def environment(python_path: list[str] | None = None) -> dict[str, str]:
    """This process's environment, with its module path by default: the process started
    imports this gyrocompass and the test modules (whose outputs a chunk may name)."""
    return {**os.environ, "PYTHONPATH": os.pathsep.join(python_path or sys.path)}


@contextlib.contextmanager
def processes() -> Iterator[list[subprocess.Popen[bytes]]]:
    """Processes the test starts, all killed and reaped at its end."""
    started: list[subprocess.Popen[bytes]] = []
    try:
        yield started
    finally:
        for process in started:
            process.kill()
        for process in started:
            process.wait(timeout=60)


def start_scheduler(
    started: list[subprocess.Popen[bytes]], folder: Path, program: list[str] | None = None
) -> str:
    info = folder / "scheduler.json"
    command = [*(program or [str(DASK), "scheduler"]), "--host", "127.0.0.1", "--port", "0"]
    command += ["--no-dashboard", "--scheduler-file", str(info)]
    started.append(subprocess.Popen(command, env=environment(), **QUIET))
    deadline = time.monotonic() + START
    while time.monotonic() < deadline:
        with contextlib.suppress(OSError, ValueError, KeyError):  # not written yet
            return str(json.loads(info.read_text())["address"])
        time.sleep(0.1)
    pytest.fail(f"the scheduler did not start within {START} s")


def start_worker(
    started: list[subprocess.Popen[bytes]],
    address: str,
    name: str,
    *,
    python_path: list[str] | None = None,
    program: list[str] | None = None,
) -> None:
    """A worker process of one thread (see :func:`environment`)."""
    args = [address, "--name", name, "--nthreads", "1", "--no-dashboard", "--no-nanny"]
    command = [*(program or [str(DASK), "worker"]), *args]
    started.append(subprocess.Popen(command, env=environment(python_path), **QUIET))


def addresses_by_name(address: str, names: set[str]) -> dict[str, str]:
    """Wait until the workers ``names`` have joined; their addresses by name."""
    with distributed.Client(address, timeout=f"{START}s") as client:
        client.wait_for_workers(len(names), timeout=START)
        workers = client.scheduler_info(n_workers=-1)["workers"]
    return {str(w["name"]): a for a, w in workers.items() if str(w["name"]) in names}


def run_cli(*args: str) -> subprocess.CompletedProcess[str]:
    """``gyrocompass sweep ...`` in a process of its own, as a user runs it; at most
    ``START`` s."""
    command = [sys.executable, "-m", "gyrocompass.cli.main", "sweep", *args, "--no-progress"]
    return subprocess.run(command, capture_output=True, text=True, timeout=START + 60)


def interrupted_after(chunks: int, spec_text: str, out: Path) -> None:
    """A serial run of ``spec_text`` stopped after ``chunks`` chunks, as Ctrl-C does."""

    def stop(done: int, total: int) -> None:
        if done >= 2 * chunks:  # GRID's chunks hold 2 points
            raise KeyboardInterrupt

    assert sweep(parse_sweep(spec_text), out, serial=True, on_chunk=stop).status == "interrupted"


@pytest.mark.parametrize(
    "address",
    ["127.0.0.1:notaport", "notaurl", "tcp://127.0.0.1:99999", "foo://h:1", "TCP://h:1", ""],
)
def test_a_malformed_scheduler_address_is_one_line_naming_the_option_before_any_work(
    address: str, grid_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out"
    assert main(["sweep", str(grid_file), "--scheduler", address, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1
    assert err.startswith("gyrocompass sweep: error: --scheduler must be a Dask scheduler's")
    assert f"got {address!r}" in err
    assert not out.exists()
    with pytest.raises(InputError, match=r"^scheduler must be a Dask scheduler's address"):
        sweep(grid_file, out, scheduler=address)
    assert not out.exists()


def test_a_scheduler_address_dask_cannot_use_here_is_one_line(
    grid_file: Path, tmp_path: Path
) -> None:
    # TLS without certificates configured: Dask refuses before it connects.
    with pytest.raises(
        InputError,
        match=r"^scheduler: cannot connect to 'tls://127.0.0.1:1' \(TypeError: TLS expects",
    ):
        sweep(grid_file, tmp_path / "out", scheduler="tls://127.0.0.1:1")


@pytest.mark.parametrize("typed", ["0 s", "-5 s", "3 kg"])
def test_a_bad_worker_timeout_is_refused_naming_the_option(
    typed: str, grid_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["sweep", str(grid_file), "--worker-timeout", typed, "--out", "x"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--worker-timeout" in err and repr(typed) in err
    assert main(["sweep", str(grid_file), "--serial", "--worker-timeout", "5 s"]) == 2
    assert "cannot go with --serial" in capsys.readouterr().err
    with pytest.raises(InputError, match=r"^worker_timeout must be a positive, finite"):
        sweep(grid_file, tmp_path / "out", worker_timeout=0.0)


@pytest.mark.slow  # a scheduler process starts (a few seconds), then 2 s of waiting
def test_a_scheduler_without_workers_gives_up_after_the_worker_timeout(
    tmp_path: Path, grid_file: Path
) -> None:
    out = tmp_path / "out"
    interrupted_after(2, GRID, out)
    parts = {p.name: p.read_bytes() for p in out.glob("part-*.parquet")}
    assert len(parts) == 2
    with processes() as started:
        address = start_scheduler(started, tmp_path)
        began = time.monotonic()
        options = ["--scheduler", address, "--out", str(out), "--worker-timeout", "2 s"]
        done = run_cli(str(grid_file), *options)
        waited = time.monotonic() - began
    assert done.returncode == 1, done.stderr
    assert done.stderr == (
        f"gyrocompass sweep: no worker joined the scheduler at {address} within 2 s (start "
        f"workers with 'dask worker {address}', or wait longer: worker_timeout / "
        f"--worker-timeout); 4 of 12 scenarios are in {out}: run the same sweep again to "
        "resume\n"
    )
    assert waited >= 2.0  # it did wait the 2 s it was given
    # The chunks written before are kept as they were.
    assert {p.name: p.read_bytes() for p in out.glob("part-*.parquet")} == parts


@pytest.mark.slow  # a scheduler and a worker process start
def test_a_worker_that_cannot_import_gyrocompass_is_named_at_once(
    tmp_path: Path, grid_file: Path
) -> None:
    with processes() as started:
        address = start_scheduler(started, tmp_path)
        bare_worker = [sys.executable, "-c", WITHOUT_GYROCOMPASS.format("worker")]
        start_worker(started, address, "bare", program=bare_worker)
        bare = addresses_by_name(address, {"bare"})["bare"]
        # The timeout is the default minute: the refusal does not wait for it.
        done = run_cli(str(grid_file), "--scheduler", address, "--out", str(tmp_path / "out"))
    assert done.returncode == 1, done.stderr
    assert done.stderr.count("\n") == 1
    assert f"1 of the 1 workers of {address} differ from this process" in done.stderr
    assert f"{bare} cannot run gyrocompass (ModuleNotFoundError" in done.stderr
    assert "0 of 12 scenarios are in" in done.stderr
    assert not list((tmp_path / "out").glob("part-*"))


@pytest.mark.slow  # a scheduler process starts
def test_a_scheduler_that_cannot_import_gyrocompass_is_named_at_once(
    tmp_path: Path, grid_file: Path
) -> None:
    # The scheduler unpickles every task: without gyrocompass it would fail every chunk.
    with processes() as started:
        bare = [sys.executable, "-c", WITHOUT_GYROCOMPASS.format("scheduler")]
        address = start_scheduler(started, tmp_path, program=bare)
        done = run_cli(str(grid_file), "--scheduler", address, "--out", str(tmp_path / "out"))
    assert done.returncode == 1, done.stderr
    assert done.stderr.startswith(
        f"gyrocompass sweep: the scheduler at {address} cannot run gyrocompass (ModuleNotFoundError"
    )
    assert done.stderr.count("\n") == 1 and "0 of 12 scenarios are in" in done.stderr


def other_constants(folder: Path) -> Path:
    """A copy of this gyrocompass whose paper Earth turns 1 % faster (a constant changed,
    the version the same)."""
    package = Path(gyrocompass.__file__).parent
    copy = folder / "other" / "gyrocompass"
    shutil.copytree(package, copy, ignore=shutil.ignore_patterns("__pycache__"))
    earth = copy / "model" / "earth.py"
    text = earth.read_text(encoding="utf-8")
    assert text.count("rate=7.3e-5,") == 1
    earth.write_text(text.replace("rate=7.3e-5,", "rate=7.373e-5,"), encoding="utf-8")
    return copy.parent


def other_version(folder: Path) -> Path:
    """A folder that makes the same code report gyrocompass 9.9.9 when it comes first on
    the module path (importlib.metadata reads the first distribution it finds)."""
    info = folder / "newer" / "gyrocompass-9.9.9.dist-info"
    info.mkdir(parents=True)
    metadata = "Metadata-Version: 2.1\nName: gyrocompass\nVersion: 9.9.9\n"
    (info / "METADATA").write_text(metadata, encoding="utf-8")
    return info.parent


@pytest.mark.slow  # a scheduler and three worker processes start
def test_workers_with_other_constants_or_another_version_are_refused_naming_them(
    tmp_path: Path, grid_file: Path
) -> None:
    other, newer = other_constants(tmp_path), other_version(tmp_path)
    with processes() as started:
        address = start_scheduler(started, tmp_path)
        start_worker(started, address, "same")
        start_worker(started, address, "other", python_path=[str(other), *sys.path])
        start_worker(started, address, "newer", python_path=[str(newer), *sys.path])
        workers = addresses_by_name(address, {"same", "other", "newer"})
        done = run_cli(str(grid_file), "--scheduler", address, "--out", str(tmp_path / "out"))
    assert done.returncode == 1, done.stderr
    assert done.stderr.count("\n") == 1
    assert f"2 of the 3 workers of {address} differ from this process" in done.stderr
    mine = identity()
    # The copy with another constant: the same version, another model digest.
    found = re.search(rf"{workers['other']} runs gyrocompass (\S+) \(model (\w+);", done.stderr)
    assert found is not None and found[1] == mine.version and found[2] != mine.model[:12]
    # The same code reporting another version: the same digest.
    newer_runs = f"{workers['newer']} runs gyrocompass 9.9.9 (model {mine.model[:12]};"
    assert newer_runs in done.stderr
    assert workers["same"] not in done.stderr
    assert not list((tmp_path / "out").glob("part-*"))


def test_a_worker_that_joined_later_with_other_code_refuses_the_chunk() -> None:
    # Every chunk carries the identity of the process that started the sweep.
    spec = parse_sweep(GRID)
    assert evaluate_checked(spec, 0, 1, identity())["index"] == [0, 1]
    other = replace(identity(), model="0" * 64)
    with pytest.raises(WorkerMismatchError, match=r"^the worker this process runs gyrocompass"):
        evaluate_checked(spec, 0, 1, other)


def test_a_directory_begun_by_another_version_is_not_resumed(tmp_path: Path) -> None:
    out = tmp_path / "out"
    interrupted_after(1, GRID, out)
    manifest = out / "_sweep.json"
    meta = json.loads(manifest.read_text(encoding="utf-8"))
    assert (meta["gyrocompass"], meta["model"]) == (identity().version, identity().model)
    meta["gyrocompass"] = "0.0.1"
    manifest.write_text(json.dumps(meta), encoding="utf-8")
    with pytest.raises(InputError, match=r"was begun by gyrocompass 0\.0\.1 \(model "):
        sweep(parse_sweep(GRID), out, serial=True)
    assert len(list(out.glob("part-*.parquet"))) == 1


def _sleepy(scenario: gyrocompass.Scenario) -> dict[str, float]:
    """Half a second per point in a Dask worker (so that chunks are still in flight when
    the scheduler is killed); at once elsewhere."""
    try:
        distributed.get_worker()
    except ValueError:  # not in a worker
        pass
    else:
        time.sleep(0.5)
    return {"point": float(scenario.name.rsplit("[", 1)[1].rstrip("]"))}


def _sleepy_sweep() -> Sweep:
    """The 12-point grid, one point a chunk, each point half a second in a worker."""
    sleepy = Output("sleepy", "test", (Column("point", "", "the point"),), _sleepy)
    return replace(parse_sweep(GRID), outputs=Selection(((sleepy, ("point",)),)), chunk=1)


@pytest.mark.slow  # a scheduler and a worker process start
def test_a_scheduler_that_dies_is_one_line_without_dask_tracebacks(
    tmp_path: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    spec = _sleepy_sweep()
    out = tmp_path / "out"
    with processes() as started:
        address = start_scheduler(started, tmp_path)
        start_worker(started, address, "w")
        addresses_by_name(address, {"w"})
        capfd.readouterr()

        def kill_the_scheduler(done: int, total: int) -> None:
            started[0].kill()

        with pytest.raises(ClusterError) as raised:
            sweep(spec, out, scheduler=address, on_chunk=kill_the_scheduler, worker_timeout=5)
    # Each of the 12 chunks takes 0.5 s on the one worker: the scheduler is killed once
    # the first is written, with most of the others still to come.
    written = list(read_sweep(out).frame["sleepy.point"])
    assert 1 <= len(written) < 12 and set(written) <= {float(i) for i in range(12)}
    assert str(raised.value) == (
        f"lost the connection to the scheduler at {address}; {len(written)} of 12 scenarios "
        f"are in {out}: run the same sweep again to resume"
    )
    assert capfd.readouterr().err == ""


@pytest.mark.slow  # a scheduler and a worker process start, then 2 s of waiting
def test_a_sweep_whose_every_worker_left_gives_up_after_the_worker_timeout(
    tmp_path: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    spec = _sleepy_sweep()
    out = tmp_path / "out"
    with processes() as started:
        address = start_scheduler(started, tmp_path)
        start_worker(started, address, "w")
        addresses_by_name(address, {"w"})
        capfd.readouterr()

        def kill_the_worker(done: int, total: int) -> None:
            started[1].kill()

        began = time.monotonic()
        with pytest.raises(ClusterError) as raised:
            sweep(spec, out, scheduler=address, on_chunk=kill_the_worker, worker_timeout=2)
        waited = time.monotonic() - began
    written = list(read_sweep(out).frame["sleepy.point"])
    assert 1 <= len(written) < 12 and set(written) <= {float(i) for i in range(12)}
    assert str(raised.value) == (
        f"every worker left the scheduler at {address} and none joined within 2 s; "
        f"{len(written)} of 12 scenarios are in {out}: run the same sweep again to resume"
    )
    assert waited >= 2.0  # the 2 s given to a worker to come back
    assert capfd.readouterr().err == ""


def _listening(process: psutil.Process) -> set[tuple[int, str, int]]:
    """(pid, address, port) of the sockets ``process`` and its children listen on."""
    found = set()
    for p in [process, *process.children(recursive=True)]:
        with contextlib.suppress(psutil.NoSuchProcess):
            for c in p.net_connections(kind="inet"):
                if c.status == psutil.CONN_LISTEN:
                    found.add((p.pid, c.laddr.ip, c.laddr.port))
    return found


def test_a_local_sweep_listens_on_no_port(tmp_path: Path) -> None:
    """Without a scheduler the workers are processes of this machine, fed through pipes:
    nothing listens on a port while they compute."""
    this = psutil.Process()
    before = _listening(this)
    during: set[tuple[int, str, int]] = set()

    def look(done: int, total: int) -> None:
        during.update(_listening(this) - before)

    run = sweep(parse_sweep(GRID), tmp_path / "out", workers=2, on_chunk=look)
    assert run.status == "completed"
    assert during == set()


def test_to_xarray_of_an_incomplete_sweep_keeps_the_whole_grid(tmp_path: Path) -> None:
    out = tmp_path / "out"
    interrupted_after(2, GRID, out)  # points 0-3: the first latitude, 4 courses
    table = read_sweep(out)
    ds = table.to_xarray()
    assert dict(ds.sizes) == {"base.latitude": 3, "base.course": 4}
    assert list(ds["base.latitude"].values) == table.grid_values["base.latitude"]
    assert list(ds["base.course"].values) == table.grid_values["base.course"]
    alpha = ds["equilibrium.alpha"].values
    # The rows read are put where they belong, unchanged; the missing ones are NaN.
    assert list(alpha[0]) == list(table.frame["equilibrium.alpha"])
    assert bool(ds["index"].isnull()[1:].all()) and list(ds["index"].values[0]) == [0, 1, 2, 3]
    assert ds["equilibrium.alpha"].attrs["units"] == "rad"
