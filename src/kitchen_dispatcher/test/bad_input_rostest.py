#!/usr/bin/env python3
"""Bad input through the dispatcher (three cameras): each bad object array or object points
cloud must be left out with the dispatcher's /diagnostics status naming the problem, the other
cameras' objects still fused, and the next good frame fused as usual. Stamps that go back or
repeat, empty arrays and clouds are no error; a message that cannot be deserialized never
reaches the node (roscpp drops it), so only recovery is checked for it."""
import sys
import threading

import numpy as np
import rospy
import rostest
from kitchen_diagnostics.testing import (XYZ, BadInputCase, InputStatus, cloud, kitchen_object, now, object_array,
                                         short_data, truncated, wait_for_subscribers, wait_until)
from kitchen_msgs.msg import ObjectArray
from sensor_msgs.msg import PointCloud2

CAMERAS = ['cam1', 'cam2', 'cam3']


def mug(camera):
    return kitchen_object('mug', 0.1, 0.0, 0.95, camera=camera)


GOOD_POINTS = 20


def points(count=GOOD_POINTS, value=0.5):
    return np.full((1, count, 4), value, np.float32)


class BadInput(BadInputCase):
    RETRY_S = 0.2  # well within ~camera_timeout: a camera silent longer is left out of the fusion

    @classmethod
    def setUpClass(cls):
        rospy.init_node('dispatcher_bad_input_test')
        cls.lock = threading.Lock()
        cls.outputs = {}  # stamp -> ObjectArray
        cls.merged_points = {}  # stamp -> points in kitchen/object_points
        rospy.Subscriber('kitchen/objects', ObjectArray, cls.on_objects)
        # Subscribing to the merged points makes the dispatcher take in each camera's object points.
        rospy.Subscriber('kitchen/object_points', PointCloud2, cls.on_points)
        cls.status = InputStatus('dispatcher: input')
        cls.objects_pubs = {c: rospy.Publisher(c + '/objects', ObjectArray, queue_size=5) for c in CAMERAS}
        cls.points_pubs = {c: rospy.Publisher(c + '/object_segmentation/cloud', PointCloud2, queue_size=5) for c in CAMERAS}
        assert wait_for_subscribers(*cls.objects_pubs.values(), *cls.points_pubs.values())

    @classmethod
    def on_objects(cls, msg):
        with cls.lock:
            cls.outputs[msg.header.stamp] = msg

    @classmethod
    def on_points(cls, msg):
        with cls.lock:
            cls.merged_points[msg.header.stamp] = msg.width * msg.height

    def fused(self, stamp):
        with self.lock:
            return self.outputs.get(stamp)

    def publish_frame(self, stamp, arrays=None):
        """One frame of every camera: ``arrays`` (camera -> ObjectArray) replaces the usual one mug."""
        for camera in CAMERAS:
            msg = (arrays or {}).get(camera) or object_array([mug(camera)], stamp)
            self.objects_pubs[camera].publish(msg)

    def publish_good(self, stamp):
        for camera in CAMERAS:
            self.points_pubs[camera].publish(cloud(points(), stamp, 'world'))
        self.publish_frame(stamp)

    def processed(self, stamp):
        """The frame came out fused, with every camera's points."""
        with self.lock:
            return (stamp in self.outputs and len(self.outputs[stamp].objects) == 1
                    and self.merged_points.get(stamp) == len(CAMERAS) * GOOD_POINTS)

    def setUp(self):
        super().setUp()
        # Waiting for the status took longer than ~camera_timeout: the cameras are taken back first.
        self.assert_recovers('the wait for the status')

    def check_object_left_out(self, bad_mug, reason):
        stamp = now()
        self.publish_frame(stamp, {'cam1': object_array([bad_mug], stamp)})
        self.assertTrue(wait_until(lambda: self.fused(stamp) is not None, 5.0), 'the frame was not fused at all')
        self.assertEqual(sorted(self.fused(stamp).objects[0].cameras), ['cam2', 'cam3'], 'the bad object was fused')
        self.expect_dropped(reason)

    def check_points_left_out(self, bad_cloud, reason):
        self.points_pubs['cam1'].publish(bad_cloud)
        stamp = now()
        self.publish_frame(stamp)
        self.expect_dropped(reason)

    def test_empty_arrays_fuse_to_no_objects(self):
        stamp = now()
        self.publish_frame(stamp, {c: object_array([], stamp) for c in CAMERAS})
        self.assertTrue(wait_until(lambda: self.fused(stamp) is not None, 5.0), 'empty arrays were not fused')
        self.assertEqual(len(self.fused(stamp).objects), 0)
        self.assert_recovers('empty arrays')

    def test_nan_position(self):
        bad = mug('cam1')
        bad.pose.position.y = float('nan')
        self.check_object_left_out(bad, "object 0 ('mug') of cam1 dropped: its position is not finite")

    def test_infinite_dimensions(self):
        bad = mug('cam1')
        bad.dimensions.z = float('inf')
        self.check_object_left_out(bad, 'its dimensions are not finite')

    def test_zero_orientation_quaternion(self):
        bad = mug('cam1')
        bad.pose.orientation.w = 0.0
        self.check_object_left_out(bad, 'its orientation quaternion is zero')

    def test_huge_object_count(self):
        stamp = now()
        crowd = [kitchen_object('mug', 0.001 * i, 0.0, 0.95, camera='cam1') for i in range(10000)]
        self.publish_frame(stamp, {'cam1': object_array(crowd, stamp)})
        self.expect_dropped('objects of cam1 dropped: 10000 objects, more than the limit of 100')

    def test_frame_without_a_transform(self):
        stamp = now()
        self.publish_frame(stamp, {'cam1': object_array([mug('cam1')], stamp, frame='nowhere_frame')})
        self.expect_dropped("frame 'nowhere_frame' has no transform to 'world'")

    def test_stamp_going_backwards(self):
        self.publish_frame(self.last_good - rospy.Duration(5.0))
        self.assert_recovers('stamps that went back')

    def test_duplicated_stamp(self):
        self.publish_frame(self.last_good)
        self.assert_recovers('a repeated stamp')

    def test_message_that_cannot_be_deserialized(self):
        stamp = now()
        self.publish_frame(stamp, {'cam1': truncated(object_array([mug('cam1')], stamp))})
        self.assert_recovers('a corrupt message')

    def test_points_in_another_frame(self):
        self.check_points_left_out(cloud(points(), now(), 'cam1_rgb_optical_frame'),
                                   "object points of cam1 left out of kitchen/object_points: they are in frame "
                                   "'cam1_rgb_optical_frame', not 'world'")

    def test_corrupt_points(self):
        self.check_points_left_out(short_data(cloud(points(), now(), 'world')), 'corrupt cloud')

    def test_points_without_rgb(self):
        self.check_points_left_out(cloud(points(), now(), 'world', fields=XYZ), 'point fields differ')

    def test_empty_and_all_nan_points_are_merged(self):
        for bad in (points(0), points(value=np.nan)):
            self.points_pubs['cam1'].publish(cloud(bad, now(), 'world'))
            stamp = now()
            self.publish_frame(stamp)
            self.assertTrue(wait_until(lambda: stamp in self.merged_points, 5.0), 'no merged points')
        self.assertFalse(self.status.wait_for('', 1.5), 'dropped: %s' % self.status.reasons())


if __name__ == '__main__':
    rostest.rosrun('kitchen_dispatcher', 'bad_input', BadInput, sys.argv)
