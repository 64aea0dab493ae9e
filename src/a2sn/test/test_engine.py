import threading

import numpy as np
import pytest

from a2sn.engine import Pool
from a2sn.errors import A2SNError
from a2sn.graph import A2SNGraph
from a2sn.reference import NetworkxPool


@pytest.fixture
def diamond():
    """{} -31-> {31} -41-> {31,41} and {} -41-> {41} -31-> {31,41}; ids 0 {}, 1 {31}, 2 {41}, 3 {31,41}."""
    return A2SNGraph.from_sequences([[31, 41], [41, 31]], "diamond")


def test_update_step_computed_by_hand(diamond):
    diamond.graph.edges[1, 3, 41]["weight"] = 2.0
    pool = Pool([diamond], decay=0.9)
    pool.update_events([31])
    pool.update()
    # only 0 -31-> 1 fires: v1 = 0.9 * (0 + 1 * 1 * 1); the start node decays to 0.9.
    assert pool.values(0) == pytest.approx([0.9, 0.9, 0.0, 0.0])
    pool.update_events([31, 41])
    pool.update()
    # messages from the values before the tick: 0->1 0.9, 0->2 0.9, 1->3 0.9*2*0.5, 2->3 0*1*0.5.
    assert pool.values(0) == pytest.approx([0.81, 0.9 * 1.8, 0.81, 0.9 * 0.9])


def test_max_values_are_depth_corrected_and_skip_the_start_node(diamond):
    pool = Pool([diamond], decay=0.5)
    assert pool.max_values()[0, 0] == 0.0  # start node at 1 is not counted
    pool.update_events([31, 41])
    pool.update()
    pool.update()
    v = pool.values(0)
    assert pool.max_values()[0, 0] == pytest.approx(max(v[1], v[2], v[3] / 2))


def test_inactive_events_do_not_propagate(chain_graph):
    pool = Pool([chain_graph], decay=0.9)
    pool.update_events([41])  # the first edge needs 31
    for _ in range(3):
        pool.update()
    assert pool.values(0)[1:] == pytest.approx([0.0, 0.0])
    assert pool.values(0)[0] == pytest.approx(0.9 ** 3)


def test_reset_restores_start_values(chain_graph):
    pool = Pool([chain_graph], decay=0.9)
    pool.update_events([31])
    pool.update()
    pool.reset()
    assert list(pool.values(0)) == [1.0, 0.0, 0.0]
    assert pool.active_events == ()


def test_batches_run_independently(chain_graph):
    pool = Pool([chain_graph], decay=0.9)
    pool.update_events([31])
    pool.update()
    pool.add_batch()
    pool.update()
    assert pool.values(0, batch=1) == pytest.approx([0.9, 0.9, 0.0])
    assert pool.values(0, batch=0) == pytest.approx([0.81, 0.9 * 1.8, 0.0])
    pool.remove_batches([0])
    assert pool.n_batches == 1 and pool.values(0, batch=0) == pytest.approx([0.9, 0.9, 0.0])


def test_bad_decay_is_rejected(chain_graph):
    with pytest.raises(A2SNError, match="decay"):
        Pool([chain_graph], decay=1.0)


def random_graphs(rng, n_graphs):
    graphs = []
    for i in range(n_graphs):
        vocabulary = rng.choice([11, 12, 21, 22, 31, 32, 41, 42, 51, 52], size=6, replace=False)
        seqs = [list(rng.choice(vocabulary, size=rng.integers(2, 7))) for _ in range(rng.integers(1, 5))]
        g = A2SNGraph.from_sequences(seqs, "g%d" % i)
        for _, _, d in g.graph.edges(data=True):
            d["weight"] = float(rng.uniform(0.2, 3.0))
        graphs.append(g)
    return graphs


@pytest.mark.parametrize("seed", range(5))
def test_fast_engine_matches_networkx_reference_on_random_graphs(seed):
    rng = np.random.default_rng(seed)
    graphs = random_graphs(rng, 6)
    fast, plain = Pool(graphs, decay=0.8), NetworkxPool(graphs, decay=0.8)
    for _ in range(12):
        events = list(rng.choice([11, 12, 21, 22, 31, 32, 41, 42, 51, 52], size=rng.integers(0, 5)))
        for pool in (fast, plain):
            pool.update_events(events)
            pool.update()
    for i in range(len(graphs)):
        assert fast.values(i) == pytest.approx(plain.values(i), rel=1e-12, abs=1e-15)
    assert fast.max_values()[:, 0] == pytest.approx(plain.max_values(), rel=1e-12)
    assert fast.max_values().max() > 0  # the comparison saw activation spread


def test_concurrent_updates_are_serialised(chain_graph):
    pool = Pool([chain_graph], decay=0.99)

    def work():
        for _ in range(200):
            pool.update_events([41])
            pool.update()
    threads = [threading.Thread(target=work) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert pool.values(0)[0] == pytest.approx(0.99 ** 600)
