"""The opening the workspace's scripts share (scripts/ros-env.sh): --help prints the script's help
text, a bad option stops it with one line naming the option, and parse_options fills each declared
option's variable. Only --help and refused options run the scripts, so nothing is built or started."""
import os
import subprocess

import pytest

WORKSPACE = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..', '..'))
ROS_ENV = os.path.join(WORKSPACE, 'scripts', 'ros-env.sh')
SCRIPTS = ['setup', 'test', 'demo', 'evaluate-system', 'soak', 'screenshot', 'fresh-check', 'multihost', 'teach']


def run(command, *args, cwd=WORKSPACE):
    return subprocess.run([command] + list(args), cwd=cwd, capture_output=True, text=True, timeout=60)


@pytest.mark.parametrize('script', SCRIPTS)
def test_help_prints_the_usage_first(script, tmp_path):
    done = run(os.path.join(WORKSPACE, 'scripts', script), '--help', cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith('scripts/%s' % script) and len(done.stdout.splitlines()) >= 2


@pytest.mark.parametrize('script', SCRIPTS)
def test_unknown_option_fails_with_one_line(script):
    done = run(os.path.join(WORKSPACE, 'scripts', script), '--no-such-option')
    assert done.returncode == 1
    assert done.stderr.splitlines() == ["%s: unknown option '--no-such-option' (see --help)" % script]


def parse(*args):
    """Runs parse_options on args in bash; its variables, or its one-line failure."""
    script = ('set -euo pipefail; source "$1"; script_start probe; shift; '
              'declare -A option_kind=([--bag]=file [--out]=path [--first-seed]=value [--gui]=flag); '
              'max_arguments=1 bag="" out="" first_seed="" gui=false; parse_options "$@"; '
              'echo "bag=$bag out=$out first_seed=$first_seed gui=$gui arguments=${arguments[*]:-}"')
    return subprocess.run(['bash', '-c', script, 'probe', ROS_ENV] + list(args), capture_output=True, text=True,
                          timeout=30, cwd='/tmp')


def test_parse_options_fills_the_variables_of_each_kind(tmp_path):
    bag = tmp_path / 'a.bag'
    bag.write_bytes(b'')
    done = parse('--bag', str(bag), '--out', 'rel/dir', '--first-seed', '7', '--gui', 'DIR')
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ['bag=%s' % bag, 'out=/tmp/rel/dir', 'first_seed=7', 'gui=true', 'arguments=DIR']


@pytest.mark.parametrize('args, message', [
    (['--bag', '/no/such.bag'], "probe: --bag: file '/no/such.bag' not found"),
    (['--first-seed'], 'probe: --first-seed needs a value'),
    (['one', 'two'], "probe: unexpected argument 'two' (see --help)"),
])
def test_parse_options_refuses_with_one_line(args, message):
    done = parse(*args)
    assert done.returncode == 1 and done.stderr.splitlines() == [message]
