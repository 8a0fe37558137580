"""The README's Python example runs and does what it says."""

import math
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_readme_python_example_runs() -> None:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert blocks, "the README has a Python example"
    namespace: dict[str, object] = {}
    exec(compile(blocks[0], "README.md", "exec"), namespace)
    trajectory = namespace["trajectory"]
    assert trajectory.completed  # type: ignore[attr-defined]
    assert math.isclose(trajectory.t[-1], 1.0)  # type: ignore[attr-defined]
