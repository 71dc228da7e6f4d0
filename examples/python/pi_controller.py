"""A PI position controller for nhms in Python, over LCM in lockstep.

u = kp e + ki int e on e = y_r - y, the integral held where it would drive |u| past u_max, u
clamped to +-u_max: the C++ `pi` (src/nhms/control/pi_position_controller.cc). The sim owns the
scenario and sends the reference with each sensor message; its status gives u_max and the period.
nhms-run --controller-command starts it with $LCM_DEFAULT_URL and $NHMS_CHANNEL_PREFIX set; the
types are lcm-gen's (PYTHONPATH=build/python).
"""
import argparse
import os
import random

import lcm
from nhms import command_t, reference_t, sensor_t, sim_status_t

parser = argparse.ArgumentParser()
parser.add_argument("--kp", type=float, required=True, help="V/m (config/controllers.yaml pi.kp)")
parser.add_argument("--ki", type=float, required=True, help="V/(m s) (pi.ki)")
args = parser.parse_args()

prefix = os.environ.get("NHMS_CHANNEL_PREFIX", "NHMS_")
lc = lcm.LCM(os.environ.get("LCM_DEFAULT_URL", "udpm://239.255.76.67:7667?ttl=0"))
session = os.getpid() << 32 | random.getrandbits(32)  # not 0: pairs the sim with this controller
sensors, references, answers = {}, {}, {}  # by seq
status = None
integral = 0.0  # V
done = False


def answer(seq):
    """Answers sensor seq once its reference and the sim's status are in."""
    global integral
    if seq in answers or seq not in sensors or seq not in references or status is None:
        return
    sensor, u_max = sensors.pop(seq), status.u_max
    e = references.pop(seq).y_r - sensor.y
    increment, fixed = args.ki * status.control_period * e, args.kp * e
    if increment > 0 and fixed + integral + increment > u_max:
        integral = max(integral, u_max - fixed)
    elif increment < 0 and fixed + integral + increment < -u_max:
        integral = min(integral, -u_max - fixed)
    else:
        integral += increment
    command = command_t()
    command.utime, command.seq, command.sim_session = sensor.utime, seq, sensor.sim_session
    command.u = min(max(fixed + integral, -u_max), u_max)
    command.controller, command.controller_session = "python-pi", session
    answers[seq] = command.encode()
    lc.publish(prefix + "COMMAND", answers[seq])


def on_sensor(channel, data):
    sensor = sensor_t.decode(data)
    if sensor.seq in answers:  # a lockstep repeat: the same answer again
        lc.publish(prefix + "COMMAND", answers[sensor.seq])
    else:
        sensors[sensor.seq] = sensor
        answer(sensor.seq)


def on_reference(channel, data):
    reference = reference_t.decode(data)
    references[reference.seq] = reference
    answer(reference.seq)


def on_status(channel, data):
    global status, done
    status = sim_status_t.decode(data)
    done = status.finished
    for seq in list(sensors):
        answer(seq)


lc.subscribe(prefix + "SENSOR", on_sensor)
lc.subscribe(prefix + "REFERENCE", on_reference)
lc.subscribe(prefix + "SIM_STATUS", on_status)
while not done:
    lc.handle_timeout(100)
