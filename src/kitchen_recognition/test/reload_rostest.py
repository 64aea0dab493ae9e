#!/usr/bin/env python3
"""rostest: the recognition nodelet's ~reload takes a model re-trained into its model directory
(the new class count in the answer) and refuses a broken one (missing file, missing directory),
the old model labelling the next frames; frames keep coming out through every reload."""
import os
import shutil
import tempfile
import threading
import time
import unittest

import rospkg
import rospy
import rostest
from dynamic_reconfigure.client import Client
from kitchen_diagnostics.testing import now
from kitchen_msgs.msg import ObjectArray
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import PointCloud2
from std_srvs.srv import Trigger

from check_object_recognition import synthetic_frame

NODE = '/test_cam_object_recognition'


class ReloadTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.outputs = []  # (wall time, label of the box)
        self.work = tempfile.mkdtemp(prefix='recognition_reload_')
        self.models = os.path.join(rospkg.RosPack().get_path('kitchen_recognition'), 'models')
        self.logged = []  # the nodelet's log lines
        rospy.Subscriber('test_cam/recognised_objects', ObjectArray, self.on_output)
        rospy.Subscriber('/rosout', Log, lambda msg: self.logged.append(msg.msg))
        self.cloud_pub = rospy.Publisher('test_cam/sd/points', PointCloud2, queue_size=2)
        self.objects_pub = rospy.Publisher('test_cam/objects', ObjectArray, queue_size=2)
        self.publishing = True
        self.publisher = threading.Thread(target=self.publish_frames)
        self.publisher.start()

    def tearDown(self):
        self.publishing = False
        self.publisher.join()
        shutil.rmtree(self.work, ignore_errors=True)

    def publish_frames(self):
        while self.publishing and not rospy.is_shutdown():
            cloud, objects = synthetic_frame(now())
            self.cloud_pub.publish(cloud)
            self.objects_pub.publish(objects)
            time.sleep(0.1)

    def on_output(self, msg):
        with self.lock:
            self.outputs.append((time.monotonic(), msg.objects[0].label))

    def wait_for_frames(self, what, count):
        with self.lock:
            target = len(self.outputs) + count
        deadline = time.monotonic() + 20.0
        while len(self.outputs) < target:
            self.assertLess(time.monotonic(), deadline, 'no %d recognised frames %s' % (count, what))
            time.sleep(0.05)
        with self.lock:
            return [label for _, label in self.outputs[-count:]]

    def test_reload_takes_a_retrained_model_and_refuses_a_broken_one(self):
        self.wait_for_frames('from the shipped model', 3)
        rospy.wait_for_service(NODE + '/reload', timeout=10.0)
        reload = rospy.ServiceProxy(NODE + '/reload', Trigger)
        reconfigure = Client(NODE, timeout=10.0)

        # A lab's model directory, then a model re-trained into it (one class more: the reject class).
        lab_model = os.path.join(self.work, 'improved')
        shutil.copytree(os.path.join(self.models, 'improved'), lab_model)
        reconfigure.update_configuration({'model_dir': self.work, 'method': 'improved'})
        for name in os.listdir(lab_model):
            os.remove(os.path.join(lab_model, name))
        for name in os.listdir(os.path.join(self.models, 'improved_reject')):
            shutil.copy(os.path.join(self.models, 'improved_reject', name), lab_model)
        taken = reload()
        self.assertTrue(taken.success, taken.message)
        self.assertIn('(12 classes)', taken.message)
        self.assertIn(lab_model, taken.message)
        before = self.wait_for_frames('after the reload', 3)[-1]

        os.remove(os.path.join(lab_model, 'shape.yaml'))  # a re-training that stopped half way
        refused = reload()
        self.assertFalse(refused.success)
        self.assertIn('shape.yaml', refused.message)
        self.assertIn('kept', refused.message)
        self.assertNotIn('\n', refused.message)
        self.assertEqual(self.wait_for_frames('after the refused reload', 3), [before] * 3)

        missing = os.path.join(self.work, 'nowhere')  # a mistyped model_dir: loaded in the background, refused
        reconfigure.update_configuration({'model_dir': missing})
        refused = reload()
        self.assertFalse(refused.success)
        self.assertIn(missing, refused.message)
        self.assertEqual(self.wait_for_frames('after a model_dir that does not exist', 3), [before] * 3)

        # Back to the shipped models by dynamic_reconfigure alone: loaded between two frames.
        reconfigure.update_configuration({'model_dir': self.models})
        shipped = 'from %s (11 classes)' % os.path.join(self.models, 'improved')
        deadline = time.monotonic() + 20.0
        while not any(shipped in line for line in self.logged):
            self.assertLess(time.monotonic(), deadline, 'the shipped model was not loaded again')
            time.sleep(0.05)
        self.wait_for_frames('after the model_dir change', 3)

        with self.lock:
            walls = [wall for wall, _ in self.outputs]
        gap = max(b - a for a, b in zip(walls, walls[1:]))
        print('%d frames recognised through the reloads, longest pause %.2f s' % (len(walls), gap))
        self.assertLess(gap, 1.0)


if __name__ == '__main__':
    rospy.init_node('object_recognition_reload_test')
    rostest.rosrun('kitchen_recognition', 'object_recognition_reload', ReloadTest)
