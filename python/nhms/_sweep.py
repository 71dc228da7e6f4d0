"""Sweeps: plant variations x controllers x scenarios (``nhms-sweep``, docs/interfaces.md), on
this machine's cores or on Dask's distributed scheduler."""

from __future__ import annotations

import io
import json
import os
from typing import Any, Mapping, Optional, Union

from . import _files, _nhms
from ._errors import InputError


class SweepRows(list):
    """The rows of a sweep, in nhms-sweep's order, each the dict ``nhms-sweep --jsonl`` writes
    (case, parameters, controller, scenario, windows, u_max_abs, saturated_share, stable,
    fault)."""

    def __init__(self, rows_json: list[str]) -> None:
        super().__init__(json.loads(r) for r in rows_json)
        self._rows_json = rows_json

    def to_csv(self) -> str:
        """The rows as ``nhms-sweep --csv`` writes them."""
        return _nhms.sweep_csv(self._rows_json)

    def to_pandas(self) -> Any:
        """The rows as a pandas DataFrame with nhms-sweep's CSV columns (needs pandas)."""
        import pandas
        return pandas.read_csv(io.StringIO(self.to_csv()))


def _run_case(run_json: str) -> str:
    """One run of a sweep, its row as JSON: what each Dask task calls (the GIL released)."""
    return _nhms.run_sweep_case(run_json)


def sweep(spec: Union[_files.PathLike, Mapping[str, Any]], jobs: Optional[int] = None,
          engine: str = "local", client: Any = None,
          duration: Optional[float] = None) -> SweepRows:
    """Runs a sweep spec as ``nhms-sweep`` does and returns its rows.

    Args:
        spec: a spec file (YAML, config/sweeps/) or the same spec as a dict.
        jobs: runs at once (threads, or a local Dask cluster's worker processes); None: every
            core.
        engine: "local" (threads in this process, the GIL released while C++ runs) or "dask".
        client: with engine="dask", a ``distributed.Client`` to run on; None: a LocalCluster of
            `jobs` single-threaded workers, closed afterwards.
        duration: s per run; None: the spec's, else each scenario's.

    Raises:
        InputError: a spec nhms-sweep refuses, with its one-line message; bad jobs or engine.
    """
    if jobs is None:
        jobs = os.cpu_count() or 1
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise InputError(f"--jobs {jobs!r}: give a whole number >= 1")
    if engine not in ("local", "dask"):
        raise InputError(f"--engine {engine}: give local or dask")
    if client is not None and engine != "dask":
        raise InputError("client: needs engine='dask'")
    if duration is not None and not (isinstance(duration, (int, float)) and duration > 0):
        raise InputError(f"--duration {duration!r}: give a positive number of s")
    if isinstance(spec, Mapping):
        # JSON is YAML: the dict goes through nhms-sweep's own strict reader.
        runs, config = _nhms.plan_sweep_text(json.dumps(spec), "<spec dict>",
                                             float(duration or 0))
    else:
        runs, config = _nhms.plan_sweep_file(os.fspath(spec), float(duration or 0))
    if engine == "local":
        return SweepRows(_nhms.run_sweep_local(runs, config, jobs))
    return SweepRows(_on_dask(runs, jobs, client))


def _on_dask(runs: list[str], jobs: int, client: Any) -> list[str]:
    import distributed
    own = client is None
    if own:
        cluster = distributed.LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True,
                                           host="127.0.0.1", dashboard_address=None)
        client = distributed.Client(cluster)
    try:
        futures = client.map(_run_case, runs, pure=False)
        return client.gather(futures)
    finally:
        if own:
            client.close()
            cluster.close()
