#!/usr/bin/env python3
"""The packed FMU as an importer sees it, through fmpy (docs/fmu.md, What is tested).

- fmpy's validation finds no problem in the FMU of models/nhms.xml nor of models/gantry.xml;
- fmpy's simulation with an input equals `nhms-sim --open-loop` on the same input bit for bit
  (every output, both models);
- a PI in Python stepping the FMU at 5 ms equals `nhms-run --controller pi` bit for bit;
- bad calls (a wrong GUID, a NaN input, a step off the timestep grid) give fmi2Error and a line
  in the importer's log;
- MuJoCo's library is the one in the FMU's binaries/linux64/, not a system copy.

Usage: fmu_fmpy_test.py --bin BUILD/bin --source SOURCE --work DIR. Prints the largest
differences; exits 1 with the failures.
"""
import argparse
import csv
import math
import os
import shutil
import subprocess
import sys

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, defaultCallbacks, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.validation import validate_fmu

PERIOD = 0.005  # s, the communication step: nhms's control period, 20 MuJoCo timesteps
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def run(*command):
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{command[0]} failed ({done.returncode}): {done.stderr.strip()}")


def read_csv(path):
    """The numeric columns (a trace's controller and transport are names)."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    numeric = [n for n in rows[0] if n not in ("controller", "transport")]
    return {name: np.array([float(r[name]) for r in rows]) for name in numeric}


def voltage(k, phase):
    """A schedule that drives the load both ways through both friction regimes, V."""
    return 3.0 * math.sin(0.05 * k + phase) + (0.8 if k % 60 < 30 else -0.8)


def open_loop(fmu, model, cylinders, work, tag):
    """The FMU in fmpy against nhms-sim --open-loop on one schedule of 1 s."""
    n = 200
    schedule = [[voltage(k, 1.3 * c) for c in range(len(cylinders))] for k in range(n + 1)]
    columns = ["u"] if cylinders == [""] else cylinders
    schedule_csv = os.path.join(work, f"{tag}_schedule.csv")
    with open(schedule_csv, "w") as f:
        f.write("t," + ",".join(columns) + "\n")
        for k, u in enumerate(schedule):
            f.write(repr(k * PERIOD) + "," + ",".join(repr(x) for x in u) + "\n")
    sim_csv = os.path.join(work, f"{tag}_sim.csv")
    run(os.path.join(args.bin, "nhms-sim"), "--model", model, "--open-loop", schedule_csv,
        "--output", sim_csv)
    sim = read_csv(sim_csv)

    # Each row holds from its t: a step there (fmpy takes the value after a repeated time).
    prefix = [c + "/" if c else "" for c in cylinders]
    names = [p + "u" for p in prefix] + [p + "f_ext" for p in prefix]
    rows = []
    for k, u in enumerate(schedule):
        if k > 0:
            rows.append((k * PERIOD, *schedule[k - 1], *[0.0] * len(cylinders)))
        rows.append((k * PERIOD, *u, *[0.0] * len(cylinders)))
    signals = np.array(rows, dtype=[("time", np.float64)] + [(m, np.float64) for m in names])
    outputs = [p + s for p in prefix for s in ("y", "v", "p_a", "p_b", "x_v")]
    result = simulate_fmu(fmu, stop_time=n * PERIOD, output_interval=PERIOD, input=signals,
                          output=outputs)
    check(len(result) == len(sim["t"]), f"{tag}: fmpy gave {len(result)} samples, nhms-sim "
          f"{len(sim['t'])}")
    for name in outputs:
        fmu_values, sim_values = result[name], sim[name]
        worst = float(np.max(np.abs(fmu_values - sim_values)))
        check(np.array_equal(fmu_values, sim_values),
              f"{tag} open loop: FMU {name} equals nhms-sim's bit for bit (max |diff| {worst:g})")
    span = float(np.ptp(result[prefix[0] + "y"]))
    check(span > 1e-3, f"{tag} open loop: the load moved ({span:.4g} m)")


def closed_loop(fmu, model, work):
    """A PI in Python stepping the FMU at 5 ms against nhms-run --controller pi."""
    trace_csv = os.path.join(work, "pi_trace.csv")
    run(os.path.join(args.bin, "nhms-run"), "--model", model, "--controller", "pi",
        "--duration", "2", "--csv", trace_csv)
    trace = read_csv(trace_csv)
    kp, ki, u_max = 400.0, 3000.0, 10.0  # config/controllers.yaml pi, nominal_hydraulics.u_max

    description = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in description.modelVariables}
    unzipped = extract(fmu)
    slave = FMU2Slave(guid=description.guid, unzipDirectory=unzipped,
                      modelIdentifier=description.coSimulation.modelIdentifier,
                      instanceName="pi")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    integral, ys, us = 0.0, [], []
    for k in range(len(trace["t"])):
        y = slave.getReal([vr["y"]])[0]
        ys.append(y)
        # src/nhms/control/pi_position_controller.cc and anti_windup.h, line for line.
        e = trace["y_r"][k] - y
        increment, fixed = ki * PERIOD * e, kp * e
        if increment > 0 and fixed + (integral + increment) > u_max:
            integral = max(integral, u_max - fixed)
        elif increment < 0 and fixed + (integral + increment) < -u_max:
            integral = min(integral, -u_max - fixed)
        else:
            integral = integral + increment
        u = min(max(fixed + integral, -u_max), u_max)
        us.append(u)
        slave.setReal([vr["u"]], [u])
        slave.doStep(currentCommunicationPoint=k * PERIOD, communicationStepSize=PERIOD)
    slave.terminate()
    slave.freeInstance()
    shutil.rmtree(unzipped, ignore_errors=True)
    ys, us = np.array(ys), np.array(us)
    worst = float(np.max(np.abs(ys - trace["y"])))
    check(worst <= 1e-9, f"closed loop: FMU y within 1e-9 m of nhms-run's (max |diff| {worst:g} m)")
    check(np.array_equal(ys, trace["y"]), "closed loop: FMU y equals nhms-run's bit for bit")
    check(np.array_equal(us, trace["u"]), "closed loop: the Python PI's u equals nhms-run's pi's")
    check(float(np.ptp(ys)) > 1e-3, f"closed loop: the load moved ({float(np.ptp(ys)):.4g} m)")


def bad_calls(fmu):
    """Each refusal is fmi2Error with a line in the importer's log."""
    log = []

    def logger(environment, instance, status, category, message):
        log.append(message.decode())

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(logger)
    callbacks.allocateMemory = defaultCallbacks.allocateMemory
    callbacks.freeMemory = defaultCallbacks.freeMemory
    description = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in description.modelVariables}
    unzipped = extract(fmu)

    def slave(guid):
        return FMU2Slave(guid=guid, unzipDirectory=unzipped,
                         modelIdentifier=description.coSimulation.modelIdentifier,
                         instanceName="bad")

    wrong = slave("{00000000-0000-0000-0000-000000000000}")
    try:
        wrong.instantiate(callbacks=callbacks)
        check(False, "a wrong GUID is refused")
    except Exception:
        check(any("is not this FMU's" in m for m in log), "a wrong GUID: no instance, logged: "
              + (log[-1] if log else "nothing"))

    good = slave(description.guid)
    good.instantiate(callbacks=callbacks)
    good.setupExperiment(startTime=0.0)
    good.enterInitializationMode()
    good.exitInitializationMode()
    for what, call, expected in [
            ("a NaN input", lambda: good.setReal([vr["u"]], [float("nan")]), "'u' must be finite"),
            ("a step off the grid",
             lambda: good.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.0011),
             "allowed are n x 0.00025 s")]:
        try:
            call()
            check(False, f"{what} is refused")
        except FMICallException as e:
            check(e.status == 3 and expected in log[-1], f"{what}: fmi2Error, logged: {log[-1]}")
    good.terminate()
    good.freeInstance()
    shutil.rmtree(unzipped, ignore_errors=True)


parser = argparse.ArgumentParser()
parser.add_argument("--bin", required=True)
parser.add_argument("--source", required=True)
parser.add_argument("--work", required=True)
args = parser.parse_args()
shutil.rmtree(args.work, ignore_errors=True)
os.makedirs(args.work)

models = {"nhms": ([""], os.path.join(args.source, "models", "nhms.xml")),
          "gantry": (["x_axis", "z_axis"], os.path.join(args.source, "models", "gantry.xml"))}
fmus = {}
for tag, (cylinders, model) in models.items():
    fmus[tag] = os.path.join(args.work, tag + ".fmu")
    run(os.path.join(args.bin, "nhms-fmu"), model, fmus[tag])
    problems = validate_fmu(fmus[tag])
    check(problems == [], f"{tag}.fmu: fmpy's validation finds no problem {problems or ''}")
for tag, (cylinders, model) in models.items():
    open_loop(fmus[tag], model, cylinders, args.work, tag)
closed_loop(fmus["nhms"], models["nhms"][1], args.work)
bad_calls(fmus["nhms"])

# The FMUs loaded their own MuJoCo and core (binaries/linux64, by $ORIGIN), not a system copy.
with open("/proc/self/maps") as maps:
    loaded = {line.split(None, 5)[-1].strip() for line in maps
              if "libmujoco" in line or "nhms_fmu" in line}
check(loaded != set() and all(not path.startswith(("/usr/", "/lib")) for path in loaded),
      "MuJoCo and the FMU's core mapped from an extracted FMU: " + ", ".join(sorted(loaded)))

print(f"{len(failures)} failed" if failures else "all passed")
sys.exit(1 if failures else 0)
