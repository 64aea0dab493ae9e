import networkx as nx
import pytest
import yaml

from a2sn.errors import A2SNError
from a2sn.engine import Pool
from a2sn.graph import A2SNGraph, load_graph_dir
from a2sn.state import State

COFFEE = [[91, 41, 61, 31, 42, 62, 32], [41, 91, 31, 61, 62, 42, 32], [31, 61, 91, 41, 42, 32, 62]]


def prefixes(seqs):
    return {State(s[:k]) for s in seqs for k in range(len(s) + 1)}


def test_one_sequence_is_a_chain():
    g = A2SNGraph.from_sequences(COFFEE[:1], "coffee")
    assert g.n_nodes == 8 and g.n_edges == 7
    assert [g.graph.nodes[n]["depth"] for n in range(8)] == list(range(8))


def test_merging_sequences_shares_equal_states_like_fig_12_1():
    g = A2SNGraph.from_sequences(COFFEE, "coffee")
    assert g.n_nodes == len(prefixes(COFFEE))  # one node per distinct state
    full_step_1 = g.node_of(State([91, 41, 61, 31]))
    assert g.graph.in_degree(full_step_1) == 3  # three orders of step 1 meet there
    starts = [n for n in g.graph if g.graph.in_degree(n) == 0]
    ends = [n for n in g.graph if g.graph.out_degree(n) == 0]
    assert starts == [0] and ends == [g.end_node] and g.graph.nodes[g.end_node]["end"]


def test_more_sequences_never_duplicate_a_state():
    g1 = A2SNGraph.from_sequences(COFFEE[:2], "c")
    g2 = A2SNGraph.from_sequences(COFFEE, "c")
    states = [d["state"] for _, d in g2.graph.nodes(data=True)]
    assert len(states) == len(set(states)) and g2.n_nodes > g1.n_nodes


def test_edge_factor_is_one_over_edges_entering_destination():
    g = A2SNGraph.from_sequences(COFFEE, "coffee")
    for u, v, d in g.graph.edges(data=True):
        assert d["factor"] == pytest.approx(1.0 / g.graph.in_degree(v))
    assert {d["factor"] for _, _, d in g.graph.edges(data=True)} >= {1.0, 1.0 / 3}


def test_nodes_are_relabelled_by_depth_with_start_first_and_end_last():
    g = A2SNGraph.from_sequences(COFFEE, "coffee")
    depths = [g.graph.nodes[n]["depth"] for n in sorted(g.graph)]
    assert depths == sorted(depths)
    assert g.end_node == g.n_nodes - 1 and depths[0] == 0


def test_edge_triggers_are_the_event_between_states():
    g = A2SNGraph.from_sequences(COFFEE, "coffee")
    for u, v, d in g.graph.edges(data=True):
        assert g.graph.nodes[v]["state"] - g.graph.nodes[u]["state"] == d["trigger"]


def test_different_final_states_are_merged_into_one_end_node():
    g = A2SNGraph.from_sequences([[11, 12], [11, 21, 22]], "x")
    end = g.end_node
    assert [n for n in g.graph if g.graph.out_degree(n) == 0] == [end]
    assert g.graph.in_degree(end) == 2
    assert g.graph.nodes[end]["depth"] == 3
    assert g.graph.nodes[end]["state"] == State([11, 12, 21, 22])


def test_a_node_enters_the_end_node_by_each_final_event_it_led_to():
    # Both sequences end one event after the state {11}: by 12 or by 21.
    g = A2SNGraph.from_sequences([[11, 12], [11, 21]], "x")
    entering = sorted((u, key) for u, _, key in g.graph.in_edges(g.end_node, keys=True))
    assert entering == [(g.node_of(State([11])), 12), (g.node_of(State([11])), 21)]
    assert all(d["factor"] == 0.5 for _, _, d in g.graph.in_edges(g.end_node, data=True))
    h = A2SNGraph.from_dict(g.to_dict())
    assert nx.utils.graphs_equal(g.graph, h.graph)
    pool = Pool([g], decay=0.5)
    pool.update_events([11])
    pool.update()
    pool.update_events([11, 21])  # the second final event alone reaches the end node
    pool.update()
    assert pool.values(0)[g.end_node] > 0


@pytest.mark.parametrize("new, parent, event, message", [
    (State([31]), State([31]), None, "equals its parent"),
    (State([31, 41, 61]), State([31]), None, "more than one event"),
    (State([41]), State([31]), None, "more than one event"),
    (State([31]), State([31, 41]), None, "lacks event 41"),
    (State([31, 41]), State([31]), 61, "does not lead"),
    (State([31, 41]), State([61]), None, "not in the graph"),
])
def test_add_node_by_state_error_cases(new, parent, event, message):
    g = A2SNGraph("x")
    g.add_node_by_event(31)
    g.add_node_by_event(41)
    with pytest.raises(A2SNError, match=message):
        g.add_node_by_state(new, parent, event)


def test_add_node_by_state_merges_an_existing_state():
    g = A2SNGraph("x")
    a = g.add_node_by_state(State([31]), State())
    g.add_node_by_state(State([31, 41]), State([31]))
    g.add_node_by_state(State([41]), State())
    b = g.add_node_by_state(State([31, 41]), State([41]))
    assert g.node_of(State([31, 41])) == b and a != b and g.n_nodes == 4


def test_ended_graph_is_read_only(chain_graph):
    with pytest.raises(A2SNError, match="ended"):
        chain_graph.add_node_by_event(61)


def test_graph_without_events_cannot_end():
    with pytest.raises(A2SNError, match="no events"):
        A2SNGraph("x").end()


# ------------------------------------------------------------------ YAML
def test_yaml_round_trip_keeps_structure_and_attributes(tmp_path):
    g = A2SNGraph.from_sequences(COFFEE, "coffee", ["a", "b", "c"])
    g.graph.edges[0, 1, 31]["weight"] = 2.5
    path = str(tmp_path / "coffee.yaml")
    g.export(path)
    h = A2SNGraph.load(path)
    assert h.action == "coffee" and h.objects == ["a", "b", "c"] and h.end_node == g.end_node
    assert nx.utils.graphs_equal(g.graph, h.graph)
    assert h.graph.edges[0, 1, 31]["weight"] == 2.5


def broken(tmp_path, change):
    doc = A2SNGraph.from_sequences(COFFEE[:1], "coffee").to_dict()
    change(doc)
    path = tmp_path / "g.yaml"
    path.write_text(yaml.safe_dump(doc))
    return str(path)


@pytest.mark.parametrize("change, message", [
    (lambda d: d.pop("edges"), "missing key 'edges'"),
    (lambda d: d.update(format="other"), "not an A2SN graph"),
    (lambda d: d["edges"][0].update(target=99), "unknown node"),
    (lambda d: d["edges"][0].update(trigger=30), "trigger must be an event id"),
    (lambda d: d["edges"][0].update(trigger=42), "not the event between its states"),
    (lambda d: d["edges"][0].update(factor=0), "0 < factor <= 1"),
    (lambda d: d["edges"][0].update(weight=-1), "weight >= 0"),
    (lambda d: d["nodes"][3].update(depth=7), "node 3: depth 7, expected 3"),
    (lambda d: d["nodes"][-1].pop("end"), "exactly one node must be the end node"),
    (lambda d: d["edges"].append({"source": 3, "target": 1, "trigger": 91, "weight": 1, "factor": 1}), "cycle"),
])
def test_malformed_graph_yaml_is_rejected_with_the_reason(tmp_path, change, message):
    path = broken(tmp_path, change)
    with pytest.raises(A2SNError, match=message) as err:
        A2SNGraph.load(path)
    assert str(err.value).startswith(path)


def test_graph_yaml_that_is_not_yaml(tmp_path):
    path = tmp_path / "g.yaml"
    path.write_text("nodes: [\n")
    with pytest.raises(A2SNError, match="invalid YAML"):
        A2SNGraph.load(str(path))


def test_graph_dir_rejects_two_graphs_of_one_action(tmp_path):
    g = A2SNGraph.from_sequences(COFFEE[:1], "coffee")
    g.export(str(tmp_path / "a.yaml"))
    g.export(str(tmp_path / "b.yaml"))
    with pytest.raises(A2SNError, match="several graphs for one action"):
        load_graph_dir(str(tmp_path))


def test_empty_graph_dir_is_an_error(tmp_path):
    with pytest.raises(A2SNError, match="no graph YAML"):
        load_graph_dir(str(tmp_path))
