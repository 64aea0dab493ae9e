"""The thread that runs the node's pool and plotter at a fixed rate (thesis §13.2.4), without ROS."""
import threading
import time


class PeriodicWorker:
    """A thread calling ``work()`` at a fixed rate until ``stop()`` or ``is_shutdown()``.

    It sleeps on a threading.Condition, so ``stop()`` wakes it at once; ticks keep to the
    rate's schedule (a late tick is not made up for by bunching the following ones).
    ``is_shutdown`` and ``clock`` are injected (rospy.is_shutdown and rospy.get_time in the
    node, so that ticks follow simulated time), keeping this module ROS-free. It waits at
    most ``max_wait_s`` of real time between looks at the clock (default: one period), so a
    simulated clock running faster than real time (``rosbag play -r 4``) needs a smaller one.
    """

    def __init__(self, rate_hz, work, is_shutdown=lambda: False, clock=time.monotonic, name="a2sn-worker",
                 max_wait_s=None):
        if not rate_hz > 0:
            raise ValueError("rate must be > 0")
        self.period = 1.0 / rate_hz
        self.max_wait_s = self.period if max_wait_s is None else max_wait_s
        self._work = work
        self._is_shutdown = is_shutdown
        self._clock = clock
        self._stopped = False
        self._condition = threading.Condition()
        self._thread = threading.Thread(target=self._run, name=name, daemon=True)

    def start(self):
        self._thread.start()
        return self

    def stop(self, timeout=None):
        with self._condition:
            self._stopped = True
            self._condition.notify_all()
        if self._thread.is_alive() and threading.current_thread() is not self._thread:
            self._thread.join(timeout)

    def join(self, timeout=None):
        self._thread.join(timeout)

    @property
    def alive(self):
        return self._thread.is_alive()

    def _run(self):
        next_time = self._clock() + self.period
        while True:
            with self._condition:
                while not self._stopped:
                    remaining = next_time - self._clock()
                    if remaining <= 0:
                        break
                    if remaining > 2 * self.period:  # the clock went back (a bag restarted)
                        next_time = self._clock() + self.period
                    # Wake at least every max_wait_s: a simulated clock may run at any speed.
                    self._condition.wait(min(remaining, self.max_wait_s))
                if self._stopped or self._is_shutdown():
                    return
            self._work()
            next_time = max(next_time + self.period, self._clock())
