"""The perception tools' input files broken the ways files break (truncated, garbage, wrong
values; a tool must refuse them, not crash or misread them): the site
parameter YAML (``--params``, the nodelets' config/default.yaml format) and PCD clouds
(scenes, the ground-truth clouds of kitchen_bringup). segment_pcd must exit non-zero with
one stderr line naming the file and the problem. Runs the built tool (devel/lib), no roscore.

``test_the_valid_files_are_accepted`` proves the starting points work, so each failure is
the broken part's.
"""
import os
import subprocess
from concurrent.futures import ThreadPoolExecutor

import pytest

PACKAGE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORKSPACE = os.path.dirname(os.path.dirname(PACKAGE))
SEGMENT_PCD = os.path.join(WORKSPACE, "devel", "lib", "kitchen_perception", "segment_pcd")
with open(os.path.join(PACKAGE, "config", "default.yaml")) as f:
    PARAMS = f.read()
GROUND_TRUTH = os.path.join(WORKSPACE, "src", "kitchen_bringup", "config", "ground_truth", "cam1.pcd")

HEADER = """# .PCD v0.7
VERSION 0.7
FIELDS x y z rgb
SIZE 4 4 4 4
TYPE F F F U
COUNT 1 1 1 1
WIDTH 80
HEIGHT 60
VIEWPOINT 0 0 0 1 0 0 0
POINTS 4800
DATA ascii
"""


def scene_points():
    """A table 1 m in front of the camera with a 10 cm box on it, 80 x 60 pixels."""
    rows = []
    for v in range(60):
        for u in range(80):
            z = 0.9 if 32 <= u < 48 and 22 <= v < 38 else 1.0
            rows.append("%g %g %g %d" % ((u - 40) * 0.0125, (v - 30) * 0.0125, z, 0xC86432))
    return "\n".join(rows) + "\n"


PCD = HEADER + scene_points()
BINARY = b"\xff\x00\x13garbage\x80" * 20


def with_header(old, new):
    return PCD.replace(old, new, 1)


def compressed_with_more_points():
    """The site's binary_compressed cloud, its header claiming twice its points: PCL only
    warns and keeps the header's size, so its data would be read past the end."""
    with open(GROUND_TRUTH, "rb") as f:
        cloud = f.read()
    header = cloud[:cloud.index(b"DATA binary_compressed\n")].decode()
    points = int(header.split("POINTS ")[1].split("\n")[0])
    doubled = header.replace("WIDTH %d" % points, "WIDTH %d" % (2 * points)).replace(
        "POINTS %d" % points, "POINTS %d" % (2 * points))
    return doubled.encode() + cloud[len(header):]


# (case id, file content or None for a missing file, text the error line must contain)
PARAMS_CASES = [
    ("missing", None, "cannot read the file"),
    ("empty", "", "expected a map of nodelet sections"),
    ("truncated", PARAMS[:PARAMS.index("plane_segmentation:") + 40], "not valid YAML"),
    ("binary", BINARY, "not valid YAML"),
    ("not-yaml", "calibration: [1, 2\n", "not valid YAML"),
    ("unknown-section", PARAMS.replace("plane_segmentation:", "plane_segmentaion:"), "unknown section plane_segmentaion"),
    ("unknown-key", PARAMS.replace("max_planes:", "max_plane:"), "unknown parameter max_plane"),
    ("key-twice", PARAMS.replace("  max_planes: 1\n", "  max_planes: 1\n  max_planes: 2\n"), "max_planes given twice"),
    ("section-twice", PARAMS + "surface_segmentation:\n  min_surf_points: 5\n", "section surface_segmentation given twice"),
    ("section-not-map", "calibration: 3\n", "calibration must be a map"),
    ("int-as-text", PARAMS.replace("max_planes: 1", "max_planes: many"), "max_planes must be an integer"),
    ("int-as-real", PARAMS.replace("max_planes: 1", "max_planes: 1.5"), "max_planes must be an integer"),
    ("bool-as-int", PARAMS.replace("crop: true", "crop: 5"), "crop must be true or false"),
    ("real-as-text", PARAMS.replace("distance_tolerance: 0.012", "distance_tolerance: far"),
     "distance_tolerance must be a finite number"),
    ("real-nan", PARAMS.replace("voxel_dimx: 0.01", "voxel_dimx: .nan"), "voxel_dimx must be a finite number"),
]

PCD_CASES = [
    ("missing", None, "no such PCD file"),
    ("empty", "", "empty file"),
    ("truncated", PCD[:len(PCD) // 2], "not a valid PCD file"),
    ("binary", BINARY, "not a PCD file"),
    ("no-data-line", HEADER.replace("DATA ascii\n", ""), "no DATA line"),
    ("unknown-keyword", with_header("VIEWPOINT", "COLOUR red\nVIEWPOINT"), "unknown header line 'COLOUR'"),
    ("x-uint8", with_header("SIZE 4 4 4 4\nTYPE F F F U", "SIZE 1 4 4 4\nTYPE U F F U"), "float32 (F 4, COUNT 1) field 'x'"),
    ("z-double", with_header("SIZE 4 4 4 4\nTYPE F F F U", "SIZE 4 4 8 4\nTYPE F F F U"), "field 'z'"),
    ("no-z", HEADER.replace("x y z rgb", "x y q rgb") + scene_points(), "field 'z'"),
    ("rgb-int16", with_header("SIZE 4 4 4 4\nTYPE F F F U", "SIZE 4 4 4 2\nTYPE F F F I"), "field 'rgb' must be one uint32"),
    ("no-points", HEADER.replace("WIDTH 80", "WIDTH 0").replace("POINTS 4800", "POINTS 0"), "no points"),
    ("points-mismatch", with_header("POINTS 4800", "POINTS 9000"), "not a valid PCD file"),
    ("compressed-more-points", compressed_with_more_points(), "fewer points than the header says"),
]


def test_the_case_count():
    """README: the number of malformed files this suite tries."""
    assert len(PARAMS_CASES) + len(PCD_CASES) == 28


def segment_pcd(*argv):
    assert os.access(SEGMENT_PCD, os.X_OK), "build the workspace first: %s is missing" % SEGMENT_PCD
    return subprocess.run([SEGMENT_PCD] + list(argv), capture_output=True, text=True, errors="replace", timeout=120)


def write(path, content):
    if content is not None:
        path.write_bytes(content if isinstance(content, bytes) else content.encode())
    return str(path)


def test_the_valid_files_are_accepted(tmp_path):
    result = segment_pcd(write(tmp_path / "scene.pcd", PCD), "--json", str(tmp_path / "out.json"),
                         "--params", write(tmp_path / "params.yaml", PARAMS.replace("crop: true", "crop: false")))
    assert result.returncode == 0, result.stderr


def test_the_ground_truth_clouds_load():
    """The site's binary_compressed clouds pass the loader and, unorganized, are segmented."""
    result = segment_pcd(GROUND_TRUTH, "--json", os.devnull)
    assert result.returncode == 0 and GROUND_TRUTH not in result.stderr, result.stderr


CASES = [("params",) + c for c in PARAMS_CASES] + [("pcd",) + c for c in PCD_CASES]
CASE_IDS = ["%s-%s" % (kind, case) for kind, case, _, _ in CASES]


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    """Every case run at once: case id -> (result, path of the broken file)."""
    jobs = {}
    for case_id, (kind, _, content, _) in zip(CASE_IDS, CASES):
        folder = tmp_path_factory.mktemp(case_id)
        scene, params = folder / "scene.pcd", folder / "params.yaml"
        broken = write(params if kind == "params" else scene, content)
        write(scene if kind == "params" else params, PCD if kind == "params" else PARAMS)
        jobs[case_id] = ([str(scene), "--json", str(folder / "out.json"), "--params", str(params)], broken)
    with ThreadPoolExecutor(max_workers=2) as pool:
        runs = {case_id: pool.submit(segment_pcd, *argv) for case_id, (argv, _) in jobs.items()}
        return {case_id: (runs[case_id].result(), jobs[case_id][1]) for case_id in jobs}


@pytest.mark.parametrize("case_id, text", [(i, c[3]) for i, c in zip(CASE_IDS, CASES)], ids=CASE_IDS)
def test_malformed_file_fails_with_one_line_naming_it(results, case_id, text):
    result, path = results[case_id]
    lines = result.stderr.strip().splitlines()
    assert result.returncode != 0 and len(lines) == 1, result.stderr
    assert path in lines[0] and text in lines[0], lines[0]
