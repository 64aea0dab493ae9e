#!/usr/bin/env python3
"""A camera's nodelet manager killed (SIGKILL) while clouds keep coming: roslaunch must start a
new manager process and the stages must be loaded into it again, so that objects come out of
the pipeline again within a minute."""
import os
import signal
import sys
import threading
import time
import unittest
from xmlrpc.client import ServerProxy

import rosgraph
import rospy
import rostest
from kitchen_msgs.msg import ObjectArray
from sensor_msgs.msg import PointCloud2

from kitchen_diagnostics.testing import now, wait_until

from bad_input_rostest import CAMERA, cloud, scene_points

MANAGER = '/%s_manager' % CAMERA
RECOVERY_S = 60.0


def manager_pid():
    """The process id of the running manager, or None while there is none."""
    try:
        uri = rosgraph.Master('/manager_respawn_test').lookupNode(MANAGER)
        code, _, pid = ServerProxy(uri).getPid('/manager_respawn_test')
    except Exception:  # not registered (yet), or registered but already dead
        return None
    return pid if code == 1 else None


class ManagerRespawn(unittest.TestCase):
    def setUp(self):
        rospy.init_node('manager_respawn_test')
        self.outputs = []
        rospy.Subscriber('/%s/object_segmentation/objects' % CAMERA, ObjectArray,
                         lambda msg: self.outputs.append(time.time()))
        publisher = rospy.Publisher('/%s/sd/points' % CAMERA, PointCloud2, queue_size=1)
        points = scene_points()

        def publish_at_5_hz():
            while not rospy.is_shutdown():
                publisher.publish(cloud(points, now()))
                time.sleep(0.2)
        threading.Thread(target=publish_at_5_hz, daemon=True).start()

    def output_after(self, start, timeout_s):
        return wait_until(lambda: any(t > start for t in self.outputs), timeout_s)

    def test_objects_come_again_after_the_manager_is_killed(self):
        self.assertTrue(self.output_after(0, 60), 'the pipeline never produced objects')
        old_pid = manager_pid()
        self.assertIsNotNone(old_pid, 'no pid of %s' % MANAGER)
        os.kill(old_pid, signal.SIGKILL)
        killed = time.time()
        self.assertTrue(self.output_after(killed + 1.0, RECOVERY_S),
                        'no objects within %.0f s of killing %s' % (RECOVERY_S, MANAGER))
        new_pid = manager_pid()
        self.assertNotIn(new_pid, (None, old_pid), 'objects came, but not from a new manager process')
        rospy.loginfo('manager_respawn: objects again %.1f s after the kill', min(t for t in self.outputs if t > killed + 1.0) - killed)


if __name__ == '__main__':
    rostest.rosrun('kitchen_perception', 'fault_manager_respawn', ManagerRespawn, sys.argv)
