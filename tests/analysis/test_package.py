"""The analysis package exports its names, the SymPy-based ones on first use."""

import pytest


def test_lazy_names_of_the_analysis_package_resolve() -> None:
    import gyrocompass.analysis as analysis

    for name in analysis.__all__:
        assert getattr(analysis, name) is not None
    with pytest.raises(AttributeError, match="no attribute 'nonexistent'"):
        analysis.nonexistent  # noqa: B018
