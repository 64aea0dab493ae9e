"""What a ROS master knows, kept so that a restarted master can be told it again.

A ROS 1 master that dies takes the registrations of every node and the parameter server with
it. The nodes keep running and their existing connections keep carrying messages, but they
never register again: a node started afterwards (rviz, rostopic, a restarted loader) finds no
publisher. The master API lets any client register on a node's behalf (caller id and caller
API are arguments), so a watchdog that took a snapshot while the old master was up can give a
new master the same registrations and parameters.

Works on an XML-RPC proxy of the master (``xmlrpc.client.ServerProxy(ROS_MASTER_URI)``) and a
factory of proxies for node APIs, so it is tested without ROS.
"""
from dataclasses import dataclass, field

CALLER_ID = "/master_watchdog"


class MasterError(RuntimeError):
    """A master call returned an error code."""


def _call(proxy, method, *args, caller=CALLER_ID):
    code, message, value = getattr(proxy, method)(caller, *args)
    if code != 1:
        raise MasterError("%s%r: %s" % (method, args, message))
    return value


@dataclass
class Snapshot:
    """The registrations and parameters of one master, with each node's API URI."""
    master_pid: int
    params: dict = field(default_factory=dict)
    node_uris: dict = field(default_factory=dict)             # node -> XML-RPC URI
    publications: list = field(default_factory=list)          # (node, topic, type)
    subscriptions: list = field(default_factory=list)         # (node, topic, type)
    services: list = field(default_factory=list)              # (node, service, rosrpc URI)

    def summary(self):
        return "%d nodes, %d publications, %d subscriptions, %d services, %d parameters" % (
            len(self.node_uris), len(self.publications), len(self.subscriptions), len(self.services),
            len(_flatten(self.params)))


def _flatten(params, prefix="/"):
    """Parameter tree -> {full name: value} of its leaves."""
    leaves = {}
    for key, value in params.items():
        if isinstance(value, dict) and value:
            leaves.update(_flatten(value, prefix + key + "/"))
        else:
            leaves[prefix + key] = value
    return leaves


def take_snapshot(master):
    """Everything ``master`` knows now. Raises OSError/MasterError when it cannot be asked."""
    pid = _call(master, "getPid")
    publishers, subscribers, providers = _call(master, "getSystemState")
    types = dict(_call(master, "getTopicTypes"))
    snapshot = Snapshot(master_pid=pid, params=_call(master, "getParam", "/"))
    nodes = {n for _, names in publishers + subscribers + providers for n in names}
    for node in nodes:
        try:
            snapshot.node_uris[node] = _call(master, "lookupNode", node)
        except MasterError:  # unregistered between the two calls
            continue
    for registrations, out in ((publishers, snapshot.publications), (subscribers, snapshot.subscriptions)):
        out.extend((node, topic, types.get(topic, "*")) for topic, names in registrations
                   for node in names if node in snapshot.node_uris)
    for service, names in providers:
        try:
            uri = _call(master, "lookupService", service)
        except MasterError:
            continue
        snapshot.services.extend((node, service, uri) for node in names if node in snapshot.node_uris)
    return snapshot


def alive_nodes(snapshot, node_proxy):
    """The snapshot's nodes whose API still answers: a node that died is not brought back."""
    alive = set()
    for node, uri in snapshot.node_uris.items():
        try:
            _call(node_proxy(uri), "getPid")
        except (OSError, MasterError):
            continue
        alive.add(node)
    return alive


def restore(master, snapshot, alive):
    """Registers on ``master`` what ``snapshot`` held for the ``alive`` nodes, and its parameters.
    Returns the number of registrations made."""
    for name, value in _flatten(snapshot.params).items():
        _call(master, "setParam", name, value)
    count = 0
    for node, topic, topic_type in snapshot.publications:
        if node in alive:
            _call(master, "registerPublisher", topic, topic_type, snapshot.node_uris[node], caller=node)
            count += 1
    for node, topic, topic_type in snapshot.subscriptions:
        if node in alive:
            _call(master, "registerSubscriber", topic, topic_type, snapshot.node_uris[node], caller=node)
            count += 1
    for node, service, uri in snapshot.services:
        if node in alive:
            _call(master, "registerService", service, uri, snapshot.node_uris[node], caller=node)
            count += 1
    return count


class MasterWatchdog:
    """Polls the master; while it is up, keeps a fresh snapshot; when another master process
    answers (it restarted), restores the last snapshot into it first."""

    def __init__(self, master, node_proxy, log, snapshot_period_s=5.0):
        self.master, self.node_proxy, self.log = master, node_proxy, log
        self.snapshot_period_s = snapshot_period_s
        self.snapshot = None
        self.snapshot_time = -float("inf")
        self.reachable = True

    def step(self, now):
        """One poll at time ``now`` (s). Returns the registrations restored (0 most of the time)."""
        try:
            pid = _call(self.master, "getPid")
        except (OSError, MasterError) as error:
            if self.reachable:
                self.log("master_watchdog: the master does not answer (%s); waiting for it" % error)
            self.reachable = False
            return 0
        self.reachable = True
        restored = 0
        if self.snapshot is not None and pid != self.snapshot.master_pid:
            alive = alive_nodes(self.snapshot, self.node_proxy)
            restored = restore(self.master, self.snapshot, alive)
            self.log("master_watchdog: a new master (pid %d) answers; registered again %d topics and services of %d "
                     "running nodes (%d gone) and the parameters" % (
                         pid, restored, len(alive), len(self.snapshot.node_uris) - len(alive)))
            self.snapshot_time = -float("inf")
        if now - self.snapshot_time >= self.snapshot_period_s:
            try:
                snapshot = take_snapshot(self.master)
            except (OSError, MasterError):  # the master went away while asked: keep the last snapshot
                return restored
            if self.snapshot is None or snapshot.summary() != self.snapshot.summary():
                self.log("master_watchdog: snapshot of %s" % snapshot.summary())
            self.snapshot, self.snapshot_time = snapshot, now
        return restored
