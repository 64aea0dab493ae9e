#!/usr/bin/env python3
"""End to end: the committed coffee-task bag through the whole system (3 camera pipelines,
dispatcher, A2SN). The table's objects must be reported with their names and coffee must be
recognised, and still be recognised, before the task ends; prints the summary with EDT."""
import json
import sys
import unittest

import rospy
import rostest

from kitchen_bringup.run_monitor import RunMonitor, summary_line


class WholeSystemBag(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('whole_system_test')
        monitor = RunMonitor(region=rospy.get_param('~region'), match_m=rospy.get_param('~match_m', 0.05))
        cls.result = monitor.wait_until_finished(stall_s=rospy.get_param('~stall_s', 20.0))
        print(summary_line(cls.result))
        print(json.dumps(cls.result, indent=2))

    def test_every_object_on_the_table_is_reported_with_its_name(self):
        self.assertGreater(self.result['objects_true'], 0, 'no ground truth objects on the table: is the bag playing?')
        self.assertEqual(self.result['objects_missed'], [])
        self.assertGreaterEqual(self.result['mean_frame_recall'], rospy.get_param('~min_frame_recall'))

    def test_coffee_is_recognised_before_the_task_ends(self):
        self.assertEqual(self.result['true_action'], 'coffee')
        self.assertTrue(self.result['recognised_before_end'],
                        'coffee not held to the end of the task: first decision %r, EDT %r'
                        % (self.result['recognised_action'], self.result['edt']))


if __name__ == '__main__':
    rostest.rosrun('kitchen_bringup', 'whole_system_bag', WholeSystemBag, sys.argv)
