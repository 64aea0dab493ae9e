#!/usr/bin/env python3
"""PlaneSegmentation's nodelet orients a plane found without an up axis towards the camera
(~camera_frame in tf), as Pipeline does with the registered camera position: the plane z = 1
in the world frame has its normal up for a camera above it and down for one below it."""
import sys
import threading
import unittest

import numpy as np
import rospy
import rostest
from kitchen_diagnostics.testing import cloud, now, wait_for_subscribers, wait_until
from kitchen_msgs.msg import PlaneArray
from sensor_msgs.msg import PointCloud2


def plane_points(size=40, spacing=0.01, height=1.0):
    """A size x size grid of points on z = height, grey. (size, size, 4) float32."""
    x, y = np.meshgrid(np.arange(size) * spacing, np.arange(size) * spacing)
    grey = np.full(x.shape, 0x808080, np.uint32).view(np.float32)
    return np.stack([x, y, np.full(x.shape, height), grey], axis=-1).astype(np.float32)


class PlaneViewpoint(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('plane_viewpoint_test')
        cls.lock = threading.Lock()
        cls.planes = {}  # nodelet -> last PlaneArray
        cls.subscribers = [rospy.Subscriber('%s/planes' % name, PlaneArray, cls.on_planes, name)
                           for name in ('planes_above', 'planes_below')]
        cls.pub = rospy.Publisher('plane_cloud', PointCloud2, queue_size=2)
        assert wait_for_subscribers(cls.pub)

    @classmethod
    def on_planes(cls, msg, name):
        if msg.planes:
            with cls.lock:
                cls.planes[name] = msg.planes[0]

    def normal_seen_by(self, name):
        def found():
            with self.lock:
                return name in self.planes

        # Until the static camera poses are on tf, the stage drops the frame: send again.
        def sent_until_found():
            self.pub.publish(cloud(plane_points(), now(), 'world'))
            return wait_until(found, 1.0)

        self.assertTrue(wait_until(sent_until_found, 30.0, 0.0), 'no plane from ' + name)
        with self.lock:
            return np.array(self.planes[name].coefficients[:3])

    def test_plane_normal_points_to_a_camera_above(self):
        np.testing.assert_allclose(self.normal_seen_by('planes_above'), [0, 0, 1], atol=1e-3)

    def test_plane_normal_points_to_a_camera_below(self):
        np.testing.assert_allclose(self.normal_seen_by('planes_below'), [0, 0, -1], atol=1e-3)


if __name__ == '__main__':
    rostest.rosrun('kitchen_perception', 'plane_viewpoint', PlaneViewpoint, sys.argv)
