"""Staged scenes for teaching the recogniser: one object alone on the table, or the hand alone.

``capture``: the object stands alone on the table (every other object stays on
its shelf); between short rests the hand comes, picks it up, turns it and sets
it down a little elsewhere, so the cameras see it from many sides and the hand
is in view part of the time (what a person at a table does to teach an
object). Without an object only the hand moves over the empty table: the
recogniser's reject class.
"""
import numpy as np

from .config import ConfigError
from .geometry import Pose, rot_z
from .tasks import PRESENT, Script

CAPTURE_S = 30.0          # default length of a capture: what the recogniser needs, kept short
REST_S = (1.0, 2.0)       # the object left alone between turns
TURN_S = 3.6              # reach, turn and set down, retract (the hand's motions below)
TURN_DEG = 75.0           # the largest turn at one time
SHIFT_M = 0.12            # the largest move of the object at one time
HAND_HOVER_M = (0.04, 0.30)   # the hand over the empty table: heights above the worktop, up to 4 points
                              # of up to 2 s each, then back to its rest


def capture_timeline(kitchen, task_objects, rng, name=None, duration=CAPTURE_S):
    """The Timeline of a capture of object `name` (None: the hand alone over the empty table)."""
    if name is not None and name not in kitchen.by_name:
        raise ConfigError('%s: no object %r to capture (known: %s)'
                          % (kitchen.path, name, ', '.join(sorted(kitchen.by_name))))
    script = Script(kitchen, task_objects, rng)
    if name is None:
        _hover(script, duration)
    else:
        _turns(script, name, duration)
    return script.finish()


def _centre_spot(kitchen):
    x0, x1, y0, y1 = kitchen.static_region
    return np.array([(x0 + x1) / 2, (y0 + y1) / 2])


def _turns(script, name, duration):
    kitchen, rng = script.kitchen, script.rng
    obj = kitchen.by_name[name]
    centre = _centre_spot(kitchen)
    place = lambda xy, yaw: kitchen.resting_pose(obj, xy[0], xy[1], yaw, kitchen.table_height)
    yaw = rng.uniform(-np.pi, np.pi)
    script.pose[name] = place(centre, yaw)
    script.timeline.rests[name] = [(-np.inf, script.pose[name])]
    script.on_table.append(name)
    while script.now + REST_S[1] + TURN_S < duration - 1.0:
        script._wait_until(script.now + rng.uniform(*REST_S))
        script._pick(name)
        offset = script._grasp_start[1]
        yaw += np.radians(rng.uniform(-TURN_DEG, TURN_DEG))
        target = place(centre + rng.uniform(-SHIFT_M, SHIFT_M, 2), yaw)
        # The hand that puts the object at target, whatever the turn does to the grasp.
        final = target @ offset.inverse()
        script._move(script._raised(script.hand, 0.03), 0.3)
        script._move(script._raised(final, 0.03), 0.8)
        script._move(final, 0.3)
        script._release(name)
        script._retract(final)
    script._wait_until(duration - 1.0)       # finish() adds the last second
    script._event(name, PRESENT, -np.inf, np.inf)
    script.on_table.remove(name)


def _hover(script, duration):
    """The hand visits random points over the worktop, sometimes dropping back to its rest."""
    kitchen, rng, person = script.kitchen, script.rng, script.person
    x0, x1, y0, y1 = kitchen.static_region
    while script.now + 4 * 2.0 + 1.0 + REST_S[1] < duration - 1.0:
        for _ in range(rng.integers(2, 5)):
            target = np.array([rng.uniform(x0, x1), rng.uniform(y0, y1),
                               kitchen.table_height + rng.uniform(*HAND_HOVER_M)])
            towards = target[:2] - [np.clip(target[0], -person.x_limit, person.x_limit), person.stand_y]
            yaw = np.arctan2(towards[1], towards[0]) + np.radians(rng.uniform(-30, 30))
            script._move(Pose(rot_z(yaw), target), rng.uniform(0.6, 1.4))
            script._wait_until(script.now + rng.uniform(0.0, 0.6))
        script._move(person.rest_pose(script.hand.t[0]), 1.0)
        script._wait_until(script.now + rng.uniform(*REST_S))
    script._wait_until(duration - 1.0)
