"""scripts/multihost: the same layout as docker/compose.yaml, and (as root, where network
namespaces are permitted) a short run whose three camera hosts' objects reach the core host."""
import json
import os
import pathlib
import subprocess

import pytest
import yaml

WORKSPACE = pathlib.Path(__file__).resolve().parents[3]
MULTIHOST = WORKSPACE / 'scripts' / 'multihost'
COMPOSE = WORKSPACE / 'docker' / 'compose.yaml'
CAMERAS = ['cam1', 'cam2', 'cam3']


def layout():
    """{host: command} as scripts/multihost --layout prints it."""
    out = subprocess.run([str(MULTIHOST), '--layout'], check=True, capture_output=True, text=True).stdout
    return dict(line.split(': ', 1) for line in out.splitlines())


def test_compose_runs_the_same_hosts_launch_files_and_arguments_as_multihost():
    services = yaml.safe_load(COMPOSE.read_text())['services']
    assert {name: service['command'] for name, service in services.items()} == layout()


def test_compose_gives_every_host_its_own_name():
    for name, service in yaml.safe_load(COMPOSE.read_text())['services'].items():
        assert service['hostname'] == name
        assert service['environment']['ROS_HOSTNAME'] == name


def namespaces_permitted():
    """None when this process may make network namespaces, else why not."""
    if os.geteuid() != 0:
        return 'not root: scripts/multihost needs network namespaces'
    probe = 'kitchen-probe-%d' % os.getpid()
    made = subprocess.run(['ip', 'netns', 'add', probe], capture_output=True, text=True)
    if made.returncode != 0:
        return 'ip netns not permitted here: ' + made.stderr.strip()
    subprocess.run(['ip', 'netns', 'del', probe], check=True)
    return None


def our_namespaces(pid):
    listed = subprocess.run(['ip', 'netns', 'list'], capture_output=True, text=True).stdout
    return [line for line in listed.splitlines() if line.startswith('kitchen-%d-' % pid)]


def test_objects_of_all_three_camera_hosts_reach_the_core_host(tmp_path):
    reason = namespaces_permitted()
    if reason:
        pytest.skip(reason)
    out = tmp_path / 'run.json'
    run = subprocess.Popen([str(MULTIHOST), '--seconds', '90', '--seed', '1903', '--json', str(out)],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    log, _ = run.communicate(timeout=900)
    assert run.returncode == 0, log
    network = json.loads(out.read_text())['network']
    heard = network['camera_objects_heard_on_core']
    assert all(heard[camera] > 0 for camera in CAMERAS), heard
    assert network['cameras_in_fused_objects'] == CAMERAS
    clouds = [topic for topic in network['crossing_topics'] if '/sd/' in topic or topic == '/kitchen/object_points']
    assert clouds == [], 'full clouds or images crossed between hosts: %s' % clouds
    assert not our_namespaces(run.pid), 'namespaces left behind'
    assert not processes_of_run(run.pid), 'processes left behind: %s' % processes_of_run(run.pid)


def processes_of_run(pid):
    """Processes whose environment names the run's ROS_HOME (every process it starts on a host)."""
    marker = ('ROS_HOME=%s/build/multihost/kitchen-%d/' % (WORKSPACE, pid)).encode()
    found = []
    for environ in pathlib.Path('/proc').glob('[0-9]*/environ'):
        try:
            if marker in environ.read_bytes():
                found.append(int(environ.parent.name))
        except OSError:
            continue   # gone meanwhile, or not ours to read
    return found
