"""Plain per-node networkx implementation of the update rule, the reference for engine.Pool.

It follows the thesis's A2SN_RUN.update literally (edges marked triggered, messages queued,
then a loop over every node). Used by ``a2sn bench`` and the engine's correctness test.
"""
import networkx as nx
import numpy as np

from .engine import check_decay


class NetworkxPool:
    """Same run interface as engine.Pool for one batch, one networkx graph per action."""

    def __init__(self, graphs, decay=0.9):
        self.decay = check_decay(decay)
        self.actions = [g.action for g in graphs]
        self.graphs = [nx.MultiDiGraph(g.graph) for g in graphs]
        self._active = set()
        self.reset()

    def update_events(self, events):
        self._active = set(events)

    def reset(self):
        for g in self.graphs:
            for n, data in g.nodes(data=True):
                data["value"] = 1.0 if g.in_degree(n) == 0 else 0.0

    def update(self):
        for g in self.graphs:
            queue = {}
            for u, v, d in g.edges(data=True):
                if d["trigger"] in self._active:
                    queue[v] = queue.get(v, 0.0) + g.nodes[u]["value"] * d["weight"] * d["factor"]
            for n, data in g.nodes(data=True):
                data["value"] = (data["value"] + queue.get(n, 0.0)) * self.decay

    def values(self, graph):
        g = self.graphs[graph]
        return np.array([g.nodes[n]["value"] for n in sorted(g.nodes)])

    def max_values(self):
        return np.array([max((d["value"] / d["depth"] for _, d in g.nodes(data=True) if d["depth"] > 0),
                             default=0.0) for g in self.graphs])
