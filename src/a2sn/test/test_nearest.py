"""NearestMatching (engine): the generalisation of exact state matching for recordings."""
import numpy as np
import pytest

from conftest import sequence
from a2sn.decision import load_parameters, save_parameters
from a2sn.engine import NearestMatching, Pool, matching_from_dict
from a2sn.errors import A2SNError
from a2sn.graph import A2SNGraph
from a2sn.simulation import run_sequence


def graphs():
    return [A2SNGraph.from_sequences([[11, 21, 31]], "abc", ["a", "b", "c", "d"]),
            A2SNGraph.from_sequences([[41, 21]], "db", ["a", "b", "c", "d"])]


def final(pool, events):
    return run_sequence(pool, sequence(events, held=True), 1.0)[-1]


def test_an_unseen_order_stops_exact_matching_but_not_nearest():
    # 31 before 11: no edge leaves the start with 31, exact activation stops there.
    exact = final(Pool(graphs(), 0.9), [31, 11, 21])
    nearest = final(Pool(graphs(), 0.9, matching=NearestMatching()), [31, 11, 21])
    assert exact[0] < nearest[0] and nearest[0] > nearest[1]


def test_match_score_by_hand():
    # after 11: node {11} scores 1, {11,21} 1 - 0.5 * 1; the nearest node gets 1, then decay.
    pool = Pool(graphs(), 0.5, matching=NearestMatching(missing_penalty=0.5))
    pool.update_events([11])
    pool.update()
    assert pool.max_values()[:, 0] == pytest.approx([0.5, 0.0])
    pool.update_events([11, 21])
    pool.update()
    # abc: now {11,21} is nearest (2): 2 * 0.5, {11} decays to 0.25; db: {41,21} 1 - 0.5 -> 0.25
    assert pool.max_values()[:, 0] == pytest.approx([1.0, 0.25])
    assert pool.values(0) == pytest.approx([0.25, 0.25, 1.0, 0.0])  # start, {11}, {11,21}, {11,21,31}


def test_missed_event_lowers_but_does_not_stop_activation():
    full = final(Pool(graphs(), 0.9, matching=NearestMatching()), [11, 21, 31])
    missed = final(Pool(graphs(), 0.9, matching=NearestMatching()), [11, 31])
    assert 0 < missed[0] < full[0] and missed[0] > missed[1]


def test_repeats_are_tolerated_unless_counted():
    g = [A2SNGraph.from_sequences([[11, 21]], "ab"), A2SNGraph.from_sequences([[11, 11, 21]], "aab")]
    seq = sequence([11, 21, 11], held=False)  # 11 starts twice
    tolerant = run_sequence(Pool(g, 0.9, matching=NearestMatching()), seq, 1.0)[-1]
    counting = run_sequence(Pool(g, 0.9, matching=NearestMatching(count_repeats=True)), seq, 1.0)[-1]
    assert tolerant[0] == pytest.approx(tolerant[1])  # both graphs are {11, 21} as sets
    assert counting[1] > counting[0]


def test_unexpected_events_earn_nothing():
    plain = final(Pool(graphs(), 0.9, matching=NearestMatching()), [11, 21])
    extra = final(Pool(graphs(), 0.9, matching=NearestMatching()), [11, 51, 21])
    assert extra[0] == pytest.approx(plain[0], rel=0.2) and extra[1] == pytest.approx(plain[1], rel=0.2)


def test_edge_weights_are_the_event_weights_of_the_match():
    g = graphs()
    for _, _, d in g[0].graph.edges(data=True):
        d["weight"] = 3.0 if d["trigger"] == 11 else 1.0
    pool = Pool(g, 0.5, matching=NearestMatching(missing_penalty=0.0))
    pool.update_events([11])
    pool.update()
    assert pool.max_values()[0, 0] == pytest.approx(1.5)


def test_confusion_aware_matching_credits_the_confused_object(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text("labels: [a, b, c, d]\nmatrix: [[1,0,0,0],[0,1,0,0],[0,0,0.5,0.5],[0,0,0,1]]\n")
    plain = final(Pool(graphs(), 0.9, matching=NearestMatching(0.0)), [11, 21, 41])
    aware = final(Pool(graphs(), 0.9, matching=NearestMatching(0.0, confusion=str(path))), [11, 21, 41])
    # an observed d may be a c (likelihood ratio 0.5 / 1): abc gains, db is unchanged
    assert aware[0] > plain[0] and aware[1] == pytest.approx(plain[1])


def test_batches_keep_their_own_observed_state():
    pool = Pool(graphs(), 0.9, matching=NearestMatching())
    pool.update_events([11])
    pool.update()
    pool.add_batch()
    pool.update_events([11, 21])
    pool.update()
    pool.remove_batches([0])
    assert pool.n_batches == 1 and pool.max_values()[0, 0] > 0


def test_matching_round_trips_through_decision_yaml(tmp_path):
    path = str(tmp_path / "decision.yaml")
    save_parameters(path, 0, 1, 0.9, 1, matching=NearestMatching(0.5, True).to_dict())
    assert load_parameters(path)["matching"] == NearestMatching(0.5, True)
    save_parameters(path, 0, 1, 0.9, 1)
    assert "matching" not in load_parameters(path)
    assert matching_from_dict({"mode": "exact"}) is None
    with pytest.raises(A2SNError):
        matching_from_dict({"mode": "fuzzy"})
    with pytest.raises(A2SNError):
        NearestMatching(missing_penalty=-1)


def test_exact_mode_is_unchanged_by_the_option():
    seq = sequence([11, 21, 31], held=True)
    assert np.array_equal(run_sequence(Pool(graphs(), 0.9), seq, 1.0),
                          run_sequence(Pool(graphs(), 0.9, matching=None), seq, 1.0))
