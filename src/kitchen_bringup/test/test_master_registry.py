"""kitchen_bringup.master_registry: a restarted master gets the registrations and parameters
of the nodes still running. Unit tests on an in-memory master, then the real thing: rosmaster
killed and started again under a running publisher, with the master_watchdog script."""
import os
import signal
import socket
import subprocess
from xmlrpc.client import ServerProxy

import pytest

from kitchen_bringup.master_registry import MasterWatchdog, restore, take_snapshot
from kitchen_diagnostics.testing import wait_until

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "scripts", "master_watchdog")


class FakeMaster:
    """The part of the master API the registry uses, in memory."""

    def __init__(self, pid):
        self.pid, self.params, self.nodes = pid, {}, {}
        self.pubs, self.subs, self.srvs, self.types = {}, {}, {}, {}

    def getPid(self, caller):
        return 1, "", self.pid

    def getParam(self, caller, key):
        return 1, "", self.params

    def setParam(self, caller, key, value):
        tree = self.params
        *parents, leaf = key.strip("/").split("/")
        for name in parents:
            tree = tree.setdefault(name, {})
        tree[leaf] = value
        return 1, "", 0

    def getSystemState(self, caller):
        listing = lambda table: [[name, sorted(nodes)] for name, nodes in table.items()]
        return 1, "", [listing(self.pubs), listing(self.subs), listing({s: [n] for s, (n, _) in self.srvs.items()})]

    def getTopicTypes(self, caller):
        return 1, "", [[t, ty] for t, ty in self.types.items()]

    def lookupNode(self, caller, node):
        return (1, "", self.nodes[node]) if node in self.nodes else (-1, "unknown node", "")

    def lookupService(self, caller, service):
        return 1, "", self.srvs[service][1]

    def _register(self, table, caller, topic, topic_type, uri):
        self.nodes[caller] = uri
        self.types.setdefault(topic, topic_type)
        table.setdefault(topic, set()).add(caller)
        return 1, "", []

    def registerPublisher(self, caller, topic, topic_type, uri):
        return self._register(self.pubs, caller, topic, topic_type, uri)

    def registerSubscriber(self, caller, topic, topic_type, uri):
        return self._register(self.subs, caller, topic, topic_type, uri)

    def registerService(self, caller, service, service_uri, uri):
        self.nodes[caller] = uri
        self.srvs[service] = (caller, service_uri)
        return 1, "", 0


class FakeNode:
    def __init__(self, alive):
        self.alive = alive

    def getPid(self, caller):
        if not self.alive:
            raise ConnectionRefusedError("node is gone")
        return 1, "", 42


def populated_master():
    master = FakeMaster(pid=100)
    master.setParam("/x", "/use_sim_time", True)
    master.setParam("/x", "/cam1/calibration/voxel", 0.01)
    master.registerPublisher("/dispatcher", "/kitchen/objects", "kitchen_msgs/ObjectArray", "http://h:1/")
    master.registerSubscriber("/dispatcher", "/cam1/objects", "kitchen_msgs/ObjectArray", "http://h:1/")
    master.registerService("/dispatcher", "/dispatcher/get_loggers", "rosrpc://h:2", "http://h:1/")
    master.registerPublisher("/gone", "/old", "std_msgs/String", "http://h:3/")
    return master


def test_snapshot_holds_every_registration_with_its_type_and_uri():
    snapshot = take_snapshot(populated_master())
    assert snapshot.master_pid == 100
    assert ("/dispatcher", "/kitchen/objects", "kitchen_msgs/ObjectArray") in snapshot.publications
    assert snapshot.subscriptions == [("/dispatcher", "/cam1/objects", "kitchen_msgs/ObjectArray")]
    assert snapshot.services == [("/dispatcher", "/dispatcher/get_loggers", "rosrpc://h:2")]
    assert snapshot.node_uris == {"/dispatcher": "http://h:1/", "/gone": "http://h:3/"}
    assert snapshot.summary() == "2 nodes, 2 publications, 1 subscriptions, 1 services, 2 parameters"


def test_restore_registers_only_the_nodes_still_alive_and_every_parameter():
    snapshot = take_snapshot(populated_master())
    fresh = FakeMaster(pid=200)
    assert restore(fresh, snapshot, alive={"/dispatcher"}) == 3
    assert fresh.pubs == {"/kitchen/objects": {"/dispatcher"}}
    assert fresh.subs == {"/cam1/objects": {"/dispatcher"}}
    assert fresh.srvs == {"/dispatcher/get_loggers": ("/dispatcher", "rosrpc://h:2")}
    assert fresh.params == {"use_sim_time": True, "cam1": {"calibration": {"voxel": 0.01}}}


def test_watchdog_restores_once_when_another_master_process_answers():
    class Switchable:  # the proxy the watchdog holds; the master behind it is replaced
        master = populated_master()

        def __getattr__(self, name):
            return getattr(self.master, name)

    proxy, lines = Switchable(), []
    nodes = {"http://h:1/": FakeNode(alive=True), "http://h:3/": FakeNode(alive=False)}
    watchdog = MasterWatchdog(proxy, nodes.__getitem__, lines.append, snapshot_period_s=5.0)
    assert watchdog.step(0.0) == 0
    proxy.master = FakeMaster(pid=200)
    assert watchdog.step(1.0) == 3
    assert proxy.master.pubs == {"/kitchen/objects": {"/dispatcher"}}
    assert any("1 running nodes (1 gone)" in line for line in lines)
    assert lines[0].startswith("master_watchdog: snapshot of 2 nodes")
    assert watchdog.step(2.0) == 0  # the new snapshot is of the new master


def test_watchdog_waits_quietly_while_no_master_answers():
    class Down:
        def __getattr__(self, name):
            def refuse(*args):
                raise ConnectionRefusedError("connection refused")
            return refuse

    lines = []
    watchdog = MasterWatchdog(Down(), ServerProxy, lines.append)
    assert watchdog.step(0.0) == 0 and watchdog.step(1.0) == 0
    assert len(lines) == 1 and "does not answer" in lines[0]


def free_port():
    with socket.socket() as s:
        s.bind(("", 0))
        return s.getsockname()[1]


@pytest.fixture
def ros_env():
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port, PATH="/usr/bin:" + os.environ["PATH"])
    processes = []

    def start(*command, stdout=subprocess.PIPE):
        processes.append(subprocess.Popen(command, env=env, stdout=stdout, stderr=subprocess.STDOUT,
                                          start_new_session=True))
        return processes[-1]

    yield port, env, start
    for process in processes:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()


def _answers(master):
    try:
        return master.getPid("/test")[0] == 1
    except OSError:
        return False


def publishers_of(master, topic):
    try:
        _, _, (publishers, _, _) = master.getSystemState("/test")
    except OSError:
        return []
    return [nodes for name, nodes in publishers if name == topic]


def test_fault_master_restart_a_new_subscriber_finds_the_running_publisher(ros_env, tmp_path):
    port, env, start = ros_env
    master = ServerProxy(env["ROS_MASTER_URI"])
    first_master = start("rosmaster", "--core", "-p", str(port))
    assert wait_until(lambda: _answers(master), 10), "rosmaster did not start"
    master.setParam("/test", "/site/table_height", 0.74)
    start("rostopic", "pub", "-r", "5", "/chatter", "std_msgs/String", "data: hello")
    assert wait_until(lambda: publishers_of(master, "/chatter"), 15), "the publisher did not register"
    log = tmp_path / "watchdog.log"
    with open(log, "w") as out:
        start("/usr/bin/python3", SCRIPT, "--poll", "0.2", "--snapshot-period", "0.5", stdout=out)
    assert wait_until(lambda: "snapshot of" in log.read_text(), 15), "the watchdog took no snapshot"

    os.killpg(first_master.pid, signal.SIGKILL)
    first_master.wait()
    start("rosmaster", "--core", "-p", str(port))
    assert wait_until(lambda: publishers_of(master, "/chatter"), 15), \
        "the new master never learnt of /chatter: %s" % log.read_text()
    assert master.getParam("/test", "/site/table_height")[2] == 0.74
    echo = subprocess.run(["rostopic", "echo", "-n", "1", "/chatter"], env=env, capture_output=True, text=True,
                          timeout=20)
    assert "hello" in echo.stdout
