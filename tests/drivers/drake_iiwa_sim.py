"""Drake's simulated KUKA iiwa14 as a real LCM peer: the arm, its driver's servo
(BuildIiwaControl: IiwaCommandReceiver, Drake's sim of drake-iiwa-driver's position mode,
IiwaStatusSender) and LcmInterfaceSystem on the given LCM URL, speaking lcmt_iiwa_status on
IIWA_STATUS (every 5 ms of simulated time) and lcmt_iiwa_command on IIWA_COMMAND, as a real
arm's driver does. Run with pydrake's Python (.deps/drake, scripts/setup).

Pacing: --pace realtime publishes at 200 Hz of wall time (Drake's own realtime rate) whatever
the controller does. --pace lockstep (repeatable, any machine speed) paces in real time until
the first command, then publishes the next status only when the command echoing the last
status's utime has arrived (or --timeout passed: then it fails). While it waits it re-sends the
last status every --resend s (a datagram lost on a busy machine; the controller answers a
repeated status again with the same command, as it does for augtask-plant's lockstep).

It also keeps drake-iiwa-driver's rules and counts what breaks them (protocol errors): a command
that does not decode or has num_joints != 7 or num_torques != 0, a command within
--start-guard s of the first status (the real driver aborts), a command whose utime is no
published status's, a position outside the driver's limits less its 1 degree margin.
Commands are judged when the run is over, against the statuses published (the sim's own
schedule, every 5 ms, and those seen): the sim's own copy of a status can arrive after the
command answering it, or be lost, on a busy machine.
At the end it writes a JSON report (--report): statuses, commands, errors, the status rate,
the status-to-command latency and, per status, utime and measured positions (--positions).
"""
import argparse
import json
import math
import sys
import time

from pydrake.lcm import DrakeLcm
from pydrake.manipulation import BuildIiwaControl, IiwaDriver
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, MultibodyPlant
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.lcm import LcmInterfaceSystem

import drake  # pydrake's own lcmt_iiwa_* Python types

PERIOD = 0.005  # s: Drake's kIiwaLcmStatusPeriod, the real driver's time_step
# drake-iiwa-driver (kuka_driver.cc): joint limits +/- degrees, less a 1 degree margin.
DRIVER_LIMITS_DEG = [170, 120, 170, 120, 170, 120, 175]
DRIVER_MARGIN_DEG = 1.0


def build(urdf, url, plant_step):
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlantSceneGraph(builder, time_step=plant_step)
    iiwa = Parser(plant).AddModels(urdf)[0]
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base", iiwa))
    plant.Finalize()
    controller_plant = MultibodyPlant(time_step=plant_step)
    ci = Parser(controller_plant).AddModels(urdf)[0]
    controller_plant.WeldFrames(controller_plant.world_frame(),
                                controller_plant.GetFrameByName("base", ci))
    controller_plant.Finalize()
    lcm = DrakeLcm(url)
    builder.AddSystem(LcmInterfaceSystem(lcm))
    driver = IiwaDriver()
    driver.control_mode = "position_only"
    BuildIiwaControl(builder, lcm, plant, iiwa, driver, controller_plant)
    diagram = builder.Build()
    return diagram, plant, iiwa, controller_plant, lcm


class Peer:
    """Watches both channels on the sim's own LCM: what was published, what came back."""

    def __init__(self, lcm, guard):
        self.guard = guard
        self.limit = [math.radians(d - DRIVER_MARGIN_DEG) for d in DRIVER_LIMITS_DEG]
        self.status_wall = {}  # utime -> wall time the status was seen published
        self.last_status = None  # the bytes of the newest status seen (re-sent in lockstep)
        self.command_wall = {}  # utime echoed -> wall time of the first command echoing it
        self.positions = []    # [utime, q...] per status
        self.first_status_wall = None
        self.first_answer = self.last_answer = None  # time.monotonic(): CLOCK_MONOTONIC
        self.commands = 0
        self.answered = set()
        self.resent = 0
        self.latency = []
        self.errors = {"decode": 0, "num_joints": 0, "num_torques": 0, "in_guard": 0,
                       "unknown_utime": 0, "outside_limits": 0}
        lcm.Subscribe("IIWA_STATUS", self.on_status)
        lcm.Subscribe("IIWA_COMMAND", self.on_command)

    def on_status(self, data):
        now = time.monotonic()
        msg = drake.lcmt_iiwa_status.decode(data)
        self.last_status = data
        if self.first_status_wall is None:
            self.first_status_wall = now
        if msg.utime not in self.status_wall:  # not a re-send
            self.status_wall[msg.utime] = now
            self.positions.append([msg.utime] + list(msg.joint_position_measured))

    def answered_near(self, utime):
        """Whether a command echoed the status at `utime` (Drake truncates to the microsecond)."""
        return utime in self.command_wall or utime - 1 in self.command_wall

    def judge(self, sim_time):
        """After the run: commands echoing no status published up to `sim_time` (every PERIOD,
        Drake's utime truncated to the microsecond, or seen) are errors; latency per status."""
        published = set(self.status_wall)
        for k in range(int(round(sim_time / PERIOD)) + 1):
            u = round(k * PERIOD * 1e6)
            published.update((u, u - 1))
        for utime, wall in self.command_wall.items():
            if utime not in published:
                self.errors["unknown_utime"] += 1
                continue
            self.answered.add(utime)
            if utime in self.status_wall:
                self.latency.append(wall - self.status_wall[utime])

    def on_command(self, data):
        now = time.monotonic()
        self.commands += 1
        try:
            msg = drake.lcmt_iiwa_command.decode(data)
        except Exception:  # any bytes that are not an lcmt_iiwa_command
            self.errors["decode"] += 1
            return
        if msg.num_joints != 7:
            self.errors["num_joints"] += 1
            return
        if msg.num_torques != 0:
            self.errors["num_torques"] += 1
        if self.first_status_wall is None or now - self.first_status_wall < self.guard:
            self.errors["in_guard"] += 1
        if msg.utime not in self.command_wall:
            self.command_wall[msg.utime] = now
            self.first_answer = self.first_answer or now
            self.last_answer = now
        if any(abs(q) > lim + 1e-12 for q, lim in zip(msg.joint_position, self.limit)):
            self.errors["outside_limits"] += 1


def percentile(values, p):
    if not values:
        return 0.0
    s = sorted(values)
    return s[min(len(s) - 1, int(p * len(s)))]


def run(args):
    diagram, plant, iiwa, _, lcm = build(args.urdf, args.lcm_url, args.plant_step)
    peer = Peer(lcm, args.start_guard)
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    plant.SetPositions(plant.GetMyMutableContextFromRoot(context), iiwa, args.q0)
    simulator.Initialize()
    steps = int(round(args.duration / PERIOD))
    wall0 = time.monotonic()
    sim_time = 0.0  # simulated time reached
    if args.pace == "realtime":
        simulator.set_target_realtime_rate(1.0)
        simulator.AdvanceTo(steps * PERIOD)
        sim_time = steps * PERIOD
    else:
        for k in range(1, steps + 1):
            if peer.commands == 0:  # not commanded yet: real time, like the real driver
                lcm.HandleSubscriptions(0)
                delay = wall0 + k * PERIOD - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
            else:
                # The command echoing the status published at the last step (its utime is
                # Drake's, truncated to the microsecond); that status again every args.resend s.
                expected = round((k - 1) * PERIOD * 1e6)
                deadline = time.monotonic() + args.timeout
                resend_at = time.monotonic() + args.resend
                while not peer.answered_near(expected) and time.monotonic() < deadline:
                    lcm.HandleSubscriptions(10)
                    if time.monotonic() >= resend_at and peer.last_status is not None:
                        lcm.Publish("IIWA_STATUS", peer.last_status)
                        peer.resent += 1
                        resend_at = time.monotonic() + args.resend
                if not peer.answered_near(expected):  # the controller is done (or gone): stop
                    print(f"drake_iiwa_sim: no command echoing utime {expected} within "
                          f"{args.timeout} s: the controller stopped answering; ending")
                    break
            simulator.AdvanceTo(k * PERIOD)
            sim_time = k * PERIOD
    for _ in range(20):  # the last answers
        lcm.HandleSubscriptions(5)
    peer.judge(sim_time)
    wall = time.monotonic() - wall0
    report = {
        "pace": args.pace, "statuses": len(peer.status_wall), "commands": peer.commands,
        "answered": len(peer.answered), "resent": peer.resent,
        "first_answered_utime": min(peer.answered, default=None),
        "first_answer_mono": peer.first_answer, "last_answer_mono": peer.last_answer, "protocol_errors": sum(peer.errors.values()),
        "errors": peer.errors, "sim_time_s": sim_time, "wall_s": wall,
        "status_rate_hz": len(peer.status_wall) / wall if wall > 0 else 0.0,
        "latency_p50_ms": 1e3 * percentile(peer.latency, 0.5),
        "latency_p99_ms": 1e3 * percentile(peer.latency, 0.99),
        "latency_max_ms": 1e3 * max(peer.latency, default=0.0),
    }
    print("drake_iiwa_sim: " + ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}"
                                         for k, v in report.items() if k != "errors"))
    if args.positions:
        with open(args.positions, "w") as f:
            for row in peer.positions:
                f.write(",".join(repr(x) for x in row) + "\n")
    if args.report:
        with open(args.report, "w") as f:
            json.dump(report, f)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--lcm-url", required=True)
    p.add_argument("--urdf", required=True, help="the iiwa14 URDF (tests/data/urdf/iiwa14.urdf)")
    p.add_argument("--q0", type=float, nargs=7, required=True, help="initial positions (rad)")
    p.add_argument("--duration", type=float, required=True, help="s of simulated time")
    p.add_argument("--pace", choices=["lockstep", "realtime"], default="lockstep")
    p.add_argument("--timeout", type=float, default=2.0,
                   help="lockstep: s to wait for the command answering a status before ending")
    p.add_argument("--resend", type=float, default=0.2,
                   help="lockstep: s between re-sends of the last status while waiting")
    p.add_argument("--start-guard", type=float, default=0.25,
                   help="s after the first status in which a command is an error (driver's)")
    p.add_argument("--plant-step", type=float, default=0.001, help="MultibodyPlant time step")
    p.add_argument("--report", help="write the JSON report here")
    p.add_argument("--positions", help="write utime,q1..q7 per status (CSV) here")
    run(p.parse_args())


if __name__ == "__main__":
    main()
