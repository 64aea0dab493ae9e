#!/usr/bin/env python3
"""End to end: a coffee task (the committed bag, or the simulator with a camera dropping out)
through the whole system (3 camera pipelines, dispatcher, A2SN). The table's objects must be
reported with their names and coffee must be recognised, and still be recognised, before the
task ends; with ~max_gap_s, /kitchen/objects must never pause longer, and with a simulated
dropout (/kitchen_sim/dropout) the silent camera must be left out and then taken back.
Prints the summary."""
import json
import sys
import unittest

import rospy
import rostest
from kitchen_msgs.msg import ObjectArray

from kitchen_bringup.run_monitor import RunMonitor, summary_line


class WholeSystemBag(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('whole_system_test')
        cls.scene_start, cls.fused_cameras = [], []  # first ground-truth stamp; (stamp, cameras) per fused frame
        rospy.Subscriber('/kitchen_sim/ground_truth/objects', ObjectArray,
                         lambda msg: cls.scene_start.append(msg.header.stamp.to_sec()) if not cls.scene_start else None)
        rospy.Subscriber('/kitchen/objects', ObjectArray, lambda msg: cls.fused_cameras.append(
            (msg.header.stamp.to_sec(), {camera for o in msg.objects for camera in o.cameras})))
        monitor = RunMonitor(region=rospy.get_param('~region'), match_m=rospy.get_param('~match_m', 0.05))
        cls.result = monitor.wait_until_finished(stall_s=rospy.get_param('~stall_s', 20.0))
        print(summary_line(cls.result))
        print(json.dumps(cls.result, indent=2))

    def test_every_object_on_the_table_is_reported_with_its_name(self):
        self.assertGreater(self.result['objects_true'], 0, 'no ground truth objects on the table: is the bag playing?')
        self.assertEqual(self.result['objects_missed'], [])
        self.assertGreaterEqual(self.result['mean_frame_recall'], rospy.get_param('~min_frame_recall'))

    def test_objects_keep_coming(self):
        max_gap_s = rospy.get_param('~max_gap_s', None)
        if max_gap_s is None:
            self.skipTest('no ~max_gap_s for this run')
        self.assertLessEqual(self.result['max_object_gap_s'], max_gap_s)

    def test_a_silent_camera_is_left_out_and_taken_back(self):
        dropout = rospy.get_param('/kitchen_sim/dropout', None)
        if dropout is None:
            self.skipTest('no simulated dropout in this run')
        camera, start, end = dropout['camera'], dropout['from_s'], dropout['to_s']
        scene = [(stamp - self.scene_start[0], cameras) for stamp, cameras in self.fused_cameras]
        self.assertTrue(any(start + 1.0 < t < end and cameras and camera not in cameras for t, cameras in scene),
                        'no frame fused without %s while it was silent' % camera)
        self.assertTrue(any(t > end and camera in cameras for t, cameras in scene),
                        '%s never fused again after it returned at %g s' % (camera, end))

    def test_coffee_is_recognised_before_the_task_ends(self):
        self.assertEqual(self.result['true_action'], 'coffee')
        self.assertTrue(self.result['recognised_before_end'],
                        'coffee not held to the end of the task: first decision %r, EDT %r'
                        % (self.result['recognised_action'], self.result['edt']))


if __name__ == '__main__':
    rostest.rosrun('kitchen_bringup', 'whole_system_bag', WholeSystemBag, sys.argv)
