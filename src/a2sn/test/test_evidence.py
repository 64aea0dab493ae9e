"""The evidence recogniser (a2sn.evidence): pooled graphs, order evidence, calibration, the node's runner."""
import time

import numpy as np
import pytest

from a2sn import evidence
from a2sn.confidence import MAX_FALSE_POSITIVES
from a2sn.decision import NONE
from a2sn.evidence import EvidenceModel, EvidenceRunner, build_graphs
from a2sn.evidence_training import fit
from a2sn.sequences import Sequence

DT = 1.0


def chain(name, action, events, gap=2.0, length=1.0):
    """Events one after the other, each ``length`` s, ``gap`` s apart."""
    return Sequence(name, action, [(e, i * gap, i * gap + length) for i, e in enumerate(events)])


def model_of(sequences, smoothing=1.0, order_weight=0.0, threshold=0.9, duration_weight=0.0, burstiness=0.0,
             pooled_kinds=False):
    """``threshold``: the log-odds margin of a decision."""
    return EvidenceModel(build_graphs(sequences, DT), smoothing, order_weight, duration_weight, threshold,
                         burstiness=burstiness, pooled_kinds=pooled_kinds)


def test_an_order_no_training_sequence_had_is_still_recognised():
    train = [chain("a1", "a", [11, 21, 31]), chain("a2", "a", [21, 11, 31]),
             chain("b1", "b", [41, 51, 61]), chain("b2", "b", [51, 41, 61])]
    posteriors, decisions = model_of(train).run(chain("t", "a", [31, 11, 21]), DT)
    assert posteriors[-1].argmax() == 0 and posteriors[-1, 0] > 0.9
    assert decisions[-1] == 0


def test_the_order_separates_actions_with_the_same_events_only_with_order_weight():
    train = [chain("a%d" % i, "a", [11, 21, 31]) for i in range(3)] + \
            [chain("b%d" % i, "b", [31, 21, 11]) for i in range(3)]
    test = chain("t", "a", [11, 21, 31])
    without, _ = model_of(train, order_weight=0.0).run(test, DT)
    with_order, _ = model_of(train, order_weight=0.5).run(test, DT)
    assert without[-1] == pytest.approx([0.5, 0.5])
    assert with_order[-1, 0] > 0.8


def test_repeats_are_evidence_of_the_action_that_repeats():
    train = [chain("a", "a", [12, 12, 12, 12, 22]), chain("b", "b", [12, 22, 22, 22, 22])]
    model = model_of(train)
    once, _ = model.run(chain("t1", "a", [12, 22]), DT)
    often, _ = model.run(chain("t2", "a", [12, 12, 12, 22]), DT)
    assert often[-1, 0] > once[-1, 0] + 0.2


def test_with_pooled_kinds_an_action_seen_without_moving_events_does_not_gain_on_present_ones():
    # "tea" recorded: mug 91, tea 101, sugar 31 present only; "coffee" generated: mug, coffee 41, sugar
    # present, then coffee and sugar moving. Mug and sugar present say nothing of which of the two it is.
    train = [chain("t%d" % i, "tea", [91, 101, 31]) for i in range(3)] + \
            [chain("c%d" % i, "coffee", [91, 41, 31, 42, 32]) for i in range(3)]
    shared = chain("x", "coffee", [91, 31])
    for order_weight, duration_weight in ((0.0, 0.0), (0.5, 0.3)):
        own, _ = model_of(train, order_weight=order_weight, duration_weight=duration_weight).run(shared, DT)
        pooled, _ = model_of(train, order_weight=order_weight, duration_weight=duration_weight,
                             pooled_kinds=True).run(shared, DT)
        assert own[-1, 1] > own[-1, 0] + 0.2  # actions: coffee, tea
        assert pooled[-1] == pytest.approx([0.5, 0.5])
    # the object of an onset is still evidence, whatever its kind
    pooled, _ = model_of(train, pooled_kinds=True).run(chain("y", "coffee", [91, 41, 42]), DT)
    assert pooled[-1, 0] > 0.75


def test_pooled_kinds_are_distributions():
    train = [chain("a", "a", [11, 12, 21]), chain("b", "b", [31, 32, 32, 41])]
    model = model_of(train, order_weight=0.5, duration_weight=0.3, pooled_kinds=True)
    assert model.p_event.sum(axis=1) == pytest.approx(np.ones(2))
    assert model.p_next.sum(axis=2) == pytest.approx(np.ones(model.p_next.shape[:2]))


def test_with_burstiness_a_burst_of_one_event_does_not_outweigh_the_first_onsets():
    # 31 is twice as frequent in b: ten repeats of it in one performance are not ten observations
    train = [chain("a1", "a", [11, 31]), chain("a2", "a", [11, 21]), chain("b1", "b", [41, 31, 31])]
    test = chain("t", "a", [11] + [31] * 10)
    p_a = [model_of(train, burstiness=w).run(test, DT)[0][-1, 0] for w in (0.0, 0.1, 0.3, 1.0)]
    assert p_a[0] < 0.05 and all(np.diff(p_a) > 0.1) and p_a[-1] > 0.5
    # first onsets weigh as much as without burstiness
    first = [model_of(train, burstiness=w).run(chain("t", "a", [11, 31]), DT)[0][-1] for w in (0.0, 1.0)]
    assert first[0] == pytest.approx(first[1])


@pytest.mark.parametrize("order_weight", [0.0, 0.5])
def test_the_bursty_evidence_of_each_onset_is_a_probability_over_the_next_events(order_weight):
    train = [chain("a", "a", [11, 21, 11]), chain("b", "b", [21, 31, 31, 41])]
    model = model_of(train, order_weight=order_weight, burstiness=0.1)
    seen = {11: 2, 21: 1, 31: 0, 41: 0}  # a sequence 11, 21, 11 so far; unseen events: none of them
    events = list(seen) + [999]
    gains = model.gains([11] * len(events), events, [seen.get(e, 0) for e in events], [3] * len(events))
    assert np.exp(gains).sum(axis=0) == pytest.approx(np.ones(2))


def test_the_time_an_event_is_active_is_evidence_with_a_duration_weight():
    train = [Sequence("a", "a", [(11, 0, 20), (21, 20, 22)]), Sequence("b", "b", [(11, 0, 2), (21, 2, 22)])]
    test = Sequence("t", "a", [(11, 0, 15), (21, 15, 16)])
    untimed, _ = model_of(train).run(test, DT)
    timed, _ = model_of(train, duration_weight=0.3).run(test, DT)
    assert untimed[-1] == pytest.approx([0.5, 0.5]) and timed[-1, 0] > 0.9


def test_nothing_is_decided_before_the_first_onset():
    model = model_of([chain("a", "a", [11]), chain("b", "b", [21])], threshold=0.5)
    posteriors, decisions = model.run(Sequence("t", "a", [(11, 5.0, 6.0)]), DT)
    assert (decisions[:5] == NONE).all() and decisions[5] == 0
    assert posteriors[0] == pytest.approx([0.5, 0.5])


def order_only_data(rng, n_per_action):
    """Two actions with the same events, told apart by their order alone (with some swaps)."""
    seqs = []
    for i in range(n_per_action):
        for action, order in (("a", [11, 21, 31, 41]), ("b", [41, 31, 21, 11])):
            events = list(order)
            j = int(rng.integers(3))
            events[j], events[j + 1] = events[j + 1], events[j]
            seqs.append(chain("%s%d" % (action, i), action, events))
    return seqs


def test_fit_learns_to_use_the_order_when_only_the_order_tells_the_actions_apart(rng):
    model, selection = fit(order_only_data(rng, 10), DT)
    assert model.order_weight > 0
    assert selection["chosen"]["accuracy_at_end"] > 0.9


def bursty_data(rng, n_per_action):
    """Each performance: its action's events once each, and a burst (4-9 repeats) of an event
    both actions handle, a little more often the one of its own action."""
    seqs = []
    for i in range(n_per_action):
        for action, own, burst in (("a", [11, 21, 31], [71, 71, 81]), ("b", [31, 41, 51], [81, 81, 71])):
            events = [int(e) for e in rng.permutation(own)]
            at = int(rng.integers(1, 3))
            events[at:at] = [int(rng.choice(burst))] * int(rng.integers(4, 10))
            seqs.append(chain("%s%d" % (action, i), action, events))
    return seqs


def test_fit_discounts_repeats_when_performances_are_bursty(rng):
    model, selection = fit(bursty_data(rng, 12), DT)
    chosen = selection["chosen"]
    multinomial = next(c for c in selection["candidates"] if c["burstiness"] == 0 and all(
        c[k] == chosen[k] for k in ("smoothing", "order_weight", "duration_weight")))
    assert model.burstiness > 0 and chosen["objective"] > multinomial["objective"]


def test_fit_keeps_the_validation_false_positives_within_the_bound(rng):
    # half of the sequences of each action look like the other action: decisions must wait
    seqs = order_only_data(rng, 10) + [chain("x%d" % i, "a", [41, 31, 21, 11]) for i in range(3)]
    _, selection = fit(seqs, DT)
    assert selection["chosen"]["false_positive_rate"] <= MAX_FALSE_POSITIVES
    assert all(c["threshold"] > 0 for c in selection["candidates"])


def test_fit_on_held_out_groups_never_validates_on_a_training_group(rng):
    seqs = order_only_data(rng, 6)
    for i, s in enumerate(seqs):
        s.attributes["person"] = "p%d" % (i % 3)
    _, selection = fit(seqs, DT, group=lambda s: s.attributes["person"])
    assert selection["n_folds"] == 3 and selection["n_validation"] == len(seqs)


@pytest.mark.parametrize("burstiness", [0.0, 0.3])
def test_the_node_runner_decides_as_the_offline_run_does(burstiness):
    train = [chain("a1", "a", [11, 21, 31]), chain("a2", "a", [21, 11, 31]), chain("b", "b", [41, 21, 51])]
    model = model_of(train, order_weight=0.5, threshold=0.8, duration_weight=0.03, burstiness=burstiness)
    test = chain("t", "a", [21, 41, 11, 31, 21, 21, 41])
    posteriors, decisions = model.run(test, DT)
    runner = EvidenceRunner(model, DT, period_s=float("inf"), max_age_s=1e9)
    online = [(runner.tick(active), runner.values[0].copy()) for active in test.active_per_tick(DT)]
    assert [d for d, _ in online] == list(decisions)
    assert np.allclose([v for _, v in online], posteriors)


def test_a_younger_batch_recognises_the_next_action():
    train = [chain("a", "a", [11, 21]), chain("b", "b", [31, 41])]
    runner = EvidenceRunner(model_of(train, threshold=0.75), DT, period_s=10.0, max_age_s=30.0)
    stream = [[11], [], [21], []] + [[]] * 8 + [[31], [], [41], [], [31], [], [41]] + [[]] * 20
    decided = [runner.tick(events) for events in stream]
    assert decided[3] == 0 and decided[18] == 1
    assert len(runner.starts) <= 4  # batches older than max_age_s are retired


def test_training_300_recordings_of_50_events_takes_at_most_60_s(rng):
    actions = ["action%d" % i for i in range(10)]
    typical = {a: rng.choice(np.arange(1, 41), size=15, replace=False) * 10 + 1 for a in actions}
    seqs = []
    for i in range(300):
        a = actions[i % 10]
        events = np.where(rng.random(50) < 0.7, rng.choice(typical[a], 50), rng.integers(1, 41, 50) * 10 + 2)
        seqs.append(chain("r%d" % i, a, [int(e) for e in events], gap=3.0, length=2.0))
    started = time.process_time()
    _, selection = fit(seqs, DT)
    assert time.process_time() - started <= 60.0
    assert selection["training_cpu_s"] <= 60.0


def test_softmax_of_log_likelihoods_is_the_posterior():
    assert evidence.softmax(np.log([[1.0, 3.0]]))[0] == pytest.approx([0.25, 0.75])
