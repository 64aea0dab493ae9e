"""Objects seen on the table -> A2SN events, with hysteresis (ROS-free; used by the node).

Per object (one track per object name of the object list):
- ``present`` switches on once the object is seen in ``confirm_frames`` consecutive frames,
  and off once it has not been seen for more than ``lost_s`` seconds: one missed or one
  spurious detection neither erases nor creates the event;
- ``moving`` switches on once the object is seen displaced from its rest position by more
  than ``move_m`` horizontally or ``lift_m`` vertically, in ``confirm_frames`` consecutive
  frames; it switches off once the object has stayed within ``still_m`` of one place for
  ``still_s`` seconds, and that place becomes its new rest position. A moving
  object that goes out of sight (lifted, occluded by a hand) stays moving until it is lost.
Perception labels are mapped to object names with ``labels`` (e.g. ``nescafe: coffee``);
labels that map to no object ("", "unknown", other objects) are ignored. With a ``region``
(the table's volume), objects outside it (on the shelves, in the person's hands far above the
table) are not seen at all: "present" means present on the table.

``extractor_from_params`` builds the extractor from the node's private parameters (the keys of
config/events.yaml): the node and ``a2sn demonstrations`` extract events by the same rules.
"""
import math
from dataclasses import dataclass

from .errors import A2SNError
from .objects import KitchenObjects


#: The node's parameters of event extraction besides ``labels`` (config/events.yaml, launch overrides).
EVENT_PARAMS = ("confirm_frames", "lost_s", "move_m", "lift_m", "still_m", "still_s", "min_confidence", "region",
                "support_z", "support_m")


@dataclass
class Observation:
    label: str
    position: tuple  # (x, y, z) in a frame whose z axis points up, metres
    confidence: float = 1.0
    bottom_z: float = None  # height of the object's lowest point; None: unknown (taken as resting)


@dataclass
class _Track:
    present: bool = False
    moving: bool = False
    seen_streak: int = 0
    displaced_streak: int = 0
    last_seen: float = -math.inf
    rest: tuple = None
    still_anchor: tuple = None
    still_since: float = 0.0


class EventExtractor:
    """Turns per-frame object observations into the set of active event ids."""

    def __init__(self, objects, labels=None, confirm_frames=2, lost_s=2.0, move_m=0.05, lift_m=0.03,
                 still_m=0.02, still_s=1.0, min_confidence=0.0, region=None,
                 support_z=None, support_m=0.03):
        if not isinstance(objects, KitchenObjects):
            objects = KitchenObjects(objects)
        self.objects = objects
        self.labels = {name: name for name in objects.names}
        for label, name in (labels or {}).items():
            if name not in objects:
                raise A2SNError("label %r maps to unknown object %r (known: %s)"
                                % (label, name, ", ".join(objects.names)))
            self.labels[label] = name
        if (confirm_frames < 1 or lost_s <= 0 or move_m <= 0 or lift_m <= 0 or still_m <= 0 or still_s <= 0
                or support_m <= 0):
            raise A2SNError("event thresholds must be positive (confirm_frames >= 1)")
        self.confirm_frames, self.lost_s = int(confirm_frames), float(lost_s)
        self.move_m, self.lift_m = float(move_m), float(lift_m)
        self.still_m, self.still_s = float(still_m), float(still_s)
        self.min_confidence = float(min_confidence)
        self.region = _region(region)
        self.support_z = None if support_z is None else float(support_z)
        self.support_m = float(support_m)
        self.reset()

    def reset(self):
        self._tracks = {name: _Track() for name in self.objects.names}

    def adopt_tracks(self, other):
        """Carry the tracks of the objects ``other`` (an extractor being replaced) shares with this one,
        so that their events go on without waiting for ``confirm_frames`` again."""
        for name, track in other._tracks.items():
            if name in self._tracks:
                self._tracks[name] = _Track(**vars(track))

    def update(self, stamp, observations):
        """One frame at time ``stamp`` (seconds); returns the active event ids, ascending."""
        best = {}
        for obs in observations:
            name = self.labels.get(obs.label)
            if name is not None and obs.confidence >= self.min_confidence and self._inside(obs.position):
                if name not in best or obs.confidence > best[name].confidence:
                    best[name] = obs
        for name, track in self._tracks.items():
            obs = best.get(name)
            if obs is None or not (track.present or self._resting(obs)):
                self._unseen(track, stamp)
            else:
                self._seen(track, stamp, tuple(float(c) for c in obs.position))
        return self.active

    def expire(self, stamp):
        """Objects unseen for more than ``lost_s`` at ``stamp`` are lost even when no frame
        arrives (the perception stopped publishing); returns the active events."""
        for track in self._tracks.values():
            if (track.present or track.moving) and stamp - track.last_seen > self.lost_s:
                self._lose(track)
        return self.active

    def _resting(self, obs):
        return self.support_z is None or obs.bottom_z is None or obs.bottom_z <= self.support_z + self.support_m

    def _inside(self, position):
        return self.region is None or all(low <= float(c) <= high for c, (low, high) in zip(position, self.region))

    @property
    def active(self):
        events = []
        for name, track in self._tracks.items():
            obj = self.objects[name]
            if track.present:
                events.append(obj.PRESENT)
            if track.moving:
                events.append(obj.MOVING)
        return sorted(events)

    def _unseen(self, track, stamp):
        track.seen_streak = 0
        track.displaced_streak = 0
        if (track.present or track.moving) and stamp - track.last_seen > self.lost_s:
            self._lose(track)

    @staticmethod
    def _lose(track):
        track.present = track.moving = False
        track.rest = track.still_anchor = None

    def _seen(self, track, stamp, position):
        track.last_seen = stamp
        track.seen_streak += 1
        if not track.present:
            if track.seen_streak >= self.confirm_frames:
                track.present = True
                track.rest = track.still_anchor = position
                track.still_since = stamp
            return
        if _distance(position, track.still_anchor) > self.still_m:
            track.still_anchor, track.still_since = position, stamp
        displaced = (math.hypot(position[0] - track.rest[0], position[1] - track.rest[1]) > self.move_m
                     or abs(position[2] - track.rest[2]) > self.lift_m)
        if not track.moving:
            track.displaced_streak = track.displaced_streak + 1 if displaced else 0
            if track.displaced_streak >= self.confirm_frames:
                track.moving = True
        elif stamp - track.still_since >= self.still_s:
            track.moving = False
            track.displaced_streak = 0
            track.rest = track.still_anchor


def extractor_from_params(objects, params):
    """An EventExtractor for ``objects`` from a mapping of the node's parameters (``labels`` and
    EVENT_PARAMS; absent, None or "" values take the defaults)."""
    labels = params.get("labels") or {}
    if not isinstance(labels, dict):
        raise A2SNError("labels must be a mapping from perception label to object name")
    thresholds = {k: params[k] for k in EVENT_PARAMS if params.get(k) not in (None, "")}
    try:
        return EventExtractor(objects, labels, **thresholds)
    except (TypeError, ValueError) as e:
        raise A2SNError("event extraction parameters: %s" % e) from None


def _region(region):
    """[min_x, max_x, min_y, max_y, min_z, max_z] -> ((min, max) per axis), or None for no region."""
    if region is None:
        return None
    try:
        bounds = [float(v) for v in region]
    except (TypeError, ValueError):
        raise A2SNError("region must be 6 numbers [min_x, max_x, min_y, max_y, min_z, max_z], got %r" % (region,))
    if len(bounds) != 6 or any(bounds[i] >= bounds[i + 1] for i in (0, 2, 4)):
        raise A2SNError("region must be 6 numbers [min_x, max_x, min_y, max_y, min_z, max_z] with min < max, got %r"
                        % (region,))
    return tuple(zip(bounds[0::2], bounds[1::2]))


def _distance(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))
