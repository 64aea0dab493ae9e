#!/usr/bin/env python3
"""rostest: the dispatcher fuses three cameras, survives one stopping, and takes it back."""
import sys
import threading
import unittest

import rospy
import rostest
from kitchen_msgs.msg import Object, ObjectArray

CAMERAS = ['cam1', 'cam2', 'cam3']
RATE_HZ = 10.0


class DispatcherDropoutTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.received = []  # (wall receive time, ObjectArray)
        self.stopped = set()
        self.publishers = {camera: rospy.Publisher(camera + '/objects', ObjectArray, queue_size=10) for camera in CAMERAS}
        rospy.Subscriber('kitchen/objects', ObjectArray, self.on_objects)
        self.timer = rospy.Timer(rospy.Duration(1.0 / RATE_HZ), self.publish_frame)

    def tearDown(self):
        self.timer.shutdown()

    def on_objects(self, msg):
        with self.lock:
            self.received.append((rospy.get_time(), msg))

    def publish_frame(self, _event):
        stamp = rospy.Time.now()
        for index, camera in enumerate(CAMERAS):
            if camera in self.stopped:
                continue
            mug = Object(label='mug', label_confidence=0.9, point_count=100 + index, cameras=[camera])
            mug.pose.position.x = 0.1 + 0.005 * index  # each camera sees it slightly elsewhere
            mug.pose.position.z = 0.8
            mug.pose.orientation.w = 1.0
            mug.dimensions.x = mug.dimensions.y = 0.08
            mug.dimensions.z = 0.1
            msg = ObjectArray(objects=[mug])
            msg.header.stamp = stamp
            msg.header.frame_id = 'world'
            self.publishers[camera].publish(msg)

    def wait_for(self, condition, timeout, what):
        deadline = rospy.get_time() + timeout
        while rospy.get_time() < deadline and not rospy.is_shutdown():
            with self.lock:
                if condition(list(self.received)):
                    return
            rospy.sleep(0.05)
        self.fail(f'timed out after {timeout} s waiting for {what}')

    def cameras_of_last(self, received):
        return received[-1][1].objects[0].cameras if received and received[-1][1].objects else []

    def test_dropout_and_return(self):
        self.wait_for(lambda r: sorted(self.cameras_of_last(r)) == CAMERAS, 10.0, 'one mug fused from all three cameras')
        with self.lock:
            self.assertEqual(len(self.received[-1][1].objects), 1)
        stop_time = rospy.get_time()
        self.stopped.add('cam2')
        self.wait_for(lambda r: r[-1][0] > stop_time and self.cameras_of_last(r) == ['cam1', 'cam3'], 5.0,
                      'fusion of the two cameras still running')
        # Keep cam2 silent for 3 s more; the output must never pause for 1 s or longer.
        quiet_until = rospy.get_time() + 3.0
        self.wait_for(lambda r: r[-1][0] >= quiet_until, 5.0, 'three more seconds of output')
        with self.lock:
            times = [t for t, _ in self.received if t >= stop_time]
        gaps = [later - earlier for earlier, later in zip(times, times[1:])]
        self.assertTrue(times and times[0] - stop_time < 1.0, 'first output after the stop came late')
        self.assertLess(max(gaps), 1.0, f'/kitchen/objects paused {max(gaps):.2f} s while cam2 was stopped')
        self.stopped.clear()
        self.wait_for(lambda r: sorted(self.cameras_of_last(r)) == CAMERAS, 5.0, 'cam2 taken back')


if __name__ == '__main__':
    rospy.init_node('dispatcher_dropout_test')
    rostest.rosrun('kitchen_dispatcher', 'fault_camera_dropout', DispatcherDropoutTest, sys.argv)
