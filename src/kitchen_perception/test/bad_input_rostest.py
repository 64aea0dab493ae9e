#!/usr/bin/env python3
"""Bad input through one camera's pipeline (camera.launch): each bad cloud on ~input must be
dropped by the calibration stage with its /diagnostics status naming the problem (stamps that
go back or repeat are no error), the manager must stay up, and the next good cloud must come
out of object segmentation as usual. An unorganized cloud is no bad input: it must give the
objects of its organized original, with or without the camera's camera_info."""
import functools
import sys

import threading

import numpy as np
import rospy
import rostest
from kitchen_diagnostics import testing
from kitchen_diagnostics.testing import (XYZ, BadInputCase, InputStatus, now, short_data, wait_for_subscribers,
                                         wait_until)
from kitchen_msgs.msg import ObjectArray
from sensor_msgs.msg import CameraInfo, PointCloud2

CAMERA = 'badcam'
FRAME = CAMERA + '_rgb_optical_frame'
WIDTH, HEIGHT, FOCAL = 160, 120, 140.0
cloud = functools.partial(testing.cloud, frame=FRAME)


def scene_points(width=WIDTH, height=HEIGHT):
    """A camera 2 m above the floor looking down (see the static tf in the .test): a table top
    1.1 m away with a 15 cm box on it, the floor around the table. (height, width, 4) float32."""
    u, v = np.meshgrid(np.arange(width) - width / 2.0, np.arange(height) - height / 2.0)
    depth = np.full(u.shape, 2.0)
    rx, ry = u / FOCAL, v / FOCAL
    on_table = (np.abs(rx * 1.1) < 0.5) & (np.abs(ry * 1.1) < 0.35)
    depth[on_table] = 1.1
    on_box = (np.abs(rx * 0.95) < 0.05) & (np.abs(ry * 0.95) < 0.05)
    depth[on_box] = 0.95
    rgb = np.full(u.shape, 0x808080, np.uint32)
    rgb[on_box] = 0xc02020
    points = np.stack([rx * depth, ry * depth, depth, rgb.view(np.float32)], axis=-1).astype(np.float32)
    return points


class BadInput(BadInputCase):
    GOOD_TIMEOUT_S = 20.0  # the first frames run ICP
    RETRY_S = 2.0

    @classmethod
    def setUpClass(cls):
        rospy.init_node('bad_input_test')
        cls.lock = threading.Lock()
        cls.outputs = {}  # stamp -> ObjectArray
        rospy.Subscriber('/%s/object_segmentation/objects' % CAMERA, ObjectArray, cls.on_objects)
        # The calibration stage's status names its last dropped frame.
        cls.status = InputStatus('calibration: input')
        cls.pub = rospy.Publisher('/%s/sd/points' % CAMERA, PointCloud2, queue_size=5)
        wait_for_subscribers(cls.pub)
        cls.points = scene_points()
        cls.info_pub = rospy.Publisher('/%s/sd/camera_info' % CAMERA, CameraInfo, queue_size=1, latch=True)

    @classmethod
    def on_objects(cls, msg):
        with cls.lock:
            cls.outputs[msg.header.stamp] = msg

    def publish_good(self, stamp):
        self.pub.publish(cloud(self.points, stamp))

    def processed(self, stamp):
        """The frame came out of object segmentation."""
        with self.lock:
            return stamp in self.outputs

    def objects_of(self, msg):
        """The objects segmented in `msg` (None if none came out within 10 s)."""
        self.pub.publish(msg)
        if not wait_until(lambda: self.processed(msg.header.stamp), 10.0):
            return None
        with self.lock:
            return self.outputs[msg.header.stamp].objects

    def assert_same_objects(self, unorganized, organized, camera):
        self.assertIsNotNone(unorganized, 'no objects from the unorganized cloud (%s)' % camera)
        self.assertEqual(len(unorganized), len(organized), camera)
        for u, o in zip(unorganized, organized):
            self.assertEqual(list(u.indices), list(o.indices), camera)
            for axis in 'xyz':
                self.assertAlmostEqual(getattr(u.pose.position, axis), getattr(o.pose.position, axis), 3, camera)
                self.assertAlmostEqual(getattr(u.dimensions, axis), getattr(o.dimensions, axis), 3, camera)

    def check(self, bad, expected_warning=None):
        self.pub.publish(bad)
        if expected_warning:
            self.expect_dropped(expected_warning)
        else:
            self.assert_recovers()

    def test_empty_cloud(self):
        self.check(cloud(np.zeros((0, 0, 4), np.float32), now()), 'empty')

    def test_all_nan_cloud(self):
        self.check(cloud(np.full((HEIGHT, WIDTH, 4), np.nan, np.float32), now()), 'NaN')

    def test_unorganized_cloud_gives_the_objects_of_its_organized_original(self):
        organized = self.objects_of(cloud(self.points, now()))
        self.assertIsNotNone(organized, 'no objects from the organized cloud')
        self.assertEqual(len(organized), 1, 'the box on the table')
        # Flattened to one row, the points keep their indices: the same index sets must come out.
        fitted = self.objects_of(cloud(self.points, now(), organized=False))
        self.assert_same_objects(fitted, organized, 'intrinsics fitted to the points')
        info = CameraInfo(width=WIDTH, height=HEIGHT, K=[FOCAL, 0, WIDTH / 2.0, 0, FOCAL, HEIGHT / 2.0, 0, 0, 1])
        info.header.frame_id = FRAME
        self.info_pub.publish(info)
        # Latched: the object stage gets it on connecting, before a cloud has passed the stages before it.
        self.assertTrue(wait_until(lambda: self.info_pub.get_num_connections() > 0, 10.0), 'nobody takes camera_info')
        from_info = self.objects_of(cloud(self.points, now(), organized=False))
        self.assert_same_objects(from_info, organized, 'camera_info')

    def test_all_nan_unorganized_cloud(self):
        self.check(cloud(np.full((HEIGHT, WIDTH, 4), np.nan, np.float32), now(), organized=False), 'NaN')

    def test_ten_times_oversized_unorganized_cloud(self):
        self.check(cloud(scene_points(512 * 10, 424), now(), organized=False), 'larger than the limit')

    def test_cloud_without_rgb(self):
        self.check(cloud(self.points, now(), fields=XYZ), 'rgb')

    def test_ten_times_oversized_cloud(self):
        self.check(cloud(scene_points(512 * 10, 424), now()), 'larger than the limit')

    def test_frame_without_a_transform(self):
        self.check(cloud(self.points, now(), frame='nowhere_frame'), 'nowhere_frame')

    def test_corrupt_cloud_data_shorter_than_its_size(self):
        self.check(short_data(cloud(self.points, now())), 'corrupt')

    def test_stamp_going_backwards(self):
        self.check(cloud(self.points, self.last_good - rospy.Duration(5.0)))

    def test_duplicated_stamp(self):
        self.check(cloud(self.points, self.last_good))


if __name__ == '__main__':
    rostest.rosrun('kitchen_perception', 'bad_input', BadInput, sys.argv)
