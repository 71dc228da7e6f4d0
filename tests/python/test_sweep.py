"""nhms.sweep: the rows of nhms-sweep, on threads and on Dask."""

import json
import subprocess

import pytest

import nhms

SPEC = {"controllers": ["pi", "casc"], "duration": 1.0,
        "grid": {"mass": {"factor": [0.5, 2]}}}


def test_rows_are_nhms_sweeps(program, tmp_path):
    spec = tmp_path / "spec.yaml"
    spec.write_text(json.dumps(SPEC))
    jsonl = tmp_path / "rows.jsonl"
    subprocess.run([program("nhms-sweep"), str(spec), "--jobs", "2", "--jsonl", str(jsonl)],
                   check=True, capture_output=True)
    expected = [json.loads(line) for line in jsonl.read_text().splitlines()]
    assert nhms.sweep(spec, jobs=2) == expected
    one = nhms.sweep(SPEC, jobs=1)
    assert one == expected and len(one) == 4
    assert one.to_csv().splitlines()[0].startswith("case,")


def test_sweep_on_dask_gives_the_same_rows():
    pytest.importorskip("distributed")
    assert nhms.sweep(SPEC, jobs=2, engine="dask") == nhms.sweep(SPEC, jobs=2)


@pytest.mark.parametrize("kwargs, message", [
    ({"spec": {"controllers": ["nope"]}}, "nope"),
    ({"spec": {"controllers": ["pi"], "colour": 1}}, "colour"),
    ({"spec": "missing.yaml"}, "missing.yaml"),
    ({"spec": SPEC, "jobs": 0}, "--jobs"),
    ({"spec": SPEC, "engine": "mpi"}, "--engine"),
])
def test_bad_specs_are_input_errors(kwargs, message):
    with pytest.raises(nhms.InputError, match=message):
        nhms.sweep(**kwargs)
