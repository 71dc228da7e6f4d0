"""nhms-tune on a cheap case: the tuned config beats the start, a rerun with the same seed gives
the same best config and objective bit for bit, a rerun on the journal (whole or cut short)
gives it again without running what the journal has, and bad input is one line and exit 2.

Run by ctest (tests/tune/CMakeLists.txt) with NHMS_TUNE and NHMS_SWEEP set to the build's
programs. The case: casc started at a slow outer loop (L1 70 where the config has 100) on a 1 mm
step held for 2 s, on the nominal plant and on twice the mass; 12 evaluations of two runs each,
tuning L1 and L2 for the worst MPA; the held-out case, 1.5 times the mass.
"""
import json
import math
import os
import shutil
import subprocess

import pytest

TUNE = os.environ["NHMS_TUNE"]
SWEEP = os.environ["NHMS_SWEEP"]

SWEEP_SPEC = """controllers: [casc]
scenarios: [{scenario}]
cases:
  - name: nominal
  - name: M x2
    set: {{mass: {{factor: 2}}}}
"""
HELD_OUT_SPEC = """controllers: [casc]
scenarios: [{scenario}]
cases:
  - name: M x1.5
    set: {{mass: {{factor: 1.5}}}}
"""
TUNE_SPEC = """controller: casc
sweep: {dir}/sweep.yaml
held_out: {dir}/held_out.yaml
keys:
  casc.backstepping.l1: {{lo: 60, hi: 200, start: 70}}
  casc.backstepping.l2: {{lo: 30, hi: 150}}
objective: {{metric: mpa, window: 0-2, over_cases: worst}}
optimizer: {{seed: 3, evaluations: 12, population: 4}}
"""


@pytest.fixture
def case(tmp_path):
    (tmp_path / "step.csv").write_text("t,r\n0,0\n0.2,1e-3\n2,1e-3\n")
    scenario = tmp_path / "step.csv"
    (tmp_path / "sweep.yaml").write_text(SWEEP_SPEC.format(scenario=scenario))
    (tmp_path / "held_out.yaml").write_text(HELD_OUT_SPEC.format(scenario=scenario))
    (tmp_path / "tune.yaml").write_text(TUNE_SPEC.format(dir=tmp_path))
    return tmp_path


def tune(spec, out, *extra):
    done = subprocess.run([TUNE, str(spec), "--out", str(out), "--jobs", "2", *extra],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done


def journal(out):
    with open(out / "journal.jsonl") as f:
        return [json.loads(line) for line in f]


def best_objective(out):
    return min(r["objective"] for r in journal(out)[1:] if r["which"] == "tuning")


def test_tuned_beats_start_and_repeats_from_its_seed(case):
    tune(case / "tune.yaml", case / "a")
    records = journal(case / "a")[1:]
    start = records[0]
    assert start["which"] == "tuning" and start["values"] == [70.0, 70.0]
    assert start["feasible"], start["violations"]
    tuning = [r for r in records if r["which"] == "tuning"]
    assert len(tuning) == 1 + 12  # the start and three generations of four
    best = min(tuning, key=lambda r: r["objective"])
    assert best["feasible"]
    assert best["objective"] < 0.9 * start["objective"], (best, start)

    # best.yaml is a config nhms-sweep takes, and gives the tuned objective again.
    spec = (case / "sweep.yaml").read_text()
    (case / "check.yaml").write_text(f"controller_config: {case / 'a' / 'best.yaml'}\n" + spec)
    subprocess.run([SWEEP, str(case / "check.yaml"), "--jsonl", str(case / "check.jsonl")],
                   check=True, capture_output=True, timeout=120)
    with open(case / "check.jsonl") as f:
        rows = [json.loads(line) for line in f]
    assert max(r["windows"]["0-2"]["mpa"] for r in rows) == best["objective"]

    # The held-out case was run for the start and the best, and is in the report.
    held = [r for r in records if r["which"] == "held_out"]
    assert [r["values"] for r in held] == [start["values"], best["values"]]
    report = (case / "a" / "report.md").read_text()
    assert "held-out cases" in report and "M x1.5" in report

    # The same seed, afresh: the same evaluations, the same best config, bit for bit.
    tune(case / "tune.yaml", case / "b")
    assert (case / "a" / "best.yaml").read_bytes() == (case / "b" / "best.yaml").read_bytes()
    assert (case / "a" / "journal.jsonl").read_bytes() == \
        (case / "b" / "journal.jsonl").read_bytes()
    assert best_objective(case / "b") == best["objective"]


def test_resumes_from_its_journal_without_running_again(case):
    tune(case / "tune.yaml", case / "a")
    whole = (case / "a" / "journal.jsonl").read_bytes()
    lines = whole.decode().splitlines(keepends=True)

    # All of it: nothing runs again (the journal is not appended to), the same result.
    (case / "c").mkdir()
    shutil.copy(case / "a" / "journal.jsonl", case / "c" / "journal.jsonl")
    done = tune(case / "tune.yaml", case / "c")
    assert "(15 taken from the journal)" in (case / "c" / "report.md").read_text(), done.stdout
    assert (case / "c" / "journal.jsonl").read_bytes() == whole
    assert (case / "c" / "best.yaml").read_bytes() == (case / "a" / "best.yaml").read_bytes()

    # Cut after 6 evaluations and a half-written line, as a stopped run leaves it: the rest is
    # run, and the journal and the result are those of the uninterrupted run.
    (case / "d").mkdir()
    (case / "d" / "journal.jsonl").write_text("".join(lines[:7]) + lines[7][:40])
    tune(case / "tune.yaml", case / "d")
    assert "(6 taken from the journal)" in (case / "d" / "report.md").read_text()
    assert (case / "d" / "best.yaml").read_bytes() == (case / "a" / "best.yaml").read_bytes()
    resumed = journal(case / "d")
    assert [r["set"] for r in resumed[1:]] == [json.loads(x)["set"] for x in lines[1:]]
    assert [r["objective"] for r in resumed[1:]] == [json.loads(x)["objective"]
                                                     for x in lines[1:]]

    # Another seed is another run: its journal is refused, not mixed in.
    other = (case / "tune.yaml").read_text().replace("seed: 3", "seed: 4")
    (case / "other.yaml").write_text(other)
    done = subprocess.run([TUNE, str(case / "other.yaml"), "--out", str(case / "a")],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2
    assert "--journal" in done.stderr and "another spec" in done.stderr


def test_a_candidate_the_config_refuses_is_infeasible_not_an_error(case):
    # L1 down to 20 1/s: below l1_schedule.l1_low (60) the config refuses the candidate, which
    # then scores 1 + every run (two here) + 0.999 (no figures) and the tuning goes on.
    spec = (case / "tune.yaml").read_text().replace("lo: 60, hi: 200", "lo: 20, hi: 200")
    (case / "low.yaml").write_text(spec)
    tune(case / "low.yaml", case / "low")
    records = [r for r in journal(case / "low")[1:] if r["which"] == "tuning"]
    refused = [r for r in records if r["violations"][:1] and
               r["violations"][0].startswith("config refused")]
    assert refused, "seed 3 asks for L1 below 60 at least once"
    for r in refused:
        assert r["values"][0] < 60 and not r["feasible"] and r["objective"] == 1.0 + 2 + 0.999
        assert "l1_low" in r["violations"][0]
    assert min(r["objective"] for r in records) < records[0]["objective"]


def test_where_every_candidate_fails_the_failing_runs_figures_lead(case):
    # A 0.5 s hold is too short to judge (stable null), so every run of every candidate fails:
    # each scores 1 + its two failing runs + their mean MPA, and CMA-ES still improves on the
    # start by that last term.
    (case / "short.csv").write_text("t,r\n0,0\n0.2,1e-3\n0.7,1e-3\n")
    for name in ("sweep.yaml", "held_out.yaml"):
        text = (case / name).read_text().replace(str(case / "step.csv"), str(case / "short.csv"))
        (case / name).write_text(text)
    spec = (case / "tune.yaml").read_text().replace("window: 0-2", "window: 0-0.7")
    (case / "short.yaml").write_text(spec)
    tune(case / "short.yaml", case / "short")
    records = [r for r in journal(case / "short")[1:] if r["which"] == "tuning"]
    assert records and not any(r["feasible"] for r in records)
    for r in records:
        mpas = [c["window"]["mpa"] for c in r["cases"]]
        assert len(r["violations"]) == 2
        assert r["objective"] == 1.0 + 2 + math.fsum(mpas) / 2
    assert min(r["objective"] for r in records) < records[0]["objective"]


@pytest.mark.parametrize("edit, named", [
    (("casc.backstepping.l2:", "casc.backstepping.l9:"), "'casc.backstepping.l9' is not a key"),
    (("lo: 30, hi: 150", "lo: 150, hi: 30"), "lo 150 must be below hi 30"),
    (("lo: 60, hi: 200, start: 70", "lo: 60, hi: 200, start: 20"), "start 20 is outside"),
    (("metric: mpa", "metric: mpx"), "metric must be one of"),
    (("controller: casc", "controller: casc\nspeed: 3"), "'speed' is not a known key"),
    (("keys:", "keys: [oops"), "malformed YAML"),
    (("sweep: ", "sweep: /nonexistent"), "no such file"),
    (("window: 0-2", "window: 0-9"), "window 0-9 is not covered"),
])
def test_bad_input_is_one_line_and_exit_2(case, edit, named):
    (case / "bad.yaml").write_text((case / "tune.yaml").read_text().replace(*edit))
    done = subprocess.run([TUNE, str(case / "bad.yaml"), "--out", str(case / "bad")],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2, done.stderr
    assert len(done.stderr.strip().splitlines()) == 1, done.stderr
    assert done.stderr.startswith("nhms-tune: ") and named in done.stderr, done.stderr


def test_missing_spec_is_exit_2(tmp_path):
    done = subprocess.run([TUNE, str(tmp_path / "none.yaml")], capture_output=True, text=True,
                          timeout=60)
    assert done.returncode == 2 and "none.yaml: no such file" in done.stderr, done.stderr
