"""The README's Python example runs and does what it says; the docs' figures and
examples are what the code gives."""

import ast
import math
import re
from pathlib import Path

import pytest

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


def _toml_blocks(text: str) -> list[str]:
    return re.findall(r"```toml\n(.*?)```", text, flags=re.S)


def test_sweep_files_of_the_docs_are_the_example_and_a_valid_file(tmp_path: Path) -> None:
    from gyrocompass.sweep import load_sweep

    text = (ROOT / "docs" / "sweeps.md").read_text(encoding="utf-8")
    chart, complete = _toml_blocks(text)[:2]
    assert chart == (ROOT / "examples" / "sweep-chart.toml").read_text(encoding="utf-8")
    # The complete file is read by the loader as it stands (its base scenario beside it),
    # with the number of points the text gives.
    (tmp_path / "paper.toml").write_bytes((ROOT / "examples" / "paper.toml").read_bytes())
    (tmp_path / "design-study.toml").write_text(complete, encoding="utf-8")
    sweep = load_sweep(tmp_path / "design-study.toml")
    assert (sweep.name, sweep.samples, sweep.n_points) == ("design-study", 4, 720)
    assert "= 720 here" in text


def test_the_floquet_oracle_imports_nothing_of_the_averaging() -> None:
    # docs/stability.md: the oracle shares nothing with the averaging but the equations.
    tree = ast.parse((ROOT / "tests" / "floquet_oracle.py").read_text(encoding="utf-8"))
    imported = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            imported |= {f"{node.module}.{a.name}" for a in node.names}
        elif isinstance(node, ast.Import):
            imported |= {a.name for a in node.names}
    ours = {name for name in imported if name.startswith("gyrocompass")}
    assert ours == {
        "gyrocompass.analysis.steady.linearise.Conditions",
        "gyrocompass.analysis.steady.equilibrium.equilibrium",
        "gyrocompass.model.Scenario",
    }


def test_architecture_names_every_analysis_module() -> None:
    # docs/ARCHITECTURE.md has a paragraph per analysis package naming each of its modules.
    text = (ROOT / "docs" / "ARCHITECTURE.md").read_text(encoding="utf-8")
    folder = ROOT / "src" / "gyrocompass" / "analysis"
    modules = sorted(
        p.name for p in folder.glob("*/**/*.py") if p.name not in ("__init__.py", "_generated.py")
    )
    assert len(modules) > 20, folder
    assert [m for m in modules if f"`{m}`" not in text] == []


def test_certify_prints_what_the_docs_show(capsys: pytest.CaptureFixture[str]) -> None:
    # docs/certification.md shows the output of certify on examples/certify-small.toml;
    # every line but the suite's own time must be what the command prints now.
    from gyrocompass.cli.main import main

    text = (ROOT / "docs" / "certification.md").read_text(encoding="utf-8")
    start = text.index("```\nsmall: IMO A.821(19)") + 4
    shown = text[start : text.index("```", start)]
    assert (
        main(
            [
                "certify",
                str(ROOT / "examples" / "certify-small.toml"),
                "--quick",
                "--standard",
                "a821",
            ]
        )
        == 0
    )
    printed = capsys.readouterr().out

    def untimed(block: str) -> list[str]:
        return [re.sub(r"\(\d+ s\)$", "(N s)", line) for line in block.strip().splitlines()]

    assert untimed(printed) == untimed(shown)
    # Judged on the whole record the small rotor settles while rolling at 4.63 h (on three
    # readings alone it "settled" at 1.35 h and then read out of the band).
    assert "settling while rolling and pitching: measured 4.63 h" in printed
    assert "(4.63 h for the small rotor, 4.88 h for the paper's rotor)" in text


@pytest.mark.slow  # the paper's rotor's rolling run-ups: about 15 s of CPU
def test_the_paper_rotor_settles_while_rolling_as_the_docs_say(
    capsys: pytest.CaptureFixture[str],
) -> None:
    from gyrocompass.cli.main import main

    assert (
        main(["certify", str(ROOT / "examples" / "certify.toml"), "--quick", "--standard", "a821"])
        == 0
    )
    assert (
        "PASS           settling while rolling and pitching: measured 4.88 h, limit 6 h, margin "
        "1.12 h (IMO A.821(19) 4.2.1; averaged model)"
    ) in capsys.readouterr().out


def test_a_swell_sets_the_averaged_models_steps() -> None:
    # docs/voyages.md: a day of examples/voyage.toml takes 32 301 Taylor steps with its
    # 8-s heave (about three a heave period) and 53 without it.  The step sizes are the
    # integrator's, so they may differ in a step or two between processors: 1 %.
    from dataclasses import replace

    from gyrocompass import simulate
    from gyrocompass.io import load_scenario

    voyage = load_scenario(ROOT / "examples" / "voyage.toml")
    calm = replace(voyage, base=replace(voyage.base, harmonics=()))
    heaving = simulate(voyage, duration=86400.0, model="averaged", output_step=3600.0)
    assert heaving.steps == pytest.approx(32301, rel=0.01)
    assert simulate(calm, duration=86400.0, model="averaged", output_step=3600.0).steps < 100


def test_readme_drift_figures_are_the_reproductions() -> None:
    # The README's "What the reproduction finds": the complete second-order average
    # against the exact drift, as percentages rounded as printed there.
    from gyrocompass.paper.reproduce import reproduce_paper

    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    rep = reproduce_paper()
    runs = rep.runs
    # (percent, half a unit of its last printed digit)
    printed = {"alpha": ((2.4, 0.05), (1.0, 0.05)), "beta": ((0.12, 0.005), (0.2, 0.05))}
    for which, label in (("alpha", "α̇0"), ("beta", "β̇0")):
        window, start = printed[which]
        azimuth = rep.row(f"⟨α̇2⟩ / {label}², complete second order")
        assert azimuth.recomputed is not None and azimuth.exact is not None
        assert abs(azimuth.recomputed / azimuth.exact - 1) < 3e-4  # "to 0.03%"
        tilt = rep.row(f"⟨β̇2⟩ / {label}², complete second order")
        assert tilt.recomputed is not None and tilt.exact is not None
        full = getattr(runs, f"drift_{which}").beta_even
        half = getattr(runs, f"drift_{which}_half").beta_even
        at_start = 2 * half.slope - full.slope
        assert 100 * abs(tilt.recomputed / tilt.exact - 1) == pytest.approx(
            window[0], abs=window[1]
        )
        assert 100 * abs(tilt.recomputed * 0.01**2 / at_start - 1) == pytest.approx(
            start[0], abs=start[1]
        )
    assert "0.03%" in readme and "2.4% and 0.12%" in readme and "1.0% and 0.2%" in readme
