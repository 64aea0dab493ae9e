#!/usr/bin/env python3
"""Bad input through one camera's pipeline (camera.launch): each bad cloud on ~input must be
dropped by the calibration stage with its /diagnostics status naming the problem (stamps that
go back or repeat are no error), the manager must stay up, and the next good cloud must come
out of object segmentation as usual."""
import functools
import sys

import numpy as np
import rospy
import rostest
from kitchen_diagnostics import testing
from kitchen_diagnostics.testing import XYZ, BadInputCase, InputStatus, now, short_data, wait_for_subscribers
from kitchen_msgs.msg import ObjectArray
from sensor_msgs.msg import PointCloud2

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
        cls.outputs = []
        rospy.Subscriber('/%s/object_segmentation/objects' % CAMERA, ObjectArray,
                         lambda msg: cls.outputs.append(msg.header.stamp))
        # The calibration stage's status names its last dropped frame.
        cls.status = InputStatus('calibration: input')
        cls.pub = rospy.Publisher('/%s/sd/points' % CAMERA, PointCloud2, queue_size=5)
        wait_for_subscribers(cls.pub)
        cls.points = scene_points()

    def publish_good(self, stamp):
        self.pub.publish(cloud(self.points, stamp))

    def processed(self, stamp):
        """The frame came out of object segmentation."""
        return stamp in self.outputs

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

    def test_unorganized_cloud(self):
        self.check(cloud(self.points, now(), organized=False), 'organized')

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
