#!/usr/bin/env python3
"""Bad input through one camera's pipeline (camera.launch): each bad cloud on ~input must be
dropped by the calibration stage with its /diagnostics status naming the problem (stamps that
go back or repeat are no error), the manager must stay up, and the next good cloud must come
out of object segmentation as usual."""
import sys
import time
import unittest

import numpy as np
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from kitchen_msgs.msg import ObjectArray
from sensor_msgs.msg import PointCloud2, PointField

CAMERA = 'badcam'
FRAME = CAMERA + '_rgb_optical_frame'
WIDTH, HEIGHT, FOCAL = 160, 120, 140.0
XYZ = [PointField(n, 4 * i, PointField.FLOAT32, 1) for i, n in enumerate('xyz')]
XYZRGB = XYZ + [PointField('rgb', 12, PointField.FLOAT32, 1)]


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


def cloud(points, stamp, fields=XYZRGB, frame=FRAME, organized=True):
    height, width = (points.shape[0], points.shape[1]) if organized else (1, points.shape[0] * points.shape[1])
    data = np.ascontiguousarray(points[..., :len(fields)]).tobytes()
    msg = PointCloud2(height=height, width=width, fields=fields, is_bigendian=False, point_step=4 * len(fields),
                      row_step=4 * len(fields) * width, data=data, is_dense=False)
    msg.header.stamp, msg.header.frame_id = stamp, frame
    return msg


def now():
    """The current time in whole microseconds: PCL stamps keep no more, so outputs carry this."""
    t = rospy.Time.now()
    return rospy.Time(t.secs, t.nsecs // 1000 * 1000)


def corrupt(msg):
    msg.data = msg.data[:len(msg.data) // 2]
    return msg


class BadInput(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('bad_input_test')
        cls.outputs, cls.warnings = [], []
        rospy.Subscriber('/%s/object_segmentation/objects' % CAMERA, ObjectArray,
                         lambda msg: cls.outputs.append(msg.header.stamp))
        # The calibration stage's status names its last dropped frame (and WARNs in the second it happens).
        rospy.Subscriber('/diagnostics', DiagnosticArray, lambda msg: cls.warnings.extend(
            v.value for s in msg.status if 'calibration' in s.name for v in s.values if v.key == 'last dropped frame'))
        cls.pub = rospy.Publisher('/%s/sd/points' % CAMERA, PointCloud2, queue_size=1, latch=False)
        deadline = time.time() + 30
        while cls.pub.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.1)
        cls.points = scene_points()
        cls.last_good = None
        cls.send_good(cls)  # the pipeline is up (and ICP/tf settled) before the first bad frame

    def send_good(self):
        stamp = now()
        self.pub.publish(cloud(self.points, stamp))
        deadline = time.time() + 10
        while stamp not in self.outputs and time.time() < deadline:
            time.sleep(0.05)
        self.last_good = stamp
        return stamp in self.outputs

    def check(self, bad, expected_warning=None):
        del self.warnings[:]
        self.pub.publish(bad)
        time.sleep(0.3)
        if expected_warning:
            deadline = time.time() + 4
            while not any(expected_warning in w for w in self.warnings) and time.time() < deadline:
                time.sleep(0.1)
            self.assertTrue(any(expected_warning in w for w in self.warnings),
                            'no /diagnostics warning with %r: %s' % (expected_warning, self.warnings))
        self.assertTrue(self.send_good(), 'the good frame after the bad one was not processed')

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
        self.check(corrupt(cloud(self.points, now())), 'corrupt')

    def test_stamp_going_backwards(self):
        self.check(cloud(self.points, self.last_good - rospy.Duration(5.0)))

    def test_duplicated_stamp(self):
        self.check(cloud(self.points, self.last_good))


if __name__ == '__main__':
    rostest.rosrun('kitchen_perception', 'bad_input', BadInput, sys.argv)
