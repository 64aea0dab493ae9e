"""What the rostests share: builders of good and bad messages, a watch on the /diagnostics
status of a kitchen_diagnostics.InputHealth and the base of the bad-input test cases, and a
record of a topic's arrivals for the tests that a topic never pauses."""
import io
import threading
import time
import unittest

import numpy as np
import rospy
from diagnostic_msgs.msg import DiagnosticArray
from kitchen_msgs.msg import Object, ObjectArray
from sensor_msgs.msg import PointCloud2, PointField

XYZ = [PointField(n, 4 * i, PointField.FLOAT32, 1) for i, n in enumerate('xyz')]
XYZRGB = XYZ + [PointField('rgb', 12, PointField.FLOAT32, 1)]


def now():
    """The current time in whole microseconds: PCL stamps keep no more, so outputs carry this."""
    t = rospy.Time.now()
    return rospy.Time(t.secs, t.nsecs // 1000 * 1000)


def wait_until(condition, timeout_s, poll_s=0.05):
    """Polls ``condition()`` on the wall clock until it holds (True) or ``timeout_s`` passes (False)."""
    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > deadline or rospy.is_shutdown():
            return False
        time.sleep(poll_s)
    return True


def wait_for_subscribers(*publishers, timeout_s=30.0):
    return wait_until(lambda: all(p.get_num_connections() > 0 for p in publishers), timeout_s, 0.1)


class Arrivals:
    """(wall time, stamp, value(msg)) of every message of a topic, in arrival order."""

    def __init__(self, topic, msg_type, value):
        self._lock = threading.Lock()
        self._items = []
        self._value = value
        self._subscriber = rospy.Subscriber(topic, msg_type, self._on_message)

    def _on_message(self, msg):
        with self._lock:
            self._items.append((time.monotonic(), msg.header.stamp.to_sec(), self._value(msg)))

    def __len__(self):
        with self._lock:
            return len(self._items)

    def since(self, start):
        """A copy of the arrivals from the start-th on."""
        with self._lock:
            return self._items[start:]

    def last_value(self):
        with self._lock:
            return self._items[-1][2] if self._items else None


def longest_pauses(arrivals):
    """(longest wall-time gap, longest stamp step) between consecutive arrivals."""
    walls, stamps = [a[0] for a in arrivals], [a[1] for a in arrivals]
    return max(b - a for a, b in zip(walls, walls[1:])), max(b - a for a, b in zip(stamps, stamps[1:]))


def cloud(points, stamp, frame, fields=XYZRGB, organized=True):
    """PointCloud2 of (height, width, 4) float32 points (x, y, z, packed rgb), the first
    ``len(fields)`` channels of each; ``organized=False`` flattens it to one row."""
    height, width = (points.shape[0], points.shape[1]) if organized else (1, points.shape[0] * points.shape[1])
    data = np.ascontiguousarray(points[..., :len(fields)]).tobytes()
    msg = PointCloud2(height=height, width=width, fields=fields, is_bigendian=False, point_step=4 * len(fields),
                      row_step=4 * len(fields) * width, data=data, is_dense=False)
    msg.header.stamp, msg.header.frame_id = stamp, frame
    return msg


def short_data(msg):
    """The cloud with half its data: its size fields no longer match (a corrupt cloud)."""
    msg.data = msg.data[:len(msg.data) // 2]
    return msg


def truncated(msg):
    """A message of the same type whose wire form is cut in half: the receiving node's client
    library fails to deserialize it (the node itself never sees it)."""
    buffer = io.BytesIO()
    msg.serialize(buffer)
    wire = buffer.getvalue()[:len(buffer.getvalue()) // 2]

    class Truncated(type(msg)):
        __slots__ = ()  # genpy fills only the fields named here from keywords: none

        def serialize(self, buff):
            buff.write(wire)

    return Truncated()


def kitchen_object(label, x, y, z, size=0.08, confidence=0.9, camera='cam1'):
    """An upright box-shaped object of ``size`` m resting with its centre at (x, y, z)."""
    obj = Object(label=label, label_confidence=confidence, shape=Object.SHAPE_CYLINDER, shape_confidence=0.9,
                 point_count=100, cameras=[camera])
    obj.pose.position.x, obj.pose.position.y, obj.pose.position.z = x, y, z
    obj.pose.orientation.w = 1.0
    obj.dimensions.x = obj.dimensions.y = obj.dimensions.z = size
    return obj


def object_array(objects, stamp, frame='world'):
    msg = ObjectArray(objects=list(objects))
    msg.header.stamp, msg.header.frame_id = stamp, frame
    return msg


class InputStatus:
    """Watches the /diagnostics status of an InputHealth whose name contains ``status_part``
    (the node's name and its task): the reasons of the drops it reports and its count of
    inputs taken. A reason counts only while the summary reports drops ("N inputs dropped: "):
    InputHealth says so once per new drop, so an earlier case's reason is not seen again."""

    def __init__(self, status_part):
        self._lock = threading.Lock()
        self._reasons = []
        self._summaries = []
        self._frames = None
        self._status_part = status_part
        self._subscriber = rospy.Subscriber('/diagnostics', DiagnosticArray, self._on_diagnostics)

    def _on_diagnostics(self, msg):
        for status in msg.status:
            if self._status_part not in status.name:
                continue
            values = {v.key: v.value for v in status.values}
            with self._lock:
                self._frames = int(values['frames'])
                self._summaries.append(status.message)
                if 'inputs dropped' in status.message:
                    self._reasons.append(values['last dropped frame'])

    def clear(self):
        with self._lock:
            del self._reasons[:]
            del self._summaries[:]

    def reasons(self):
        with self._lock:
            return list(self._reasons)

    def frames(self):
        """Inputs taken so far (None before the first status)."""
        with self._lock:
            return self._frames

    def wait_for(self, reason_part, timeout_s=4.0):
        """True once a status reports a dropped input whose reason contains ``reason_part``."""
        return wait_until(lambda: any(reason_part in r for r in self.reasons()), timeout_s, 0.02)

    def settle(self, timeout_s=4.0):
        """Waits for a status that reports no new drop (every earlier drop has been reported),
        then forgets what was seen: a case starts from here."""
        self.clear()
        settled = self.wait_for_summary('', timeout_s, lambda summary: 'inputs dropped' not in summary)
        self.clear()
        return settled

    def wait_for_summary(self, part, timeout_s=4.0, condition=None):
        """True once a status summary contains ``part`` (and meets ``condition(summary)``)."""
        def seen():
            with self._lock:
                return any(part in summary and (condition is None or condition(summary)) for summary in self._summaries)
        return wait_until(seen, timeout_s, 0.02)

    def wait_for_frames(self, more_than, timeout_s=4.0):
        """True once the status counts more than ``more_than`` inputs taken."""
        return wait_until(lambda: (self.frames() or 0) > more_than, timeout_s, 0.02)


class BadInputCase(unittest.TestCase):
    """Base of the bad-input rostests: every case starts after a good input went through and
    the node's status has settled, sends its bad input, expects the drop to be reported
    (``expect_dropped``) and the next good input to go through (``assert_recovers``).
    A subclass sets ``status`` (an InputStatus) in setUpClass and implements
    ``publish_good(stamp)`` and ``processed(stamp)`` (the good input of ``stamp`` came through)."""

    GOOD_TIMEOUT_S = 10.0  # the first good input may take a while (connections, a model to load)
    RETRY_S = 0.5  # a good input is sent again when none came through after this long

    def send_good(self):
        """Good inputs until one comes through; True if one did within GOOD_TIMEOUT_S. Sets
        ``last_good`` to the stamp of the last one sent."""
        sent = []

        def through():
            return any(self.processed(stamp) for stamp in sent)

        deadline = time.monotonic() + self.GOOD_TIMEOUT_S
        while not through() and time.monotonic() < deadline and not rospy.is_shutdown():
            sent.append(now())
            self.publish_good(sent[-1])
            wait_until(through, self.RETRY_S)
        self.last_good = sent[-1]
        return through()

    def setUp(self):
        self.assertTrue(self.send_good(), 'no good input came through')
        self.assertTrue(self.status.settle(), 'no /diagnostics status')

    def assert_recovers(self, after='the bad one'):
        self.assertTrue(self.send_good(), 'the good input after %s did not come through' % after)

    def expect_dropped(self, reason):
        """The bad input just sent is reported with ``reason``, and the next good one comes through."""
        self.assertTrue(self.status.wait_for(reason), 'no /diagnostics warning with %r: %s' % (reason, self.status.reasons()))
        self.assert_recovers()
