#!/usr/bin/env python3
"""Integration test of the ObjectRecognition nodelet: one synthetic organized frame with a box-like
object and an object whose indices lie outside the cloud; the output must keep the stamp and the
objects, name the first and mark the second unknown, and the nodelet must keep running."""
import struct
import sys
import unittest

import numpy as np
import rospy
import rostest
from kitchen_diagnostics.testing import now
from kitchen_msgs.msg import Object, ObjectArray
from sensor_msgs.msg import PointCloud2, PointField

WIDTH, HEIGHT = 64, 48


def synthetic_frame(stamp):
    """A camera-frame cloud (y down = world down): a red face and a white top of a box 1.2 m away."""
    points = np.full((HEIGHT, WIDTH, 4), np.nan, np.float32)
    indices = []
    for row in range(10, 40):
        for col in range(20, 44):
            top = row < 18
            x = (col - 32) * 0.004
            y = -0.06 if top else (row - 25) * 0.004
            z = 1.2 + (18 - row) * 0.004 if top else 1.2
            rgb = 0xF0F0F0 if top else 0xC02020
            points[row, col, :3] = (x, y, z)
            points[row, col, 3] = struct.unpack('f', struct.pack('I', rgb))[0]
            indices.append(row * WIDTH + col)
    cloud = PointCloud2(height=HEIGHT, width=WIDTH, is_dense=False, is_bigendian=False, point_step=16,
                        row_step=16 * WIDTH, data=points.tobytes(),
                        fields=[PointField(name, 4 * i, PointField.FLOAT32, 1) for i, name in enumerate('xyz')] +
                        [PointField('rgb', 12, PointField.FLOAT32, 1)])
    cloud.header.stamp, cloud.header.frame_id = stamp, 'test_cam_rgb_optical_frame'
    objects = ObjectArray(header=cloud.header)
    objects.objects = [Object(indices=indices, point_count=len(indices)),
                       Object(indices=[WIDTH * HEIGHT + 7] * 30, point_count=30)]
    return cloud, objects


class ObjectRecognitionTest(unittest.TestCase):
    def test_names_objects_and_survives_bad_indices(self):
        received = []
        rospy.Subscriber('test_cam/recognised_objects', ObjectArray, received.append)
        cloud_pub = rospy.Publisher('test_cam/sd/points', PointCloud2, queue_size=2)
        objects_pub = rospy.Publisher('test_cam/objects', ObjectArray, queue_size=2)
        deadline = rospy.Time.now() + rospy.Duration(40)
        stamps = []
        while len(received) < 2 and rospy.Time.now() < deadline and not rospy.is_shutdown():
            stamps.append(now())  # whole microseconds: the cloud's PCL stamp keeps no more
            cloud, objects = synthetic_frame(stamps[-1])
            cloud_pub.publish(cloud)
            objects_pub.publish(objects)
            rospy.sleep(0.2)
        self.assertGreaterEqual(len(received), 2, 'no output from the nodelet within the deadline')
        out = received[-1]
        self.assertIn(out.header.stamp, stamps)
        self.assertEqual(len(out.objects), 2)
        named, bad = out.objects
        self.assertNotEqual(named.label, '')
        self.assertIn(named.shape, (Object.SHAPE_BOX, Object.SHAPE_CYLINDER))
        self.assertTrue(0.0 <= named.label_confidence <= 1.0 and 0.0 < named.shape_confidence <= 1.0)
        self.assertEqual(bad.label, 'unknown')
        self.assertEqual(bad.shape, Object.SHAPE_UNKNOWN)
        self.assertEqual(len(named.indices), 30 * 24, 'the input fields must pass through unchanged')


if __name__ == '__main__':
    rospy.init_node('check_object_recognition')
    rostest.rosrun('kitchen_recognition', 'object_recognition', ObjectRecognitionTest, sys.argv)
