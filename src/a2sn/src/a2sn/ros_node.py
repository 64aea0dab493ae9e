"""The action_recognition node: a thin ROS wrapper of a2sn.action_recogniser.ActionRecogniser.

The only module of the package that imports rospy and kitchen_msgs. Three threads
(thesis §13.2.4): the rospy subscriber thread turns each ``objects`` frame into events;
a PeriodicWorker updates the A2SN pool at ``~rate`` and publishes ``events`` and ``action``;
an optional PeriodicWorker writes a PNG of the recent max node values to ``~plot_dir``.

Topics (relative, remapped in launch/action_recognition.launch):
  objects  kitchen_msgs/ObjectArray  in   objects on the table, z axis up
  events   kitchen_msgs/EventArray   out  active events, at ~rate
  action   kitchen_msgs/ActionState  out  scores and the recognised action, at ~rate
  /diagnostics  "action_recognition: input": frames taken and dropped (a2sn.message_check
                decides), the last problem, the age of the last objects
Parameters: see launch/action_recognition.launch.
"""
import os
import sys

import genpy
import rospy
from diagnostic_msgs.msg import DiagnosticStatus
from kitchen_diagnostics.input_health import InputHealth
from kitchen_msgs.msg import ActionState, EventArray, ObjectArray
from std_srvs.srv import Trigger, TriggerResponse

from .errors import A2SNError
from .action_recogniser import ActionRecogniser, describe, load_graphs, object_names
from .events import extractor_from_params
from .message_check import input_check_from_params
from .worker import PeriodicWorker

SIM_CLOCK_POLL_S = 0.01  # real seconds between looks at a simulated clock, which may run fast (rosbag play -r 4)


def _param(name, default=None):
    value = rospy.get_param("~" + name, default)
    return None if value == "" else value


def _typed_param(name, default, kind):
    """~name as ``kind`` (int, float or bool); A2SNError naming the parameter when it is not one."""
    value = _param(name, default)
    if kind is bool:
        if not isinstance(value, bool):
            raise A2SNError("~%s must be true or false, got %r" % (name, value))
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise A2SNError("~%s must be %s, got %r" % (name, "an integer" if kind is int else "a number", value))
    return kind(value)


class ActionRecognitionNode:
    """Loads the graphs, wires the recogniser to the topics, runs the worker threads."""

    def __init__(self):
        self.recogniser, params, description = self.load_recogniser()
        self.rate_hz = params["rate_hz"]
        self.frame_id = ""
        self.input_check = input_check_from_params(rospy.get_param("~"))
        self.health = InputHealth("input", self.diagnose_staleness)
        self.events_pub = rospy.Publisher("events", EventArray, queue_size=10)
        self.action_pub = rospy.Publisher("action", ActionState, queue_size=10)
        self.pool_worker = PeriodicWorker(self.rate_hz, self.on_tick, rospy.is_shutdown, rospy.get_time,
                                          name="a2sn-pool",
                                          max_wait_s=SIM_CLOCK_POLL_S if rospy.get_param("/use_sim_time", False) else None)
        self.plot_dir = _param("plot_dir")
        self.plot_worker = None
        if self.plot_dir:
            os.makedirs(self.plot_dir, exist_ok=True)
            self.plot_worker = PeriodicWorker(_typed_param("plot_rate_hz", 0.2, float), self.on_plot, rospy.is_shutdown,
                                              name="a2sn-plotter")
        # Subscribe last: a callback may come at once and needs everything above. Raw bytes, deserialized
        # in on_raw_objects: rospy drops a publisher's connection for good on a message it cannot deserialize.
        self.subscriber = rospy.Subscriber("objects", rospy.AnyMsg, self.on_raw_objects, queue_size=10)
        self.reload_service = rospy.Service("~reload", Trigger, self.on_reload)
        rospy.loginfo("action_recognition: %s", description)

    @staticmethod
    def load_recogniser():
        """(ActionRecogniser, decision parameters, a line describing them) from the current parameters: ~graphs_dir (it wins)
        or ~master_sequences; A2SNError when they do not load."""
        graphs_dir = _param("graphs_dir")
        graphs, params = load_graphs(
            graphs_dir=graphs_dir, master_sequences=None if graphs_dir else _param("master_sequences"),
            train=_typed_param("train", 5, int), seed=_typed_param("seed", 0, int),
            train_params=_typed_param("train_params", False, bool), recogniser=_param("recogniser"),
            **{k: _param(k) for k in ("alpha", "beta", "decay", "rate_hz")})
        extractor = extractor_from_params(object_names(graphs), rospy.get_param("~"))
        recogniser = ActionRecogniser(graphs, extractor, batch_period_s=_typed_param("batch_period_s", 10.0, float),
                                      max_batch_age_s=_typed_param("max_batch_age_s", 120.0, float), **params)
        return recogniser, params, describe(graphs, params)

    def on_reload(self, _request):
        """Service thread: the graphs of ~graphs_dir again (it may have been set anew); the input and pool
        threads go on with the old recogniser until the new one has loaded, which then takes the objects
        over. Graphs that do not load leave the old ones running."""
        try:
            recogniser, params, description = self.load_recogniser()
            if params["rate_hz"] != self.rate_hz:
                raise A2SNError("rate_hz %g differs from the running %g Hz: restart the node for it"
                                % (params["rate_hz"], self.rate_hz))
        except (A2SNError, OSError) as e:
            rospy.logerr("action_recognition: reload refused, the old graphs keep running: %s", e)
            return TriggerResponse(success=False, message="kept the old graphs: %s" % e)
        recogniser.take_over(self.recogniser)
        self.recogniser = recogniser  # one assignment: each thread sees the old or the new recogniser whole
        rospy.loginfo("action_recognition: reloaded %s", description)
        return TriggerResponse(success=True, message=description)

    def on_raw_objects(self, raw):
        """Subscriber thread: the serialized message -> on_objects, or reported when it is no ObjectArray."""
        sent_type = raw._connection_header.get("type")
        if sent_type != ObjectArray._type:
            self.health.rejected("objects of type %s, not %s" % (sent_type, ObjectArray._type))
            return
        try:
            msg = ObjectArray().deserialize(raw._buff)
        except genpy.DeserializationError as e:
            self.health.rejected("corrupt %s message (%d bytes): %s" % (ObjectArray._type, len(raw._buff), e))
            return
        self.on_objects(msg)

    def on_objects(self, msg):
        """Subscriber thread: one frame of objects -> events (kept for the next tick)."""
        recogniser = self.recogniser  # the same one for the whole frame, should a reload replace it
        last_stamp = self.input_check.last_stamp
        verdict = self.input_check.check_message(msg)
        stamp = msg.header.stamp.to_sec()
        if verdict.restart:
            # A bag that loops or a restarted simulation: what was seen belongs to another run.
            rospy.logwarn("action_recognition: objects went back %.1f s in time (input restarted?): "
                          "recognition starts over", last_stamp - stamp)
            recogniser.reset()
        if verdict.observations is not None:
            self.frame_id = msg.header.frame_id
            recogniser.observe(stamp, verdict.observations)
        if verdict.problems:
            self.health.rejected("; ".join(verdict.problems))
        else:
            self.health.accepted()

    def diagnose_staleness(self, status):
        """Diagnostics thread: how old the last objects are; WARN while nothing is recognised for want of them."""
        age = self.recogniser.input_age(rospy.get_time())
        status.add("seconds since the last objects", "none yet" if age is None else "%.1f" % age)
        if age is not None and age > self.recogniser.extractor.lost_s:
            status.mergeSummary(DiagnosticStatus.WARN, "no objects for %.1f s: nothing recognised" % age)

    def on_tick(self):
        """Pool thread: one A2SN update, then publish the events and the action state."""
        stamp = rospy.Time.now()
        state = self.recogniser.tick(stamp.to_sec())
        events = EventArray(events=state.events, names=state.event_names)
        action = ActionState(actions=state.actions, max_values=state.max_values,
                             relative_values=state.relative_values, recognised=state.recognised,
                             confidence=state.confidence, elapsed=rospy.Duration.from_sec(state.elapsed))
        for msg in (events, action):
            msg.header.stamp = stamp
            msg.header.frame_id = self.frame_id
        self.events_pub.publish(events)
        self.action_pub.publish(action)

    def on_plot(self):
        """Plotter thread: the recent max node values to <plot_dir>/max_values.png."""
        from .plotting import plot_max_values  # matplotlib only in a node asked to plot (~plot_dir)
        times, values = self.recogniser.history()
        if len(times):
            path = os.path.join(self.plot_dir, "max_values.png")
            plot_max_values(values, 1.0 / self.rate_hz, self.recogniser.actions, path + ".tmp.png",
                            "A2SN action recognition (live)", times=times)
            os.replace(path + ".tmp.png", path)  # readers never see a half-written file

    def start(self):
        self.pool_worker.start()
        if self.plot_worker:
            self.plot_worker.start()

    def stop(self):
        self.subscriber.unregister()
        self.health.shutdown()
        for worker in (self.pool_worker, self.plot_worker):
            if worker:
                worker.stop(timeout=2.0)


def main():
    rospy.init_node("action_recognition")
    try:
        node = ActionRecognitionNode()
    except A2SNError as e:
        rospy.logfatal("action_recognition: %s", e)
        sys.exit(2)
    rospy.on_shutdown(node.stop)
    node.start()
    rospy.spin()
