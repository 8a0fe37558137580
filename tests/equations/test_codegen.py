"""The committed generated module is exactly what the derivation produces today."""

from gyrocompass.equations import codegen


def test_generated_module_is_up_to_date() -> None:
    committed = codegen.GENERATED.read_text(encoding="utf-8")
    assert committed == codegen.generate_source(), (
        "equations/_generated.py is stale: run `python -m gyrocompass.equations.codegen`"
    )
