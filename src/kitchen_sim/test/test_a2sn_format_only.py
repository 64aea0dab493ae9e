"""The simulator reads A2SN's master sequences through that format's own module: importing any
kitchen_sim module must not load the recogniser (engine, training, evaluation, the ROS node)."""
import glob
import os
import subprocess
import sys

SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src')
# a2sn.sequences (the format) and the two small modules it is written with
FORMAT_MODULES = {'a2sn', 'a2sn.sequences', 'a2sn.objects', 'a2sn.errors'}


def test_kitchen_sim_imports_only_the_master_sequences_format_of_a2sn():
    modules = sorted('kitchen_sim.' + os.path.basename(path)[:-3]
                     for path in glob.glob(os.path.join(SOURCE, 'kitchen_sim', '*.py'))
                     if not path.endswith('__init__.py'))
    assert 'kitchen_sim.tasks' in modules
    script = ('import importlib, sys\n'
              'for name in sys.argv[1:]:\n'
              '    importlib.import_module(name)\n'
              'print(" ".join(sorted(m for m in sys.modules if m == "a2sn" or m.startswith("a2sn."))))\n')
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, [SOURCE, os.environ.get('PYTHONPATH')])))
    done = subprocess.run([sys.executable, '-c', script] + modules, env=env, capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    loaded = set(done.stdout.split())
    assert 'a2sn.sequences' in loaded, 'kitchen_sim no longer reads the master sequences with a2sn.sequences'
    extra = sorted(loaded - FORMAT_MODULES)
    assert not extra, 'kitchen_sim pulls in more of a2sn than its format: %s' % extra
