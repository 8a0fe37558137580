"""Run the command line against hostile inputs and judge each run by the project's contract.

Usage::

    PYTHONPATH=src python tools/hostile.py [--only PATTERN] [--jobs N] [--json FILE] [--list]

Each case is a small declarative record (:class:`Case`): the command's arguments, the
files it finds in its working directory (scenario files edited from the examples, raw
text, directories, FIFOs, symbolic links, a tiny or read-only file system), an optional
signal and its delay, where stdout goes (a file, ``/dev/full``, a pipe closed early) and
the class of behaviour the contract asks for.  Every case runs as a real process,
``python -m gyrocompass.cli.main ...``, in a fresh temporary directory with a time limit,
and is judged by :func:`judge`:

``bad``
    bad input: exit 2, exactly one line on stderr that names the option or scenario key
    and the value typed, nothing created in the working directory.
``fail``
    a computation or an output that fails: exit 1 and one line.
``interrupt``
    a signal sent while the command works: exit 130 within a few seconds of the signal,
    one line saying it was interrupted, what was computed kept.
``extreme``
    valid but extreme physics: accepted (exit 0), or refused (exit 1 or 2) in one line
    that says why, matching the case's ``refuse`` pattern.
``ok``
    an ordinary run (exit 0, or the case's codes).
``quiet``
    stdout closed by its reader: ends without a traceback and at most one line.
``concurrent``
    several copies into the same output directory at once: at least one completes, the
    others complete too or are refused in one line saying the directory is in use.

Whatever the class: no traceback, no hidden temporary file (``.*.tmp``) left, no process
of the case alive after it ends, the time limit kept, stdout a JSON document when
``--json`` is given and the run completed, and the files a case marks ``unchanged``
untouched.  The last line printed is ``N passed, M failed``; the exit status is 1 when
any case failed.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import contextlib
import dataclasses
import fnmatch
import json
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import tomllib
import uuid
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
MARKER = "GYROCOMPASS_HOSTILE_CASE"
# How soon after the signal an interrupted command must have exited.  The contract says
# "within a second"; the margin covers a machine loaded by the other cases of the run.
STOP_WITHIN_S = 3.0
# A run still going this long after its signal is killed and reported as not stopping.
GIVE_UP_AFTER_SIGNAL_S = 15.0
INTERRUPTED = re.compile(r"interrupt|stopp|signal|sigterm|sighup|sigint|ctrl-c", re.I)
IN_USE = re.compile(r"in use|lock", re.I)
HIDDEN_TMP = re.compile(r"^\..*\.tmp($|\.)|^\..*\.tmp[-.]")
EXTREME_REFUSAL = (
    r"undefined|not defined|no (steady|equilibrium)|unstable|top-heavy|laboratory|lab base"
    r"|earth rate|rate = 0|pendulous instrument|no north-seeking"
)


class Raw(str):
    """TOML text put into a scenario file as it is (``nan``, ``{a = 1}``, ``20000``)."""


DROP = object()


@dataclasses.dataclass(frozen=True)
class Scenario:
    """A file made from an example: ``edits`` maps dotted keys to a value or :data:`DROP`.

    A key may index an array of tables (``base.legs[1].rate``); a value is a Python value
    written as TOML, or :class:`Raw` text.
    """

    base: str
    edits: Mapping[str, Any] = dataclasses.field(default_factory=dict)


@dataclasses.dataclass(frozen=True)
class Case:
    """One hostile run and the behaviour the contract asks of it.

    ``files`` maps a path in the working directory to text, bytes or a :class:`Scenario`;
    ``setup`` lists further steps in order: ``("mkdir", p)``, ``("fifo", p)``,
    ``("symlink", target, p)``, ``("tmpfs", p, kib)`` (a file system of that size, or a
    file size limit where none can be mounted), ``("readonly", p)``, ``("pre", argv)``
    (a command run first, which must succeed) and ``("write", p, text)``.
    ``signals`` lists ``(delay_s, signal)`` from the start.  ``stdout`` is ``"file"``,
    ``"devfull"``, ``"pipe0"`` (closed before anything is read) or ``"pipe5"`` (closed
    after 5 bytes, as ``| head -c5``).  ``names`` are the strings the one-line message of
    a ``bad`` case must contain; ``keep`` globs that must exist afterwards; ``command``
    replaces ``python -m gyrocompass.cli.main`` (to check the judge itself).
    """

    name: str
    argv: tuple[str, ...]
    expect: str
    files: Mapping[str, str | bytes | Scenario] = dataclasses.field(default_factory=dict)
    setup: tuple[tuple[Any, ...], ...] = ()
    names: tuple[str, ...] = ()
    codes: tuple[int, ...] = ()
    refuse: str | None = EXTREME_REFUSAL
    signals: tuple[tuple[float, int], ...] = ()
    stdout: str = "file"
    env: Mapping[str, str] = dataclasses.field(default_factory=dict)
    keep: tuple[str, ...] = ()
    keep_stdout: bool = False
    unchanged: tuple[str, ...] = ()
    copies: int = 1
    timeout: float = 60.0
    command: tuple[str, ...] | None = None


@dataclasses.dataclass
class Run:
    """What one process of a case did."""

    code: int | None
    stdout: str
    stderr: str
    elapsed_s: float
    running_at_signal: bool | None = None
    stop_latency_s: float | None = None
    timed_out: bool = False


@dataclasses.dataclass
class Observation:
    """What a case left behind, beside its runs."""

    runs: list[Run]
    created: list[str]
    hidden_tmp: list[str]
    orphans: list[str]
    missing: list[str]
    changed: list[str]
    skipped: str | None = None
    setup_error: str | None = None


@dataclasses.dataclass
class Verdict:
    """The judgement of one case."""

    name: str
    expect: str
    got: str
    passed: bool | None  # None: skipped
    reason: str
    elapsed_s: float
    last_line: str = ""  # the last line the command wrote on stderr


class SetupUnavailableError(Exception):
    """The machine cannot set up this case (e.g. no way to make a read-only directory)."""


# ---------------------------------------------------------------------------- TOML files


def _toml_key(key: str) -> str:
    return key if re.fullmatch(r"[A-Za-z0-9_-]+", key) else json.dumps(key)


def _toml_value(value: Any) -> str:
    if isinstance(value, Raw):
        return str(value)
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float):
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, list):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{_toml_key(k)} = {_toml_value(v)}" for k, v in value.items()) + "}"
    raise TypeError(f"cannot write {value!r} as TOML")


def _is_tables(value: Any) -> bool:
    return isinstance(value, list) and bool(value) and all(isinstance(v, dict) for v in value)


def dump_toml(data: Mapping[str, Any], prefix: tuple[str, ...] = ()) -> str:
    """Write a parsed TOML document (with :class:`Raw` values) back as TOML text."""
    lines = [
        f"{_toml_key(k)} = {_toml_value(v)}"
        for k, v in data.items()
        if not isinstance(v, dict) and not _is_tables(v)
    ]
    for key, value in data.items():
        path = ".".join(_toml_key(p) for p in (*prefix, key))
        if isinstance(value, dict):
            lines.append(f"\n[{path}]")
            lines.append(dump_toml(value, (*prefix, key)))
        elif _is_tables(value):
            for item in value:
                lines.append(f"\n[[{path}]]")
                lines.append(dump_toml(item, (*prefix, key)))
    return "\n".join(line for line in lines if line != "")


def _edit(data: dict[str, Any], dotted: str, value: Any) -> None:
    parts = re.findall(r"[^.\[\]]+|\[\d+\]", dotted.replace('"', ""))
    node: Any = data
    for i, part in enumerate(parts):
        last = i == len(parts) - 1
        key: Any = int(part[1:-1]) if part.startswith("[") else part
        if last:
            if value is DROP:
                del node[key]
            else:
                node[key] = value
        else:
            if isinstance(key, str) and key not in node:
                node[key] = {}
            node = node[key]


def render_scenario(spec: Scenario) -> str:
    """The text of a scenario file made from an example and the case's edits."""
    data = tomllib.loads((EXAMPLES / spec.base).read_text())
    for key, value in spec.edits.items():
        _edit(data, key, value)
    return dump_toml(data) + "\n"


# ---------------------------------------------------------------------------- running


class _Mounts:
    """File systems a case mounted, unmounted whatever happens."""

    def __init__(self) -> None:
        self.paths: list[Path] = []
        self.fsize: int | None = None

    def tmpfs(self, path: Path, kib: int) -> None:
        path.mkdir(parents=True, exist_ok=True)
        if os.geteuid() == 0 and _run_quiet(
            ["mount", "-t", "tmpfs", "-o", f"size={kib}k", "tmpfs", str(path)]
        ):
            self.paths.append(path)
        else:  # without a mount, a file size limit gives the same "cannot write" (EFBIG)
            self.fsize = kib * 1024

    def readonly(self, path: Path) -> None:
        path.mkdir(parents=True, exist_ok=True)
        if os.geteuid() != 0:
            for p in [path, *path.rglob("*")]:
                if not p.is_symlink():
                    p.chmod(p.stat().st_mode & ~0o222)
            return
        if path not in self.paths:
            if not _run_quiet(["mount", "--bind", str(path), str(path)]):
                raise SetupUnavailableError(
                    "cannot make a read-only directory (root without mount)"
                )
            self.paths.append(path)
        if not _run_quiet(["mount", "-o", "remount,bind,ro", str(path)]):
            raise SetupUnavailableError("cannot remount read-only")

    def release(self) -> None:
        for path in reversed(self.paths):
            _run_quiet(["umount", "-l", str(path)])
        self.paths.clear()


def _run_quiet(argv: Sequence[str]) -> bool:
    try:
        return subprocess.run(argv, capture_output=True, timeout=30).returncode == 0
    except (OSError, subprocess.TimeoutExpired):
        return False


def _tree(root: Path) -> set[str]:
    found = set()
    for dirpath, dirnames, filenames in os.walk(root):
        for name in dirnames + filenames:
            found.add(os.path.relpath(os.path.join(dirpath, name), root))
    return found


def _digest(path: Path) -> bytes | None:
    try:
        return path.read_bytes()
    except OSError:
        return None


def _marked_processes(marker: str) -> list[tuple[int, str]]:
    """Processes whose environment carries the case's marker (its own and its children)."""
    needle = f"{MARKER}={marker}".encode()
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit() or int(entry) == os.getpid():
            continue
        try:
            with open(f"/proc/{entry}/environ", "rb") as f:
                if needle not in f.read().split(b"\0"):
                    continue
            with open(f"/proc/{entry}/stat", "rb") as f:
                if f.read().rsplit(b")", 1)[1].split()[0] == b"Z":
                    continue  # a zombie is dead already, only not yet reaped
            with open(f"/proc/{entry}/cmdline", "rb") as f:
                cmd = f.read().replace(b"\0", b" ").decode(errors="replace").strip()
            found.append((int(entry), cmd[:80]))
        except OSError:
            continue
    return found


def _kill_marked(marker: str) -> list[str]:
    left = []
    for _ in range(30):  # workers that die with their parent get a moment to do so
        left = _marked_processes(marker)
        if not left:
            return []
        time.sleep(0.1)
    for pid, _cmd in left:
        with contextlib.suppress(OSError):
            os.kill(pid, signal.SIGKILL)
    return [f"{pid} ({cmd})" for pid, cmd in left]


def _child_setup(fsize: int | None) -> Callable[[], None] | None:
    if fsize is None:
        return None

    def limit() -> None:
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit fails (EFBIG)
        resource.setrlimit(resource.RLIMIT_FSIZE, (fsize, fsize))

    return limit


def _launch(
    case: Case, work: Path, logs: Path, index: int, env: Mapping[str, str], fsize: int | None
) -> tuple[subprocess.Popen[bytes], Path, Path, Any]:
    prefix = case.command or (sys.executable, "-m", "gyrocompass.cli.main")
    out_path, err_path = logs / f"stdout.{index}", logs / f"stderr.{index}"
    err = open(err_path, "wb")  # closed below, once the child has it
    if case.stdout == "devfull":
        out: Any = open("/dev/full", "wb")
    elif case.stdout.startswith("pipe"):
        out = subprocess.PIPE
    else:
        out = open(out_path, "wb")
    proc = subprocess.Popen(
        [*prefix, *case.argv],
        cwd=work,
        stdin=subprocess.DEVNULL,
        stdout=out,
        stderr=err,
        env=dict(env),
        start_new_session=True,
        preexec_fn=_child_setup(fsize),
    )
    err.close()
    if out is not subprocess.PIPE:
        out.close()
    return proc, out_path, err_path, out


def _drain(proc: subprocess.Popen[bytes], mode: str, out_path: Path) -> None:
    """Be the reader of a piped stdout: take 0 or 5 bytes, then close the pipe."""
    assert proc.stdout is not None
    got = b""
    if mode == "pipe5":
        with contextlib.suppress(OSError):
            while len(got) < 5:
                chunk = os.read(proc.stdout.fileno(), 5 - len(got))
                if not chunk:
                    break
                got += chunk
    proc.stdout.close()
    out_path.write_bytes(got)


def _send(proc: subprocess.Popen[bytes], sig: int) -> None:
    with contextlib.suppress(OSError):
        if sig == signal.SIGINT:  # a terminal's Ctrl-C reaches the whole foreground group
            os.killpg(proc.pid, sig)
        else:  # kill(1), a service manager: the command's own process only
            proc.send_signal(sig)


def _supervise(proc: subprocess.Popen[bytes], case: Case, start: float) -> Run:
    """Wait for one process, sending the case's signals on time; kill it at the time limit."""
    running_at_signal = None
    signal_at = None
    latency = None
    timed_out = False
    pending = sorted(case.signals)
    deadline = start + case.timeout
    while True:
        now = time.monotonic()
        while pending and now - start >= pending[0][0]:
            _delay, sig = pending.pop(0)
            if signal_at is None:
                running_at_signal = proc.poll() is None
                signal_at = time.monotonic()
            if proc.poll() is None:
                _send(proc, sig)
        code = proc.poll()
        if code is not None:
            if signal_at is not None:
                latency = time.monotonic() - signal_at
            break
        if signal_at is not None:  # no need to wait out the whole limit for a stuck run
            deadline = min(deadline, signal_at + GIVE_UP_AFTER_SIGNAL_S)
        if now >= deadline:
            timed_out = True
            with contextlib.suppress(OSError):
                os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            break
        time.sleep(0.02)
    return Run(
        code=None if timed_out else proc.returncode,
        stdout="",
        stderr="",
        elapsed_s=time.monotonic() - start,
        running_at_signal=running_at_signal,
        stop_latency_s=latency,
        timed_out=timed_out,
    )


def run_case(case: Case, scratch: Path | None = None) -> Observation:
    """Set up ``case`` in a fresh temporary directory, run it and record what it left."""
    base = Path(tempfile.mkdtemp(prefix="hostile-", dir=scratch))
    work, logs = base / "work", base / "logs"
    work.mkdir()
    logs.mkdir()
    mounts = _Mounts()
    marker = uuid.uuid4().hex
    env = {**os.environ, MARKER: marker, "MPLBACKEND": "Agg", **case.env}
    try:
        try:
            _prepare(case, work, mounts, env)
        except SetupUnavailableError as skip:
            return Observation([], [], [], [], [], [], skipped=str(skip))
        except RuntimeError as error:
            return Observation([], [], [], [], [], [], setup_error=str(error))
        before = _tree(work)
        watched = {p: _digest(work / p) for p in case.unchanged}
        start = time.monotonic()
        launched = [_launch(case, work, logs, i, env, mounts.fsize) for i in range(case.copies)]
        drains = []
        for proc, out_path, _e, _o in launched:
            if case.stdout.startswith("pipe"):
                drain = threading.Thread(target=_drain, args=(proc, case.stdout, out_path))
                drain.start()
                drains.append(drain)
        runs = []
        for proc, _out, err_path, _o in launched:
            run = _supervise(proc, case, start)
            run.stderr = err_path.read_text(errors="replace")
            runs.append(run)
        for drain in drains:
            drain.join(timeout=5)
        for run, (_p, out_path, _e, _o) in zip(runs, launched, strict=True):
            run.stdout = out_path.read_text(errors="replace") if out_path.exists() else ""
        orphans = _kill_marked(marker)
        after = _tree(work)
        hidden = sorted(p for p in after if HIDDEN_TMP.match(os.path.basename(p)))
        missing = [g for g in case.keep if not list(work.glob(g))]
        changed = [p for p, d in watched.items() if _digest(work / p) != d]
        return Observation(
            runs=runs,
            created=sorted(after - before),
            hidden_tmp=hidden,
            orphans=orphans,
            missing=missing,
            changed=changed,
        )
    finally:
        _kill_marked(marker)
        mounts.release()
        for p in [base, *base.rglob("*")]:  # give back what "readonly" took away
            with contextlib.suppress(OSError):
                if not p.is_symlink():
                    p.chmod(0o700)
        shutil.rmtree(base, ignore_errors=True)


def _prepare(case: Case, work: Path, mounts: _Mounts, env: Mapping[str, str]) -> None:
    for path, content in case.files.items():
        target = work / path
        target.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(content, Scenario):
            target.write_text(render_scenario(content))
        elif isinstance(content, bytes):
            target.write_bytes(content)
        else:
            target.write_text(content)
    for step in case.setup:
        kind, *args = step
        if kind == "mkdir":
            (work / args[0]).mkdir(parents=True, exist_ok=True)
        elif kind == "fifo":
            os.mkfifo(work / args[0])
        elif kind == "symlink":
            (work / args[1]).parent.mkdir(parents=True, exist_ok=True)
            os.symlink(args[0], work / args[1])
        elif kind == "write":
            (work / args[0]).parent.mkdir(parents=True, exist_ok=True)
            (work / args[0]).write_text(args[1])
        elif kind == "tmpfs":
            mounts.tmpfs(work / args[0], args[1])
        elif kind == "readonly":
            mounts.readonly(work / args[0])
        elif kind == "pre":
            prefix = case.command or (sys.executable, "-m", "gyrocompass.cli.main")
            done = subprocess.run(
                [*prefix, *args[0]], cwd=work, env=dict(env), capture_output=True, timeout=300
            )
            if done.returncode not in (0, 1):
                last = done.stderr.decode(errors="replace").strip().splitlines()[-1:]
                raise RuntimeError(f"set-up command failed ({done.returncode}): {last}")
        else:
            raise ValueError(f"unknown set-up step {kind!r}")


# ---------------------------------------------------------------------------- judging


def _lines(text: str) -> list[str]:
    # A progress bar redraws one line with carriage returns: each redraw is not a line.
    return [line for line in text.replace("\r", "\n").splitlines() if line.strip()]


#: A physics warning is a line of its own beside the command's one line (the command
#: line's contract: each warning is shown as one line), so it is not the message.
WARNING = re.compile(r"^gyrocompass( [\w-]+)?: warning: ")


def _message_lines(text: str) -> list[str]:
    """The lines of stderr that are the command's message, its warnings left out."""
    return [line for line in _lines(text) if not WARNING.match(line)]


def _describe(run: Run) -> str:
    if run.timed_out:
        return "timeout"
    code = run.code
    assert code is not None
    if code < 0:
        return f"killed by {signal.Signals(-code).name}"
    return f"exit {code}, {len(_lines(run.stderr))} line(s)"


def _json_problem(case: Case, run: Run) -> str | None:
    if "--json" not in case.argv or case.stdout != "file" or run.code != 0:
        return None
    try:
        json.loads(run.stdout)
    except ValueError as error:
        return f"stdout is not JSON ({error})"
    return None


def _names(message: str, typed: str) -> bool:
    """Whether ``message`` names what the user typed.

    An option or key must appear as typed.  A value may appear as typed, by its number
    (``-1`` of ``"-1 min"``), or converted: a message that says what it ``got`` or that
    refuses a size by its estimate names the value in the units it checks.
    """
    low = message.lower()
    if typed.lower() in low:
        return True
    if not re.match(r"[-+]?(\d|\.\d|nan|inf)", typed, re.I):
        return False  # a name, or a word the user typed, must be there as it was typed
    number = re.match(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?", typed.strip())
    if number and re.search(rf"(?<![\d.]){re.escape(number.group())}(?![\d])", message):
        return True
    return bool(re.search(r"\bgot\b|estimated|would take|samples per run|more than", low))


def _one_line(run: Run, code: int) -> str | None:
    lines = _message_lines(run.stderr)
    if run.code != code:
        return f"expected exit {code}"
    if len(lines) != 1:
        return f"{len(lines)} lines on stderr, expected one"
    return None


def _judge_run(case: Case, run: Run, obs: Observation) -> str | None:
    """The first breach of the contract by one run, or None."""
    lines = _message_lines(run.stderr)
    message = lines[-1] if lines else ""
    expect = case.expect
    if expect == "bad":
        if problem := _one_line(run, 2):
            return problem
        absent = [n for n in case.names if not _names(message, n)]
        if absent:
            return f"message does not name {', '.join(map(repr, absent))}"
        if obs.created:
            return f"created {', '.join(obs.created[:3])}"
        return None
    if expect == "fail":
        codes = case.codes or (1,)
        if run.code not in codes:
            return f"expected exit {'/'.join(map(str, codes))}"
        if not lines and case.argv[0] == "sweep":  # a sweep's status line is its result
            lines = [line for line in _lines(run.stdout) if line.startswith("sweep ")]
        if len(lines) != 1:
            return f"{len(lines)} lines on stderr, expected one"
        return None
    if expect == "interrupt":
        if case.signals and run.running_at_signal is not True:
            return "the command ended before the signal (the case is too short)"
        if run.code is not None and run.code < 0:
            return "died of the signal (no handler)"
        if run.code != 130:
            return "expected exit 130"
        if run.stop_latency_s is not None and run.stop_latency_s > STOP_WITHIN_S:
            return f"stopped {run.stop_latency_s:.1f} s after the signal"
        said = [line for line in lines if INTERRUPTED.search(line)]
        if not said and "--json" not in case.argv:  # a status line may be the command's result
            said = [line for line in _lines(run.stdout) if INTERRUPTED.search(line)]
        if len(said) != 1:
            return f"{len(said)} lines say it was interrupted, expected one"
        if case.keep_stdout and not run.stdout.strip():
            return "nothing computed was printed"
        return None
    if expect == "extreme":
        if run.code == 0:
            return _json_problem(case, run)
        if run.code in (1, 2) and case.refuse is not None:
            if len(lines) != 1:
                return f"refused in {len(lines)} lines"
            if not re.search(case.refuse, message, re.I):
                return "refused without saying the analysis is undefined for it"
            return None
        return "a valid input was not accepted"
    if expect == "ok":
        codes = case.codes or (0,)
        if run.code not in codes:
            return f"expected exit {'/'.join(map(str, codes))}"
        if run.code == 2 and len(lines) != 1:
            return f"{len(lines)} lines on stderr, expected one"
        return _json_problem(case, run)
    if expect == "quiet":
        if run.code not in (0, 1, 141, -signal.SIGPIPE):
            return "expected exit 0, 1 or a quiet SIGPIPE"
        if "Exception ignored" in run.stderr or "BrokenPipe" in run.stderr:
            return "the broken pipe is reported"
        if len(lines) > 1:
            return f"{len(lines)} lines on stderr"
        return None
    raise ValueError(f"unknown class {expect!r}")


def _judge_copies(case: Case, obs: Observation) -> str | None:
    completed = case.codes or (0,)
    if not any(r.code in completed for r in obs.runs):
        return "no copy completed"
    for run in obs.runs:
        if run.code in completed:
            if problem := _json_problem(case, run):
                return problem
            continue
        lines = _lines(run.stderr)
        if run.code not in (1, 2) or len(lines) != 1 or not IN_USE.search(lines[0]):
            return f"a copy ended with {_describe(run)} without saying the directory is in use"
    return None


def judge(case: Case, obs: Observation) -> Verdict:
    """Judge what ``case`` did against the contract."""
    elapsed = max((r.elapsed_s for r in obs.runs), default=0.0)
    if obs.skipped:
        return Verdict(case.name, case.expect, "-", None, f"skipped: {obs.skipped}", elapsed)
    if obs.setup_error:
        return Verdict(case.name, case.expect, "-", False, obs.setup_error, elapsed)
    got = "; ".join(_describe(r) for r in obs.runs)
    problems = []
    for run in obs.runs:
        if run.timed_out and run.running_at_signal:
            problems.append(f"did not stop within {GIVE_UP_AFTER_SIGNAL_S:.0f} s of the signal")
        elif run.timed_out:
            problems.append(f"did not end within {case.timeout:.0f} s")
        if "Traceback" in run.stderr:
            problems.append("traceback on stderr")
    if obs.hidden_tmp:
        problems.append(f"left {', '.join(obs.hidden_tmp[:2])}")
    if obs.orphans:
        problems.append(f"left {len(obs.orphans)} process(es) running: {obs.orphans[0]}")
    if obs.missing:
        problems.append(f"lost {', '.join(obs.missing)}")
    if obs.changed:
        problems.append(f"changed {', '.join(obs.changed)}")
    if not any(r.timed_out for r in obs.runs):
        if case.expect == "concurrent":
            problem = _judge_copies(case, obs)
        else:
            problem = _judge_run(case, obs.runs[0], obs)
        if problem:
            problems.insert(0, problem)
    lines = _lines(obs.runs[0].stderr)
    last = lines[-1] if lines else ""
    if problems:
        said = f' [stderr: "{last[:90]}"]' if last else ""
        reason = "; ".join(problems) + said
        return Verdict(case.name, case.expect, got, False, reason, elapsed, last)
    return Verdict(case.name, case.expect, got, True, "", elapsed, last)


# ---------------------------------------------------------------------------- the cases

PAPER = "paper.toml"
SMALL = "certify-small.toml"
EXAMPLE_FILES = {
    name: (EXAMPLES / name).read_text()
    for name in ("paper.toml", "certify-small.toml", "certify.toml", "sweep-chart.toml")
}
SHORT = ("--duration", "0.02 s", "--no-plots")  # a simulate run of about a second
TERM, HUP, INT = signal.SIGTERM, signal.SIGHUP, signal.SIGINT


def _case(name: str, argv: Iterable[str], expect: str, **kw: Any) -> Case:
    files = {**EXAMPLE_FILES, **kw.pop("files", {})}
    return Case(name=name, argv=tuple(argv), expect=expect, files=files, **kw)


def _bad_values(
    command: str,
    option: str,
    values: Iterable[str],
    before: Sequence[str],
    after: Sequence[str] = (),
) -> list[Case]:
    cases = []
    for value in values:
        label = value if value else "empty"
        cases.append(
            _case(
                f"{command} {option} {label}",
                [*before, f"{option}={value}", *after],
                "bad",
                names=(option, value) if value else (option,),
            )
        )
    return cases


def _simulate_cases() -> list[Case]:
    run = ["simulate", PAPER, "--out", "o", "--no-plots"]
    cases = [_case("simulate baseline", [*run, "--duration", "0.02 s", "--json"], "ok")]
    for option, values in {
        "--duration": ["0 s", "-1 s", "nan s", "inf s", "1e300 s", "", "10 kg", "10", "abc s"],
        "--output-step": ["0 s", "-1 ms", "nan s", "inf s", "1e-15 s", "", "1 m", "1"],
        "--tolerance": ["0", "-1e-14", "nan", "inf", "1e-30", "1", "", "abc", "1e-14 s"],
        "--solver": ["euler", ""],
        "--model": ["bogus", ""],
        "--max-samples": ["0", "-5", "nan", "abc", "1.5", ""],
        "--max-run-time": ["-1 s", "0 s", "nan s", "1 kg", ""],
    }.items():
        after = ["--duration", "0.02 s"] if option != "--duration" else []
        cases += _bad_values("simulate", option, values, run, after)
    cases += [
        _case(
            "simulate --duration -1 s (no =)",
            [*run, "--duration", "-1 s"],
            "bad",
            names=("--duration", "-1"),
        ),
        _case("simulate --bogus option", [*run, "--bogus"], "bad", names=("--bogus",)),
        _case("simulate no scenario", ["simulate"], "bad", names=("SCENARIO",)),
        _case("simulate two scenarios", ["simulate", PAPER, PAPER, *SHORT], "bad", names=(PAPER,)),
        _case(
            "simulate --out is a file",
            ["simulate", PAPER, "--out", "f", *SHORT],
            "fail",
            codes=(1, 2),
            setup=(("write", "f", "x"),),
        ),
        _case(
            "simulate --out in a read-only dir",
            ["simulate", PAPER, "--out", "ro/o", *SHORT],
            "fail",
            codes=(1, 2),
            setup=(("readonly", "ro"),),
        ),
        _case(
            "simulate --out read-only itself",
            ["simulate", PAPER, "--out", "ro", *SHORT],
            "fail",
            codes=(1, 2),
            setup=(("readonly", "ro"),),
        ),
        _case(
            "simulate a directory named trajectory.csv",
            [*run, "--duration", "0.02 s"],
            "fail",
            codes=(1, 2),
            setup=(("mkdir", "o/trajectory.csv"),),
        ),
        _case(
            "simulate full disk",
            [
                "simulate",
                PAPER,
                "--out",
                "full/o",
                "--duration",
                "1 s",
                "--output-step",
                "1e-4 s",
                "--no-plots",
            ],
            "fail",
            setup=(("tmpfs", "full", 128),),
        ),
        _case(
            "simulate full disk --json",
            [
                "simulate",
                PAPER,
                "--out",
                "full/o",
                "--duration",
                "1 s",
                "--output-step",
                "1e-4 s",
                "--json",
            ],
            "fail",
            setup=(("tmpfs", "full", 128),),
        ),
        _case(
            "simulate --json > /dev/full",
            [*run, "--duration", "0.02 s", "--json"],
            "fail",
            stdout="devfull",
        ),
        _case("simulate stdout closed", [*run, "--duration", "0.02 s"], "quiet", stdout="pipe0"),
        _case(
            "simulate --json | head -c5",
            [*run, "--duration", "0.02 s", "--json"],
            "quiet",
            stdout="pipe5",
        ),
        _case(
            "simulate lock is a symlink",
            [*run, "--duration", "0.02 s"],
            "ok",
            codes=(0, 1, 2),
            setup=(
                ("write", "victim.txt", "keep me\n"),
                ("mkdir", "o"),
                ("symlink", "../victim.txt", "o/.gyrocompass.lock"),
            ),
            unchanged=("victim.txt",),
        ),
        _case(
            "simulate two runs into one --out", [*run, "--duration", "1 s"], "concurrent", copies=2
        ),
        _case(
            "simulate ascii stdout",
            [*run, "--duration", "0.02 s"],
            "ok",
            env={"PYTHONIOENCODING": "ascii"},
        ),
        # Absurd but within the model: accepted (with a warning where the model has
        # one), the run's cost estimated from the scenario deciding whether it runs.
        _case(
            "simulate pendulum.offset 1e9 km",
            ["simulate", "s.toml", "--out", "o", *SHORT, "--json"],
            "extreme",
            files={"s.toml": Scenario(PAPER, {"pendulum.offset": "1e9 km"})},
            timeout=120,
        ),
        _case(
            "equilibrium base.speed 1e12 km/h",
            ["equilibrium", "s.toml", "--json"],
            "extreme",
            refuse="no equilibrium",
            files={"s.toml": Scenario(PAPER, {"base.speed": "1e12 km/h"})},
        ),
        _case(
            "simulate follow_latitude past the pole",
            ["simulate", "s.toml", "--out", "o", "--no-plots", "--model", "averaged"],
            "fail",
            codes=(1, 2),  # refused up front, or stopped when the latitude leaves the sphere
            files={
                "s.toml": Scenario(
                    "voyage.toml",
                    {
                        "base.speed": "10000 km/h",
                        "base.course": "0 deg",
                        "base.legs": DROP,
                        "base.harmonics": DROP,
                        "simulation.duration": "30 min",
                    },
                )
            },
            timeout=120,
        ),
    ]
    long_run = [
        "simulate",
        PAPER,
        "--out",
        "o",
        "--duration",
        "3000 s",
        "--no-plots",
        "--no-limits",
    ]
    kept = ("o/trajectory.csv", "o/summary.json")
    for sig, delay in ((INT, 3.0), (TERM, 3.0), (HUP, 3.0), (TERM, 0.3), (HUP, 0.3), (TERM, 1.2)):
        cases.append(
            _case(
                f"simulate {sig.name} at {delay} s",
                long_run,
                "interrupt",
                signals=((delay, sig),),
                keep=kept if delay > 2 else (),
                timeout=40,
            )
        )
    burst = tuple((3.0 + 0.04 * i, TERM) for i in range(12))
    cases.append(
        _case("simulate SIGTERM burst", long_run, "interrupt", signals=burst, keep=kept, timeout=40)
    )
    cases.append(
        _case(
            "simulate SIGTERM full disk",
            [
                "simulate",
                PAPER,
                "--out",
                "full/o",
                "--duration",
                "3000 s",
                "--no-plots",
                "--no-limits",
            ],
            "interrupt",
            setup=(("tmpfs", "full", 4096),),
            signals=((3.0, TERM),),
            timeout=40,
        )
    )
    return cases


SCENARIO_EDITS: dict[str, tuple[str, dict[str, Any], tuple[str, ...]]] = {
    # name: (base, edits, strings the message must contain)
    "missing rotor.spin": (PAPER, {"rotor.spin": DROP}, ("rotor.spin",)),
    "missing rotor.radius": (PAPER, {"rotor.radius": DROP}, ("rotor.radius",)),
    "missing pendulum.offset": (PAPER, {"pendulum.offset": DROP}, ("pendulum.offset",)),
    "missing base.latitude": (PAPER, {"base.latitude": DROP}, ("base.latitude",)),
    "missing [base]": (PAPER, {"base": DROP}, ("base",)),
    "missing [rotor]": (PAPER, {"rotor": DROP}, ("rotor",)),
    "unknown top-level key": (PAPER, {"colour": "red"}, ("colour",)),
    "unknown rotor key": (PAPER, {"rotor.colour": "red"}, ("rotor.colour",)),
    "unknown table": (PAPER, {"bogus": {"a": 1}}, ("bogus",)),
    "unknown simulation key": (PAPER, {"simulation.colour": "red"}, ("simulation.colour",)),
    "rotor.spin bare number": (PAPER, {"rotor.spin": 20000}, ("rotor.spin", "20000")),
    "rotor.spin boolean": (PAPER, {"rotor.spin": True}, ("rotor.spin",)),
    "rotor.spin list": (PAPER, {"rotor.spin": ["1 rpm"]}, ("rotor.spin",)),
    "rotor.spin in Hz": (PAPER, {"rotor.spin": "300 Hz"}, ("rotor.spin", "Hz")),
    "rotor.spin unit only": (PAPER, {"rotor.spin": "rpm"}, ("rotor.spin",)),
    "rotor.spin nan": (PAPER, {"rotor.spin": "nan rpm"}, ("rotor.spin", "nan")),
    "rotor.spin inf": (PAPER, {"rotor.spin": "inf rpm"}, ("rotor.spin", "inf")),
    "rotor.spin wrong unit": (PAPER, {"rotor.spin": "20000 kg"}, ("rotor.spin", "kg")),
    "rotor.spin 1e30 rpm": (PAPER, {"rotor.spin": "1e30 rpm"}, ("rotor.spin",)),
    "rotor.mass negative": (PAPER, {"rotor.mass": "-1 kg"}, ("rotor.mass", "-1")),
    "rotor.mass zero": (PAPER, {"rotor.mass": "0 kg"}, ("rotor.mass", "0")),
    "rotor.radius zero": (PAPER, {"rotor.radius": "0 m"}, ("rotor.radius", "0")),
    "rotor.radius negative": (PAPER, {"rotor.radius": "-3 cm"}, ("rotor.radius", "-3")),
    "rotor mass and density": (PAPER, {"rotor.density": "7850 kg/m^3"}, ("density",)),
    "rotor inertias break the triangle": (
        SMALL,
        {"rotor.axial_inertia": "3e-3 kg*m^2"},
        ("inertia",),
    ),
    "pendulum.offset nan": (PAPER, {"pendulum.offset": "nan mm"}, ("pendulum.offset", "nan")),
    "pendulum.mass negative": (PAPER, {"pendulum.mass": "-1 kg"}, ("pendulum.mass", "-1")),
    "base.latitude 91 deg": (PAPER, {"base.latitude": "91 deg"}, ("base.latitude", "91")),
    "base.latitude -100 deg": (PAPER, {"base.latitude": "-100 deg"}, ("base.latitude", "-100")),
    "base.latitude nan": (PAPER, {"base.latitude": "nan deg"}, ("base.latitude", "nan")),
    "base.latitude inline table": (PAPER, {"base.latitude": {"a": 1}}, ("base.latitude",)),
    "base.speed inf": (PAPER, {"base.speed": "inf km/h"}, ("base.speed", "inf")),
    "base.coriolis string": (PAPER, {"base.coriolis": "yes"}, ("base.coriolis", "yes")),
    "base.acceleration two items": (
        PAPER,
        {"base.acceleration": ["1 m/s^2", "1 m/s^2"]},
        ("base.acceleration",),
    ),
    "base.acceleration four items": (
        PAPER,
        {"base.acceleration": ["1 m/s^2"] * 4},
        ("base.acceleration",),
    ),
    "base.acceleration nan": (
        PAPER,
        {"base.acceleration": ["nan m/s^2", "0 m/s^2", "0 m/s^2"]},
        ("base.acceleration", "nan"),
    ),
    "earth.preset mars": (PAPER, {"earth.preset": "mars"}, ("earth.preset", "mars")),
    "earth.rate nan": (PAPER, {"earth.rate": "nan rad/s"}, ("earth.rate", "nan")),
    "earth.radius zero": (PAPER, {"earth.radius": "0 m"}, ("earth.radius", "0")),
    "earth.gravity negative": (PAPER, {"earth.gravity": "-9.81 m/s^2"}, ("earth.gravity", "-9.81")),
    "initial.beta 85 deg": (PAPER, {"initial.beta": "85 deg"}, ("initial.beta", "85")),
    "initial.alpha_rate inf": (
        PAPER,
        {"initial.alpha_rate": "inf rad/s"},
        ("initial.alpha_rate", "inf"),
    ),
    "initial.alpha bare": (PAPER, {"initial.alpha": "0.5"}, ("initial.alpha", "0.5")),
    "name is a number": (PAPER, {"name": 5}, ("name", "5")),
    "name with escape codes": (PAPER, {"name": "\x1b[31mred\x1b[0m"}, ("name",)),
    "legs kind warp": (
        PAPER,
        {"base.legs": [{"kind": "warp", "duration": "1 s"}]},
        ("base.legs[0].kind", "warp"),
    ),
    "legs turn rate zero": (
        PAPER,
        {"base.legs": [{"kind": "turn", "course": "90 deg", "rate": "0 deg/s"}]},
        ("base.legs[0].rate", "0"),
    ),
    "legs steady negative": (
        PAPER,
        {"base.legs": [{"kind": "steady", "duration": "-1 min"}]},
        ("base.legs[0].duration", "-1"),
    ),
    "legs speed acceleration zero": (
        PAPER,
        {"base.legs": [{"kind": "speed", "speed": "20 kn", "acceleration": "0 m/s^2"}]},
        ("base.legs[0].acceleration", "0"),
    ),
    "legs not a list": (PAPER, {"base.legs": "steady"}, ("base.legs",)),
    "legs missing duration": (
        PAPER,
        {"base.legs": [{"kind": "steady"}]},
        ("base.legs[0].duration",),
    ),
    "harmonics axis up": (
        PAPER,
        {"base.harmonics": [{"axis": "up", "amplitude": "1 m/s^2", "period": "8 s"}]},
        ("base.harmonics[0].axis", "up"),
    ),
    "harmonics period zero": (
        PAPER,
        {"base.harmonics": [{"axis": "heave", "amplitude": "1 m/s^2", "period": "0 s"}]},
        ("base.harmonics[0].period", "0"),
    ),
    "harmonics period nan": (
        PAPER,
        {"base.harmonics": [{"axis": "heave", "amplitude": "1 m/s^2", "period": "nan s"}]},
        ("base.harmonics[0].period", "nan"),
    ),
    "oscillations amplitude 90 deg": (
        PAPER,
        {"base.oscillations": [{"axis": "roll", "amplitude": "90 deg", "period": "10 s"}]},
        ("base.oscillations[0].amplitude", "90"),
    ),
    "oscillations axis spin": (
        PAPER,
        {"base.oscillations": [{"axis": "spin", "amplitude": "5 deg", "period": "10 s"}]},
        ("base.oscillations[0].axis", "spin"),
    ),
    "damping ballistic without lag": (
        SMALL,
        {"damping.ballistic": "1e-4 N*m/rad"},
        ("ballistic_lag",),
    ),
    "damping ballistic_lag zero": (
        SMALL,
        {"damping.ballistic": "1e-4 N*m/rad", "damping.ballistic_lag": "0 s"},
        ("damping.ballistic_lag", "0"),
    ),
    "damping tilt nan": (SMALL, {"damping.tilt": "nan N*m/rad"}, ("damping.tilt", "nan")),
    "damping tilt wrong unit": (SMALL, {"damping.tilt": "1 kg"}, ("damping.tilt", "kg")),
    "parts inner_gimbal two items": (
        PAPER,
        {"parts.inner_gimbal": ["1e-6 kg*m^2", "1e-6 kg*m^2"]},
        ("parts.inner_gimbal",),
    ),
    "parts friction_rate zero": (
        PAPER,
        {"parts.friction_rate": "0 rad/s"},
        ("parts.friction_rate", "0"),
    ),
    "parts pendulum_inertia string": (
        PAPER,
        {"parts.pendulum_inertia": "yes"},
        ("parts.pendulum_inertia", "yes"),
    ),
    "quantity of 300 characters": (PAPER, {"rotor.spin": "1" * 296 + " rpm"}, ("rotor.spin",)),
    "simulation.solver euler": (
        PAPER,
        {"simulation.solver": "euler"},
        ("simulation.solver", "euler"),
    ),
    "simulation.tolerance string": (
        PAPER,
        {"simulation.tolerance": "1e-14"},
        ("simulation.tolerance",),
    ),
    "simulation.tolerance zero": (
        PAPER,
        {"simulation.tolerance": 0.0},
        ("simulation.tolerance", "0"),
    ),
    "simulation.tolerance 1e-20": (
        PAPER,
        {"simulation.tolerance": 1e-20},
        ("simulation.tolerance", "1e-20"),
    ),
    "simulation.tolerance nan": (
        PAPER,
        {"simulation.tolerance": Raw("nan")},
        ("simulation.tolerance", "nan"),
    ),
    "simulation.duration zero": (
        PAPER,
        {"simulation.duration": "0 s"},
        ("simulation.duration", "0"),
    ),
    "simulation.output_step negative": (
        PAPER,
        {"simulation.output_step": "-1 s"},
        ("simulation.output_step", "-1"),
    ),
    "simulation.duration 1e12 s": (PAPER, {"simulation.duration": "1e12 s"}, ("duration",)),
    "harmonics amplitude 1e30": (
        PAPER,
        {"base.harmonics": [{"axis": "heave", "amplitude": "1e30 m/s^2", "period": "8 s"}]},
        ("base.harmonics[0].amplitude",),
    ),
}


def _scenario_cases() -> list[Case]:
    cases = []
    for label, (base, edits, names) in SCENARIO_EDITS.items():
        simulation = label.startswith("simulation.") or "1e30" in label
        command = ["simulate", "s.toml", "--out", "o", "--no-plots"]
        if not simulation:
            command += ["--duration", "0.02 s"]
        cases.append(
            _case(
                f"scenario {label}",
                command,
                "bad",
                names=names,
                files={"s.toml": Scenario(base, edits)},
            )
        )
    raw_files: dict[str, tuple[str | bytes, tuple[str, ...]]] = {
        "malformed TOML": ("[rotor\nspin = 1\n", ("malformed TOML",)),
        "empty file": ("", ("rotor",)),
        "not UTF-8": (b'name = "\xff\xfe"\n', ("s.toml",)),
        "binary garbage": (bytes(range(256)) * 4, ("s.toml",)),
        "duplicate key": ('name = "again"\n' + EXAMPLE_FILES[PAPER], ("malformed TOML",)),
        "unknown key in [simulation]": (
            EXAMPLE_FILES[PAPER] + '\ncolour = "red"\n',
            ("simulation.colour",),
        ),
        "nested too deeply": ("x = " + "[" * 5000 + "]" * 5000 + "\n", ("s.toml",)),
        "file of 2 MB": ("# " + "x" * 2_000_000 + "\n", ("s.toml",)),
    }
    for label, (content, names) in raw_files.items():
        cases.append(
            _case(
                f"scenario {label}",
                ["equilibrium", "s.toml"],
                "bad",
                names=names,
                files={"s.toml": content},
            )
        )
    for command in ("equilibrium", "modes", "simulate", "certify"):
        cases += [
            _case(
                f"{command} scenario is a directory",
                [command, "d.toml"],
                "bad",
                names=("d.toml",),
                setup=(("mkdir", "d.toml"),),
            ),
            _case(
                f"{command} scenario is missing",
                [command, "none.toml"],
                "bad",
                names=("none.toml",),
            ),
            _case(
                f"{command} scenario is a FIFO",
                [command, "f.toml"],
                "bad",
                names=("f.toml",),
                setup=(("fifo", "f.toml"),),
                timeout=20,
            ),
        ]
    cases += [
        _case(
            "equilibrium dangling symlink",
            ["equilibrium", "l.toml"],
            "bad",
            names=("l.toml",),
            setup=(("symlink", "gone.toml", "l.toml"),),
        ),
        _case(
            "equilibrium symlink to /dev/zero",
            ["equilibrium", "z.toml"],
            "bad",
            names=("z.toml",),
            setup=(("symlink", "/dev/zero", "z.toml"),),
            timeout=30,
        ),
        _case(
            "equilibrium symlink to a scenario",
            ["equilibrium", "l.toml", "--json"],
            "ok",
            setup=(("symlink", PAPER, "l.toml"),),
        ),
    ]
    return cases


EXTREMES: dict[str, dict[str, Any]] = {
    "no Earth rate": {"earth.rate": "0 rad/s"},
    "top-heavy rotor": {"pendulum.offset": "-0.1 mm"},
    "latitude 0": {"base.latitude": "0 deg"},
    "latitude 89.9": {"base.latitude": "89.9 deg"},
    "latitude -89.9": {"base.latitude": "-89.9 deg"},
    "zero speed": {"base.speed": "0 km/h"},
    "free gyro": {"pendulum.offset": "0 m"},
    "no gravity": {"earth.gravity": "0 m/s^2"},
    "spin reversed": {"rotor.spin": "-20000 rpm"},
}


def _analysis_cases() -> list[Case]:
    cases = []
    commands = {
        "equilibrium": ["equilibrium", "s.toml", "--json"],
        "modes": ["modes", "s.toml", "--json"],
        "approximate": ["approximate", "s.toml", "--no-exact", "--json"],
    }
    for label, edits in EXTREMES.items():
        for command, argv in commands.items():
            cases.append(
                _case(
                    f"{command} {label}",
                    argv,
                    "extreme",
                    files={"s.toml": Scenario(PAPER, edits)},
                    refuse=EXTREME_REFUSAL + "|base.latitude|latitude",
                )
            )
        if label in ("no Earth rate", "top-heavy rotor", "latitude 0", "zero speed"):
            cases.append(
                _case(
                    f"simulate {label}",
                    ["simulate", "s.toml", "--out", "o", *SHORT, "--json"],
                    "extreme",
                    refuse=None,
                    files={"s.toml": Scenario(PAPER, edits)},
                )
            )
    for command in ("equilibrium", "modes", "approximate"):
        argv = [command, PAPER, "--json"] + (["--no-exact"] if command == "approximate" else [])
        cases += [
            _case(f"{command} baseline", argv, "ok"),
            _case(f"{command} --json > /dev/full", argv, "fail", stdout="devfull"),
            _case(f"{command} stdout closed", argv[:-1], "quiet", stdout="pipe0"),
            _case(f"{command} | head -c5", argv[:-1], "quiet", stdout="pipe5"),
            _case(f"{command} --bogus", [*argv, "--bogus"], "bad", names=("--bogus",)),
            _case(f"{command} ascii stdout", argv[:-1], "ok", env={"PYTHONIOENCODING": "ascii"}),
            _case(f"{command} SIGTERM at 0.3 s", argv, "interrupt", signals=((0.3, TERM),)),
        ]
    approx = ["approximate", PAPER]
    cases += _bad_values(
        "approximate", "--duration", ["0 s", "-1 s", "nan s", "inf s", "1e30 s", "1 kg", ""], approx
    )
    cases += _bad_values("approximate", "--tolerance", ["0", "-1", "nan", "abc", "1e-30"], approx)
    cases.append(
        _case(
            "approximate SIGTERM mid exact runs",
            ["approximate", PAPER, "--duration", "200 s"],
            "interrupt",
            signals=((3.0, TERM),),
            timeout=60,
        )
    )
    cases.append(
        _case(
            "approximate SIGHUP mid exact runs",
            ["approximate", PAPER, "--duration", "200 s"],
            "interrupt",
            signals=((3.0, HUP),),
            timeout=60,
        )
    )
    eq = ["equations"]
    cases += [
        _case("equations baseline", eq, "ok"),
        _case("equations --json", [*eq, "--json"], "ok"),
        _case("equations --latex", [*eq, "--latex"], "ok"),
        _case("equations --compare-paper --json", [*eq, "--compare-paper", "--json"], "ok"),
        _case("equations --json > /dev/full", [*eq, "--json"], "fail", stdout="devfull"),
        _case("equations stdout closed", eq, "quiet", stdout="pipe0"),
        _case("equations | head -c5", [*eq, "--compare-paper"], "quiet", stdout="pipe5"),
        _case("equations extra argument", [*eq, PAPER], "bad", names=(PAPER,)),
        _case(
            "equations SIGTERM at 1 s",
            [*eq, "--compare-paper"],
            "interrupt",
            signals=((1.0, TERM),),
        ),
        _case(
            "equations SIGINT at 1 s", [*eq, "--compare-paper"], "interrupt", signals=((1.0, INT),)
        ),
        _case(
            "equations ascii stdout",
            [*eq, "--compare-paper"],
            "ok",
            env={"PYTHONIOENCODING": "ascii"},
        ),
    ]
    return cases


def _main_cases() -> list[Case]:
    return [
        _case("main no command", [], "bad", names=("command",)),
        _case("main unknown command", ["frobnicate"], "bad", names=("frobnicate",)),
        _case("main --bogus", ["--bogus"], "bad", names=("--bogus",)),
        _case("main --version", ["--version"], "ok"),
        _case("main --help closed pipe", ["--help"], "quiet", stdout="pipe0"),
    ]


def _paper_cases() -> list[Case]:
    return [
        _case("paper baseline --json", ["paper", "--json"], "ok", timeout=90),
        _case("paper --report", ["paper", "--report", "r"], "ok", keep=("r/*",), timeout=120),
        _case(
            "paper --json > /dev/full", ["paper", "--json"], "fail", stdout="devfull", timeout=90
        ),
        _case("paper | head -c5", ["paper"], "quiet", stdout="pipe5", timeout=90),
        _case(
            "paper --report read-only",
            ["paper", "--report", "ro/r"],
            "fail",
            codes=(1, 2),
            setup=(("readonly", "ro"),),
            timeout=120,
        ),
        _case(
            "paper --report is a file",
            ["paper", "--report", "f"],
            "fail",
            codes=(1, 2),
            setup=(("write", "f", "x"),),
            timeout=120,
        ),
        _case(
            "paper --report full disk",
            ["paper", "--report", "full/r"],
            "fail",
            setup=(("tmpfs", "full", 64),),
            timeout=120,
        ),
        _case(
            "paper SIGTERM at 1.5 s",
            ["paper", "--report", "r"],
            "interrupt",
            signals=((1.5, TERM),),
            timeout=60,
        ),
        _case(
            "paper SIGHUP at 1.5 s",
            ["paper", "--report", "r"],
            "interrupt",
            signals=((1.5, HUP),),
            timeout=60,
        ),
        _case(
            "paper two reports into one dir",
            ["paper", "--report", "r"],
            "concurrent",
            copies=2,
            timeout=180,
        ),
    ]


def _stability_cases() -> list[Case]:
    base = ["stability", SMALL, "--out", "o", "--no-plots"]
    chart = [*base, "--frequency", "9..11 rad/s", "--amplitude", "0..1 m/s^2", "--workers", "1"]
    cases = [
        _case("stability baseline chart", [*chart, "--grid", "4x3", "--json"], "ok"),
        _case(
            "stability single point",
            ["stability", SMALL, "--frequency", "10 rad/s", "--amplitude", "1 m/s^2", "--json"],
            "ok",
        ),
    ]
    for value in ["0x3", "3x", "axb", "3.5x2", "1e9x1e9", "100000x100000", ""]:
        cases.append(
            _case(
                f"stability --grid {value or 'empty'}",
                [*chart, f"--grid={value}"],
                "bad",
                names=("--grid", value) if value else ("--grid",),
            )
        )
    cases.append(
        _case(
            "stability --grid -3x3 (no =)",
            [*chart, "--grid", "-3x3"],
            "bad",
            names=("--grid", "-3"),
        )
    )
    for value in ["0 rad/s", "nan rad/s", "-1 rad/s", "1 kg", "", "11..9 rad/s", "inf rad/s"]:
        cases.append(
            _case(
                f"stability --frequency {value or 'empty'}",
                [*base, f"--frequency={value}", "--amplitude", "1 m/s^2"],
                "bad",
                names=("--frequency", value.split()[0]) if value else ("--frequency",),
            )
        )
    for value in ["0..1 kg", "nan m/s^2", "1 rad", ""]:
        cases.append(
            _case(
                f"stability --amplitude {value or 'empty'}",
                [*base, "--frequency", "10 rad/s", f"--amplitude={value}"],
                "bad",
                names=("--amplitude", value.split()[0]) if value else ("--amplitude",),
            )
        )
    for value in ["0", "-1", "abc"]:
        cases.append(
            _case(
                f"stability --workers {value}",
                [*chart, "--grid", "4x3", f"--workers={value}"],
                "bad",
                names=("--workers", value),
            )
        )
    for value in ["0 rad/s", "-1 rad/s", "1 kg"]:
        cases.append(
            _case(
                f"stability --refine {value}",
                [*chart, "--grid", "4x3", f"--refine={value}"],
                "bad",
                names=("--refine", value.split()[0]),
            )
        )
    cases += [
        _case(
            "stability --axis bogus",
            [*chart, "--grid", "4x3", "--axis", "bogus"],
            "bad",
            names=("--axis", "bogus"),
        ),
        _case(
            "stability --max-run-time -1 s",
            [*chart, "--grid", "4x3", "--max-run-time=-1 s"],
            "bad",
            names=("--max-run-time", "-1"),
        ),
        _case(
            "stability missing --frequency",
            [*base, "--amplitude", "1 m/s^2"],
            "bad",
            names=("--frequency",),
        ),
        _case(
            "stability --json > /dev/full",
            [*chart, "--grid", "4x3", "--json"],
            "fail",
            stdout="devfull",
        ),
        _case(
            "stability | head -c5",
            ["stability", SMALL, "--frequency", "10 rad/s", "--amplitude", "1 m/s^2"],
            "quiet",
            stdout="pipe5",
        ),
        _case(
            "stability --out read-only",
            [*chart[:3], "ro/o", *chart[4:], "--grid", "4x3"],
            "fail",
            codes=(1, 2),
            setup=(("readonly", "ro"),),
        ),
        _case(
            "stability full disk",
            [*chart[:3], "full/o", *chart[4:], "--grid", "60x40"],
            "fail",
            setup=(("tmpfs", "full", 24),),
            timeout=90,
        ),
        _case(
            "stability corrupted checkpoint",
            [*chart, "--grid", "4x3"],
            "ok",
            setup=(("write", "o/stability.checkpoint.npz", "not a checkpoint"),),
        ),
        _case(
            "stability two charts into one --out",
            [*chart, "--grid", "20x10"],
            "concurrent",
            copies=2,
        ),
        _case(
            "stability top-heavy rotor",
            ["stability", "s.toml", "--frequency", "10 rad/s", "--amplitude", "1 m/s^2"],
            "extreme",
            files={"s.toml": Scenario(SMALL, {"pendulum.offset": "-3e-5 m"})},
        ),
        _case(
            "stability no Earth rate",
            ["stability", "s.toml", "--frequency", "10 rad/s", "--amplitude", "1 m/s^2"],
            "extreme",
            files={"s.toml": Scenario(SMALL, {"earth.rate": "0 rad/s"})},
        ),
    ]
    big = [
        "stability",
        PAPER,
        "--out",
        "o",
        "--no-plots",
        "--frequency",
        "7296.6024..7296.6042 rad/s",
        "--amplitude",
        "0..10 m/s^2",
        "--grid",
        "200x200",
        "--workers",
        "2",
    ]
    for sig in (TERM, HUP, INT):
        cases.append(
            _case(
                f"stability {sig.name} mid-chart",
                big,
                "interrupt",
                signals=((6.0, sig),),
                keep=("o/*",),
                timeout=40,
            )
        )
    cases.append(
        _case("stability SIGTERM at 0.5 s", big, "interrupt", signals=((0.5, TERM),), timeout=40)
    )
    return cases


SWEEP_EDITS: dict[str, tuple[dict[str, Any], tuple[str, ...]]] = {
    "unknown output": ({"outputs": ["colour"]}, ("outputs", "colour")),
    "grid key unknown": ({"grid": {"base.colour": ["1 deg"]}}, ("base.colour",)),
    "grid num zero": (
        {"grid": {"base.latitude": {"start": "0 deg", "stop": "80 deg", "num": 0}}},
        ("num", "0"),
    ),
    "grid num negative": (
        {"grid": {"base.latitude": {"start": "0 deg", "stop": "80 deg", "num": -1}}},
        ("num", "-1"),
    ),
    "grid of 1e12 points": (
        {
            "grid": {
                "base.latitude": {"start": "0 deg", "stop": "80 deg", "num": 1_000_000},
                "base.course": {"start": "0 deg", "stop": "360 deg", "num": 1_000_000},
            }
        },
        ("grid",),
    ),
    "grid value nan": ({"grid": {"base.latitude": ["nan deg"]}}, ("base.latitude", "nan")),
    "grid value wrong unit": ({"grid": {"base.latitude": ["1 kg"]}}, ("base.latitude", "kg")),
    "chunk zero": ({"chunk": 0}, ("chunk", "0")),
    "chunk string": ({"chunk": "ten"}, ("chunk", "ten")),
    "samples negative": (
        {
            "samples": -1,
            "random": {
                "base.speed": {"distribution": "uniform", "low": "0 km/h", "high": "1 km/h"}
            },
        },
        ("samples", "-1"),
    ),
    "samples 1e12": (
        {
            "samples": 1_000_000_000_000,
            "random": {
                "base.speed": {"distribution": "uniform", "low": "0 km/h", "high": "1 km/h"}
            },
        },
        ("samples",),
    ),
    "distribution bogus": (
        {
            "samples": 3,
            "random": {"base.speed": {"distribution": "bogus", "low": "0 km/h", "high": "1 km/h"}},
        },
        ("distribution", "bogus"),
    ),
    "normal std negative": (
        {
            "samples": 3,
            "random": {
                "base.speed": {"distribution": "normal", "mean": "10 km/h", "std": "-1 km/h"}
            },
        },
        ("std", "-1"),
    ),
    "log-uniform low zero": (
        {
            "samples": 3,
            "random": {
                "pendulum.offset": {"distribution": "log-uniform", "low": "0 mm", "high": "1 mm"}
            },
        },
        ("random.pendulum.offset", "0"),
    ),
    "seed string": (
        {
            "samples": 3,
            "seed": "abc",
            "random": {
                "base.speed": {"distribution": "uniform", "low": "0 km/h", "high": "1 km/h"}
            },
        },
        ("seed", "abc"),
    ),
    "scenario file missing": ({"scenario": "none.toml"}, ("none.toml",)),
    "name with escape codes": ({"name": "\x1b[2J\x1b[31mred"}, ("name",)),
    "point duration 1e12 s": (
        {"outputs": ["simulate"], "grid": {"simulation.duration": ["1e12 s"]}},
        ("simulation.duration",),
    ),
    "point output_step 1e-12 s": (
        {
            "outputs": ["simulate"],
            "grid": {"simulation.duration": ["1 s"], "simulation.output_step": ["1e-12 s"]},
        },
        ("simulation.output_step",),
    ),
}


def _sweep_cases() -> list[Case]:
    sweep = ["sweep", "w.toml", "--out", "o", "--serial", "--no-progress"]
    small = Scenario(
        "sweep-chart.toml",
        {
            "grid": {"base.latitude": ["10 deg", "40 deg"], "base.course": ["0 deg", "90 deg"]},
            "chunk": 2,
        },
    )
    cases = [_case("sweep baseline --json", [*sweep, "--json"], "ok", files={"w.toml": small})]
    # A point whose run is out of reach is that row's error, never integrated: a Monte
    # Carlo with a few absurd draws completes (docs/sweeps.md).
    cases.append(
        _case(
            "sweep point spin 1e30 rpm",
            [*sweep, "--json"],
            "ok",
            files={
                "w.toml": Scenario(
                    "sweep-chart.toml",
                    {"outputs": ["simulate"], "grid": {"rotor.spin": ["1e30 rpm"]}},
                )
            },
            timeout=60,
        )
    )
    for label, (edits, names) in SWEEP_EDITS.items():
        spec = Scenario("sweep-chart.toml", edits)
        cases.append(
            _case(f"sweep {label}", sweep, "bad", names=names, files={"w.toml": spec}, timeout=60)
        )
    for value in ["0", "-1", "abc"]:
        cases.append(
            _case(
                f"sweep --chunk {value}",
                [*sweep, f"--chunk={value}"],
                "bad",
                names=("--chunk", value),
                files={"w.toml": small},
            )
        )
    for value in ["0", "-1", "abc"]:
        cases.append(
            _case(
                f"sweep --workers {value}",
                ["sweep", "w.toml", "--out", "o", f"--workers={value}"],
                "bad",
                names=("--workers", value),
                files={"w.toml": small},
            )
        )
    for value in ["127.0.0.1:notaport", "notaurl", "tcp://127.0.0.1:99999", ""]:
        cases.append(
            _case(
                f"sweep --scheduler {value or 'empty'}",
                ["sweep", "w.toml", "--out", "o", "--no-progress", f"--scheduler={value}"],
                "bad",
                names=("--scheduler", value) if value else ("--scheduler",),
                files={"w.toml": small},
                timeout=60,
            )
        )
    cases += [
        _case(
            "sweep --scheduler with nothing listening",
            ["sweep", "w.toml", "--out", "o", "--no-progress", "--scheduler", "tcp://127.0.0.1:9"],
            "fail",
            codes=(1, 2),  # a cluster out of reach: a failure, or the address refused
            files={"w.toml": small},
            timeout=200,
        ),
        _case(
            "sweep --serial and --scheduler",
            [*sweep, "--scheduler", "tcp://127.0.0.1:8786"],
            "bad",
            names=("--scheduler",),
            files={"w.toml": small},
        ),
        _case(
            "sweep malformed TOML",
            sweep,
            "bad",
            names=("malformed TOML",),
            files={"w.toml": "[grid\n"},
        ),
        _case("sweep empty file", sweep, "bad", names=("w.toml",), files={"w.toml": ""}),
        _case(
            "sweep file is a directory",
            sweep,
            "bad",
            names=("w.toml",),
            setup=(("mkdir", "w.toml"),),
        ),
        _case(
            "sweep file is a FIFO",
            sweep,
            "bad",
            names=("w.toml",),
            setup=(("fifo", "w.toml"),),
            timeout=20,
        ),
        _case(
            "sweep --json > /dev/full",
            [*sweep, "--json"],
            "fail",
            stdout="devfull",
            files={"w.toml": small},
        ),
        _case(
            "sweep | head -c5", [*sweep, "--json"], "quiet", stdout="pipe5", files={"w.toml": small}
        ),
        _case(
            "sweep --out read-only",
            ["sweep", "w.toml", "--out", "ro/o", "--serial", "--no-progress"],
            "fail",
            codes=(1, 2),
            files={"w.toml": small},
            setup=(("readonly", "ro"),),
        ),
        _case(
            "sweep full disk",
            ["sweep", "sweep-chart.toml", "--out", "full/o", "--serial", "--no-progress"],
            "fail",
            setup=(("tmpfs", "full", 16),),
            timeout=90,
        ),
        _case(
            "sweep --plot in a read-only dir",
            ["sweep", "w.toml", "--out", "ro", "--serial", "--no-progress", "--plot"],
            "fail",
            codes=(1, 2),  # refused before any work (it cannot be locked), or failed writing
            files={"w.toml": small},
            setup=(
                ("tmpfs", "ro", 4096),
                ("pre", ["sweep", "w.toml", "--out", "ro", "--serial", "--no-progress"]),
                ("readonly", "ro"),
            ),
            timeout=90,
        ),
        _case(
            "sweep corrupted part",
            ["sweep", "w.toml", "--out", "o", "--serial", "--no-progress", "--plot"],
            "ok",
            files={"w.toml": small},
            setup=(("pre", sweep), ("write", "o/part-000000.parquet", "garbage")),
            timeout=90,
        ),
        _case(
            "sweep two runs into one --out",
            sweep,
            "concurrent",
            copies=2,
            files={"w.toml": small},
            timeout=90,
        ),
        _case(
            "sweep lock is a symlink",
            sweep,
            "ok",
            codes=(0, 1, 2),
            files={"w.toml": small},
            setup=(
                ("write", "victim.txt", "keep me\n"),
                ("mkdir", "o"),
                ("symlink", "../victim.txt", "o/.gyrocompass.lock"),
            ),
            unchanged=("victim.txt",),
        ),
    ]
    many = Scenario(
        "sweep-chart.toml",
        {
            "outputs": ["simulate.max_abs_alpha"],
            "chunk": 5,
            "grid": {
                "simulation.duration": ["60 s"],
                "base.course": {"start": "0 deg", "stop": "360 deg", "num": 400},
            },
        },
    )
    for sig in (TERM, HUP, INT):
        cases.append(
            _case(
                f"sweep serial {sig.name} mid-run",
                sweep,
                "interrupt",
                files={"w.toml": many},
                signals=((5.0, sig),),
                keep=("o/part-*",),
                timeout=60,
            )
        )
    cluster = ["sweep", "w.toml", "--out", "o", "--workers", "1", "--no-progress"]
    cases.append(
        _case("sweep local cluster baseline", cluster, "ok", files={"w.toml": small}, timeout=120)
    )
    for sig in (TERM, HUP):
        cases.append(
            _case(
                f"sweep local cluster {sig.name} mid-run",
                cluster,
                "interrupt",
                files={"w.toml": many},
                signals=((12.0, sig),),
                timeout=90,
            )
        )
    return cases


def _design_cases() -> list[Case]:
    design = ["design", "certify.toml"]
    cases = [
        _case("design baseline --json", [*design, "--schuler-latitude", "45deg", "--json"], "ok"),
        _case("design southern latitude", [*design, "--schuler-latitude", "-45deg"], "ok"),
        _case(
            "design --keep pendulosity",
            [*design, "--schuler-latitude", "45deg", "--keep", "pendulosity"],
            "ok",
        ),
        _case("design missing --schuler-latitude", design, "bad", names=("--schuler-latitude",)),
        _case(
            "design --keep bogus",
            [*design, "--schuler-latitude", "45deg", "--keep", "bogus"],
            "bad",
            names=("--keep", "bogus"),
        ),
        _case(
            "design --json > /dev/full",
            [*design, "--schuler-latitude", "45deg", "--json"],
            "fail",
            stdout="devfull",
        ),
        _case(
            "design | head -c5", [*design, "--schuler-latitude", "45deg"], "quiet", stdout="pipe5"
        ),
    ]
    cases += _bad_values(
        "design",
        "--schuler-latitude",
        ["90 deg", "nan deg", "1 kg", "", "1e300 deg", "abc", "45"],
        design,
    )
    for label, edits in {
        "no Earth rate": {"earth.rate": "0 rad/s"},
        "no gravity": {"earth.gravity": "0 m/s^2"},
        "top-heavy rotor": {"pendulum.offset": "-2 mm"},
    }.items():
        for keep in ("spin", "pendulosity"):
            cases.append(
                _case(
                    f"design {label} --keep {keep}",
                    ["design", "s.toml", "--schuler-latitude", "45deg", "--keep", keep],
                    "extreme",
                    files={"s.toml": Scenario("certify.toml", edits)},
                    refuse=EXTREME_REFUSAL + "|schuler|gravity|earth.rate|offset|pendul",
                )
            )
    return cases


def _stream_cases() -> list[Case]:
    out = ["--nmea", "file:o.nmea"]
    fast = ["--duration", "2 s", "--speedup", "0"]
    stream = ["stream", PAPER]
    cases = [
        _case("stream baseline", [*stream, *out, *fast], "ok", keep=("o.nmea",)),
        _case("stream no scenario", ["stream", *out], "bad", names=("SCENARIO",)),
        _case("stream no --nmea", [*stream, *fast], "bad", names=("--nmea",)),
        _case(
            "stream --mode bogus",
            [*stream, *out, *fast, "--mode", "bogus"],
            "bad",
            names=("--mode", "bogus"),
        ),
        _case(
            "stream file in a missing directory",
            [*stream, "--nmea", "file:no/o.nmea", *fast],
            "bad",
            names=("--nmea", "no/o.nmea"),
        ),
        _case(
            "stream file in a read-only directory",
            [*stream, "--nmea", "file:ro/o.nmea", *fast],
            "bad",
            names=("--nmea",),
            setup=(("readonly", "ro"),),
        ),
        _case(
            "stream file full disk",
            [
                *stream,
                "--nmea",
                "file:full/o.nmea",
                "--duration",
                "60 s",
                "--rate",
                "10",
                "--speedup",
                "0",
            ],
            "fail",
            setup=(("tmpfs", "full", 8),),
            keep=("full/o.nmea",),
        ),
    ]
    for option, values in {
        "--rate": ["0", "-1", "nan", "inf", "abc", "1e9", ""],
        "--speedup": ["-1", "nan", "inf", "abc", ""],
        "--duration": ["0 s", "-1 s", "nan s", "10 kg", "1e9 s", "0.01 s", ""],
        "--nmea": [
            "",
            "ftp://x:1",
            "udp://",
            "udp://h",
            "udp://127.0.0.1:0",
            "udp://127.0.0.1:99999",
            "udp://no-such-host.invalid:10110",
            "file:",
        ],
    }.items():
        after = {"--duration": ["--speedup", "0"], "--speedup": ["--duration", "2 s"]}.get(
            option, fast
        )
        before = [*stream, *(out if option != "--nmea" else [])]
        cases += _bad_values("stream", option, values, before, after)
    for sig, label in ((INT, "SIGINT"), (TERM, "SIGTERM"), (HUP, "SIGHUP")):
        cases.append(
            _case(
                f"stream {label} mid-stream",
                [*stream, *out, "--rate", "10"],
                "interrupt",
                signals=((4.0, sig),),
                keep=("o.nmea",),
            )
        )
    return cases


def _errors_cases() -> list[Case]:
    errors = ["errors", SMALL]
    cases = [
        _case("errors baseline --json", [*errors, "--json"], "ok"),
        _case("errors --manoeuvres", [*errors, "--manoeuvres"], "ok"),
        _case("errors --rolling", [*errors, "--rolling"], "ok"),
        _case("errors --plot", [*errors, "--plot", "t.png"], "ok", keep=("t.png",)),
        _case(
            "errors --plot into a missing dir",
            [*errors, "--plot", "no/such/t.png"],
            "fail",
            codes=(1, 2),
        ),
        _case(
            "errors --plot read-only",
            [*errors, "--plot", "ro/t.png"],
            "fail",
            codes=(1, 2),
            setup=(("readonly", "ro"),),
        ),
        _case(
            "errors --plot is a directory",
            [*errors, "--plot", "d"],
            "fail",
            codes=(1, 2),
            setup=(("mkdir", "d"),),
        ),
        _case(
            "errors --rolling-plot full disk",
            [*errors, "--rolling", "--rolling-plot", "full/r.png"],
            "fail",
            setup=(("tmpfs", "full", 8),),
        ),
        _case("errors --json > /dev/full", [*errors, "--json"], "fail", stdout="devfull"),
        _case("errors | head -c5", errors, "quiet", stdout="pipe5"),
        _case(
            "errors --height and --acceleration",
            [*errors, "--rolling", "--height", "1 m", "--acceleration", "0.2 m/s^2"],
            "bad",
            names=("--height", "--acceleration"),
        ),
    ]
    cases += _instrument_cases("errors", ["errors", "s.toml"], ["--rolling"], (0,))
    for option, values in {
        "--latitudes": ["abc", "90", "nan", "", "-95"],
        "--speeds": ["nan", "abc", ""],
        "--courses": ["abc", "nan"],
    }.items():
        cases += _bad_values("errors", option, values, errors)
    # 1e12 kn is within the model; the instrument has no steady state there.
    cases.append(
        _case(
            "errors --speeds 1e12",
            [*errors, "--speeds", "1e12"],
            "extreme",
            refuse="no equilibrium",
        )
    )
    man = [*errors, "--manoeuvres"]
    cases += _bad_values("errors", "--turn-rate", ["0 deg/s", "nan deg/s", "1 kg", ""], man)
    roll = [*errors, "--rolling"]
    cases += _bad_values("errors", "--roll", ["nan deg", "100 deg", "1 kg"], roll)
    cases += _bad_values("errors", "--pitch", ["nan deg", "1 kg"], roll)
    cases += _bad_values("errors", "--periods", ["0", "-1", "abc"], roll)
    cases += _bad_values("errors", "--latitude", ["100 deg", "nan deg"], roll)
    cases += _bad_values("errors", "--acceleration", ["1 kg", "nan m/s^2"], roll)
    measure = [*errors, "--rolling", "--measure", "--periods", "6 10.5 15 20 25"]
    for sig in (TERM, HUP, INT):
        cases.append(
            _case(
                f"errors --measure {sig.name} mid-run",
                measure,
                "interrupt",
                signals=((4.0, sig),),
                timeout=60,
            )
        )
    return cases


def _instrument_cases(
    label: str, argv: list[str], liquid_options: list[str], codes: tuple[int, ...]
) -> list[Case]:
    """The small instrument with a liquid ballistic (a fifth state), top-heavy, and on a
    base with no Earth rate, for a command that takes an instrument as it is."""
    liquid = {"damping.ballistic": "1e-4 N*m/rad", "damping.ballistic_lag": "10 s"}
    return [
        _case(
            f"{label} liquid ballistic{' ' if liquid_options else ''}{' '.join(liquid_options)}",
            [*argv, *liquid_options],
            "ok",
            codes=codes,
            files={"s.toml": Scenario(SMALL, liquid)},
        ),
        _case(
            f"{label} top-heavy rotor",
            argv,
            "extreme",
            files={"s.toml": Scenario(SMALL, {"pendulum.offset": "-3e-5 m"})},
        ),
        _case(
            f"{label} no Earth rate",
            argv,
            "extreme",
            files={"s.toml": Scenario(SMALL, {"earth.rate": "0 rad/s"})},
        ),
    ]


def _certify_cases() -> list[Case]:
    certify = ["certify", SMALL]
    clauses = (0, 1)  # certify-small fails one clause: exit 1 is its normal verdict
    cases = [
        _case("certify baseline --json", [*certify, "--json"], "ok", codes=clauses),
        _case(
            "certify --report",
            [*certify, "--report", "r"],
            "ok",
            codes=clauses,
            keep=("r/report.md",),
        ),
        _case("certify --standard a424", [*certify, "--standard", "a424"], "ok", codes=clauses),
        _case(
            "certify --report read-only",
            [*certify, "--report", "ro/r"],
            "fail",
            codes=(1, 2),
            setup=(("readonly", "ro"),),
        ),
        _case(
            "certify --report is a file",
            [*certify, "--report", "f"],
            "fail",
            codes=(1, 2),
            setup=(("write", "f", "x"),),
        ),
        _case(
            "certify --report full disk",
            [*certify, "--report", "full/r"],
            "fail",
            setup=(("tmpfs", "full", 32),),
        ),
        _case("certify --json > /dev/full", [*certify, "--json"], "fail", stdout="devfull"),
        _case("certify | head -c5", certify, "quiet", stdout="pipe5"),
        _case(
            "certify two reports into one dir",
            [*certify, "--report", "r"],
            "concurrent",
            codes=clauses,
            copies=2,
        ),
    ]
    cases += _bad_values("certify", "--standard", ["bogus", ""], certify)
    cases += _bad_values("certify", "--model", ["bogus", ""], certify)
    cases += _bad_values("certify", "--run-up-error", ["nan deg", "1 kg", "1e9 deg", ""], certify)
    cases += _bad_values("certify", "--latitude", ["100 deg", "nan deg", "1 kg"], certify)
    long_cert = ["certify", "certify.toml", "--report", "r"]
    for sig in (TERM, HUP, INT):
        cases.append(
            _case(
                f"certify {sig.name} mid-run",
                long_cert,
                "interrupt",
                signals=((3.5, sig),),
                keep_stdout=True,
                timeout=60,
            )
        )
    cases += _instrument_cases("certify", ["certify", "s.toml"], [], clauses)
    return cases


def all_cases() -> list[Case]:
    """Every hostile case of the project, in the order the table lists them."""
    return [
        *_main_cases(),
        *_simulate_cases(),
        *_scenario_cases(),
        *_analysis_cases(),
        *_paper_cases(),
        *_stability_cases(),
        *_sweep_cases(),
        *_design_cases(),
        *_errors_cases(),
        *_certify_cases(),
        *_stream_cases(),
    ]


# ---------------------------------------------------------------------------- command line


def _select(cases: list[Case], pattern: str | None) -> list[Case]:
    if not pattern:
        return cases
    wild = pattern if any(c in pattern for c in "*?[") else f"*{pattern}*"
    return [c for c in cases if fnmatch.fnmatch(c.name.lower(), wild.lower())]


def main(argv: Sequence[str] | None = None) -> int:
    """Run the selected cases and print the table; 1 when any case failed."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--only", metavar="PATTERN", help="cases whose name matches (substring or glob)"
    )
    parser.add_argument("--jobs", type=int, default=2, help="cases run at once (default 2)")
    parser.add_argument("--json", metavar="FILE", help="also write the verdicts as JSON")
    parser.add_argument("--list", action="store_true", help="list the cases and exit")
    args = parser.parse_args(argv)
    cases = _select(all_cases(), args.only)
    names = [c.name for c in cases]
    if len(set(names)) != len(names):
        raise SystemExit(
            f"duplicate case names: {sorted({n for n in names if names.count(n) > 1})}"
        )
    if args.list:
        for case in cases:
            print(f"{case.expect:10s} {case.name}")
        print(f"{len(cases)} cases")
        return 0
    verdicts: dict[str, Verdict] = {}
    start = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = {pool.submit(run_case, case): case for case in cases}
        for done, future in enumerate(concurrent.futures.as_completed(futures), 1):
            case = futures[future]
            verdict = judge(case, future.result())
            verdicts[case.name] = verdict
            mark = {True: "pass", False: "FAIL", None: "skip"}[verdict.passed]
            print(
                f"[{done}/{len(cases)}] {mark} {case.name} ({verdict.elapsed_s:.1f} s)",
                file=sys.stderr,
                flush=True,
            )
    ordered = [verdicts[c.name] for c in cases]
    width = max((len(v.name) for v in ordered), default=4)
    print(f"{'case':{width}}  {'expected':10}  {'got':24}  verdict  reason")
    for v in ordered:
        mark = {True: "pass", False: "FAIL", None: "skip"}[v.passed]
        print(f"{v.name:{width}}  {v.expect:10}  {v.got[:24]:24}  {mark:7}  {v.reason}")
    if args.json:
        Path(args.json).write_text(
            json.dumps([dataclasses.asdict(v) for v in ordered], indent=1) + "\n"
        )
    passed = sum(v.passed is True for v in ordered)
    failed = sum(v.passed is False for v in ordered)
    skipped = sum(v.passed is None for v in ordered)
    if skipped:
        print(f"{skipped} skipped (this machine cannot set them up)")
    print(f"({time.monotonic() - start:.0f} s)")
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
