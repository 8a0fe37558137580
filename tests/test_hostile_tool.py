"""The judge of tools/hostile.py, run on small stand-in commands instead of gyrocompass."""

from __future__ import annotations

import importlib.util
import signal
import sys
from pathlib import Path

import pytest

_PATH = Path(__file__).resolve().parent.parent / "tools" / "hostile.py"
_SPEC = importlib.util.spec_from_file_location("hostile", _PATH)
assert _SPEC is not None and _SPEC.loader is not None
hostile = importlib.util.module_from_spec(_SPEC)
sys.modules["hostile"] = hostile  # dataclasses look their module up while the class is made
_SPEC.loader.exec_module(hostile)


def _verdict(code: str, expect: str, **kw):
    case = hostile.Case(
        name="stand-in", argv=(), expect=expect, command=(sys.executable, "-c", code), **kw
    )
    return hostile.judge(case, hostile.run_case(case))


REFUSAL = (
    "import sys; sys.stderr.write('x.toml: --duration: must be positive; got -1 s\\n'); sys.exit(2)"
)


def test_a_one_line_refusal_naming_the_option_passes():
    verdict = _verdict(REFUSAL, "bad", names=("--duration", "-1"))
    assert verdict.passed, verdict.reason


def test_a_traceback_fails_even_with_the_right_exit_status():
    verdict = _verdict("int('x')", "fail")  # exit 1, as a failed computation should
    assert verdict.passed is False
    assert "traceback" in verdict.reason


def test_a_refusal_that_names_another_option_fails():
    verdict = _verdict(REFUSAL, "bad", names=("--output-step", "-1"))
    assert verdict.passed is False
    assert "'--output-step'" in verdict.reason


def test_a_value_may_be_named_in_the_units_it_is_checked_in():
    message = "import sys; sys.stderr.write('--output-step: must be positive; got -0.001 s\\n')"
    verdict = _verdict(message + "; sys.exit(2)", "bad", names=("--output-step", "-1 ms"))
    assert verdict.passed, verdict.reason


def test_a_hidden_temporary_file_left_behind_fails():
    verdict = _verdict("open('.out.csv.1.tmp', 'w').close()", "ok")
    assert verdict.passed is False
    assert ".out.csv.1.tmp" in verdict.reason


def test_a_child_left_running_is_found_and_killed():
    code = "import subprocess; subprocess.Popen(['sleep', '30'])"
    verdict = _verdict(code, "ok")
    assert verdict.passed is False
    assert "sleep 30" in verdict.reason


HANDLER = (
    "import signal, sys, time\n"
    "def stop(sig, frame):\n"
    "    sys.stderr.write('interrupted by SIGTERM at t = 1 s\\n'); sys.exit(130)\n"
    "signal.signal(signal.SIGTERM, stop)\n"
    "time.sleep(20)\n"
)


@pytest.mark.parametrize(
    ("code", "passed"), [(HANDLER, True), ("import time; time.sleep(20)", False)]
)
def test_an_interruption_needs_a_handler_and_exit_130(code, passed):
    # 2 s: long after the stand-in has set its handler (a bare interpreter starts in ~50 ms)
    verdict = _verdict(code, "interrupt", signals=((2.0, signal.SIGTERM),), timeout=20)
    assert verdict.passed is passed, verdict.reason
    if not passed:
        assert "died of the signal" in verdict.reason
