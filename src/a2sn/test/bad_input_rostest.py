#!/usr/bin/env python3
"""Bad input through action_recognition: each bad object array must be dropped (or its bad
objects left out) with the node's /diagnostics status naming the problem, and the next good
frame taken as usual. Empty arrays and labels are no error, a stamp far back restarts the
recognition. A message that cannot be deserialized must not cost the publisher's connection.
Then the coffee task loses its input for 30 s: the events expire, /kitchen/action claims
nothing from the objects last seen, and coffee is recognised again once they are back.
The test drives /clock at SPEED x real time."""
import sys
import threading
import time

import rospy
import rostest
from coffee_task import coffee_frames
from kitchen_diagnostics.testing import BadInputCase, InputStatus, kitchen_object, now, object_array, truncated, wait_until
from kitchen_msgs.msg import ActionState, EventArray, ObjectArray
from rosgraph_msgs.msg import Clock

SPEED = 5.0
TABLE_Z = 0.95  # object centres: resting on the launch file's support_z 0.90
LOST_S = 2.0  # the launch file's lost_s
MUG_PRESENT = 'mug present'


class SimClock(threading.Thread):
    """Publishes /clock at SPEED x real time from 1000 s on."""

    def __init__(self):
        super().__init__(daemon=True)
        self.publisher = rospy.Publisher('/clock', Clock, queue_size=1)

    def run(self):
        start = time.monotonic()
        while not rospy.is_shutdown():
            try:
                self.publisher.publish(Clock(clock=rospy.Time.from_sec(1000.0 + SPEED * (time.monotonic() - start))))
            except rospy.ROSException:  # shutting down
                return
            time.sleep(0.005)


class BadInput(BadInputCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('action_recognition_bad_input_test')
        SimClock().start()
        cls.lock = threading.Lock()
        cls.actions, cls.events = [], []
        rospy.Subscriber('/kitchen/action', ActionState, lambda m: cls.received(cls.actions, m))
        rospy.Subscriber('/kitchen/events', EventArray, lambda m: cls.received(cls.events, m))
        cls.status = InputStatus('action_recognition: input')
        cls.pub = rospy.Publisher('/kitchen/objects', ObjectArray, queue_size=20)
        assert wait_until(lambda: cls.pub.get_num_connections() > 0 and cls.status.frames() is not None, 60.0), \
            'action_recognition did not come up'

    @classmethod
    def received(cls, messages, msg):
        with cls.lock:
            messages.append(msg)

    def mug_frame(self, stamp, **kwargs):
        return object_array([kitchen_object('mug', 0.1, 0.0, TABLE_Z, **kwargs)], stamp)

    def taken(self, msg):
        """Publishes ``msg``; True once the node counts it as taken."""
        frames = self.status.frames()
        self.pub.publish(msg)
        return self.status.wait_for_frames(frames)

    def publish_good(self, stamp):
        self.frames_before = self.status.frames()
        self.pub.publish(self.mug_frame(stamp))

    def processed(self, _stamp):
        """The node counts one more frame taken (the node publishes no output per frame)."""
        return self.status.frames() > self.frames_before

    def check_dropped(self, bad, reason):
        self.pub.publish(bad)
        self.expect_dropped(reason)

    def test_empty_array_is_taken(self):
        self.assertTrue(self.taken(object_array([], now())))
        self.assertEqual(self.status.reasons(), [])

    def test_empty_label_is_taken(self):
        self.assertTrue(self.taken(object_array([kitchen_object('', 0.1, 0.0, TABLE_Z)], now())))
        self.assertEqual(self.status.reasons(), [])

    def test_nan_position(self):
        bad = self.mug_frame(now())
        bad.objects[0].pose.position.x = float('nan')
        self.check_dropped(bad, "object 0 ('mug') left out: its position is not finite")

    def test_infinite_dimensions(self):
        bad = self.mug_frame(now())
        bad.objects[0].dimensions.z = float('inf')
        self.check_dropped(bad, 'its height is not finite')

    def test_huge_object_count(self):
        crowd = [kitchen_object('mug', 0.1, 0.0, TABLE_Z)] * 10000
        self.check_dropped(object_array(crowd, now()), '10000 objects, more than the limit of 300')

    def test_unknown_frame_id(self):
        self.check_dropped(object_array([], now(), frame='nowhere_frame'), "objects in frame 'nowhere_frame', not 'world'")

    def test_duplicated_stamp(self):
        self.check_dropped(self.mug_frame(self.last_good), 'repeats the last one')

    def test_stamp_slightly_back(self):
        self.check_dropped(self.mug_frame(self.last_good - rospy.Duration(0.5)), 'behind the last one')

    def test_stamp_far_back_restarts(self):
        self.assertTrue(self.taken(self.mug_frame(self.last_good - rospy.Duration(30.0))))
        self.assertEqual(self.status.reasons(), [])

    def test_message_that_cannot_be_deserialized(self):
        self.check_dropped(truncated(self.mug_frame(now())), 'corrupt kitchen_msgs/ObjectArray message')

    def play_coffee(self, until_recognised):
        """The coffee task at 2 frames per simulated second; returns the stamp of its start and
        whether coffee was recognised (stopping there when ``until_recognised``)."""
        start = now()

        def recognised():
            with self.lock:
                return any(a.recognised == 'coffee' and a.header.stamp >= start for a in self.actions)

        for i, frame in enumerate(coffee_frames(TABLE_Z)):
            stamp = start + rospy.Duration(0.5 * i)
            wait_until(lambda: rospy.Time.now() >= stamp, 5.0, 0.005)
            self.pub.publish(object_array([kitchen_object(l, *p) for l, p in frame.items()], stamp))
            if until_recognised and recognised():
                break
        return start, wait_until(recognised, 3.0)

    def test_input_lost_for_30_s(self):
        _, recognised = self.play_coffee(until_recognised=True)
        self.assertTrue(recognised, 'coffee not recognised before the input was lost')
        lost_at = now()
        self.assertTrue(wait_until(lambda: rospy.Time.now() > lost_at + rospy.Duration(30.0), 30.0 / SPEED + 5.0))
        self.assertTrue(self.status.wait_for_summary('no objects for'), 'no /diagnostics warning about the lost input')
        stale_from = lost_at + rospy.Duration(LOST_S + 1.0)  # one tick of margin
        with self.lock:
            during = [a for a in self.actions if stale_from < a.header.stamp <= lost_at + rospy.Duration(30.0)]
            events = [e for e in self.events if stale_from < e.header.stamp <= lost_at + rospy.Duration(30.0)]
        self.assertGreaterEqual(len(during), 25, 'the node stopped publishing while its input was lost')
        self.assertEqual([a.recognised for a in during if a.recognised], [], 'recognised from objects not seen for 30 s')
        self.assertEqual([e.names for e in events if e.names], [], 'events kept alive without input')
        _, recognised = self.play_coffee(until_recognised=True)
        self.assertTrue(recognised, 'coffee not recognised once the objects were back')


if __name__ == '__main__':
    rostest.rosrun('a2sn', 'bad_input', BadInput, sys.argv)
