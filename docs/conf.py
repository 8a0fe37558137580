"""Sphinx configuration of the gyrocompass documentation site.

Built by ``python3 tools/dev.py docs`` into ``docs/_build/html`` with warnings as
errors.  Everything the site needs is installed by the project (no network at build or
reading time): MathJax comes with the site, and the cross-links to NumPy, SciPy, heyoka,
pint and the standard library come from the inventories in ``docs/_intersphinx``
(``tools/intersphinx_inventories.py`` writes them).
"""

from __future__ import annotations

import os
import sys
from importlib.metadata import version as _installed_version
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))
sys.path.insert(0, str(HERE / "gallery"))  # the scripts' _examples.py
# The gallery's scripts and the API pages import matplotlib: no screen, no cache in $HOME.
os.environ.setdefault("MPLBACKEND", "Agg")

project = "gyrocompass"
author = "The gyrocompass developers"
copyright = "2026, the gyrocompass developers"
release = _installed_version("gyrocompass")

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.intersphinx",
    "sphinx.ext.mathjax",
    "sphinx-mathjax-offline",
    "sphinx_gallery.gen_gallery",
    "gyrocompass_docs",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "README.md", "gallery/README.txt", "**/GALLERY_HEADER.rst"]
myst_heading_anchors = 3
myst_enable_extensions = ["colon_fence", "deflist"]

# numpydoc docstrings, read by napoleon.
napoleon_google_docstring = False
napoleon_numpy_docstring = True
napoleon_use_rtype = False
napoleon_use_ivar = False  # Attributes as attribute entries, each its own target
autodoc_typehints = "signature"
autodoc_member_order = "bysource"
autodoc_default_options = {"members": True, "undoc-members": False, "show-inheritance": False}
python_use_unqualified_type_names = True
add_module_names = False  # "ModelChoice", under the page of its package

intersphinx_mapping = {
    name: (url, str(HERE / "_intersphinx" / f"{name}.inv"))
    for name, url in {
        "python": "https://docs.python.org/3/",
        "numpy": "https://numpy.org/doc/stable/",
        "scipy": "https://docs.scipy.org/doc/scipy/",
        "heyoka": "https://bluescarni.github.io/heyoka.py/",
        "pint": "https://pint.readthedocs.io/en/stable/",
        "pandas": "https://pandas.pydata.org/docs/",
        "xarray": "https://docs.xarray.dev/en/stable/",
        "matplotlib": "https://matplotlib.org/stable/",
    }.items()
}

sphinx_gallery_conf = {
    "examples_dirs": "gallery",
    "gallery_dirs": "auto_examples",
    "filename_pattern": r"/plot_",
    "ignore_pattern": r"(__init__|_examples)\.py",
    "within_subsection_order": "FileNameSortKey",
    "download_all_examples": False,
    "remove_config_comments": True,
    "min_reported_time": 0,
    "abort_on_example_error": True,
    "matplotlib_animations": False,
    "reset_modules": ("matplotlib",),
    "capture_repr": (),  # what the scripts print is shown, not the repr of a last expression
}

html_theme = "pydata_sphinx_theme"
html_title = f"gyrocompass {release}"
html_static_path: list[str] = []
html_theme_options = {
    "navigation_depth": 2,
    "show_toc_level": 2,
    "footer_start": ["copyright"],
    "secondary_sidebar_items": ["page-toc"],
}
html_show_sourcelink = False
