"""Property tests (hypothesis): State algebra, the graph invariants of DESIGN.md's A2SN rules
for any set of sequences, file round trips, and garbage files giving A2SNError only.

Derandomized and without a database (conftest's profile), so CI runs the same examples.
"""
import string

import networkx as nx
import yaml
from hypothesis import HealthCheck, given, settings, strategies as st

from a2sn.decision import load_parameters
from a2sn.errors import A2SNError
from a2sn.graph import A2SNGraph
from a2sn.objects import KitchenObjects
from a2sn.sequences import (Sequence, SequenceGenerator, load_labelled_sequences, load_master_sequences,
                            write_labelled_csv)
from a2sn.state import MORE_THAN_ONE, State

quick = settings(deadline=None, max_examples=60, derandomize=True,
                 suppress_health_check=[HealthCheck.function_scoped_fixture])

event_ids = st.sampled_from([11, 12, 21, 22, 31, 32, 41, 43])
states = st.lists(event_ids, max_size=8).map(State)
sequences = st.lists(st.lists(event_ids, min_size=1, max_size=6), min_size=1, max_size=5)
names = st.text(string.ascii_letters + string.digits + "_", min_size=1, max_size=8)


# ---------------------------------------------------------------- State
@quick
@given(states, event_ids)
def test_adding_an_event_is_the_single_difference(s, event):
    grown = s + event
    assert grown - s == event and s - grown == event
    assert s <= grown and not grown <= s
    assert len(grown) == len(s) + 1 and grown.count(event) == s.count(event) + 1


@quick
@given(states, states)
def test_difference_is_symmetric_and_none_only_for_equal_states(a, b):
    assert (a - b) == (b - a)
    assert (a - b is None) == (a == b)
    assert a + b == b + a and a <= a + b


@quick
@given(states, event_ids)
def test_two_added_events_are_more_than_one_difference(s, event):
    assert (s + event + event) - s == MORE_THAN_ONE


@quick
@given(states)
def test_state_is_rebuilt_from_its_events_and_hash_string(s):
    assert State(s.events) == s and s.copy() == s
    assert State(int(e) for e in s.hash().split(".") if e) == s


# ---------------------------------------------------------------- graph building
@quick
@given(sequences)
def test_built_graph_keeps_the_a2sn_invariants(seqs):
    graph = A2SNGraph.from_sequences(seqs, "a")
    g = graph.graph
    assert [n for n in g if g.in_degree(n) == 0] == [A2SNGraph.START]
    assert len(g.nodes[A2SNGraph.START]["state"]) == 0
    assert [n for n in g if g.out_degree(n) == 0] == [graph.end_node] == [n for n in g if g.nodes[n]["end"]]
    assert graph.end_node == max(g.nodes)
    assert nx.is_directed_acyclic_graph(g)
    # factor = 1 / (edges entering the destination): the factors into every node sum to 1.
    for v in g:
        if v != A2SNGraph.START:
            assert abs(sum(d["factor"] for _, _, d in g.in_edges(v, data=True)) - 1) < 1e-12
    assert all(d["weight"] == 1.0 for _, _, d in g.edges(data=True))
    for u, v, d in g.edges(data=True):
        assert g.nodes[u]["depth"] < g.nodes[v]["depth"]
        if not g.nodes[v]["end"]:
            assert g.nodes[v]["state"] - g.nodes[u]["state"] == d["trigger"]
    depths = [g.nodes[n]["depth"] for n in sorted(g)]
    assert depths == sorted(depths)
    assert len({g.nodes[n]["state"] for n in g}) == g.number_of_nodes()  # equal states are merged


@quick
@given(sequences)
def test_every_prefix_of_a_training_sequence_is_a_node(seqs):
    graph = A2SNGraph.from_sequences(seqs, "a")
    for seq in seqs:
        for k in range(len(seq)):  # the full sequence may have been merged into the end node
            assert graph.node_of(State(seq[:k])) is not None


@quick
@given(sequences)
def test_graph_yaml_round_trip_is_exact(seqs):
    graph = A2SNGraph.from_sequences(seqs, "a", ["o%d" % i for i in range(1, 5)])
    doc = graph.to_dict()
    assert A2SNGraph.from_dict(yaml.safe_load(yaml.safe_dump(doc))).to_dict() == doc


# ---------------------------------------------------------------- file round trips
durations = st.tuples(st.floats(0.001, 1e4), st.floats(0.0, 1e4)).map(lambda t: (t[0], t[0] + t[1]))


@st.composite
def master_documents(draw):
    objects = draw(st.lists(names, min_size=1, max_size=5, unique=True))
    event = st.fixed_dictionaries({"object": st.sampled_from(objects), "event": st.sampled_from(["present", "moving"]),
                                   "min_s": st.just(0.0), "max_s": st.just(0.0)})
    actions = {}
    for action in draw(st.lists(names, min_size=1, max_size=3, unique=True)):
        steps = draw(st.lists(st.lists(event, min_size=1, max_size=3), min_size=1, max_size=3))
        for step in steps:
            for item in step:
                item["min_s"], item["max_s"] = draw(durations)
        actions[action] = {"steps": steps}
    return {"objects": objects, "actions": actions}


@quick
@given(master_documents())
def test_master_sequences_yaml_round_trip(tmp_path, doc):
    path = tmp_path / "m.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    objects, generators = load_master_sequences(str(path))
    assert objects.names == doc["objects"] and list(generators) == list(doc["actions"])
    for action, spec in doc["actions"].items():
        expected = [[(objects.event_id(i["object"], i["event"]), i["min_s"], i["max_s"]) for i in step]
                    for step in spec["steps"]]
        assert [[tuple(e) for e in step] for step in generators[action].step_list] == expected
        assert generators[action].variations() == SequenceGenerator(expected).variations()


millis = st.integers(0, 10 ** 7).map(lambda k: k / 1000)  # the CSV writes times with 3 decimals


@st.composite
def labelled_sequences(draw):
    objects = KitchenObjects(draw(st.lists(names, min_size=1, max_size=4, unique=True)))
    result = []
    for name in draw(st.lists(names, min_size=1, max_size=4, unique=True)):
        intervals = []
        for _ in range(draw(st.integers(1, 5))):
            start, length = draw(millis), draw(millis)
            event = objects.event_id(draw(st.sampled_from(objects.names)), draw(st.integers(1, 9)))
            intervals.append((event, start, round(start + length, 3)))
        result.append(Sequence(name, draw(names), intervals, {"subject": draw(names)}))
    return objects, result


@quick
@given(labelled_sequences())
def test_labelled_csv_round_trip(tmp_path, data):
    objects, written = data
    path = str(tmp_path / "s.csv")
    write_labelled_csv(path, written, objects, extra_columns=("subject",))
    _, (read,) = load_labelled_sequences(path, objects=objects)
    assert [(s.name, s.action, s.intervals, s.attributes) for s in read] == \
        [(s.name, s.action, s.intervals, s.attributes) for s in written]


# ---------------------------------------------------------------- garbage in, A2SNError out
LOADERS = [load_master_sequences, A2SNGraph.load, load_parameters, load_labelled_sequences]

yaml_values = st.recursive(
    st.none() | st.booleans() | st.integers(-100, 100) | st.floats(allow_nan=True) | st.text(max_size=6)
    | st.sampled_from(["objects", "actions", "steps", "format", "a2sn-graph/1", "nodes", "edges", "alpha"]),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(
        st.sampled_from(["objects", "actions", "steps", "object", "event", "min_s", "max_s", "format", "action",
                         "nodes", "edges", "id", "depth", "state", "source", "target", "trigger", "weight",
                         "factor", "alpha", "beta", "decay", "rate_hz", "matching", "mode"]) | st.text(max_size=4),
        inner, max_size=5),
    max_leaves=20)


def only_a2sn_errors(path):
    for load in LOADERS:
        try:
            load(path)
        except A2SNError as e:
            assert "\n" not in str(e)


@quick
@given(st.binary(max_size=200))
def test_random_bytes_give_a2sn_error_only(tmp_path, data):
    path = tmp_path / "garbage"
    path.write_bytes(data)
    only_a2sn_errors(str(path))


@quick
@given(yaml_values)
def test_random_yaml_documents_give_a2sn_error_only(tmp_path, doc):
    path = tmp_path / "garbage.yaml"
    path.write_text(yaml.safe_dump(doc))
    only_a2sn_errors(str(path))


@quick
@given(st.lists(st.lists(st.sampled_from(["s", "a", "mug", "present", "moving", "0", "1", "-1", "nan", "", "x"]),
                         max_size=8), max_size=5))
def test_random_csv_rows_give_a2sn_error_only(tmp_path, rows):
    path = tmp_path / "garbage.csv"
    path.write_text("sequence,action,object,event,start_s,end_s\n" + "".join(",".join(r) + "\n" for r in rows))
    only_a2sn_errors(str(path))
