"""The packages depend against the data flow (DESIGN.md): `rospack depends` succeeds for every
package of the workspace, every direct dependency is an earlier stage or a shared base, and no
runtime package reaches the simulator, the bring-up or A2SN, so a robot can install perception
and recognition without them."""
import glob
import os
import shutil
import subprocess

import pytest

WORKSPACE_SRC = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
# The order of the data flow: a package may depend only on packages before it.
DATA_FLOW = ['kitchen_msgs', 'kitchen_diagnostics', 'kitchen_rgbd', 'kitchen_perception', 'kitchen_recognition',
             'kitchen_dispatcher', 'a2sn', 'kitchen_sim', 'kitchen_bringup']
OFF_ROBOT = {'kitchen_sim', 'kitchen_bringup', 'a2sn'}   # what a runtime stage must never pull in
RUNTIME = [name for name in DATA_FLOW if name not in OFF_ROBOT]

pytestmark = pytest.mark.skipif(shutil.which('rospack') is None, reason='rospack is not installed')


def rospack(*args):
    """rospack over this checkout's packages (whether or not the workspace is sourced)."""
    path = os.pathsep.join(filter(None, [WORKSPACE_SRC, os.environ.get('ROS_PACKAGE_PATH'), '/usr/share']))
    done = subprocess.run(['rospack'] + list(args), env=dict(os.environ, ROS_PACKAGE_PATH=path),
                          capture_output=True, text=True, timeout=60)
    errors = [line for line in done.stderr.splitlines() if 'rosdep2' not in line]   # rospack's notice, not an error
    assert done.returncode == 0, 'rospack %s failed: %s' % (' '.join(args), ' '.join(errors))
    return set(done.stdout.split())


def test_the_data_flow_lists_every_package_of_the_workspace():
    found = {os.path.basename(os.path.dirname(path))
             for path in glob.glob(os.path.join(WORKSPACE_SRC, '*', 'package.xml'))}
    assert found == set(DATA_FLOW)


@pytest.mark.parametrize('package', DATA_FLOW)
def test_rospack_depends_succeeds(package):
    rospack('depends', package)


@pytest.mark.parametrize('package', DATA_FLOW)
def test_direct_dependencies_are_earlier_stages(package):
    ours = rospack('depends1', package) & set(DATA_FLOW)
    later = sorted(name for name in ours if DATA_FLOW.index(name) >= DATA_FLOW.index(package))
    assert not later, '%s depends on %s, which come later in the data flow' % (package, later)


@pytest.mark.parametrize('package', RUNTIME)
def test_runtime_package_does_not_reach_simulator_bringup_or_a2sn(package):
    reached = sorted(rospack('depends', package) & OFF_ROBOT)
    assert not reached, '%s depends (directly or not) on %s' % (package, reached)
