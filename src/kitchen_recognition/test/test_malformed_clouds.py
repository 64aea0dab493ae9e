"""The recognition tools' PCD inputs broken the ways files break: a dataset view's cloud
(``train_recogniser``, ``evaluate_recognition`` and ``bench_recognition --dataset``), an mOSD
scene (``evaluate_recognition --mosd``) and an ICP reference cloud (``evaluate_recognition
--bag --reference-dir``). PCL's reader crashed on random bytes; the tools read every PCD with
kitchen_perception's checked loader and must exit 2 with one stderr line naming the file.
Runs the built tools (devel/lib), no roscore.

``test_the_valid_files_are_accepted`` proves the synthetic dataset and mOSD scenes work, so
each failure is the broken cloud's.
"""
import json
import os
import random
import subprocess
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from kitchen_sim.recognition_dataset import write_pcd  # the writer of the real datasets

PACKAGE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORKSPACE = os.path.dirname(os.path.dirname(PACKAGE))
TOOLS = os.path.join(WORKSPACE, "devel", "lib", "kitchen_recognition")
MODEL = os.path.join(PACKAGE, "models", "thesis")
BAG = os.path.join(WORKSPACE, "test_bags", "static_3cam.bag")

VIEWS = 6
MOSD_SCENES = 45  # evaluate_recognition --mosd reads learn0 ... learn44

# Camera 0.6 m above the table, pitched down 35 degrees, 160 x 120 pixels.
WIDTH, HEIGHT, FOCAL = 160, 120, 150.0
PITCH = np.radians(35.0)
CAMERA_AXES = np.array([[1.0, 0.0, 0.0],                          # x right
                        [0.0, -np.sin(PITCH), -np.cos(PITCH)],    # y down in the image
                        [0.0, np.cos(PITCH), -np.sin(PITCH)]])    # z forward (rows: axes in the table frame)
UP = [0.0, -float(np.cos(PITCH)), -float(np.sin(PITCH))]         # the table's +z in the camera frame

# (label, category, centre x y on the table, size or radius and height, yaw, bgr, mOSD label)
OBJECTS = [
    ("acorsugar", "box", (-0.2, 0.85), (0.10, 0.06, 0.15), 0.5, (40, 40, 200), 20),
    ("cereals", "box", (-0.05, 0.95), (0.12, 0.05, 0.18), -0.4, (200, 60, 40), 30),
    ("mug", "cylinder", (0.1, 0.85), (0.04, 0.10), 0.0, (40, 180, 40), 40),
    ("sugar", "cylinder", (0.25, 0.95), (0.05, 0.12), 0.0, (40, 200, 220), 50),
]
TABLE_BGR, TABLE_LABEL = (120, 120, 120), 1


def box_hit(origin, ray, centre, size, yaw):
    """Ray parameter of the first hit of an upright box on the table (inf where none)."""
    c, s = np.cos(yaw), np.sin(yaw)
    rotate = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])  # table frame -> box frame
    o = rotate @ (origin - [centre[0], centre[1], size[2] / 2])
    d = ray @ rotate.T
    half = np.array(size) / 2
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = (-half - o) / d, (half - o) / d
    near = np.nanmax(np.minimum(t1, t2), axis=-1)
    far = np.nanmin(np.maximum(t1, t2), axis=-1)
    return np.where((near <= far) & (near > 0), near, np.inf)


def cylinder_hit(origin, ray, centre, size):
    """Ray parameter of the first hit of an upright cylinder (side or top) on the table."""
    radius, height = size
    o = origin - [centre[0], centre[1], 0.0]
    a = ray[..., 0] ** 2 + ray[..., 1] ** 2
    b = 2 * (o[0] * ray[..., 0] + o[1] * ray[..., 1])
    disc = b * b - 4 * a * (o[0] ** 2 + o[1] ** 2 - radius ** 2)
    with np.errstate(invalid="ignore"):
        side = (-b - np.sqrt(disc)) / (2 * a)
    z = o[2] + side * ray[..., 2]
    side = np.where((disc >= 0) & (z >= 0) & (z <= height), side, np.inf)
    top = (height - o[2]) / ray[..., 2]
    x, y = o[0] + top * ray[..., 0], o[1] + top * ray[..., 1]
    top = np.where((x * x + y * y <= radius ** 2) & (top > 0), top, np.inf)
    return np.minimum(side, top)


def render(shift):
    """Organized points (camera frame, NaN without depth), bgr and per-pixel object index (-1
    table, -2 nothing) of the scene seen from the camera moved `shift` metres to the right."""
    origin = np.array([shift, 0.0, 0.6])
    u, v = np.meshgrid(np.arange(WIDTH), np.arange(HEIGHT))
    rays_camera = np.dstack([(u - WIDTH / 2) / FOCAL, (v - HEIGHT / 2) / FOCAL, np.ones((HEIGHT, WIDTH))])
    rays = rays_camera @ CAMERA_AXES
    hits = [box_hit(origin, rays, c, s, yaw) if category == "box" else cylinder_hit(origin, rays, c, s)
            for _, category, c, s, yaw, _, _ in OBJECTS]
    with np.errstate(divide="ignore"):
        table = np.where(rays[..., 2] < 0, -origin[2] / rays[..., 2], np.inf)
    depth = np.minimum(np.min(hits, axis=0), table)  # the ray parameter is the depth: rays have z = 1
    owner = np.where(np.isfinite(depth), np.where(depth < table, np.argmin(hits, axis=0), -1), -2)
    points = np.where(np.isfinite(depth)[..., None], rays_camera * depth[..., None], np.nan).astype(np.float32)
    bgr = np.zeros((HEIGHT, WIDTH, 3), np.uint8)
    bgr[owner == -1] = TABLE_BGR
    for k, obj in enumerate(OBJECTS):
        bgr[owner == k] = obj[5]
    return points, bgr, owner


def write_dataset(folder):
    """A make_recognition_dataset directory of VIEWS views; returns the path of the first cloud."""
    views = folder / "views"
    views.mkdir()
    for seed in range(VIEWS):
        points, bgr, owner = render(0.02 * seed)
        stem = "seed%05d_f00_cam1" % seed
        write_pcd(str(views / (stem + ".pcd")), points, bgr)
        objects = [{"label": label, "category": category, "visibility": 1.0,
                    "indices": [int(i) for i in np.flatnonzero(owner == k)]}
                   for k, (label, category, *_) in enumerate(OBJECTS)]
        (views / (stem + ".json")).write_text(json.dumps({
            "camera": "cam1", "width": WIDTH, "height": HEIGHT, "up": UP, "objects": objects,
            "cloud": stem + ".pcd", "seed": seed, "time": 0.0}))
    return views / "seed00000_f00_cam1.pcd"


def write_mosd(folder):
    """learn0 with a labelled table and objects, learn1 ... learn44 links to it; returns learn0."""
    points, bgr, owner = render(0.0)
    labels = np.zeros(owner.shape, np.uint32)
    labels[owner == -1] = TABLE_LABEL
    for k, obj in enumerate(OBJECTS):
        labels[owner == k] = obj[6]
    data = np.empty(owner.shape, dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("rgb", "<u4"), ("label", "<u4")])
    data["x"], data["y"], data["z"] = points[..., 0], points[..., 1], points[..., 2]
    data["rgb"] = (bgr[..., 2].astype(np.uint32) << 16) | (bgr[..., 1].astype(np.uint32) << 8) | bgr[..., 0]
    data["label"] = labels
    header = ("VERSION 0.7\nFIELDS x y z rgb label\nSIZE 4 4 4 4 4\nTYPE F F F U U\nCOUNT 1 1 1 1 1\n"
              "WIDTH %d\nHEIGHT %d\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA binary\n" % (WIDTH, HEIGHT, data.size))
    (folder / "learn0.pcd").write_bytes(header.encode() + data.tobytes())
    for n in range(1, MOSD_SCENES):
        (folder / ("learn%d.pcd" % n)).symlink_to("learn0.pcd")
    return folder / "learn0.pcd"


def header_only(cloud):
    """The PCD file's header, through its DATA line (binary or binary_compressed)."""
    return cloud[:cloud.index(b"\n", cloud.index(b"\nDATA ") + 1) + 1]


def more_points_than_data(cloud):
    """The header claims twice the rows (and points) that the data holds."""
    header = header_only(cloud)
    values = dict(line.split(" ", 1) for line in header.decode().splitlines() if not line.startswith("#"))
    height, points = int(values["HEIGHT"]), int(values["POINTS"])
    doubled = header.decode().replace("HEIGHT %d\n" % height, "HEIGHT %d\n" % (2 * height)).replace(
        "POINTS %d\n" % points, "POINTS %d\n" % (2 * points))
    return doubled.encode() + cloud[len(header):]


# (case id, edit of the valid cloud's bytes or None to delete it, text the error line must contain)
CASES = [
    ("missing", None, "no such PCD file"),
    ("empty", lambda valid: b"", "empty file"),
    ("random-bytes", lambda valid: random.Random(8).randbytes(4096), "not a PCD file"),
    ("header-only", header_only, "not a valid PCD file"),
    ("truncated", lambda valid: valid[:len(valid) // 2], "not a valid PCD file"),
    ("more-points-than-data", more_points_than_data, "not a valid PCD file"),
]


def dataset_input(folder):
    return write_dataset(folder), ["--dataset", str(folder)]


def mosd_input(folder):
    return write_mosd(folder), ["--mosd", str(folder)]


def reference_input(folder):
    """cam1.pcd, the first camera's ICP reference (valid: kitchen_bringup's site cloud)."""
    reference = folder / "cam1.pcd"
    with open(os.path.join(WORKSPACE, "src", "kitchen_bringup", "config", "ground_truth", "cam1.pcd"), "rb") as f:
        reference.write_bytes(f.read())
    return reference, ["--bag", BAG, "--reference-dir", str(folder)]


# (id, tool, its PCD input, the other arguments, output of a run that went through)
RUNS = [
    ("train-dataset", "train_recogniser", dataset_input, ["--method", "thesis", "--views", str(VIEWS)], "--out"),
    ("evaluate-dataset", "evaluate_recognition", dataset_input, ["--models", MODEL], "--json"),
    ("bench-dataset", "bench_recognition", dataset_input, ["--models", MODEL, "--repeat", "1"], "--json"),
    ("evaluate-mosd", "evaluate_recognition", mosd_input, ["--models", MODEL], "--json"),
    ("evaluate-bag-reference", "evaluate_recognition", reference_input, ["--models", MODEL], "--json"),
]


def test_the_case_count():
    """README: the number of malformed clouds this suite tries."""
    assert len(RUNS) * len(CASES) == 30


def run(tool, argv):
    path = os.path.join(TOOLS, tool)
    assert os.access(path, os.X_OK), "build the workspace first: %s is missing" % path
    return subprocess.run([path] + argv, capture_output=True, text=True, errors="replace", timeout=300)


def prepare(folder, run_spec):
    """The run's valid input in `folder`: (its argv, the PCD file to break, the output path)."""
    _, _, make_input, extra, output_option = run_spec
    cloud, argv = make_input(folder)
    output = folder / "out"
    return argv + extra + [output_option, str(output)], cloud, output


def break_cloud(cloud, edit):
    if edit is None:
        cloud.unlink()
    else:
        cloud.write_bytes(edit(cloud.read_bytes()))


@pytest.mark.parametrize("run_spec", [r for r in RUNS if r[0] != "evaluate-bag-reference"], ids=lambda r: r[0])
def test_the_valid_files_are_accepted(tmp_path, run_spec):
    """(The valid reference clouds are test_bag_tools' case: a whole bag takes ~30 s.)"""
    argv, _, output = prepare(tmp_path, run_spec)
    result = run(run_spec[1], argv)
    assert result.returncode == 0 and os.path.exists(output), result.stderr


CASE_IDS = ["%s-%s" % (r[0], c[0]) for r in RUNS for c in CASES]


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    """Every case run at once: case id -> (result, path of the broken cloud)."""
    jobs = {}
    for run_spec in RUNS:
        for case_id, edit, _ in CASES:
            argv, cloud, _ = prepare(tmp_path_factory.mktemp(run_spec[0] + "-" + case_id), run_spec)
            break_cloud(cloud, edit)
            jobs["%s-%s" % (run_spec[0], case_id)] = (run_spec[1], argv, str(cloud))
    with ThreadPoolExecutor(max_workers=2) as pool:
        runs = {case_id: pool.submit(run, tool, argv) for case_id, (tool, argv, _) in jobs.items()}
        return {case_id: (runs[case_id].result(), jobs[case_id][2]) for case_id in jobs}


@pytest.mark.parametrize("case_id, text", [("%s-%s" % (r[0], c[0]), c[2]) for r in RUNS for c in CASES],
                         ids=CASE_IDS)
def test_malformed_cloud_fails_with_one_line_naming_it(results, case_id, text):
    result, path = results[case_id]
    lines = result.stderr.strip().splitlines()
    assert result.returncode == 2 and len(lines) == 1, result.stderr
    assert path in lines[0] and text in lines[0], lines[0]
