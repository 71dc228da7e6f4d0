#!@NHMS_TUNE_PYTHON@
"""nhms-tune: robust tuning of a controller's config keys with CMA-ES over a sweep's cases.

Usage: nhms-tune SPEC.yaml [--out DIR] [--journal FILE] [--jobs N] [--engine local|dask]
                 [--scheduler ADDR] [--progress]

docs/control.md "Robust tuning: nhms-tune" says what it minimises and why; docs/interfaces.md has
the flags and exit codes. Each evaluation is one `nhms-sweep --jsonl` of the tuning spec's cases
with the candidate's keys given by --set, so every run is the sweep engine's (local threads or
Dask) and a plant that diverges is a row, not a crash of the tuner. The CMA-ES is the `cma`
package's, seeded; every evaluation is one line of the journal, and a rerun with the same spec
and seed takes the evaluations it finds there instead of running them again.
"""
import argparse
import concurrent.futures
import hashlib
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

PROGRAM = "nhms-tune"
EXIT_INPUT = 2
EXIT_FAULT = 3

# Where this program was built from and what it runs, found when the build was configured.
SOURCE_DIR = Path("@PROJECT_SOURCE_DIR@")
PLOT_PYTHON = "@NHMS_PLOT_PYTHON@"  # Debian's python3 with matplotlib; empty: no plot
HERE = Path(__file__).resolve().parent
SWEEP_BINARY = HERE / "nhms-sweep"

METRICS = ("mpa", "apa", "rms", "max")
AGGREGATES = ("worst", "mean", "quantile")
# The objective of a candidate that is not feasible (docs/control.md): above any feasible figure
# (errors in metres, far below 1 m on a cylinder of this stroke), lower the fewer cases fail, and
# among as many failing the lower the better their own figures, so that CMA-ES is led back
# towards the feasible region even where every candidate near it fails the same case.
INFEASIBLE_BASE = 1.0
# The failing runs' metric is capped below 1 m so that it never outweighs one more failing run.
INFEASIBLE_TIE_CAP = 0.999


class InputError(Exception):
    """Bad input: one line naming the thing, exit 2."""


class RunFault(Exception):
    """Something that ran failed: exit 3."""


def project_file(relative):
    """A path as the other programs find project files: as given (absolute, or below the working
    directory), else in the installed share/nhms, else in the source tree."""
    path = Path(relative)
    if path.is_absolute() or path.exists():
        return path.resolve() if path.exists() else path
    for root in (HERE.parent / "share" / "nhms", SOURCE_DIR):
        if (root / relative).exists():
            return (root / relative).resolve()
    return path


def load_yaml(path, what):
    import yaml

    try:
        text = Path(path).read_text()
    except OSError as e:
        raise InputError(f"{what} {path}: cannot read it ({e.strerror})") from None
    try:
        return yaml.safe_load(text), text
    except yaml.YAMLError as e:
        where = getattr(e, "problem_mark", None)
        line = f" (line {where.line + 1})" if where is not None else ""
        problem = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise InputError(f"{what} {path}: malformed YAML{line}: {problem}") from None


def require_map(node, where, allowed, required=()):
    if not isinstance(node, dict):
        raise InputError(f"{where}: must be a mapping")
    for key in node:
        if key not in allowed:
            raise InputError(f"{where}: '{key}' is not a known key (expected: "
                             f"{', '.join(allowed)})")
    for key in required:
        if key not in node:
            raise InputError(f"{where}: '{key}' is missing")


def number(node, where, positive=False):
    if isinstance(node, bool) or not isinstance(node, (int, float)):
        if isinstance(node, str):
            try:
                node = float(node)  # PyYAML reads 1e-6 (no dot) as a string
            except ValueError:
                raise InputError(f"{where}: must be a number (got '{node}')") from None
        else:
            raise InputError(f"{where}: must be a number (got {node!r})")
    value = float(node)
    if not math.isfinite(value):
        raise InputError(f"{where}: must be finite (got {value})")
    if positive and value <= 0:
        raise InputError(f"{where}: must be > 0 (got {value})")
    return value


def config_value(config, key, config_path):
    """The number at dotted `key` of the controller config, or InputError naming it."""
    node = config
    walked = []
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            have = f" ({'.'.join(walked) or 'the file'} has: {', '.join(node)})" \
                if isinstance(node, dict) else ""
            raise InputError(f"keys: '{key}' is not a key of {config_path}{have}")
        node = node[part]
        walked.append(part)
    if isinstance(node, dict) or isinstance(node, list):
        raise InputError(f"keys: '{key}' of {config_path} is not a single number")
    return number(node, f"keys: '{key}' in {config_path}")


class Key:
    """One tuned key: its bounds, its scale and where CMA-ES starts it."""

    def __init__(self, name, lo, hi, log, start):
        self.name, self.lo, self.hi, self.log, self.start = name, lo, hi, log, start

    def value(self, unit):
        """The key's value at `unit` in [0, 1]."""
        unit = min(1.0, max(0.0, float(unit)))
        if self.log:
            return math.exp(math.log(self.lo) + unit * (math.log(self.hi) - math.log(self.lo)))
        return self.lo + unit * (self.hi - self.lo)

    def unit(self, value):
        if self.log:
            return (math.log(value) - math.log(self.lo)) / (math.log(self.hi) - math.log(self.lo))
        return (value - self.lo) / (self.hi - self.lo)


class TuneSpec:
    """What `nhms-tune SPEC.yaml` tunes (docs/interfaces.md has the format)."""

    def __init__(self, path):
        root, self.text = load_yaml(path, "spec")
        self.source = str(path)
        if root is None:
            raise InputError(f"spec {path}: is empty")
        require_map(root, f"spec {path}",
                    ("controller", "sweep", "held_out", "duration", "keys", "objective",
                     "constraints", "optimizer"),
                    ("controller", "sweep", "keys"))
        if not isinstance(root["controller"], str) or not root["controller"]:
            raise InputError(f"spec {path}: 'controller' must be a controller's name")
        self.controller = root["controller"]
        self.sweep = self._spec_file(root, "sweep")
        self.held_out = self._spec_file(root, "held_out") if "held_out" in root else None
        self.duration = number(root["duration"], f"spec {path}: 'duration'", positive=True) \
            if "duration" in root else None

        self.sweep_root, self.sweep_text = load_yaml(self.sweep, "sweep")
        if not isinstance(self.sweep_root, dict):
            raise InputError(f"sweep {self.sweep}: must be a mapping (an nhms-sweep spec)")
        self.config_path = project_file(self.sweep_root.get("controller_config",
                                                            "config/controllers.yaml"))
        self.config, self.config_text = load_yaml(self.config_path, "controller config")
        if self.held_out is not None:
            self.held_out_root, self.held_out_text = load_yaml(self.held_out, "held_out")
            if not isinstance(self.held_out_root, dict):
                raise InputError(f"held_out {self.held_out}: must be a mapping")
            other = project_file(self.held_out_root.get("controller_config",
                                                        "config/controllers.yaml"))
            if other != self.config_path:
                raise InputError(f"held_out {self.held_out}: controller_config {other} is not "
                                 f"the tuning sweep's {self.config_path}")

        keys = root["keys"]
        if not isinstance(keys, dict) or not keys:
            raise InputError(f"spec {path}: 'keys' must map each tuned key to its bounds")
        self.keys = []
        for name, bounds in keys.items():
            where = f"spec {path}: keys: '{name}'"
            require_map(bounds, where, ("lo", "hi", "scale", "start"), ("lo", "hi"))
            lo = number(bounds["lo"], f"{where}: lo")
            hi = number(bounds["hi"], f"{where}: hi")
            if lo >= hi:
                raise InputError(f"{where}: lo {lo:g} must be below hi {hi:g}")
            scale = bounds.get("scale", "linear")
            if scale not in ("linear", "log"):
                raise InputError(f"{where}: scale must be linear or log (got {scale!r})")
            if scale == "log" and lo <= 0:
                raise InputError(f"{where}: scale log needs lo > 0 (got {lo:g})")
            current = config_value(self.config, name, self.config_path)
            start = number(bounds["start"], f"{where}: start") if "start" in bounds else current
            if not lo <= start <= hi:
                raise InputError(f"{where}: start {start:g} is outside [{lo:g}, {hi:g}]")
            self.keys.append(Key(name, lo, hi, scale == "log", start))

        objective = root.get("objective", {})
        require_map(objective, f"spec {path}: objective", ("metric", "window", "over_cases",
                                                           "quantile"))
        self.metric = objective.get("metric", "mpa")
        if self.metric not in METRICS:
            raise InputError(f"spec {path}: objective: metric must be one of "
                             f"{', '.join(METRICS)} (got {self.metric!r})")
        self.window = str(objective.get("window", "0-9"))
        self.over_cases = objective.get("over_cases", "worst")
        if self.over_cases not in AGGREGATES:
            raise InputError(f"spec {path}: objective: over_cases must be one of "
                             f"{', '.join(AGGREGATES)} (got {self.over_cases!r})")
        self.quantile = None
        if self.over_cases == "quantile":
            if "quantile" not in objective:
                raise InputError(f"spec {path}: objective: over_cases quantile needs 'quantile'")
            self.quantile = number(objective["quantile"], f"spec {path}: objective: quantile")
            if not 0 <= self.quantile <= 1:
                raise InputError(f"spec {path}: objective: quantile must be in [0, 1]")
        elif "quantile" in objective:
            raise InputError(f"spec {path}: objective: 'quantile' needs over_cases quantile")

        constraints = root.get("constraints", {})
        require_map(constraints, f"spec {path}: constraints", ("saturated_share",))
        self.saturated_share = number(constraints.get("saturated_share", 0.0),
                                      f"spec {path}: constraints: saturated_share")
        if not 0 <= self.saturated_share <= 1:
            raise InputError(f"spec {path}: constraints: saturated_share must be in [0, 1]")

        optimizer = root.get("optimizer", {})
        require_map(optimizer, f"spec {path}: optimizer",
                    ("seed", "evaluations", "population", "sigma"))
        self.seed = self._whole(optimizer.get("seed", 1), "optimizer: seed", 1)
        self.evaluations = self._whole(optimizer.get("evaluations", 48), "optimizer: evaluations",
                                       1)
        self.population = self._whole(optimizer["population"], "optimizer: population", 2) \
            if "population" in optimizer else None
        self.sigma = number(optimizer.get("sigma", 0.25), f"spec {path}: optimizer: sigma",
                            positive=True)
        if self.sigma > 1:
            raise InputError(f"spec {path}: optimizer: sigma is a share of each key's range, "
                             f"<= 1 (got {self.sigma:g})")

    def _spec_file(self, root, key):
        if not isinstance(root[key], str) or not root[key]:
            raise InputError(f"spec {self.source}: '{key}' must be a sweep spec's path")
        path = project_file(root[key])
        if not path.exists():
            raise InputError(f"spec {self.source}: {key} {root[key]}: no such file")
        return path

    def _whole(self, node, what, lo):
        value = number(node, f"spec {self.source}: {what}")
        if value != int(value) or value < lo:
            raise InputError(f"spec {self.source}: {what} must be a whole number >= {lo}")
        return int(value)

    def objective_text(self):
        over = f"quantile {self.quantile:g}" if self.over_cases == "quantile" else self.over_cases
        return f"{over} {self.metric.upper()} {self.window} over the cases"

    def digest(self):
        """What the journal's evaluations depend on: the specs, the config, the model."""
        h = hashlib.sha256()
        model = project_file(self.sweep_root.get("model", "models/nhms.xml"))
        for text in (self.text, self.sweep_text, getattr(self, "held_out_text", ""),
                     self.config_text, model.read_bytes().decode(errors="replace")):
            h.update(hashlib.sha256(text.encode()).digest())
        return h.hexdigest()


def derived_sweep(root, controller, work_dir, name):
    """The sweep spec for the tuned controller alone, with its files made absolute so that it
    runs from `work_dir` (and on any Dask worker that shares the file system)."""
    import yaml

    spec = dict(root)
    spec["controllers"] = [controller]
    for key in ("model", "controller_config"):
        if key in spec:
            spec[key] = str(project_file(spec[key]))
    if "scenarios" in spec and isinstance(spec["scenarios"], list):
        spec["scenarios"] = [str(project_file(s)) if project_file(s).exists() else s
                             for s in spec["scenarios"]]
    path = Path(work_dir) / name
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


class Evaluator:
    """Runs one config (the tuned keys' values) over a sweep's cases with nhms-sweep."""

    def __init__(self, args, spec, work_dir):
        self.args, self.spec, self.work_dir = args, spec, work_dir
        self.sweeps = {"tuning": derived_sweep(spec.sweep_root, spec.controller, work_dir,
                                               "tuning.yaml")}
        if spec.held_out is not None:
            self.sweeps["held_out"] = derived_sweep(spec.held_out_root, spec.controller,
                                                    work_dir, "held_out.yaml")

    def run(self, which, values, jobs):
        """(rows, refused): the rows of the sweep, or None and nhms-sweep's line when the config
        refuses these values (exit 2 of nhms-sweep)."""
        fd, rows_path = tempfile.mkstemp(suffix=".jsonl", dir=self.work_dir)
        os.close(fd)
        command = [str(SWEEP_BINARY), str(self.sweeps[which]), "--jsonl", rows_path,
                   "--jobs", str(jobs)]
        if self.spec.duration is not None:
            command += ["--duration", repr(self.spec.duration)]
        if self.args.engine == "dask":
            command += ["--engine", "dask"]
            if self.args.scheduler:
                command += ["--scheduler", self.args.scheduler]
        for override in overrides(self.spec.keys, values):
            command += ["--set", override]
        try:
            done = subprocess.run(command, capture_output=True, text=True)
            said = (done.stderr.strip().splitlines() or ["(nothing on stderr)"])[-1]
            if done.returncode == EXIT_INPUT:
                return None, said
            if done.returncode != 0:
                raise RunFault(f"nhms-sweep exited {done.returncode} on {which} with "
                               f"{' '.join(overrides(self.spec.keys, values))}: {said}")
            with open(rows_path) as f:
                return [json.loads(line) for line in f if line.strip()], None
        finally:
            os.unlink(rows_path)


def overrides(keys, values):
    # repr: the shortest text that reads back as the same double, so --set is exact.
    return [f"{k.name}={float(v)!r}" for k, v in zip(keys, values)]


def score(spec, rows, refused, cases):
    """(objective, feasible, violations, per-case figures) of one evaluation's rows."""
    if rows is None:
        return INFEASIBLE_BASE + cases + INFEASIBLE_TIE_CAP, False, [f"config refused: {refused}"], []
    figures, violations, values, failing = [], [], [], []
    for row in rows:
        window = (row.get("windows") or {}).get(spec.window)
        problems = []
        if row.get("fault"):
            problems.append(f"fault: {row['fault']}")
        if row.get("stable") is not True:
            judged = "not judged stable" if row.get("stable") is None else "unstable"
            reason = row.get("stability")
            problems.append(f"{judged}{f' ({reason})' if reason else ''}")
        if row.get("saturated_share", 0.0) > spec.saturated_share:
            problems.append(f"saturated {row['saturated_share']:.3g} > "
                            f"{spec.saturated_share:g}")
        value = None if window is None else window.get(spec.metric)
        if value is None and not row.get("fault"):
            raise InputError(f"spec {spec.source}: objective: window {spec.window} is not covered "
                             f"by the runs (rows have: {', '.join(row.get('windows') or {})})")
        figures.append({"case": row["case"], "scenario": row["scenario"],
                        "window": window, "u_max_abs": row.get("u_max_abs"),
                        "saturated_share": row.get("saturated_share"),
                        "stable": row.get("stable"), "problems": problems})
        if problems:
            violations.append(f"{row['case']} x {row['scenario']}: {'; '.join(problems)}")
            failing.append(INFEASIBLE_TIE_CAP if value is None else min(value, INFEASIBLE_TIE_CAP))
        else:
            values.append(value)
    if violations:
        tie = math.fsum(failing) / len(failing)
        return INFEASIBLE_BASE + len(violations) + tie, False, violations, figures
    return aggregate(spec, values), True, [], figures


def aggregate(spec, values):
    if spec.over_cases == "worst":
        return max(values)
    if spec.over_cases == "mean":
        return math.fsum(values) / len(values)
    ordered = sorted(values)  # linear interpolation between order statistics (numpy's default)
    position = spec.quantile * (len(ordered) - 1)
    below = math.floor(position)
    above = min(below + 1, len(ordered) - 1)
    return ordered[below] + (position - below) * (ordered[above] - ordered[below])


class Journal:
    """JSON lines: a header naming what the evaluations depend on, then one line per evaluation.
    Evaluations are looked up by (which cases, the exact --set values)."""

    def __init__(self, path, digest, seed):
        self.path = Path(path)
        self.done = {}
        header = {"nhms_tune_journal": 1, "digest": digest, "seed": seed}
        if self.path.exists() and self.path.stat().st_size > 0:
            with open(self.path) as f:
                lines = f.read().splitlines()
            try:
                first = json.loads(lines[0])
            except ValueError:
                raise InputError(f"--journal {path}: not a journal of nhms-tune") from None
            if first.get("nhms_tune_journal") != 1:
                raise InputError(f"--journal {path}: not a journal of nhms-tune")
            if first != header:
                raise InputError(f"--journal {path}: written for another spec, config, model or "
                                 f"seed (give another --journal to start afresh)")
            kept = len(lines)
            for number_, line in enumerate(lines[1:], start=2):
                try:
                    record = json.loads(line)
                except ValueError:
                    if number_ == len(lines):
                        kept -= 1  # the last line of a run that was stopped while writing it
                        break
                    raise InputError(f"--journal {path}: line {number_} is not JSON") from None
                self.done[(record["which"], tuple(record["set"]))] = record
            # Rewritten whole lines only, so that what is appended starts on a line of its own.
            self.path.write_text("".join(line + "\n" for line in lines[:kept]))
            self.file = open(self.path, "a")
        else:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self.file = open(self.path, "w")
            self.file.write(json.dumps(header) + "\n")
            self.file.flush()
        self.reused = 0

    def find(self, which, sets):
        record = self.done.get((which, tuple(sets)))
        if record is not None:
            self.reused += 1
        return record

    def add(self, record):
        self.done[(record["which"], tuple(record["set"]))] = record
        self.file.write(json.dumps(record) + "\n")
        self.file.flush()


class Progress:
    """One line on stderr: evaluations done, the best so far, the rate, the time left."""

    def __init__(self, total, always):
        self.total, self.count, self.best = total, 0, math.inf
        self.start = time.monotonic()
        self.terminal = sys.stderr.isatty()
        self.always = always

    def done(self, objective, feasible, generation):
        self.count += 1
        if feasible:
            self.best = min(self.best, objective)
        if not (self.terminal or self.always):
            return
        elapsed = time.monotonic() - self.start
        left = elapsed / self.count * max(0, self.total - self.count)
        best = f"{self.best:.4g}" if math.isfinite(self.best) else "none feasible"
        line = (f"{PROGRAM}: {self.count}/{self.total} evaluations (generation {generation}), "
                f"best {best}, {elapsed / self.count:.1f} s each, {left:.0f} s left")
        sys.stderr.write(("\r" + line + "\033[K") if self.terminal else line + "\n")
        sys.stderr.flush()

    def close(self):
        if self.terminal and self.count:
            sys.stderr.write("\n")


def evaluate_all(evaluator, journal, spec, which, candidates, jobs, on_done, cases):
    """Records of each candidate (a list of key values), from the journal or run, `jobs` runs at
    once: several candidates side by side, each sweep on its share of the jobs."""
    records = [None] * len(candidates)
    pending = []
    for i, values in enumerate(candidates):
        record = journal.find(which, overrides(spec.keys, values))
        if record is None:
            pending.append(i)
        else:
            records[i] = record
    local = evaluator.args.engine == "local"
    side_by_side = min(len(pending), jobs) if local or evaluator.args.scheduler else 1
    per_sweep = max(1, jobs // max(1, side_by_side))

    def one(i):
        rows, refused = evaluator.run(which, candidates[i], per_sweep)
        objective, feasible, violations, figures = score(spec, rows, refused, cases)
        return {"which": which, "set": overrides(spec.keys, candidates[i]),
                "values": [float(v) for v in candidates[i]], "objective": objective,
                "feasible": feasible, "violations": violations, "cases": figures}

    # In the candidates' order whatever order they finish in, so the journal is the same bytes.
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, side_by_side)) as pool:
        ran = pool.map(one, pending)
        for i in range(len(candidates)):
            if records[i] is None:
                records[i] = next(ran)
                journal.add(records[i])
            on_done(records[i])
    return records


def tune(args, spec, out_dir):
    import warnings

    with warnings.catch_warnings():  # cma says on import that its own plots need matplotlib
        warnings.simplefilter("ignore")
        import cma

    journal = Journal(args.journal or out_dir / "journal.jsonl", spec.digest(), spec.seed)
    work_dir = Path(tempfile.mkdtemp(prefix="nhms-tune-", dir=out_dir))
    try:
        evaluator = Evaluator(args, spec, work_dir)
        start = [k.start for k in spec.keys]
        # The start first: a config it refuses, or a window its runs do not cover, is bad input.
        first = evaluate_all(evaluator, journal, spec, "tuning", [start], args.jobs,
                             lambda r: None, 0)[0]
        if first["violations"] and first["violations"][0].startswith("config refused"):
            raise InputError(f"spec {spec.source}: the start {first['violations'][0]}")
        cases = len(first["cases"])  # runs per evaluation: a refused candidate fails them all

        history = []
        tuning = [first]
        generation = 0
        # The budget is counted here, in whole generations (cma's maxfevals may run one more).
        options = {"seed": spec.seed, "bounds": [0, 1], "verbose": -9, "verb_log": 0,
                   "verb_disp": 0, "verb_filenameprefix": str(work_dir / "cma")}
        if spec.population:
            options["popsize"] = spec.population
        x0 = [k.unit(k.start) for k in spec.keys]
        es = cma.CMAEvolutionStrategy(x0, spec.sigma, options)
        generations = math.ceil(spec.evaluations / es.popsize)
        progress = Progress(generations * es.popsize, args.progress)
        while generation < generations and not es.stop():
            generation += 1
            units = es.ask()
            candidates = [[k.value(u) for k, u in zip(spec.keys, x)] for x in units]

            def done(record, generation=generation):
                history.append((len(history) + 1, generation, record["objective"],
                                record["feasible"]))
                progress.done(record["objective"], record["feasible"], generation)

            records = evaluate_all(evaluator, journal, spec, "tuning", candidates, args.jobs,
                                   done, cases)
            tuning += records
            es.tell(units, [r["objective"] for r in records])
        progress.close()

        # The best of all (the start included): the first of equal objectives, so a rerun agrees.
        best = min(tuning, key=lambda r: r["objective"])
        held = None
        if spec.held_out is not None:
            held = evaluate_all(evaluator, journal, spec, "held_out", [start, best["values"]],
                                args.jobs, lambda r: None, 0)  # both configs ran: not refused
        report(spec, out_dir, first, best, held, history, journal)
    finally:
        for path in work_dir.iterdir():
            path.unlink()
        work_dir.rmdir()
        journal.file.close()


def tuned_config_text(spec, values):
    """The controller config's text with each tuned key's value replaced on its own line, the
    comments kept, and a note of what it was; read back to check that it says what was meant."""
    import yaml

    lines = spec.config_text.splitlines(keepends=True)
    for key, value in zip(spec.keys, values):
        parts = key.name.split(".")
        path, found = [], None
        for i, line in enumerate(lines):
            stripped = line.lstrip(" ")
            if not stripped.strip() or stripped.startswith("#") or ":" not in stripped:
                continue
            indent = len(line) - len(stripped)
            name = stripped.split(":", 1)[0].strip()
            path = [(d, n) for d, n in path if d < indent] + [(indent, name)]
            if [n for _, n in path] == parts:
                found = i
                break
        if found is None:
            raise InputError(f"keys: '{key.name}' is not on a line of its own in "
                             f"{spec.config_path}, so the tuned config cannot be written")
        line = lines[found]
        head, rest = line.split(":", 1)
        comment = rest[rest.index("#"):].rstrip("\n") if "#" in rest else ""
        old = rest.split("#", 1)[0].strip()
        note = f"# nhms-tune (was {old}){'; ' + comment.lstrip('# ') if comment else ''}"
        lines[found] = f"{head}: {float(value)!r}  {note}\n"
    text = "".join(lines)
    check = yaml.safe_load(text)
    for key, value in zip(spec.keys, values):
        if config_value(check, key.name, spec.config_path) != float(value):
            raise RunFault(f"the tuned config does not read back {key.name} = {value!r}")
    return text


def report(spec, out_dir, first, best, held, history, journal):
    """best.yaml, history.csv and .png, report.md; the summary on stdout."""
    header = (f"# {PROGRAM} {spec.source}: {spec.controller}, {spec.objective_text()}, seed "
              f"{spec.seed}, {len(history)} evaluations after the start;\n"
              f"# best objective {best['objective']!r} "
              f"({'feasible' if best['feasible'] else 'NOT feasible'}). Use: nhms-run --config "
              f"THIS, nhms-sweep with controller_config: THIS.\n")
    (out_dir / "best.yaml").write_text(header + tuned_config_text(spec, best["values"]))
    with open(out_dir / "history.csv", "w") as f:
        f.write("evaluation,generation,objective,feasible\n")
        for evaluation, generation, objective, feasible in history:
            f.write(f"{evaluation},{generation},{objective!r},{int(feasible)}\n")
    plot = plot_history(out_dir, spec, first["objective"])

    out = [f"# {PROGRAM}: {spec.controller} on {spec.sweep}", "",
           f"Objective: {spec.objective_text()}; infeasible (a case faulted, not stable, or "
           f"saturated beyond {spec.saturated_share:g}): {INFEASIBLE_BASE:g} + cases failing "
           f"+ the failing runs' mean metric (below 1 m). "
           f"Seed {spec.seed}, {len(history)} evaluations after the start "
           f"({journal.reused} taken from the journal).", "",
           "| key | start | tuned | bounds |", "| --- | --- | --- | --- |"]
    for key, s_value, b_value in zip(spec.keys, first["values"], best["values"]):
        out.append(f"| {key.name} | {s_value:.6g} | {b_value:.6g} | [{key.lo:g}, {key.hi:g}]"
                   f"{' log' if key.log else ''} |")
    sections = [("tuning cases", spec.sweep, first, best)]
    if held is not None:
        sections.append(("held-out cases", spec.held_out, held[0], held[1]))
    summary = []
    for title, path, start_record, best_record in sections:
        out += ["", f"## {title} ({path})", "",
                f"Objective: start {objective_text(start_record)}, tuned "
                f"{objective_text(best_record)}.", "",
                f"| case | scenario | {spec.metric.upper()} {spec.window} start | tuned | "
                "RMS start | tuned | max start | tuned | tuned stable, sat. |",
                "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        for s_case, b_case in zip(start_record["cases"], best_record["cases"]):
            out.append(f"| {s_case['case']} | {s_case['scenario']} | "
                       f"{figure(s_case, spec.metric)} | {figure(b_case, spec.metric)} | "
                       f"{figure(s_case, 'rms')} | {figure(b_case, 'rms')} | "
                       f"{figure(s_case, 'max')} | {figure(b_case, 'max')} | "
                       f"{'; '.join(b_case['problems']) or 'yes'}, "
                       f"{b_case['saturated_share']:.3g} |")
        summary.append(f"{title}: start {objective_text(start_record)}, tuned "
                       f"{objective_text(best_record)}")
    drawn = ", history.png" if plot else f" (no plot: {PLOT_NOTE})"
    out += ["", f"History: history.csv{drawn}; the config: best.yaml; the journal: "
            f"{journal.path}.", ""]
    (out_dir / "report.md").write_text("\n".join(out))
    print(f"{PROGRAM}: {spec.controller}, {spec.objective_text()}")
    for key, s_value, b_value in zip(spec.keys, first["values"], best["values"]):
        print(f"  {key.name}: {s_value:.6g} -> {b_value:.6g}")
    for line in summary:
        print(f"  {line}")
    print(f"  report: {out_dir / 'report.md'}, config: {out_dir / 'best.yaml'}")


PLOT_NOTE = "no python3 with matplotlib was found when the build was configured"


def objective_text(record):
    if record["feasible"]:
        return f"{record['objective']:.4g}"
    return f"infeasible ({len(record['violations'])} failing: {record['violations'][0]})"


def figure(case, metric):
    window = case.get("window")
    return "-" if not window or window.get(metric) is None else f"{window[metric]:.3e}"


def plot_history(out_dir, spec, start_objective):
    """history.png by scripts/plot_tune.py in Debian's python3; False if there is none."""
    if not PLOT_PYTHON:
        return False
    script = project_file("scripts/plot_tune.py")
    done = subprocess.run([PLOT_PYTHON, str(script), str(out_dir / "history.csv"),
                           str(out_dir / "history.png"), "--start", repr(start_objective),
                           "--title", f"{spec.controller}: {spec.objective_text()}"],
                          capture_output=True, text=True)
    if done.returncode != 0:
        said = (done.stderr.strip().splitlines() or ["(nothing on stderr)"])[-1]
        raise RunFault(f"scripts/plot_tune.py exited {done.returncode}: {said}")
    return True


def main():
    parser = argparse.ArgumentParser(prog=PROGRAM, description=__doc__.splitlines()[0])
    parser.add_argument("spec", help="tune spec (YAML; see config/tune/)")
    parser.add_argument("--out", default="tune", help="report directory (default: tune)")
    parser.add_argument("--journal", help="journal file (default: OUT/journal.jsonl)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                        help="runs at once (default: every core)")
    parser.add_argument("--engine", choices=("local", "dask"), default="local")
    parser.add_argument("--scheduler", default="", help="--engine dask: scheduler address")
    parser.add_argument("--progress", action="store_true",
                        help="the progress line also when stderr is no terminal")
    args = parser.parse_args()
    if args.jobs < 1:
        raise InputError(f"--jobs {args.jobs}: must be >= 1")
    if args.scheduler and args.engine != "dask":
        raise InputError("--scheduler needs --engine dask")
    if not Path(args.spec).exists():
        raise InputError(f"spec {args.spec}: no such file")
    spec = TuneSpec(args.spec)
    out_dir = Path(args.out)
    if out_dir.exists() and not out_dir.is_dir():
        raise InputError(f"--out {args.out}: is not a directory")
    out_dir.mkdir(parents=True, exist_ok=True)
    tune(args, spec, out_dir)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except InputError as e:
        print(f"{PROGRAM}: {e}", file=sys.stderr)
        sys.exit(EXIT_INPUT)
    except RunFault as e:
        print(f"{PROGRAM}: {e}", file=sys.stderr)
        sys.exit(EXIT_FAULT)
    except KeyboardInterrupt:
        print(f"{PROGRAM}: interrupted; rerun to resume from the journal", file=sys.stderr)
        sys.exit(EXIT_FAULT)
    except Exception as e:  # noqa: BLE001 - the project's "bug:" line (core/program.cc)
        print(f"{PROGRAM}: bug: {type(e).__name__}: {e}", file=sys.stderr)
        sys.exit(EXIT_FAULT)
