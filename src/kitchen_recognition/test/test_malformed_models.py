"""Recogniser model directories broken the ways files break (truncated, garbage, missing or
wrong values; the tools and the nodelet must refuse them with one line, not crash): the manifest
(recogniser.yaml) and the classifier files (shape.yaml, colour_*.yaml; SVM and histogram
comparison). bench_recognition loads the model first, as train_recogniser's output and the
ObjectRecognition nodelet do: it must exit non-zero with one stderr line naming the broken
file and the problem. Runs the built tool (devel/lib), no roscore.

The shipped models are the starting points; ``test_the_shipped_models_load`` proves they
load (the tool then stops at the missing dataset), so each failure is the broken part's.
"""
import os
import shutil
import subprocess
from concurrent.futures import ThreadPoolExecutor

import pytest

PACKAGE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORKSPACE = os.path.dirname(os.path.dirname(PACKAGE))
BENCH = os.path.join(WORKSPACE, "devel", "lib", "kitchen_recognition", "bench_recognition")
MODELS = os.path.join(PACKAGE, "models")
NO_DATASET = "/nonexistent_dataset"
BINARY = b"\xff\x00\x13garbage\x80" * 20


def replace(old, new):
    return lambda text: text.replace(old, new, 1)


def truncate(text):
    return text[:len(text) // 2]


# (case id, model, file, edit of its text or None to delete it, text the error line must contain)
CASES = [
    ("manifest-missing", "improved", "recogniser.yaml", None, "recogniser.yaml is missing"),
    ("manifest-empty", "improved", "recogniser.yaml", lambda t: "", "recogniser.yaml"),
    ("manifest-truncated", "improved", "recogniser.yaml", truncate, "recogniser.yaml"),
    ("manifest-binary", "improved", "recogniser.yaml", BINARY, "recogniser.yaml"),
    ("manifest-unknown-key", "improved", "recogniser.yaml", replace("min_points:", "min_point:"),
     "unknown key 'min_point'"),
    ("manifest-int-as-text", "improved", "recogniser.yaml", replace("min_points: 20", "min_points: many"),
     "'min_points' must be an integer"),
    ("manifest-real-missing", "improved", "recogniser.yaml",
     replace("neighbour_radius: 1.2000000000000000e-02\n", ""), "'neighbour_radius' must be a number"),
    ("manifest-labels-not-list", "improved", "recogniser.yaml", replace("labels:\n", "labels: mug\nlabels_old:\n"),
     "unknown key 'labels_old'"),
    ("manifest-colour-unknown-key", "improved", "recogniser.yaml", replace("   class_means: 1", "   class_mean: 1"),
     "colour_classifier: unknown key 'class_mean'"),
    ("manifest-descriptor-unknown-key", "improved", "recogniser.yaml",
     replace("      type: size\n", "      type: size\n      bins: 3\n"), "descriptor size: unknown key 'bins'"),
    ("manifest-scaling-number", "improved", "recogniser.yaml", replace("scaling: hellinger", "scaling: 3"),
     "'scaling' must be a string"),
    ("shape-missing", "improved", "shape.yaml", None, "shape.yaml is missing or unreadable"),
    ("shape-truncated", "improved", "shape.yaml", truncate, "shape.yaml"),
    ("shape-binary", "improved", "shape.yaml", BINARY, "shape.yaml"),
    ("shape-unknown-key", "improved", "shape.yaml", replace("machines:", "weights: 1\nmachines:"),
     "unknown key 'weights'"),
    ("shape-dimension-text", "improved", "shape.yaml", replace("dimension: 90", "dimension: ninety"),
     "'dimension' must be an integer"),
    ("shape-machine-unknown-key", "improved", "shape.yaml", replace("      platt_a:", "      platt_c: 1\n      platt_a:"),
     "machine: unknown key 'platt_c'"),
    ("colour-platt-text", "improved", "colour_all.yaml", replace("platt_a: 5.0301946224140419e+00", "platt_a: big"),
     "'platt_a' must be a number"),
    ("colour-classes-mismatch", "improved", "colour_all.yaml", replace("   - pascual\n", ""),
     "expected 10 SVM machines for 10 classes"),
    ("hcomp-temperature-text", "thesis", "colour_box.yaml",
     replace("temperature: 1.0000000000000000e-03", "temperature: warm"), "'temperature' must be a number"),
    ("hcomp-unknown-key", "thesis", "colour_box.yaml", replace("metric:", "metrics: 1\nmetric:"),
     "unknown key 'metrics'"),
    ("hcomp-class-means-missing", "thesis", "colour_box.yaml", replace("class_means: 1\n", ""),
     "'class_means' must be an integer"),
]
CASE_IDS = [c[0] for c in CASES]


def test_the_case_count():
    """README: the number of malformed files this suite tries."""
    assert len(CASES) == 22


def bench(models):
    assert os.access(BENCH, os.X_OK), "build the workspace first: %s is missing" % BENCH
    return subprocess.run([BENCH, "--dataset", NO_DATASET, "--models", models, "--json", os.devnull],
                          capture_output=True, text=True, errors="replace", timeout=120)


@pytest.mark.parametrize("model", ["improved", "improved_reject", "thesis"])
def test_the_shipped_models_load(model):
    result = bench(os.path.join(MODELS, model))
    assert result.returncode != 0 and NO_DATASET in result.stderr, result.stderr


def broken_model(folder, model, name, edit):
    """A copy of a shipped model with one file edited (bytes: replaced; None: deleted)."""
    directory = str(folder / model)
    shutil.copytree(os.path.join(MODELS, model), directory)
    path = os.path.join(directory, name)
    if edit is None:
        os.remove(path)
    elif isinstance(edit, bytes):
        with open(path, "wb") as f:
            f.write(edit)
    else:
        with open(path) as f:
            text = edit(f.read())
        with open(path, "w") as f:
            f.write(text)
    return directory, path


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    """Every case run at once: case id -> (result, path of the broken file)."""
    jobs = {case_id: broken_model(tmp_path_factory.mktemp(case_id), model, name, edit)
            for case_id, model, name, edit, _ in CASES}
    with ThreadPoolExecutor(max_workers=2) as pool:
        runs = {case_id: pool.submit(bench, directory) for case_id, (directory, _) in jobs.items()}
        return {case_id: (runs[case_id].result(), jobs[case_id][1]) for case_id in jobs}


@pytest.mark.parametrize("case_id, text", [(c[0], c[4]) for c in CASES], ids=CASE_IDS)
def test_malformed_model_fails_with_one_line_naming_it(results, case_id, text):
    result, path = results[case_id]
    lines = result.stderr.strip().splitlines()
    assert result.returncode != 0 and len(lines) == 1, result.stderr
    assert NO_DATASET not in lines[0], "the broken model was loaded: " + lines[0]
    name = os.path.basename(path) if case_id.startswith("manifest-missing") else path
    assert name in lines[0] and text in lines[0], lines[0]
