"""Where the gallery's scripts find the project's scenario files.

The scripts run from the documentation's build (which puts this folder on the path) and
on their own (Python puts a script's folder on the path): either way the ``examples/``
folder of the checkout lies above this file.
"""

from pathlib import Path

#: The project's ``examples/`` folder.
EXAMPLES = next(
    folder / "examples"
    for folder in Path(__file__).resolve().parents
    if (folder / "examples" / "paper.toml").is_file()
)
