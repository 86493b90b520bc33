"""Packaging: the `cdm_console` packages, plus the top-level robots/ and static/ mapped into the package.

`robots/` and `static/` stay at the top of the repository (they are the robot files and the
console's static files); a built wheel carries them as `cdm_console/robots/` and
`cdm_console/static/`, which `cdm_console.resources` finds. Everything else is in pyproject.toml.
"""

from setuptools import find_packages, setup

DATA = {"cdm_console.robots": "robots", "cdm_console.static": "static"}

setup(
    packages=[*find_packages(include=["cdm_console", "cdm_console.*"]), *DATA],
    package_dir=DATA,
    package_data={name: ["**/*"] for name in DATA},
)
