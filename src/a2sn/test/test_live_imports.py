"""The live path loads only what it runs: importing the node's module pulls none of the offline tools.

The check runs in a fresh interpreter (this test session has imported everything already). The ROS
modules the node imports are replaced by empty stand-ins, so it needs neither a built workspace nor a
roscore; what is checked is which a2sn modules the node's own imports reach.
"""
import json
import os
import subprocess
import sys

from conftest import PACKAGE

# Training, evaluation and the other tools of `a2sn`; `sequences` is the master-sequences and CSV
# format, which the node never reads (graphs come from a graph directory).
OFFLINE = ("training", "baseline", "metrics", "event_noise", "experiments", "standard_classifiers", "simulation",
           "oracle", "plotting", "kscgr", "benchmark", "reference", "cli", "sequences", "breakfast", "calibration",
           "early_baseline", "evidence_training", "evidence_protocols", "evidence_cli", "demonstrations", "mixed")
ROS_MODULES = ("rospy", "genpy", "diagnostic_msgs", "diagnostic_msgs.msg", "std_srvs", "std_srvs.srv",
               "kitchen_diagnostics", "kitchen_diagnostics.input_health", "kitchen_msgs", "kitchen_msgs.msg")

IMPORT_THE_NODE = """
import json, sys, types
for name in %r:
    stand_in = types.ModuleType(name)
    stand_in.__getattr__ = lambda attribute: type(attribute, (), {})
    sys.modules[name] = stand_in
import a2sn.ros_node
print(json.dumps(sorted(m for m in sys.modules if m.startswith("a2sn."))))
""" % (ROS_MODULES,)


def node_imports():
    env = dict(os.environ, PYTHONPATH=os.path.join(PACKAGE, "src"))
    result = subprocess.run([sys.executable, "-c", IMPORT_THE_NODE], env=env, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def test_the_node_imports_no_offline_module():
    imported = node_imports()
    assert {"a2sn.ros_node", "a2sn.action_recogniser", "a2sn.engine", "a2sn.decision", "a2sn.events",
            "a2sn.graph", "a2sn.settings", "a2sn.worker"} <= set(imported)  # the stand-ins did not hide the node
    offline = sorted(set(imported) & {"a2sn." + m for m in OFFLINE})
    assert not offline, "the node imports offline modules: %s" % ", ".join(offline)


def test_every_offline_module_exists():
    """A module renamed or removed must be renamed here too, or the check above would miss it."""
    missing = [m for m in OFFLINE if not os.path.exists(os.path.join(PACKAGE, "src", "a2sn", m + ".py"))]
    assert not missing
