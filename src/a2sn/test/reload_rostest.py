#!/usr/bin/env python3
"""rostest: ~reload of action_recognition refuses a graphs dir missing its graphs (old graphs kept)
and takes new graphs with a recorded action added, /kitchen/action never pausing 1 s or more."""
import os
import shutil
import subprocess
import tempfile
import unittest

import rospkg
import rospy
import rostest
from kitchen_diagnostics.testing import Arrivals, longest_pauses, wait_until
from kitchen_msgs.msg import ActionState, EventArray
from std_srvs.srv import Trigger

NODE = '/action_recognition'
TEA = """sequence,action,object,event,start_s,end_s
tea_1,tea,mug,present,0,30
tea_1,tea,teabox,present,4,30
tea_1,tea,teabox,moving,12,20
tea_2,tea,mug,present,0,31
tea_2,tea,teabox,present,5,31
tea_2,tea,teabox,moving,13,21
"""


class ReloadTest(unittest.TestCase):
    def setUp(self):
        self.arrivals = Arrivals('/kitchen/action', ActionState, lambda msg: tuple(msg.actions))
        self.present = Arrivals('/kitchen/events', EventArray,
                                lambda msg: {name for name in msg.names if name.endswith(' present')})
        self.work = tempfile.mkdtemp(prefix='a2sn_reload_')

    def tearDown(self):
        shutil.rmtree(self.work, ignore_errors=True)

    def wait_for(self, what, condition, wall_s):
        self.assertTrue(wait_until(condition, wall_s), 'timed out waiting for %s' % what)

    def built_graphs(self):
        """Graphs of the shipped master sequences plus a recorded tea action (a2sn build mixing them)."""
        csv, out = os.path.join(self.work, 'tea.csv'), os.path.join(self.work, 'with_tea')
        with open(csv, 'w') as f:
            f.write(TEA)
        master = os.path.join(rospkg.RosPack().get_path('a2sn'), 'config', 'master_sequences.yaml')
        subprocess.run(['rosrun', 'a2sn', 'a2sn', '--no-progress', 'build', '--master-sequences', master,
                        '--sequences', csv, '--out', out], check=True, stdout=subprocess.DEVNULL, timeout=120)
        return out

    def reload(self, graphs_dir):
        rospy.set_param(NODE + '/graphs_dir', graphs_dir)
        return rospy.ServiceProxy(NODE + '/reload', Trigger)()

    def test_reload_keeps_publishing(self):
        new_graphs = self.built_graphs()  # before the bag's objects get far
        self.wait_for('the first /kitchen/action', lambda: len(self.arrivals) >= 4, 60.0)
        rospy.wait_for_service(NODE + '/reload', timeout=10.0)

        missing = os.path.join(self.work, 'missing')
        os.makedirs(missing)
        shutil.copy(os.path.join(new_graphs, 'decision.yaml'), missing)  # the graph files are missing
        refused = self.reload(missing)
        self.assertFalse(refused.success)
        self.assertIn('no graph YAML files', refused.message)
        count = len(self.arrivals)
        self.wait_for('actions after the refused reload', lambda: len(self.arrivals) >= count + 4, 10.0)
        self.assertEqual(self.arrivals.last_value(), ('cacao', 'cereals', 'coffee'))  # the old graphs run on

        self.wait_for('an object present', lambda: self.present.last_value(), 60.0)
        before = len(self.present)
        taken = self.reload(new_graphs)
        self.assertTrue(taken.success, taken.message)
        self.assertIn('tea', taken.message)
        self.wait_for('the tea graph on /kitchen/action',
                      lambda: 'tea' in (self.arrivals.last_value() or ()), 10.0)
        count = len(self.arrivals)
        self.wait_for('actions after the reload', lambda: len(self.arrivals) >= count + 8, 10.0)

        # the objects' tracks are carried over: what was present stays present (the coffee task only adds)
        present = [value for _, _, value in self.present.since(before - 1)]
        self.assertTrue(present[0], 'nothing was present before the reload')
        self.assertLessEqual(present[0], present[2])
        arrivals = self.arrivals.since(0)
        wall_gap, stamp_gap = longest_pauses(arrivals)
        rospy.loginfo('%d ActionStates over the reloads; longest pause %.2f s (wall), %.2f s (stamps)'
                      % (len(arrivals), wall_gap, stamp_gap))
        self.assertLess(wall_gap, 1.0)
        self.assertLess(stamp_gap, 1.0)


if __name__ == '__main__':
    rospy.init_node('action_recognition_reload_test')
    rostest.rosrun('a2sn', 'action_recognition_reload', ReloadTest)
