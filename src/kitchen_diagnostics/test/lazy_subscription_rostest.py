#!/usr/bin/env python3
"""Lazy subscription of a chain of stages (kitchen_diagnostics.StageNodelet): while nobody
listens to ~output, none of ~inputs has a subscriber; one subscriber to ~output subscribes
every input of the chain; when it leaves, they are all unsubscribed again.
Parameters: ~output (topic), ~inputs (topics), ~statuses (a part of each stage's
/diagnostics status name: the stages are up once each has reported)."""
import sys
import unittest

import rosgraph
import rospy
import rostest
from kitchen_diagnostics.testing import InputStatus, wait_until

TIMEOUT_S = 20.0


def subscribed_topics():
    """The topics that have a subscriber, as the master knows them."""
    _, subscribers, _ = rosgraph.Master(rospy.get_name()).getSystemState()
    return {topic for topic, nodes in subscribers if nodes}


class LazySubscription(unittest.TestCase):
    # unittest runs the cases in name order: a, b, c follow one subscriber's life.
    @classmethod
    def setUpClass(cls):
        rospy.init_node('lazy_subscription_test')
        cls.output = rospy.resolve_name(rospy.get_param('~output'))
        cls.inputs = [rospy.resolve_name(topic) for topic in rospy.get_param('~inputs')]
        cls.statuses = [InputStatus(part) for part in rospy.get_param('~statuses')]
        cls.subscriber = None

    def subscribed_inputs(self):
        return sorted(set(self.inputs) & subscribed_topics())

    def test_a_without_a_subscriber_no_input_is_subscribed(self):
        # Each stage reports a status a second after its onInit: an eager stage has subscribed by then.
        self.assertTrue(wait_until(lambda: all(s.frames() is not None for s in self.statuses), TIMEOUT_S),
                        'a stage never reported on /diagnostics')
        self.assertEqual(self.subscribed_inputs(), [])

    def test_b_one_subscriber_subscribes_every_input(self):
        type(self).subscriber = rospy.Subscriber(self.output, rospy.AnyMsg, lambda msg: None)
        self.assertTrue(wait_until(lambda: self.subscribed_inputs() == sorted(self.inputs), TIMEOUT_S),
                        'subscribed: %s of %s' % (self.subscribed_inputs(), self.inputs))

    def test_c_the_last_subscriber_leaving_unsubscribes_every_input(self):
        self.assertIsNotNone(self.subscriber, 'test_b did not run')
        self.subscriber.unregister()
        self.assertTrue(wait_until(lambda: not self.subscribed_inputs(), TIMEOUT_S),
                        'still subscribed: %s' % self.subscribed_inputs())


if __name__ == '__main__':
    rostest.rosrun('kitchen_diagnostics', 'lazy_subscription', LazySubscription, sys.argv)
