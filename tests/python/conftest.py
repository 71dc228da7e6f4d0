"""The package as the build made it: <build>/python on the path (NHMS_BUILD_DIR, default
<source>/build), the build's programs beside it for comparisons."""

import os
import pathlib
import sys

import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
BUILD_DIR = pathlib.Path(os.environ.get("NHMS_BUILD_DIR", SOURCE_DIR / "build"))
sys.path.insert(0, str(BUILD_DIR / "python"))
sys.path.insert(0, str(SOURCE_DIR / "examples" / "python"))


@pytest.fixture
def program():
    """The path of one of the build's programs, e.g. program("nhms-run")."""
    def path(name):
        p = BUILD_DIR / "bin" / name
        if not p.exists():
            pytest.fail(f"{p} is not built")
        return str(p)
    return path
