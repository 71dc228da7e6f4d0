"""A PI position controller for nhms in Python, over LCM in lockstep.

u = kp e + ki int e on e = y_r - y, the integral held where it would drive |u| past u_max, u
clamped to +-u_max: the C++ `pi` (src/nhms/control/pi_position_controller.cc). The sim owns the
scenario and sends the reference with each sensor message; its status gives u_max and the period.
nhms-run --controller-command starts it with $LCM_DEFAULT_URL and $NHMS_CHANNEL_PREFIX set; the
types are lcm-gen's, from $PYTHONPATH or else the repository's build/python.

Every message is signed (docs/interfaces.md, authentication): its last 32 bytes (the mac field)
are the HMAC-SHA-256 of the channel name, a zero byte and the bytes before them, under the rig's
key: from nhms-run on the descriptor $NHMS_KEY_FD, else --key FILE or the user's key file
(64 hexadecimal digits); none when $NHMS_INSECURE=1 or --insecure. A message that does not check
is counted and ignored.
"""
import argparse
import hashlib
import hmac
import os
import pathlib
import random
import sys



def refuse(why):
    """Bad set-up: one line and exit 2, as the nhms programs do."""
    print(f"pi_controller.py: {why}", file=sys.stderr)
    sys.exit(2)


try:
    import lcm
except ImportError:
    refuse("the Python module lcm is missing: run it with .venv/bin/python3 (scripts/setup "
           "makes .venv with PyPI's lcm)")
try:
    from nhms import command_t, reference_t, sensor_t, sim_status_t
except ImportError:
    # The types lcm-gen wrote into the build tree of this example's repository.
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "build" / "python"))
    try:
        from nhms import command_t, reference_t, sensor_t, sim_status_t
    except ImportError:
        refuse("the nhms LCM types are not importable: build the project (cmake --build build "
               "writes build/python/nhms) or set PYTHONPATH=BUILD/python")

parser = argparse.ArgumentParser()
parser.add_argument("--kp", type=float, required=True, help="V/m (config/controllers.yaml pi.kp)")
parser.add_argument("--ki", type=float, required=True, help="V/(m s) (pi.ki)")
parser.add_argument("--key", help="key file (default $XDG_CONFIG_HOME/nhms/key, ~/.config/nhms/key)")
parser.add_argument("--insecure", action="store_true", help="sign and check nothing (a demo)")
args = parser.parse_args()


def read_key():
    """The rig's key, 32 bytes; None when insecure."""
    if args.insecure or os.environ.get("NHMS_INSECURE") == "1":
        return None
    if args.key is None and "NHMS_KEY_FD" in os.environ:
        with os.fdopen(int(os.environ.pop("NHMS_KEY_FD")), "rb") as pipe:
            return bytes.fromhex(pipe.read(66).decode())
    config = os.environ.get("XDG_CONFIG_HOME") or os.path.expanduser("~/.config")
    with open(args.key or os.path.join(config, "nhms", "key"), "rb") as file:
        return bytes.fromhex(file.read(66).decode())


key = read_key()
unauthenticated = 0  # messages whose mac did not check


def mac(channel, body):
    return hmac.new(key, channel.encode() + b"\0" + body, hashlib.sha256).digest()


def signed(channel, message):
    """The message encoded, its last 32 bytes (mac) the MAC of the rest."""
    message.mac = bytes(32)
    data = message.encode()
    return data if key is None else data[:-32] + mac(channel, data[:-32])


def authentic(channel, data):
    global unauthenticated
    if key is None or hmac.compare_digest(data[-32:], mac(channel, data[:-32])):
        return True
    unauthenticated += 1
    return False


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
    answers[seq] = signed(prefix + "COMMAND", command)
    lc.publish(prefix + "COMMAND", answers[seq])


def on_sensor(channel, data):
    if not authentic(channel, data):
        return
    sensor = sensor_t.decode(data)
    if sensor.seq in answers:  # a lockstep repeat: the same answer again
        lc.publish(prefix + "COMMAND", answers[sensor.seq])
    else:
        sensors[sensor.seq] = sensor
        answer(sensor.seq)


def on_reference(channel, data):
    if not authentic(channel, data):
        return
    reference = reference_t.decode(data)
    references[reference.seq] = reference
    answer(reference.seq)


def on_status(channel, data):
    global status, done
    if not authentic(channel, data):
        return
    status = sim_status_t.decode(data)
    done = status.finished
    for seq in list(sensors):
        answer(seq)


lc.subscribe(prefix + "SENSOR", on_sensor)
lc.subscribe(prefix + "REFERENCE", on_reference)
lc.subscribe(prefix + "SIM_STATUS", on_status)
while not done:
    lc.handle_timeout(100)
if unauthenticated:
    print(f"pi_controller.py: ignored {unauthenticated} message(s) whose mac did not check",
          file=sys.stderr)
