#!/usr/bin/env python3
"""A camera pipeline on a bag that loops (camera_bag_loop.test): at every loop the clock and
the stamps go back. No frame may be dropped by the recognition for a missing transform, each
loop is recognised from its first frames on, and a tf listener finds the registered camera
pose at the stamps of the new run (a pose of the run before, taken after the clock went back,
made tf refuse the new run's as old for the length of the bag)."""
import sys
import threading
import unittest

import rospy
import rostest
import tf2_ros
from diagnostic_msgs.msg import DiagnosticArray
from kitchen_msgs.msg import ObjectArray

JUMP_S = 5.0  # stamps going back further than this are a loop


class CameraBagLoop(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('camera_bag_loop_test')
        camera, loops = rospy.get_param('~camera'), rospy.get_param('~loops')
        cls.registered_frame = '%s_rgb_optical_frame_registered' % camera
        cls.status_name = '%s_object_recognition: input' % camera
        cls.tf_buffer = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)
        cls.stamps, cls.first_after_loop, cls.pose_found = [], [], []
        cls.recognition = {}
        cls.stage_drops = {}  # every stage's dropped frames, to name the one that lost a loop's first frames
        cls.done, cls.status_after_done = threading.Event(), threading.Event()

        def on_objects(msg):
            stamp = msg.header.stamp
            if cls.stamps and stamp.to_sec() < cls.stamps[-1] - JUMP_S:
                cls.first_after_loop.append(stamp.to_sec())
            cls.stamps.append(stamp.to_sec())
            if cls.first_after_loop:
                cls.pose_found.append(cls.tf_buffer.can_transform('world', cls.registered_frame, stamp, rospy.Duration(1.0)))
            if len(cls.first_after_loop) >= loops and len(cls.pose_found) > 3 * loops:
                cls.done.set()

        def on_diagnostics(msg):
            for status in msg.status:
                values = {v.key: v.value for v in status.values}
                if values.get('dropped frames', '0') != '0':
                    cls.stage_drops[status.name] = '%s (last: %s)' % (values['dropped frames'],
                                                                       values.get('last dropped frame'))
                if status.name == cls.status_name:
                    cls.recognition = values
                    if cls.done.is_set():
                        cls.status_after_done.set()

        cls.subscribers = [rospy.Subscriber('/%s/objects' % camera, ObjectArray, on_objects, queue_size=10),
                           rospy.Subscriber('/diagnostics', DiagnosticArray, on_diagnostics, queue_size=50)]
        cls.finished = cls.done.wait(timeout=rospy.get_param('~deadline_s', 240.0))
        cls.status_after_done.wait(timeout=10.0)  # published every second: counts the frames seen
        bag_start = min(cls.stamps) if cls.stamps else None
        cls.loop_start_offsets = [t - bag_start for t in cls.first_after_loop]
        print('%d frames, loops restarted %s s after the bag start, recognition status %s, pose found %d of %d, '
              'stages that dropped frames: %s' % (len(cls.stamps), ['%.1f' % t for t in cls.loop_start_offsets],
                                                  cls.recognition, sum(cls.pose_found), len(cls.pose_found),
                                                  cls.stage_drops or 'none'))

    def test_the_bag_looped(self):
        self.assertTrue(self.finished, 'loops seen in the output: %d' % len(self.first_after_loop))

    def test_no_recognition_frame_is_dropped(self):
        self.assertIn('dropped frames', self.recognition, 'no status %r on /diagnostics' % self.status_name)
        self.assertEqual(self.recognition['dropped frames'], '0',
                         'last dropped frame: %s' % self.recognition.get('last dropped frame'))

    def test_each_loop_is_recognised_from_its_first_frames(self):
        self.assertTrue(self.first_after_loop)
        for offset in self.loop_start_offsets:
            self.assertLess(offset, 2.0, 'the first frames of a loop were not recognised; stages that dropped frames: %s'
                            % (self.stage_drops or 'none'))

    def test_the_camera_pose_is_found_at_the_stamps_of_the_new_run(self):
        self.assertTrue(self.pose_found)
        self.assertTrue(all(self.pose_found), '%d of %d frames after a loop without the camera pose on tf'
                        % (self.pose_found.count(False), len(self.pose_found)))


if __name__ == '__main__':
    rostest.rosrun('kitchen_bringup', 'camera_bag_loop', CameraBagLoop, sys.argv)
