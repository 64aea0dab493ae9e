import numpy as np
import pytest

from coffee_task import coffee_frames
from conftest import MASTER_SEQUENCES
from a2sn.errors import A2SNError
from a2sn.events import EventExtractor, Observation
from a2sn.action_recogniser import ActionRecogniser, load_graphs


@pytest.fixture(scope="module")
def built():
    return load_graphs(master_sequences=MASTER_SEQUENCES, train=5, seed=0, recogniser="states")


def test_recogniser_recognises_a_coffee_task_before_it_ends(built):
    graphs, params = built
    rec = ActionRecogniser(graphs, EventExtractor(graphs[0].objects, labels={"nescafe": "coffee"}), **params)
    frames = coffee_frames()
    states = []
    for i, frame in enumerate(frames):
        rec.observe(i * 0.5, [Observation(l, p) for l, p in frame.items()])
        if i % 2 == 1:  # 1 Hz ticks, 2 frames per tick
            states.append(rec.tick())
    recognised = [s.recognised for s in states if s.recognised]
    assert recognised and set(recognised) == {"coffee"}
    first = next(i for i, s in enumerate(states) if s.recognised)
    assert first < 0.8 * len(states)
    assert states[first].confidence >= params["alpha"] and "coffee present" in states[first].event_names
    times, values = rec.history()
    assert values.shape == (len(states), 3) and np.all(np.diff(times) > 0)


def test_load_graphs_from_a_directory_uses_its_decision_file(tmp_path, built):
    graphs, _ = built
    for g in graphs:
        g.export(str(tmp_path / ("%s.yaml" % g.action)))
    (tmp_path / "decision.yaml").write_text("alpha: 1.5\nbeta: 2.0\ndecay: 0.8\nrate_hz: 2.0\n")
    loaded, params = load_graphs(graphs_dir=str(tmp_path), beta=3.0)
    assert [g.action for g in loaded] == ["cacao", "cereals", "coffee"]
    assert params == {"alpha": 1.5, "beta": 3.0, "decay": 0.8, "rate_hz": 2.0}


def test_load_graphs_reports_a_malformed_decision_file(tmp_path, built):
    graphs, _ = built
    graphs[0].export(str(tmp_path / "a.yaml"))
    (tmp_path / "decision.yaml").write_text("alpha: -1\nbeta: 2.0\ndecay: 0.8\nrate_hz: 2.0\n")
    with pytest.raises(A2SNError, match="alpha must be >= 0"):
        load_graphs(graphs_dir=str(tmp_path))


def test_load_graphs_needs_exactly_one_source():
    with pytest.raises(A2SNError, match="exactly one"):
        load_graphs()


def test_reset_forgets_events_and_activation(built):
    graphs, params = built
    rec = ActionRecogniser(graphs, EventExtractor(graphs[0].objects, labels={"nescafe": "coffee"}), **params)
    for i, frame in enumerate(coffee_frames()):
        rec.observe(i * 0.5, [Observation(l, p) for l, p in frame.items()])
        if i % 2 == 1:
            state = rec.tick(i * 0.5)
    assert state.recognised == "coffee" and state.events
    rec.reset()
    state = rec.tick(0.5)
    assert state.events == [] and state.recognised == "" and max(state.max_values) == 0.0
    assert len(rec.history()[0]) == 1


def test_recogniser_runs_nearest_matching_from_a_graph_directory(tmp_path, built):
    """What the node does with a2sn build --matching nearest: decision.yaml carries the matching."""
    from a2sn.decision import save_parameters
    from a2sn.engine import NearestMatching
    graphs, _ = built
    for g in graphs:
        g.export(str(tmp_path / ("%s.yaml" % g.action)))
    save_parameters(str(tmp_path / "decision.yaml"), 0.5, 1.0, 0.9, 1.0, matching=NearestMatching().to_dict())
    loaded, params = load_graphs(graphs_dir=str(tmp_path))
    rec = ActionRecogniser(loaded, EventExtractor(loaded[0].objects, labels={"nescafe": "coffee"}), **params)
    assert rec.runner.pool.matching == NearestMatching()
    states = []
    for i, frame in enumerate(coffee_frames()):
        rec.observe(i * 0.5, [Observation(l, p) for l, p in frame.items()])
        if i % 2 == 1:
            states.append(rec.tick())
    assert {s.recognised for s in states if s.recognised} == {"coffee"}


def run_coffee(rec, start_s):
    """The coffee task from ``start_s`` on, 2 frames and 1 tick per second; returns its states."""
    states = []
    for i, frame in enumerate(coffee_frames()):
        stamp = start_s + i * 0.5
        rec.observe(stamp, [Observation(l, p) for l, p in frame.items()])
        if i % 2 == 1:
            states.append(rec.tick(stamp))
    return states


def test_input_lost_for_30_s_expires_events_withholds_recognition_and_recovers(built):
    graphs, params = built
    extractor = EventExtractor(graphs[0].objects, labels={"nescafe": "coffee"}, lost_s=2.0)
    rec = ActionRecogniser(graphs, extractor, **params)
    before = run_coffee(rec, 0.0)
    assert before[-1].recognised == "coffee" and not before[-1].stale
    last_frame = (len(coffee_frames()) - 1) * 0.5
    silence = [rec.tick(last_frame + k) for k in range(1, 31)]  # 30 s without a frame
    assert rec.input_age(last_frame + 30) == 30
    assert all(s.events for s in silence[:2]) and all(not s.events for s in silence[2:]), "objects expire after lost_s"
    assert [s.recognised for s in silence[2:]] == [""] * 28, "recognised from objects nobody sees"
    assert all(s.stale and s.confidence == 0.0 for s in silence[2:])
    # The activation only decays, so without the withholding coffee would still be claimed.
    assert max(silence[-1].relative_values) >= params["alpha"] and max(silence[2].max_values) >= params["beta"]
    after = run_coffee(rec, last_frame + 31)
    assert not any(s.stale for s in after)
    assert "coffee" in [s.recognised for s in after], "no recognition once the objects are back"
    assert {s.recognised for s in after} <= {"", "coffee"}
