"""Which frames of objects the recogniser takes in (ROS-free; the node only reports the verdict).

A frame is dropped when its frame id is not the expected one (the table region and support
height are in that frame), when it holds more objects than ``max_objects``, when its stamp
repeats the last one (a duplicated message would count twice towards ``confirm_frames``) or
goes back by less than ``restart_s`` (out of order). A stamp more than ``restart_s`` back means
the input started over (a looping bag, a restarted simulation): the frame is taken and the
recognition restarts. Objects with a non-finite position, confidence or height are left out of
a frame that is otherwise taken. Empty frames and empty or unknown labels are no error: the
table may be empty and the recogniser may not know an object.
"""
import math
from dataclasses import dataclass, field


@dataclass
class Verdict:
    observations: list = None  # what to observe; None: the frame is dropped
    restart: bool = False  # the input started over: forget everything first
    problems: list = field(default_factory=list)  # why the frame or some objects were dropped


class InputCheck:
    def __init__(self, frame_id="world", max_objects=300, restart_s=1.0):
        """``frame_id`` "" takes any frame."""
        self.frame_id, self.max_objects, self.restart_s = frame_id, int(max_objects), float(restart_s)
        self.last_stamp = None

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


def _observation_problem(obs):
    if not all(math.isfinite(c) for c in obs.position):
        return "its position is not finite"
    if not math.isfinite(obs.confidence):
        return "its confidence is not finite"
    if obs.bottom_z is not None and not math.isfinite(obs.bottom_z):
        return "its height is not finite (pose or dimensions)"
    return None
