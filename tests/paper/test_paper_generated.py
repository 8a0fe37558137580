"""The committed table of the printed equations' differences is what the symbolic
comparison gives today."""

from gyrocompass.paper import codegen


def test_generated_module_is_up_to_date() -> None:
    committed = codegen.GENERATED.read_text(encoding="utf-8")
    assert committed == codegen.generate_source(), (
        "paper/_generated.py is stale: run `python -m gyrocompass.paper.codegen`"
    )
