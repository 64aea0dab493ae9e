#!/usr/bin/env python3
"""rostest: ~reload of action_recognition refuses a graphs dir missing its graphs (old graphs kept)
and takes new graphs with a recorded action added, /kitchen/action never pausing 1 s or more."""
import os
import shutil
import subprocess
import tempfile
import threading
import time
import unittest

import rospkg
import rospy
import rostest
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
        self.lock = threading.Lock()
        self.arrivals = []  # (wall time, stamp, actions) of every ActionState
        self.present = []  # the objects present in every EventArray
        self.work = tempfile.mkdtemp(prefix='a2sn_reload_')
        rospy.Subscriber('/kitchen/action', ActionState, self.on_action)
        rospy.Subscriber('/kitchen/events', EventArray, self.on_events)

    def tearDown(self):
        shutil.rmtree(self.work, ignore_errors=True)

    def on_action(self, msg):
        with self.lock:
            self.arrivals.append((time.monotonic(), msg.header.stamp.to_sec(), tuple(msg.actions)))

    def on_events(self, msg):
        with self.lock:
            self.present.append({name for name in msg.names if name.endswith(' present')})

    def wait_for(self, what, condition, wall_s):
        deadline = time.monotonic() + wall_s
        while not condition():
            self.assertLess(time.monotonic(), deadline, 'timed out waiting for %s' % what)
            time.sleep(0.05)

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
        with self.lock:
            self.assertEqual(self.arrivals[-1][2], ('cacao', 'cereals', 'coffee'))  # the old graphs run on

        self.wait_for('an object present', lambda: self.present and self.present[-1], 60.0)
        with self.lock:
            before = len(self.present)
        taken = self.reload(new_graphs)
        self.assertTrue(taken.success, taken.message)
        self.assertIn('tea', taken.message)
        self.wait_for('the tea graph on /kitchen/action',
                      lambda: self.arrivals and 'tea' in self.arrivals[-1][2], 10.0)
        count = len(self.arrivals)
        self.wait_for('actions after the reload', lambda: len(self.arrivals) >= count + 8, 10.0)

        with self.lock:
            walls, stamps = [a[0] for a in self.arrivals], [a[1] for a in self.arrivals]
            # the objects' tracks are carried over: what was present stays present (the coffee task only adds)
            self.assertTrue(self.present[before - 1], 'nothing was present before the reload')
            self.assertLessEqual(self.present[before - 1], self.present[before + 1])
        wall_gap = max(b - a for a, b in zip(walls, walls[1:]))
        stamp_gap = max(b - a for a, b in zip(stamps, stamps[1:]))
        rospy.loginfo('%d ActionStates over the reloads; longest pause %.2f s (wall), %.2f s (stamps)'
              % (len(walls), wall_gap, stamp_gap))
        self.assertLess(wall_gap, 1.0)
        self.assertLess(stamp_gap, 1.0)


if __name__ == '__main__':
    rospy.init_node('action_recognition_reload_test')
    rostest.rosrun('a2sn', 'action_recognition_reload', ReloadTest)
