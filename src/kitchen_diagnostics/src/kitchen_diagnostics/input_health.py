"""InputHealth: the rospy twin of kitchen_diagnostics/input_health.h.

Inputs taken, inputs rejected and why the last one was, as one /diagnostics status
"<node>: <task>" each second, plus an error per rejection at most every 5 s. Throttling
runs on the wall clock: a looping bag sets ROS time back, and rospy's own throttle would
then stay silent until time caught up again.
"""
import threading
import time

import diagnostic_updater
import rospy
from diagnostic_msgs.msg import DiagnosticStatus

THROTTLE_S = 5.0


class InputHealth:
    def __init__(self, task, details=None):
        """``details(status)``, when given, adds the node's own values after the input counts."""
        self._details = details
        self._lock = threading.Lock()  # inputs and the diagnostics timer run on different threads
        self._accepted = self._rejected = self._reported_rejected = 0
        self._last_reason = ""
        self._last_logged = None
        self._updater = diagnostic_updater.Updater()
        self._updater.setHardwareID(rospy.get_name())
        self._updater.add(task, self._diagnose)
        # reset: the timer restarts instead of dying when a looping bag sends /clock back
        self._timer = rospy.Timer(rospy.Duration(1.0), lambda _event: self._updater.force_update(), reset=True)

    def accepted(self):
        with self._lock:
            self._accepted += 1

    def rejected(self, reason):
        with self._lock:
            self._rejected += 1
            self._last_reason = reason
            now = time.monotonic()
            log = self._last_logged is None or now - self._last_logged >= THROTTLE_S
            if log:
                self._last_logged = now
        if log:
            rospy.logerr("%s: %s", rospy.get_name(), reason)

    def shutdown(self):
        self._timer.shutdown()

    def _diagnose(self, status):
        with self._lock:
            if self._rejected > self._reported_rejected:
                status.summary(DiagnosticStatus.WARN, "%d inputs dropped: %s"
                               % (self._rejected - self._reported_rejected, self._last_reason))
            elif self._accepted == 0:
                status.summary(DiagnosticStatus.WARN, "no input yet")
            else:
                status.summary(DiagnosticStatus.OK, "ok")
            self._reported_rejected = self._rejected
            status.add("frames", str(self._accepted))
            status.add("dropped frames", str(self._rejected))
            status.add("last dropped frame", self._last_reason or "none")
        if self._details:
            self._details(status)
        return status
