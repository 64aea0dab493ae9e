"""Watches a whole-system run on the ROS graph and scores it with RunSummary.

Shared by the demo monitor (scripts/demo) and the end-to-end rostest: both subscribe to
the fused objects, the recognised action and the simulator's ground truth (live or from
a bag), print what the system recognises, and stop when the task is over.
"""
import time

import rospy
from kitchen_msgs.msg import ActionLabel, ActionState, ObjectArray

from kitchen_bringup.run_summary import RunSummary, SeenObject


def seen(objects):
    return [SeenObject(o.label, (o.pose.position.x, o.pose.position.y, o.pose.position.z), bool(o.cameras))
            for o in objects]


class RunMonitor:
    """Feeds a RunSummary from the topics; prints objects every 2 s and each change of decision."""

    def __init__(self, region=None, match_m=0.05, end_margin_s=3.0):
        self.summary = RunSummary(region=region, match_m=match_m)
        self.end_margin_s = end_margin_s
        self.last_printed = None
        self.last_action = None
        self.subscribers = [
            rospy.Subscriber('/kitchen_sim/ground_truth/action', ActionLabel, self.on_truth_action),
            rospy.Subscriber('/kitchen_sim/ground_truth/objects', ObjectArray, self.on_truth_objects),
            rospy.Subscriber('/kitchen/objects', ObjectArray, self.on_objects),
            rospy.Subscriber('/kitchen/action', ActionState, self.on_action)]

    def on_truth_action(self, msg):
        self.summary.set_truth_action(msg.action, msg.start.to_sec(), msg.end.to_sec())

    def on_truth_objects(self, msg):
        self.summary.add_truth(msg.header.stamp.to_sec(), seen(msg.objects))

    def on_objects(self, msg):
        stamp = msg.header.stamp.to_sec()
        self.summary.add_found(stamp, seen(msg.objects))
        if self.last_printed is None or stamp - self.last_printed >= 2.0:
            self.last_printed = stamp
            listed = ', '.join(f'{o.label or "?"} ({o.pose.position.x:+.2f}, {o.pose.position.y:+.2f})'
                               for o in sorted(msg.objects, key=lambda o: o.label))
            print(f'[{self.task_time(stamp):6.1f} s] objects: {listed or "none"}', flush=True)

    def on_action(self, msg):
        stamp = msg.header.stamp.to_sec()
        self.summary.add_decision(stamp, msg.recognised)
        if msg.recognised != self.last_action:
            self.last_action = msg.recognised
            scores = ', '.join(f'{a} {v:.1f}' for a, v in zip(msg.actions, msg.max_values))
            decision = f'{msg.recognised} (confidence {msg.confidence:.2f})' if msg.recognised else 'none yet'
            print(f'[{self.task_time(stamp):6.1f} s] action: {decision}   scores: {scores}', flush=True)

    def task_time(self, stamp):
        """Seconds since the true action started (negative before)."""
        return stamp - self.summary.truth_start if self.summary.truth_start is not None else 0.0

    def wait_until_finished(self, stall_s=20.0):
        """Blocks until end_margin_s after the true action's end, or until the clock has not
        moved for stall_s wall seconds (the bag or the simulation is over); the summary."""
        last_clock, last_change = rospy.Time.now(), time.monotonic()
        while not rospy.is_shutdown():
            time.sleep(0.2)
            now = rospy.Time.now()
            if now != last_clock:
                last_clock, last_change = now, time.monotonic()
            end = self.summary.truth_end
            if time.monotonic() - last_change > stall_s or (end is not None and now.to_sec() > end + self.end_margin_s):
                break
        for subscriber in self.subscribers:
            subscriber.unregister()
        return self.summary.result()


def summary_line(result):
    """The one-line summary the demo prints at the end."""
    edt = 'not recognised' if result['edt'] is None else f'EDT {100 * result["edt"]:.1f} % of the task'
    return (f'summary: true action {result["true_action"] or "?"}, first decision '
            f'{result["recognised_action"] or "none"}, {edt}; objects found {result["objects_found"]} of '
            f'{result["objects_true"]} on the table (mean recall per frame '
            f'{result["mean_frame_recall"] or 0:.2f}, precision {result["mean_frame_precision"] or 0:.2f})')
