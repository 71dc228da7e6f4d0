"""The models and configs the package's defaults name, found as nhms's programs find them."""

from __future__ import annotations

import os
from typing import Optional, Union

from . import _nhms

PathLike = Union[str, "os.PathLike[str]"]


def model_path(model: Optional[PathLike]) -> str:
    """The model file to load: `model`, or the shipped models/nhms.xml."""
    return os.fspath(model) if model is not None else _nhms.project_file("models/nhms.xml")


def config_path(config: Optional[PathLike]) -> str:
    """The controller config to read: `config`, or the shipped config/controllers.yaml."""
    if config is not None:
        return os.fspath(config)
    return _nhms.project_file("config/controllers.yaml")
