"""Make kitchen_sim importable from the source tree too; the a2sn package (the master-sequences
format) comes from the sourced workspace, as kitchen_sim's package.xml says."""
import os
import sys

SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src')
if SOURCE not in sys.path:
    sys.path.insert(0, SOURCE)
