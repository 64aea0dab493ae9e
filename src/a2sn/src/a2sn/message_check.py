"""Which frames of objects the recogniser takes in (ROS-free; the node only reports the verdict).

A frame is dropped when its frame id is not the expected one (the table region and support
height are in that frame), when it holds more objects than ``max_objects``, when its stamp
repeats the last one (a duplicated message would count twice towards ``confirm_frames``) or
goes back by less than ``restart_s`` (out of order). A stamp more than ``restart_s`` back means
the input started over (a looping bag, a restarted simulation): the frame is taken and the
recognition restarts. Objects with a non-finite position, confidence or height are left out of
a frame that is otherwise taken. Empty frames and empty or unknown labels are no error: the
table may be empty and the recogniser may not know an object.

``check_message`` takes a kitchen_msgs/ObjectArray as it is (any object with its fields): the node
and ``a2sn demonstrations`` (bags recorded from the running system) read frames through it alike.
"""
import math
from dataclasses import dataclass, field

from .errors import A2SNError
from .events import Observation


@dataclass
class Verdict:
    observations: list = None  # what to observe; None: the frame is dropped
    restart: bool = False  # the input started over: forget everything first
    problems: list = field(default_factory=list)  # why the frame or some objects were dropped


def input_check_from_params(params):
    """The InputCheck of a mapping of the node's parameters (``frame_id``, ``max_objects``)."""
    frame_id, max_objects = params.get("frame_id", "world"), params.get("max_objects", 300)
    if not isinstance(frame_id, str):
        raise A2SNError("~frame_id must be a string, got %r" % (frame_id,))
    if isinstance(max_objects, bool) or not isinstance(max_objects, int):
        raise A2SNError("~max_objects must be an integer, got %r" % (max_objects,))
    return InputCheck(frame_id, max_objects)


class InputCheck:
    def __init__(self, frame_id="world", max_objects=300, restart_s=1.0):
        """``frame_id`` "" takes any frame."""
        self.frame_id, self.max_objects, self.restart_s = frame_id, int(max_objects), float(restart_s)
        self.last_stamp = None

    def check_message(self, msg):
        """The verdict on one kitchen_msgs/ObjectArray (its objects as Observations)."""
        observations = [Observation(o.label, (o.pose.position.x, o.pose.position.y, o.pose.position.z),
                                    o.label_confidence, box_bottom(o)) for o in msg.objects]
        return self.check(msg.header.stamp.to_sec(), msg.header.frame_id, observations)

    def check(self, stamp, frame_id, observations):
        """The verdict on one frame (``observations``: a2sn.events.Observation) at ``stamp`` s."""
        if self.frame_id and frame_id != self.frame_id:
            return Verdict(problems=["objects in frame '%s', not '%s'" % (frame_id, self.frame_id)])
        if len(observations) > self.max_objects:
            return Verdict(problems=["%d objects, more than the limit of %d (~max_objects)"
                                     % (len(observations), self.max_objects)])
        if not math.isfinite(stamp):
            return Verdict(problems=["stamp %r is not finite" % stamp])
        restart = self.last_stamp is not None and stamp < self.last_stamp - self.restart_s
        if not restart and self.last_stamp is not None and stamp <= self.last_stamp:
            what = "repeats the last one" if stamp == self.last_stamp else "is %.3f s behind the last one" % (
                self.last_stamp - stamp)
            return Verdict(problems=["stamp %.3f %s" % (stamp, what)])
        self.last_stamp = stamp
        verdict = Verdict(observations=[], restart=restart)
        for index, obs in enumerate(observations):
            problem = _observation_problem(obs)
            if problem:
                verdict.problems.append("object %d ('%s') left out: %s" % (index, obs.label, problem))
            else:
                verdict.observations.append(obs)
        return verdict


def box_bottom(obj):
    """Height of the lowest corner of an object's oriented box (z up)."""
    q, d = obj.pose.orientation, obj.dimensions
    # third row of the box's rotation matrix: how much each box axis points up
    up = (2 * (q.x * q.z - q.w * q.y), 2 * (q.y * q.z + q.w * q.x), 1 - 2 * (q.x * q.x + q.y * q.y))
    return obj.pose.position.z - 0.5 * (abs(up[0]) * d.x + abs(up[1]) * d.y + abs(up[2]) * d.z)


def _observation_problem(obs):
    if not all(math.isfinite(c) for c in obs.position):
        return "its position is not finite"
    if not math.isfinite(obs.confidence):
        return "its confidence is not finite"
    if obs.bottom_z is not None and not math.isfinite(obs.bottom_z):
        return "its height is not finite (pose or dimensions)"
    return None
