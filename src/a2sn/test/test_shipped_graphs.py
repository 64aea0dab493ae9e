"""The graphs shipped in graphs/ (loaded by the whole system at start) are what the documented
`a2sn build` commands produce now: a change of the builder or the master sequences that is
not followed by a rebuild fails here."""
import filecmp
import os

import pytest

from conftest import MASTER_SEQUENCES, PACKAGE
from a2sn.cli import main

BUILDS = {"trained": [], "thesis": ["--recogniser", "states"]}  # graphs/<name>: extra `a2sn build` options


@pytest.mark.parametrize("name", sorted(BUILDS))
def test_shipped_graphs_are_reproduced_by_their_build_command(tmp_path, name):
    shipped = os.path.join(PACKAGE, "graphs", name)
    assert main(["--no-progress", "build", "--master-sequences", MASTER_SEQUENCES, "--out", str(tmp_path)]
                + BUILDS[name]) == 0
    names = sorted(os.listdir(shipped))
    assert names == sorted(os.listdir(tmp_path))
    match, mismatch, errors = filecmp.cmpfiles(shipped, tmp_path, names, shallow=False)
    assert not mismatch and not errors, "rebuild graphs/%s (see README): %s differ" % (name, mismatch + errors)
