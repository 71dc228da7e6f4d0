"""The configs nhms-tune tuned for every controller (config/tuned/, docs/control.md "Five
controllers, one spec"): each differs from config/controllers.yaml only in its tuned keys, is
stable and never saturated on every tuning case (config/tune/cases.yaml) and every held-out case
(config/tune/held_out.yaml), and is better than the shipped config on both: where the shipped one
fails a case, by not failing it; else by a lower worst MPA 0-9 s.

Run by ctest (tests/tune/CMakeLists.txt) with NHMS_SWEEP set to the build's nhms-sweep.
"""
import json
import os
import re
import subprocess
from pathlib import Path

import pytest

SWEEP = os.environ["NHMS_SWEEP"]
ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "config/controllers.yaml"
CONTROLLERS = ("casc-lugre", "casc", "casc-ff", "bs2", "pi")


def sweep_rows(tmp_path, spec, controller, config):
    text = re.sub(r"^controllers:.*$", f"controllers: [{controller}]",
                  (ROOT / spec).read_text(), flags=re.M)
    text += f"controller_config: {config}\n"
    path = tmp_path / f"{Path(spec).stem}-{Path(config).stem}.yaml"
    path.write_text(text)
    rows = tmp_path / f"{path.stem}.jsonl"
    subprocess.run([SWEEP, str(path), "--jsonl", str(rows)], check=True, capture_output=True,
                   timeout=600)
    return [json.loads(line) for line in rows.read_text().splitlines() if line.strip()]


def failing(rows):
    return sum(1 for r in rows if r["stable"] is not True or r["fault"] or r["saturated_share"])


def worst_mpa(rows):
    return max(r["windows"]["0-9"]["mpa"] for r in rows)


@pytest.mark.parametrize("controller", CONTROLLERS)
def test_only_the_tuned_keys_differ_from_the_shipped_config(controller):
    tuned = (ROOT / f"config/tuned/{controller}.yaml").read_text().splitlines()
    shipped = SHIPPED.read_text().splitlines()
    assert tuned[0].startswith(f"# nhms-tune config/tune/{controller}.yaml: {controller}")
    body = tuned[2:]  # after the two header lines nhms-tune writes
    assert len(body) == len(shipped)
    changed = [(t, s) for t, s in zip(body, shipped) if t != s]
    assert changed
    for t, s in changed:
        assert "# nhms-tune (was " in t, t
        assert t.split(":")[0] == s.split(":")[0], (t, s)


@pytest.mark.parametrize("controller", CONTROLLERS)
def test_tuned_is_stable_everywhere_and_better_than_shipped(tmp_path, controller):
    tuned_config = ROOT / f"config/tuned/{controller}.yaml"
    for spec in ("config/tune/cases.yaml", "config/tune/held_out.yaml"):
        tuned = sweep_rows(tmp_path, spec, controller, tuned_config)
        for row in tuned:
            assert row["stable"] is True and not row["fault"], (spec, row["case"], row["stability"])
            assert row["saturated_share"] == 0, (spec, row["case"])
        # Better as nhms-tune ranks: fewer failing runs, or as few and a lower worst MPA.
        shipped = sweep_rows(tmp_path, spec, controller, SHIPPED)
        if failing(shipped) == 0:
            assert worst_mpa(tuned) < worst_mpa(shipped), spec
