#!/usr/bin/env python3
"""rostest: in the running system (reload_system.test), the three recognisers take a second model
directory (dynamic_reconfigure model_dir, then ~reload) and action_recognition takes graphs with a
tea action added (the example breakfast kitchen's master sequences, ~reload). The objects are named
by the new model, tea is scored on /kitchen/action by the new graphs, and neither topic pauses 1 s
or more (wall time) nor loses a frame (stamps) across the reloads."""
import os
import shutil
import subprocess
import tempfile
import unittest

import rospkg
import rospy
import rostest
from dynamic_reconfigure.client import Client
from kitchen_diagnostics.testing import Arrivals, longest_pauses, wait_until
from kitchen_msgs.msg import ActionState, ObjectArray
from std_srvs.srv import Trigger

CAMERAS = ('cam1', 'cam2', 'cam3')
METHOD = 'improved_reject'  # kitchen.launch's recognition_method
FRAME_PERIOD_S = 1.0  # of the committed bag's cameras
WALL_PERIOD_S = FRAME_PERIOD_S / 2.0  # reload_system.test plays the bag at twice its speed
STEADY_FRAMES = 4


class ReloadSystemTest(unittest.TestCase):
    def setUp(self):
        self.objects = Arrivals('/kitchen/objects', ObjectArray, lambda msg: [o.label for o in msg.objects])
        self.actions = Arrivals('/kitchen/action', ActionState, lambda msg: tuple(msg.actions))
        self.work = tempfile.mkdtemp(prefix='reload_system_')

    def tearDown(self):
        shutil.rmtree(self.work, ignore_errors=True)

    def wait_for(self, what, condition, wall_s):
        self.assertTrue(wait_until(condition, wall_s), 'timed out waiting for %s' % what)

    def second_models(self):
        """A lab's model directory: a copy of the shipped model the cameras run."""
        shipped = os.path.join(rospkg.RosPack().get_path('kitchen_recognition'), 'models', METHOD)
        shutil.copytree(shipped, os.path.join(self.work, 'models', METHOD))
        return os.path.join(self.work, 'models')

    def tea_graphs(self):
        """Coffee, cereals, cacao and tea: the example breakfast kitchen's master sequences (20
        validation sequences per action, not 100: it runs while the cameras start, which leave
        it a fraction of the two cores)."""
        out = os.path.join(self.work, 'graphs')
        master = os.path.join(rospkg.RosPack().get_path('kitchen_sim'), 'config', 'examples', 'breakfast_sequences.yaml')
        subprocess.run(['rosrun', 'a2sn', 'a2sn', '--no-progress', 'build', '--master-sequences', master,
                        '--validation', '20', '--out', out], check=True, stdout=subprocess.DEVNULL, timeout=60)
        return out

    def looped(self):
        """The bag has begun its second pass (a stamp went back): what the loop costs (the clock
        jumps back, tf is cleared) is then behind, and a pass (31 s) is ahead of the reloads."""
        stamps = [stamp for _, stamp, _ in self.objects.since(0)]
        return any(b < a for a, b in zip(stamps, stamps[1:]))

    def steady(self):
        """The last STEADY_FRAMES of /kitchen/objects came one bag frame apart, each half a second
        of wall time after the other (the bag's rate): the system has started and caught up. A
        reload is measured in a running system, not against its start's stalls and catch-up bursts."""
        last = self.objects.since(max(0, len(self.objects) - STEADY_FRAMES))
        if len(last) < STEADY_FRAMES:
            return False
        steps = [(b[0] - a[0], b[1] - a[1]) for a, b in zip(last, last[1:])]
        return all(0.5 * WALL_PERIOD_S < wall < 1.5 * WALL_PERIOD_S and stamp < 1.5 * FRAME_PERIOD_S
                   for wall, stamp in steps)

    def named_frames_since(self, count):
        """The /kitchen/objects since the count-th in which an object has a name."""
        return [names for _, _, names in self.objects.since(count) if any(n not in ('', 'unknown') for n in names)]

    def test_reloads_keep_the_system_running(self):
        models, graphs = self.second_models(), self.tea_graphs()  # while the cameras calibrate
        self.wait_for('named objects on /kitchen/objects', lambda: len(self.named_frames_since(0)) >= 2, 60.0)
        self.wait_for('/kitchen/action', lambda: len(self.actions) >= 4, 10.0)
        self.wait_for("the bag's second pass", self.looped, 60.0)
        self.wait_for('a steady /kitchen/objects', self.steady, 20.0)
        start = len(self.objects), len(self.actions)

        for camera in CAMERAS:
            node = '/%s_object_recognition' % camera
            Client(node, timeout=5.0).update_configuration({'model_dir': models})
            answer = rospy.ServiceProxy(node + '/reload', Trigger)()
            self.assertTrue(answer.success, answer.message)
            self.assertIn('from %s' % os.path.join(models, METHOD), answer.message)
        after_models = len(self.objects)
        rospy.set_param('/action_recognition/graphs_dir', graphs)
        answer = rospy.ServiceProxy('/action_recognition/reload', Trigger)()
        self.assertTrue(answer.success, answer.message)
        self.assertIn('tea', answer.message)

        self.wait_for('tea on /kitchen/action', lambda: 'tea' in self.actions.last_value(), 10.0)
        self.wait_for('named objects after the reloads', lambda: len(self.named_frames_since(after_models)) >= 4, 20.0)
        objects, actions = self.objects.since(start[0] - 1), self.actions.since(start[1] - 1)
        first = max(0, start[0] - len(objects))
        before = self.objects.since(first)[:start[0] - first]  # as many, just before
        if len(before) > 1:  # what the machine's load alone does to the frames, for the record
            print('/kitchen/objects before the reloads: %d messages, longest pause %.2f s wall'
                  % (len(before), longest_pauses(before)[0]))
        self.check_no_pause('/kitchen/objects', objects, 1.5 * FRAME_PERIOD_S)  # not one frame lost
        self.check_no_pause('/kitchen/action', actions, 1.0)

    def check_no_pause(self, topic, arrivals, max_stamp_step_s):
        """No wall-time gap of 1 s or more, and no stamp step of max_stamp_step_s or more."""
        wall_gap, stamp_gap = longest_pauses(arrivals)
        print('%s: %d messages over the reloads, longest pause %.2f s wall, %.2f s of stamps'
              % (topic, len(arrivals), wall_gap, stamp_gap))
        self.assertLess(wall_gap, 1.0, topic)
        self.assertLess(stamp_gap, max_stamp_step_s, topic)


if __name__ == '__main__':
    rospy.init_node('reload_system_test')
    rostest.rosrun('kitchen_bringup', 'reload_system', ReloadSystemTest)
