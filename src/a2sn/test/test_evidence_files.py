"""Evidence graph directories: what a2sn build writes, the node loads, and malformed files refused."""
import os

import pytest
import yaml

from coffee_task import coffee_frames
from conftest import MASTER_SEQUENCES, PACKAGE
from a2sn.cli import main
from a2sn.errors import A2SNError
from a2sn.events import EventExtractor, Observation
from a2sn.evidence import EvidenceModel
from a2sn.evidence_files import is_evidence_dir, load_model_dir
from a2sn.action_recogniser import ActionRecogniser, load_graphs

SHIPPED = os.path.join(PACKAGE, "graphs", "trained")
CSV = "sequence,action,object,event,start_s,end_s\n" + "".join(
    "%s%d,%s,%s,moving,%d,%d\n%s%d,%s,mug,present,0,30\n" % (a, i, a, o, 2 + i, 9 + i, a, i, a)
    for i in range(6) for a, o in (("tea", "teabag"), ("soup", "pot")))


@pytest.fixture
def built(tmp_path):
    csv = tmp_path / "s.csv"
    csv.write_text(CSV)
    out = tmp_path / "graphs"
    assert main(["--no-progress", "build", "--sequences", str(csv), "--out", str(out)]) == 0
    return out


def test_build_from_recordings_writes_a_loadable_evidence_directory(built):
    assert sorted(os.listdir(built)) == ["decision.yaml", "soup.yaml", "tea.yaml"]
    assert is_evidence_dir(str(built))
    model, params = load_model_dir(str(built))
    assert model.actions == ["soup", "tea"] and model.objects == ["mug", "pot", "teabag"]
    assert params == {"rate_hz": 1.0} and model.threshold > 0


@pytest.mark.parametrize("key, other, before", [("burstiness", 0.3, 0.0), ("pooled_kinds", True, False)])
def test_a_choice_is_kept_and_a_directory_written_before_it_loads_without_it(built, key, other, before):
    decision = yaml.safe_load((built / "decision.yaml").read_text())
    assert getattr(load_model_dir(str(built))[0], key) == decision[key]
    rewrite(built / "decision.yaml", lambda d: d.update({key: other}))
    assert getattr(load_model_dir(str(built))[0], key) == other
    rewrite(built / "decision.yaml", lambda d: d.pop(key))
    assert getattr(load_model_dir(str(built))[0], key) == before


@pytest.mark.parametrize("source", ["shipped directory", "built at start"])
def test_the_node_recognises_a_coffee_task_with_the_evidence_recogniser(source):
    model, params = (load_graphs(graphs_dir=SHIPPED) if source == "shipped directory" else
                     load_graphs(master_sequences=MASTER_SEQUENCES))
    assert isinstance(model, EvidenceModel) and model.actions == ["cacao", "cereals", "coffee"]
    recogniser = ActionRecogniser(model, EventExtractor(model.objects, labels={"nescafe": "coffee"}), **params)
    states = []
    for i, frame in enumerate(coffee_frames()):
        recogniser.observe(i * 0.5, [Observation(label, p) for label, p in frame.items()])
        if i % 2 == 1:  # 1 Hz ticks, 2 frames per tick
            states.append(recogniser.tick())
    recognised = [s.recognised for s in states if s.recognised]
    assert recognised and set(recognised) == {"coffee"}
    assert next(i for i, s in enumerate(states) if s.recognised) < 0.8 * len(states)


def test_thresholds_are_not_overridden_for_the_evidence_recogniser():
    with pytest.raises(A2SNError, match="no alpha"):
        load_graphs(graphs_dir=SHIPPED, alpha=1.0)


def rewrite(path, change):
    doc = yaml.safe_load(path.read_text())
    change(doc)
    path.write_text(yaml.safe_dump(doc))


@pytest.mark.parametrize("file_name, change, problem", [
    ("decision.yaml", lambda d: d.update(alpha=5), "unknown key 'alpha'"),
    ("decision.yaml", lambda d: d.pop("threshold"), "missing key 'threshold'"),
    ("decision.yaml", lambda d: d.update(threshold=-1), "threshold must be a number in"),
    ("decision.yaml", lambda d: d.update(order_weight=2), "order_weight must be a number in"),
    ("decision.yaml", lambda d: d.update(burstiness=-0.1), "burstiness must be a number in"),
    ("decision.yaml", lambda d: d.update(burstiness="0.1"), "burstiness must be a number in"),
    ("decision.yaml", lambda d: d.update(pooled_kinds="yes"), "pooled_kinds must be true or false"),
    ("decision.yaml", lambda d: d.update(smoothing="1"), "smoothing must be a number"),
    ("decision.yaml", lambda d: d.update(rate_hz=0), "rate must be"),
    ("tea.yaml", lambda d: d.update(format="a2sn-graph/1"), "not an evidence graph"),
    ("tea.yaml", lambda d: d.update(weights=[]), "unknown key 'weights'"),
    ("tea.yaml", lambda d: d.pop("transitions"), "missing key 'transitions'"),
    ("tea.yaml", lambda d: d["onsets"][0].update(count=-1), "count must be an integer >= 0"),
    ("tea.yaml", lambda d: d["onsets"][0].update(count=99), "do not add up"),
    ("tea.yaml", lambda d: d["onsets"][0].update(active_s="2"), "active_s must be a number"),
    ("tea.yaml", lambda d: d.update(sequences=7), "out of the start node"),
    ("tea.yaml", lambda d: d["transitions"][0].update(target=777), "joins an event without onsets"),
    ("tea.yaml", lambda d: d.update(objects=["mug"]), "different object lists"),
])
def test_malformed_files_are_refused_naming_the_file_and_the_problem(built, file_name, change, problem):
    rewrite(built / file_name, change)
    with pytest.raises(A2SNError, match=problem) as e:
        load_model_dir(str(built))
    assert str(built) in str(e.value) and "\n" not in str(e.value)

