"""Scripted kitchen tasks: the hand brings objects from the shelves, pours and stirs, puts them back.

A task is one instance of an A2SN master sequence, drawn with the generator of
A2SN's master-sequences format module (``a2sn.sequences``, which imports nothing
of the recogniser), so the simulated scene and the recogniser's graphs share one
definition. The
generated event intervals are turned into hand motions; the ground-truth
events are what the scene then really shows:

- ``<object> present``: the object is on the table (or held over it), from the
  moment it lands there until it is lifted to go back to its shelf. A second
  ``present`` of an object already on the table re-places it: it is lifted and
  set down elsewhere, and its present interval restarts at the new landing.
- ``<object> moving``: the hand lifts the object off the table to pour (into
  the mug) or stir, from lift-off to set-down.

A motion starts when its generated onset asks for it, or as soon as the hand
is free, so events may run a little later than generated, never earlier.
"""
import collections

import numpy as np
from a2sn.errors import A2SNError
from a2sn.sequences import load_master_sequences as read_master_sequences
from scipy.spatial.transform import Rotation, Slerp

from .clutter import choose_objects, clutter_count, clutter_layout
from .config import ConfigError, DEFAULT_MASTER_SEQUENCES
from .geometry import Pose, rot_axis, smoothstep
from .person import Person

TASK_STREAM = 2           # rng stream of the task script (see camera.CALIBRATION_STREAM)
PRESENT, MOVING = 1, 2    # event kinds (DESIGN.md): event id = object id * 10 + kind
TASKS = ('static', 'sequence', 'capture', 'clutter')   # besides the actions of the master-sequences file

SceneState = collections.namedtuple('SceneState', 'time objects hand carried events action')
"""objects: {name: Pose}; hand: Pose or None (nobody there); carried: object name or None;
events: [(event id, 'milk present')] active; action: (name, start, end), name '' when idle."""


def load_master_sequences(path=None):
    """(a2sn KitchenObjects, {action: a2sn SequenceGenerator}) from the A2SN master-sequences YAML."""
    try:
        return read_master_sequences(path or DEFAULT_MASTER_SEQUENCES)
    except A2SNError as error:
        raise ConfigError(str(error)) from None


class Timeline:
    """Hand keyframes, object attachments and resting poses, events and actions over time."""

    def __init__(self, kitchen, task_objects=None):
        self.kitchen = kitchen
        self.task_objects = task_objects          # a2sn KitchenObjects (event ids), None: no events
        self.keys = []                            # [(t, hand Pose)]
        self.attachments = []                     # [(t_grasp, t_release, object name, hand -> object Pose)]
        self.rests = {o.name: [(-np.inf, kitchen.shelf_poses[o.name])] for o in kitchen.objects}
        self.events = []                          # [(event id, name, start, end)]
        self.actions = []                         # [(name, start, end)]
        self.duration = 0.0

    # -- queries ---------------------------------------------------------------

    def hand(self, t):
        if not self.keys:
            return None
        times = [k[0] for k in self.keys]
        i = int(np.searchsorted(times, t, side='right')) - 1
        if i < 0:
            return self.keys[0][1]
        if i >= len(self.keys) - 1:
            return self.keys[-1][1]
        (t0, a), (t1, b) = self.keys[i], self.keys[i + 1]
        s = float(smoothstep((t - t0) / (t1 - t0))) if t1 > t0 else 1.0
        R = Slerp([0.0, 1.0], Rotation.from_matrix([a.R, b.R]))([s]).as_matrix()[0]
        return Pose(R, a.t + s * (b.t - a.t))

    def state(self, t):
        hand = self.hand(t)
        carried, poses = None, {}
        for name, rests in self.rests.items():
            poses[name] = [pose for since, pose in rests if since <= t][-1]
        for t0, t1, name, offset in self.attachments:
            if t0 <= t < t1:
                poses[name] = hand @ offset
                carried = name
        events = sorted({(e, n) for e, n, start, end in self.events if start <= t < end})
        action = next((a for a in self.actions if a[1] <= t < a[2]), ('', t, t))
        return SceneState(t, poses, hand, carried, events, action)

    def event_id(self, kitchen_name, kind):
        """Event id and name in the A2SN vocabulary, None for objects the tasks do not know."""
        if self.task_objects is None:
            return None
        for task_name in self.task_objects.names:
            if self.kitchen.task_objects.get(task_name, task_name) == kitchen_name:
                event = self.task_objects.event_id(task_name, kind)
                return event, self.task_objects.event_name(event)
        return None


class Script:
    """Builds a Timeline: the hand's motions one after the other, with their events."""

    def __init__(self, kitchen, task_objects, rng):
        self.kitchen, self.rng = kitchen, rng
        self.person = Person(kitchen.person)
        self.timeline = Timeline(kitchen, task_objects)
        timing = kitchen.timing
        self.reach_s, self.lift_s = timing.number('reach_s', 1.2, 0.1), timing.number('lift_s', 0.6, 0.1)
        self.transfer_s, self.lower_s = timing.number('transfer_s', 1.8, 0.1), timing.number('lower_s', 0.6, 0.1)
        self.retract_s, self.lead_in_s = timing.number('retract_s', 1.0, 0.1), timing.number('lead_in_s', 1.0, 0.0)
        self.clearance = timing.number('clearance_m', 0.12, 0.0)
        self.pour_tilt = np.radians(timing.number('pour_tilt_deg', 100.0, 0.0, 180.0))
        self.now = 0.0
        self.pose = {o.name: kitchen.shelf_poses[o.name] for o in kitchen.objects}
        self.on_table = []                    # in arrival order
        self.present_since = {}
        self._key(0.0, self.person.rest_pose())

    # -- low level ---------------------------------------------------------------

    def _key(self, t, pose):
        self.timeline.keys.append((t, pose))
        self.now = t

    def _move(self, pose, duration):
        self._key(self.now + duration, pose)

    def _wait_until(self, t):
        if t > self.now:
            self._key(t, self.timeline.keys[-1][1])

    def _grasp(self, name):
        self._grasp_start = (self.now, Pose.inverse(self.hand) @ self.pose[name])

    def _release(self, name):
        t0, offset = self._grasp_start
        self.timeline.attachments.append((t0, self.now, name, offset))
        self.pose[name] = self.hand @ offset
        self.timeline.rests[name].append((self.now, self.pose[name]))

    @property
    def hand(self):
        return self.timeline.keys[-1][1]

    def _event(self, name, kind, start, end):
        ident = self.timeline.event_id(name, kind)
        if ident is not None:
            self.timeline.events.append((ident[0], ident[1], start, end))

    # -- geometry of grasping ---------------------------------------------------------

    def _grasp_pose(self, name, object_pose):
        """Hand pose holding the object from the side that faces the person."""
        obj = self.kitchen.by_name[name]
        shoulder = np.array([np.clip(object_pose.t[0], -self.person.x_limit, self.person.x_limit),
                             self.person.stand_y, self.person.shoulder_height])
        approach = object_pose.t - shoulder
        approach[2] = 0.0
        approach /= np.linalg.norm(approach)
        up = np.array([0.0, 0.0, 1.0])
        R = np.column_stack([approach, np.cross(up, approach), up])
        local = object_pose.R.T @ approach
        depth = abs(local[0]) * obj.size[0] / 2 + abs(local[1]) * obj.size[1] / 2
        return Pose(R, object_pose.t - approach * (depth + self.person.hand[0] / 2 - 0.025))

    def _hand_for(self, name, object_pose, offset):
        """Hand pose that puts the carried object at object_pose, approaching it like a grasp."""
        R = self._grasp_pose(name, object_pose).R
        return Pose(R, object_pose.t - R @ offset.t)

    @staticmethod
    def _raised(pose, dz):
        return Pose(pose.R, pose.t + [0.0, 0.0, dz])

    def _backed_off(self, pose):
        """The hand 12 cm back along its fingers and 5 cm up: before a grasp, after letting go."""
        return self._raised(Pose(pose.R, pose.t - pose.R[:, 0] * 0.12), 0.05)

    def _retract(self, pose):
        """After letting go at pose: back off, then let the arm hang."""
        self._move(self._backed_off(pose), self.retract_s * 0.4)
        self._move(self.person.rest_pose(pose.t[0]), self.retract_s * 0.6)

    def _free_spot(self, name, region):
        """A random table position whose footprint keeps the gap to every object on the table."""
        kitchen, obj = self.kitchen, self.kitchen.by_name[name]
        x0, x1, y0, y1 = region
        r = obj.footprint_radius
        for _ in range(200):
            x, y = self.rng.uniform(x0 + r, x1 - r), self.rng.uniform(y0 + r, y1 - r)
            if all(np.hypot(x - self.pose[o].t[0], y - self.pose[o].t[1])
                   >= r + kitchen.by_name[o].footprint_radius + kitchen.gap for o in self.on_table if o != name):
                return x, y
        raise ConfigError('%s: no free place for %s in %s' % (kitchen.path, name, list(region)))

    # -- motions -------------------------------------------------------------------

    def _pick(self, name):
        """Reach for the object and grasp it: returns the grasp time (it leaves its place right after)."""
        grasp = self._grasp_pose(name, self.pose[name])
        self._move(self._backed_off(grasp), self.reach_s * 0.7)
        self._move(grasp, self.reach_s * 0.3)
        self._grasp(name)
        return self.now

    def _carry(self, name, target):
        """From the grasp, carry the object to target (resting pose) and let go: returns the landing time."""
        offset = self._grasp_start[1]
        top = max(self.pose[name].t[2], target.t[2]) + self.clearance
        self._move(self._raised(self.hand, top - self.pose[name].t[2]), self.lift_s)
        final = self._hand_for(name, target, offset)
        self._move(self._raised(final, top - target.t[2]), self.transfer_s)
        self._move(final, self.lower_s)
        landing = self.now
        self._release(name)
        self._retract(final)
        return landing

    def _table_pose(self, name, region):
        x, y = self._free_spot(name, region)
        return self.kitchen.resting_pose(self.kitchen.by_name[name], x, y, 0.0, self.kitchen.table_height)

    def fetch(self, name, land_at):
        """Bring the object from its shelf (or re-place it on the table), landing at land_at or later."""
        before_landing = self.reach_s + self.lift_s + self.transfer_s + self.lower_s
        self._wait_until(land_at - before_landing)
        if name in self.on_table:               # a repeated "present": set it down elsewhere
            lift = self._pick(name)
            self._close_present(name, lift)
            self.on_table.remove(name)
        else:
            self._pick(name)
        landing = self._carry(name, self._table_pose(name, self.kitchen.task_region))
        self.on_table.append(name)
        self.present_since[name] = landing
        return landing

    def move_object(self, name, start, end):
        """Lift the object off the table at start (or later), pour into the mug or stir, set it down by end."""
        if name not in self.on_table:
            self.fetch(name, start)
        self._wait_until(start - self.reach_s)
        lift = self._pick(name)
        offset = self._grasp_start[1]
        obj = self.kitchen.by_name[name]
        mug = self.kitchen.task_objects.get('mug', 'mug')
        hold = self.hand
        up = self._raised(hold, 0.08)
        # Keyframes (pose, nominal seconds), scaled to the event's length; a 0 marks the pour's
        # hold, which absorbs any extra time (a stir spreads it over all its circles).
        steps = []
        if mug != name and mug in self.on_table:     # pour into the mug
            mug_obj = self.kitchen.by_name[mug]
            # Beside the mug on the side the tilt (about the fingers' axis) swings the top to.
            above = (self.pose[mug].t + [0.0, 0.0, mug_obj.size[2] / 2 + obj.size[2] / 2 + 0.06]
                     + hold.R[:, 1] * (0.35 * obj.size[2] + mug_obj.size[0] / 2))
            level = Pose(hold.R, above - hold.R @ offset.t)
            tilted = Pose(level.R @ rot_axis([1.0, 0.0, 0.0], self.pour_tilt), level.t)
            steps = [(up, 1.0), (level, 2.0), (tilted, 1.5), (tilted, 0.0), (level, 1.5), (up, 2.0), (hold, 1.0)]
        else:                                    # stir: small circles just above the table
            for k in range(8):
                a = 2 * np.pi * k / 4
                steps.append((Pose(hold.R, up.t + [0.025 * np.cos(a), 0.025 * np.sin(a), -0.04]), 0.5))
            steps = [(up, 1.0)] + steps + [(hold, 1.0)]
        fixed = sum(d for _, d in steps)
        span = max(end - lift, 0.5 * fixed)
        hold_index = next((i for i, (_, d) in enumerate(steps) if d == 0.0), None)
        scale = min(1.0, span / fixed)
        extra = max(span - fixed, 0.0)
        for i, (pose, d) in enumerate(steps):
            duration = d * scale
            if i == hold_index:
                duration = extra
            elif hold_index is None:
                duration += extra / len(steps)
            if duration > 0:
                self._move(pose, duration)
        set_down = self.now
        self._release(name)
        self._retract(hold)
        self._event(name, MOVING, lift, set_down)
        return set_down

    def put_back(self, name):
        """Carry the object from the table back to its shelf slot."""
        lift = self._pick(name)
        self._close_present(name, lift)
        self.on_table.remove(name)
        self._carry(name, self.kitchen.shelf_poses[name])

    def _close_present(self, name, end):
        self._event(name, PRESENT, self.present_since.pop(name), end)

    # -- whole tasks ------------------------------------------------------------------

    def action(self, action, generator):
        """One generated instance of an action, then the objects go back to their shelves."""
        sequence = generator.generate(self.rng)
        names = self.timeline.task_objects.names
        first = self.now + self.lead_in_s
        base = first + self.reach_s + self.lift_s + self.transfer_s + self.lower_s
        end = base
        for interval in sequence.intervals:
            task_name, kind = names[interval.event // 10 - 1], interval.event % 10
            name = self.kitchen.kitchen_object(task_name).name
            if kind == PRESENT:
                end = max(end, self.fetch(name, base + interval.start), base + interval.end)
            elif kind == MOVING:
                end = max(end, self.move_object(name, base + interval.start, base + interval.end))
            # other event kinds have no motion in a kitchen
        self.timeline.actions.append((action, first, end))
        self._wait_until(end)
        for name in reversed(list(self.on_table)):
            self.put_back(name)

    def finish(self):
        self._wait_until(self.now + 1.0)
        for name in list(self.present_since):
            self._close_present(name, np.inf)
        self.timeline.duration = self.now
        return self.timeline


def static_scene(kitchen, task_objects, rng, names=None):
    """Every object of the kitchen (or those named) at a random non-overlapping pose on the table, nobody there;
    the others stay on their shelves."""
    unknown = sorted(set(names or ()) - set(kitchen.by_name))
    if unknown:
        raise ConfigError('%s: no object %s (known: %s)' % (kitchen.path, ', '.join(map(repr, unknown)),
                                                          ', '.join(sorted(kitchen.by_name))))
    placed = [obj for obj in kitchen.objects if names is None or obj.name in names]
    for _ in range(50):                       # a fresh layout when the random packing jams
        script = Script(kitchen, task_objects, rng)
        try:
            for obj in sorted(placed, key=lambda o: -o.footprint_radius):
                x, y = script._free_spot(obj.name, kitchen.static_region)
                script.pose[obj.name] = kitchen.resting_pose(obj, x, y, rng.uniform(-np.pi, np.pi), kitchen.table_height)
                script.on_table.append(obj.name)
        except ConfigError:
            continue
        return still_scene(script, {obj.name: script.pose[obj.name] for obj in placed})
    raise ConfigError('%s: the objects do not fit in placement.static_region' % kitchen.path)


def still_scene(script, poses):
    """The Timeline of a scene where nothing moves and nobody is there: the objects at poses, present throughout."""
    timeline = script.timeline
    timeline.keys = []
    for name, pose in poses.items():
        timeline.rests[name] = [(-np.inf, pose)]
        script._event(name, PRESENT, -np.inf, np.inf)
    return timeline


def build_timeline(kitchen, task, seed, master_sequences=None, count=3, objects=None):
    """The Timeline of task ('static', 'sequence', 'capture' or an action of the master sequences) from the seed.

    objects: the names a static scene puts on the table (None: all), the one object of a capture
    (None: the hand alone over the empty table), the number of objects of a clutter scene
    (clutter.clutter_count)."""
    from .staging import capture_timeline
    rng = np.random.default_rng([seed, TASK_STREAM])
    task_objects, generators = load_master_sequences(master_sequences)
    if task == 'static':
        return static_scene(kitchen, task_objects, rng, objects)
    if task == 'clutter':
        names = choose_objects(kitchen, rng, clutter_count(objects))
        poses = clutter_layout(kitchen, names, rng)
        return still_scene(Script(kitchen, task_objects, rng), poses)    # after choose_objects: it adds objects
    if task == 'capture':
        if objects and len(objects) > 1:
            raise ConfigError('a capture stages one object alone, not %d' % len(objects))
        return capture_timeline(kitchen, task_objects, rng, objects[0] if objects else None)
    if task == 'sequence':
        actions = sorted(generators)
        chosen = [actions[i] for i in rng.choice(len(actions), size=count, replace=count > len(actions))]
    elif task in generators:
        chosen = [task]
    else:
        raise ConfigError('unknown task %r (known: %s)' % (task, ', '.join(list(TASKS) + sorted(generators))))
    script = Script(kitchen, task_objects, rng)
    for action in chosen:
        script.action(action, generators[action])
    return script.finish()
