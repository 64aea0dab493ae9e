"""A2SN graph: building from event sequences, merging, ending, YAML export/load (thesis §12.2, §13.2.1-2).

Nodes are states (multisets of events), edges are the event (``trigger``) that turns the
source state into the destination state. Node attributes: ``state``, ``depth``, ``end``;
edge attributes: ``trigger``, ``weight``, ``factor``. The networkx graph is a MultiDiGraph
keyed by trigger (``g.edges[u, v, trigger]``): a node can enter the end node by several
events (see ``end``). A graph is built (``add_node_by_*``, ``+=``), then ``end()``-ed,
after which it is read-only and can be run by engine.Pool.
"""
import glob
import os

import networkx as nx
import yaml

from .errors import A2SNError
from .state import MORE_THAN_ONE, State
from .yaml_files import is_number, load_yaml, reject_unknown_keys

FORMAT = "a2sn-graph/1"
GRAPH_KEYS = ("format", "action", "objects", "nodes", "edges")
NODE_KEYS = ("id", "depth", "state", "end")
EDGE_KEYS = ("source", "target", "trigger", "weight", "factor")


class A2SNGraph:
    """One action's A2SN: a networkx MultiDiGraph with one start node and, once ended, one end node."""

    START = 0

    def __init__(self, action="", objects=None):
        self.action = action
        self.objects = list(objects) if objects is not None else None
        self.graph = nx.MultiDiGraph()
        self.graph.add_node(self.START, state=State(), depth=0, end=False)
        self._node_of = {State(): self.START}
        self.latest_state = State()
        self.end_node = None

    # ------------------------------------------------------------------ building
    @classmethod
    def from_sequences(cls, sequences, action="", objects=None):
        """Merge one graph per sequence and end it (thesis §12.2).

        ``sequences``: Sequence objects (their onset order is used) or lists of event ids.
        """
        result = cls(action, objects)
        for seq in sequences:
            single = cls(action, objects)
            for event in seq.onsets() if hasattr(seq, "onsets") else seq:
                single.add_node_by_event(event)
            result += single
        return result.end()

    @property
    def ended(self):
        return self.end_node is not None

    def _check_building(self):
        if self.ended:
            raise A2SNError("graph %s is ended: it cannot be changed" % self.action)

    def add_node_by_state(self, new_state, parent_state=None, event=None):
        """Add the node of ``new_state`` (merged with an existing node of the same state).

        Raises A2SNError if the parent is not in the graph, if both states are equal, if they
        differ by more than one event, if the new state lacks an event of the parent, or if
        ``event`` is given and is not the event between them. Returns the node id.
        """
        self._check_building()
        parent_state = self.latest_state if parent_state is None else parent_state
        if parent_state not in self._node_of:
            raise A2SNError("parent state %s is not in the graph" % parent_state.events)
        diff = new_state - parent_state
        if diff is None:
            raise A2SNError("new state equals its parent %s" % parent_state.events)
        if diff == MORE_THAN_ONE:
            raise A2SNError("states %s and %s differ by more than one event"
                            % (parent_state.events, new_state.events))
        if not parent_state <= new_state:
            raise A2SNError("new state %s lacks event %d of its parent" % (new_state.events, diff))
        if event is not None and event != diff:
            raise A2SNError("event %d does not lead from %s to %s"
                            % (event, parent_state.events, new_state.events))
        node = self._node_of.get(new_state)
        if node is None:
            node = self.graph.number_of_nodes()
            self.graph.add_node(node, state=new_state, depth=len(new_state), end=False)
            self._node_of[new_state] = node
        parent = self._node_of[parent_state]
        if not self.graph.has_edge(parent, node, diff):
            self.graph.add_edge(parent, node, diff, trigger=diff, weight=1.0, factor=1.0)
        self.latest_state = new_state
        return node

    def add_node_by_event(self, event, parent_state=None):
        """Add the state reached from ``parent_state`` (default: the latest state) by ``event``."""
        parent_state = self.latest_state if parent_state is None else parent_state
        return self.add_node_by_state(parent_state + event, parent_state, event)

    def __iadd__(self, other):
        """Merge the (not yet ended) graph ``other`` into this one: nodes of equal state become one."""
        self._check_building()
        other._check_building()
        order = sorted(other.graph.nodes, key=lambda n: other.graph.nodes[n]["depth"])
        for node in order:
            for parent in other.graph.predecessors(node):
                self.add_node_by_state(other.graph.nodes[node]["state"], other.graph.nodes[parent]["state"])
        self.latest_state = State()
        return self

    def end(self):
        """Finish building: one end node, nodes relabelled by depth, edge factors set.

        When the sequences end in different states their final nodes are merged into one end
        node (thesis §12.2: "merging the beginning and final state of each sequence"); its
        state is the union of theirs and its depth the longest path from the start. A node
        that led to several final nodes enters the end node by each of their events.
        """
        self._check_building()
        g = self.graph
        if g.number_of_nodes() == 1:
            raise A2SNError("graph %s has no events" % self.action)
        sinks = [n for n in g.nodes if g.out_degree(n) == 0]
        if len(sinks) > 1:
            union = State()
            for n in sinks:
                union = _union(union, g.nodes[n]["state"])
            end = max(g.nodes) + 1
            g.add_node(end, state=union, depth=0, end=True)
            for n in sinks:
                for parent, _, trigger, data in list(g.in_edges(n, keys=True, data=True)):
                    g.add_edge(parent, end, trigger, **data)
                g.remove_node(n)
        else:
            end = sinks[0]
            g.nodes[end]["end"] = True
        depth = longest_depths(g, self.START)
        order = sorted(g.nodes, key=lambda n: (depth[n], g.nodes[n]["end"], g.nodes[n]["state"].events))
        mapping = {old: new for new, old in enumerate(order)}
        self.graph = nx.relabel_nodes(g, mapping)
        for old, new in mapping.items():
            self.graph.nodes[new]["depth"] = depth[old]
        self._node_of = {data["state"]: n for n, data in self.graph.nodes(data=True)}
        self.end_node = mapping[end]
        set_edge_factors(self.graph)
        self.latest_state = State()
        return self

    # ------------------------------------------------------------------ access
    @property
    def n_nodes(self):
        return self.graph.number_of_nodes()

    @property
    def n_edges(self):
        return self.graph.number_of_edges()

    def node_of(self, state):
        return self._node_of.get(state)

    def copy(self):
        return A2SNGraph.from_dict(self.to_dict())

    # ------------------------------------------------------------------ YAML
    def to_dict(self):
        if not self.ended:
            raise A2SNError("graph %s must be ended before export" % self.action)
        g = self.graph
        doc = {"format": FORMAT, "action": self.action}
        if self.objects is not None:
            doc["objects"] = list(self.objects)
        doc["nodes"] = [dict(id=n, depth=g.nodes[n]["depth"], state=g.nodes[n]["state"].events,
                             **({"end": True} if g.nodes[n]["end"] else {})) for n in sorted(g.nodes)]
        edges = sorted(g.edges(keys=True, data=True), key=lambda edge: edge[:3])
        doc["edges"] = [dict(source=u, target=v, trigger=d["trigger"], weight=float(d["weight"]),
                             factor=float(d["factor"])) for u, v, _, d in edges]
        return doc

    def export(self, path):
        with open(path, "w") as f:
            yaml.safe_dump(self.to_dict(), f, default_flow_style=None, sort_keys=False)

    @classmethod
    def load(cls, path):
        doc = load_yaml(path)
        try:
            return cls.from_dict(doc)
        except A2SNError as e:
            raise A2SNError("%s: %s" % (path, e)) from None

    @classmethod
    def from_dict(cls, doc):
        """Validate and rebuild an exported graph; A2SNError names the first problem found."""
        if not isinstance(doc, dict) or doc.get("format") != FORMAT:
            raise A2SNError("not an A2SN graph (expected format: %s)" % FORMAT)
        reject_unknown_keys(doc, GRAPH_KEYS, "graph")
        for key in ("action", "nodes", "edges"):
            if key not in doc:
                raise A2SNError("missing key %r" % key)
        if not isinstance(doc["action"], str) or not doc["action"]:
            raise A2SNError("'action' must be a non-empty name")
        objects = doc.get("objects")
        if objects is not None and not (isinstance(objects, list) and all(isinstance(o, str) for o in objects)):
            raise A2SNError("'objects' must be a list of names")
        self = cls(doc["action"], objects)
        g = nx.MultiDiGraph()
        if not isinstance(doc["nodes"], list) or not isinstance(doc["edges"], list):
            raise A2SNError("'nodes' and 'edges' must be lists")
        for item in doc["nodes"]:
            if not isinstance(item, dict) or not {"id", "depth", "state"} <= set(item):
                raise A2SNError("each node needs id, depth and state")
            node, depth, events = item["id"], item["depth"], item["state"]
            if not _is_int(node) or not _is_int(depth) or depth < 0:
                raise A2SNError("node %r: id and depth must be integers >= 0" % (node,))
            reject_unknown_keys(item, NODE_KEYS, "node %d" % node)
            if not isinstance(events, list) or not all(_is_event(e) for e in events):
                raise A2SNError("node %d: state must be a list of event ids" % node)
            if not isinstance(item.get("end", False), bool):
                raise A2SNError("node %d: end must be true or false" % node)
            if node in g:
                raise A2SNError("duplicate node id %d" % node)
            g.add_node(node, state=State(events), depth=depth, end=item.get("end", False))
        for item in doc["edges"]:
            if not isinstance(item, dict) or not set(EDGE_KEYS) <= set(item):
                raise A2SNError("each edge needs source, target, trigger, weight and factor")
            u, v = item["source"], item["target"]
            if not (_is_int(u) and _is_int(v) and u in g and v in g):
                raise A2SNError("edge %r->%r: unknown node" % (u, v))
            where = "edge %d->%d" % (u, v)
            reject_unknown_keys(item, EDGE_KEYS, where)
            if not _is_event(item["trigger"]):
                raise A2SNError("%s: trigger must be an event id" % where)
            if g.has_edge(u, v, item["trigger"]):
                raise A2SNError("%s: given twice with trigger %d" % (where, item["trigger"]))
            weight, factor = item["weight"], item["factor"]
            if not (is_number(weight) and weight >= 0 and is_number(factor) and 0 < factor <= 1):
                raise A2SNError("%s: need weight >= 0 and 0 < factor <= 1" % where)
            g.add_edge(u, v, item["trigger"], trigger=item["trigger"], weight=float(weight), factor=float(factor))
        _validate_structure(g)
        self.graph = g
        self._node_of = {data["state"]: n for n, data in g.nodes(data=True)}
        self.end_node = next(n for n in g.nodes if g.nodes[n]["end"])
        return self


def load_graph_dir(path):
    """All ``*.yaml`` graphs of a directory, sorted by action name; they must share one object list."""
    if not os.path.isdir(path):
        raise A2SNError("%s: not a directory" % path)
    files = sorted(glob.glob(os.path.join(path, "*.yaml")))
    graphs = [A2SNGraph.load(f) for f in files if os.path.basename(f) != "decision.yaml"]
    if not graphs:
        raise A2SNError("%s: no graph YAML files" % path)
    check_pool_graphs(graphs)
    return sorted(graphs, key=lambda g: g.action)


def check_pool_graphs(graphs):
    """Graphs competing in one pool need distinct actions and the same object list."""
    actions = [g.action for g in graphs]
    if len(set(actions)) != len(actions):
        raise A2SNError("several graphs for one action: %s" % ", ".join(sorted(actions)))
    object_lists = {tuple(g.objects) for g in graphs if g.objects is not None}
    if len(object_lists) > 1:
        raise A2SNError("graphs use different object lists: %s" % ", ".join(actions))


def longest_depths(g, start):
    depth = {start: 0}
    for n in nx.topological_sort(g):
        for m in g.successors(n):
            depth[m] = max(depth.get(m, 0), depth.get(n, 0) + 1)
    return depth


def set_edge_factors(g):
    """factor = 1 / (number of edges entering the destination), thesis §13.2.1."""
    for v in g.nodes:
        n_in = g.in_degree(v)
        for _, _, data in g.in_edges(v, data=True):
            data["factor"] = 1.0 / n_in


def _validate_structure(g):
    starts = [n for n in g.nodes if g.in_degree(n) == 0]
    if starts != [A2SNGraph.START] or len(g.nodes[A2SNGraph.START]["state"]) != 0:
        raise A2SNError("node 0 must be the only node without parents and have an empty state")
    ends = [n for n in g.nodes if g.nodes[n]["end"]]
    if len(ends) != 1 or g.out_degree(ends[0]) != 0:
        raise A2SNError("exactly one node must be the end node, and it must have no children")
    if not nx.is_directed_acyclic_graph(g):
        raise A2SNError("the graph has a cycle")
    depth = longest_depths(g, A2SNGraph.START)
    for n in g.nodes:
        if g.nodes[n]["depth"] != depth[n]:
            raise A2SNError("node %d: depth %d, expected %d" % (n, g.nodes[n]["depth"], depth[n]))
    for u, v, d in g.edges(data=True):
        if abs(d["factor"] * g.in_degree(v) - 1) > 1e-9:
            raise A2SNError("edge %d->%d: factor %g, expected 1/%d (edges entering node %d)"
                            % (u, v, d["factor"], g.in_degree(v), v))
        if g.nodes[v]["end"]:
            continue
        su, sv = g.nodes[u]["state"], g.nodes[v]["state"]
        if not su <= sv or sv - su != d["trigger"]:
            raise A2SNError("edge %d->%d: trigger %d is not the event between its states" % (u, v, d["trigger"]))


def _union(a, b):
    events = []
    for e in set(a.events) | set(b.events):
        events += [e] * max(a.count(e), b.count(e))
    return State(events)


def _is_int(x):
    return isinstance(x, int) and not isinstance(x, bool)


def _is_event(x):
    return _is_int(x) and x > 10 and x % 10 != 0
