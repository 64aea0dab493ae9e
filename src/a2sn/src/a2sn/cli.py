"""The ``a2sn`` command-line tool: build, evaluate, evaluate-streams, plot, oracle, classifiers, bench,
convert-kscgr, demonstrations.

Bad input ends with one line on stderr and exit status 2; an output that cannot be written
with one line and status 1.
"""
import argparse
import glob
import json
import os
import sys
import tempfile

import numpy as np

from . import benchmark, converters_cli, demonstrations, evidence_cli, evidence_protocols, experiments, mixed, \
    oracle, plotting, standard_classifiers
from .batches import BatchRunner
from .decision import PARAMETERS_FILE, decide_trace, load_parameters, save_parameters
from .engine import NearestMatching, Pool, check_rate, matching_to_dict
from .errors import A2SNError
from .event_noise import NoiseSettings
from .experiments import THESIS_TABLE_15_1
from .graph import load_graph_dir
from .objects import KitchenObjects
from .sequences import Sequence, group_by_action, load_labelled_sequences
from .settings import (DEFAULT_DECAY, DEFAULT_RATE_HZ, EVENT_WEIGHT_RULES, FALSE_POSITIVE_COST, THESIS_ALPHA,
                       THESIS_BETA, Settings)
from .simulation import evaluate_streams, generate_stream, run_sequence


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line (no usage dump), status 2."""

    def error(self, message):
        raise SystemExit(_fail("%s: error: %s" % (self.prog, message), 2))


def _fail(line, status):
    print(line, file=sys.stderr)
    return status


def _progress(args):
    if getattr(args, "no_progress", False):
        return None
    from tqdm import tqdm
    return lambda items: tqdm(items, file=sys.stderr, leave=False, mininterval=0.5)


# ---------------------------------------------------------------- shared option groups
def _add_run_options(p):
    g = p.add_argument_group("recognition parameters")
    g.add_argument("--alpha", type=float, default=None,
                   help="relative-value threshold, >= 0 (default %g, the thesis's)" % THESIS_ALPHA)
    g.add_argument("--beta", type=float, default=None,
                   help="minimum-value threshold, > 0 (default %g, the thesis's)" % THESIS_BETA)
    g.add_argument("--train-params", action="store_true",
                   help="learn alpha, beta and the edge weights from the training sequences only")
    g.add_argument("--train-confusion", metavar="FILE",
                   help="perception known at training time: graphs also built from copies of the training "
                        "sequences with this confusion matrix applied (the tests stay as they are)")
    g.add_argument("--train-copies", type=int, default=20,
                   help="perceived copies per training sequence for --train-confusion (default 20)")
    g.add_argument("--event-weights", choices=sorted(EVENT_WEIGHT_RULES), default="specificity",
                   help="base of the learned edge weights: specificity, K P(action|event) (default); likelihood, "
                        "1 + the naive Bayes log-likelihood ratio of the event (counts)")
    g.add_argument("--gamma", type=float, default=None,
                   help="edge weight exponent without --train-params (default 0: the thesis's uniform weights)")
    g.add_argument("--false-positive-cost", type=float, default=FALSE_POSITIVE_COST, metavar="C",
                   help="--train-params: cost of a false positive in the objective, TP - C FP - 0.25 EDT "
                        "(default %g: twice an undetected sequence)" % FALSE_POSITIVE_COST)
    g.add_argument("--decay", type=float, default=None, help="decay factor per tick (default %g)" % DEFAULT_DECAY)
    g.add_argument("--rate", type=float, default=None, help="update rate in Hz (default %g)" % DEFAULT_RATE_HZ)
    _add_matching_options(p)


def _add_matching_options(p):
    g = p.add_argument_group("state matching")
    g.add_argument("--matching", choices=("exact", "nearest"), default=None,
                   help="exact: a node is the identical state, the thesis (default); nearest: the observed "
                        "state activates the nearest known state(s) of each graph")
    g.add_argument("--missing-penalty", type=float, default=None,
                   help="nearest: weight of a node's events not observed against the ones matched (default 0.25)")
    g.add_argument("--count-repeats", action="store_true",
                   help="nearest: a repeated event is a new event (default: repeats tolerated, counts capped at 1)")
    g.add_argument("--matching-confusion", metavar="FILE",
                   help="nearest: an observed object also counts for the objects the perception confuses with it")


def _matching(args, defaults):
    """None (exact) or a NearestMatching from the options, else from decision.yaml's."""
    loaded = defaults.get("matching")
    mode = args.matching or ("nearest" if loaded is not None else "exact")
    if mode == "exact":
        if args.missing_penalty is not None or args.count_repeats or args.matching_confusion:
            raise A2SNError("--missing-penalty, --count-repeats and --matching-confusion need --matching nearest")
        return None
    loaded = loaded or NearestMatching()
    return NearestMatching(args.missing_penalty if args.missing_penalty is not None else loaded.missing_penalty,
                           args.count_repeats or loaded.count_repeats, args.matching_confusion or loaded.confusion)


def _add_noise_options(p):
    g = p.add_argument_group("perception noise on the test sequences only")
    g.add_argument("--drop-events", type=float, default=0.0, metavar="P", help="each event missed with probability P")
    g.add_argument("--spurious-events", type=float, default=0.0, metavar="P",
                   help="per event, an event of another object inserted with probability P")
    g.add_argument("--confusion", metavar="FILE",
                   help="object labels swapped by a confusion matrix (e.g. config/thesis_confusion.yaml)")
    g.add_argument("--noisy-validation", action="store_true",
                   help="thesis protocol with --train-params: the same noise on the generated validation "
                        "sequences (an independent stream), so the parameters suit the noisy perception")


def _add_generation_options(p):
    g = p.add_argument_group("generated sequences")
    g.add_argument("--train", type=int, default=5, help="training sequences per action (default 5)")
    g.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    g.add_argument("--validation", type=int, default=100,
                   help="validation sequences per action for --train-params, generated apart (default 100)")
    g.add_argument("--no-hold-present", dest="hold_present", action="store_false",
                   help="a present event lasts only its own duration instead of until the sequence ends")


def _settings(args, defaults=None):
    defaults = defaults or {}
    train_params = getattr(args, "train_params", False)
    if train_params and (args.alpha is not None or args.beta is not None or getattr(args, "gamma", None) is not None):
        raise A2SNError("--train-params learns alpha, beta and gamma: do not give --alpha/--beta/--gamma with it")

    def pick(value, key, default):
        return value if value is not None else defaults.get(key, default)
    return Settings(alpha=pick(args.alpha, "alpha", THESIS_ALPHA), beta=pick(args.beta, "beta", THESIS_BETA),
                    decay=pick(args.decay, "decay", DEFAULT_DECAY),
                    rate_hz=pick(args.rate, "rate_hz", DEFAULT_RATE_HZ), train_params=train_params,
                    matching=_matching(args, defaults), train_confusion=getattr(args, "train_confusion", None),
                    train_copies=getattr(args, "train_copies", 20),
                    event_weights=getattr(args, "event_weights", "specificity"), gamma=getattr(args, "gamma", None) or 0.0,
                    false_positive_cost=getattr(args, "false_positive_cost", FALSE_POSITIVE_COST))


def _write_json(path, doc):
    if path:
        with open(path, "w") as f:
            json.dump(doc, f, indent=2, default=_json_default)
            f.write("\n")


def _json_default(x):
    if isinstance(x, np.generic):
        return x.item()
    raise TypeError(type(x))


def _makedirs(path):
    os.makedirs(path, exist_ok=True)
    return path


# ---------------------------------------------------------------- build
def replace_graph_dir(out, write):
    """``write(directory)`` apart first, then its files replace the YAML files of ``out``: a failed
    write replaces nothing, and an action no longer built does not stay loaded."""
    out = _makedirs(out)
    new = tempfile.mkdtemp(prefix=".build-", dir=out)
    write(new)
    for old in glob.glob(os.path.join(out, "*.yaml")):
        os.remove(old)
    for name in os.listdir(new):
        os.replace(os.path.join(new, name), os.path.join(out, name))
    os.rmdir(new)
    return out


def cmd_build(args):
    if not (args.master_sequences or args.sequences):
        raise A2SNError("give --master-sequences, --sequences or both")
    if args.sequences and args.models:
        mixed.check_known_objects(args.sequences, args.models, args.labels or demonstrations.package_config("labels.yaml"))
    if evidence_cli.recogniser(args) == "evidence":
        return evidence_cli.build(args, replace_graph_dir)
    settings = _settings(args)
    if args.sequences:
        graphs, params, _ = mixed.mixed_graphs(args.master_sequences, args.sequences, args.train, args.seed, settings,
                                               args.hold_present, _progress(args))
    else:
        run = experiments.master_graphs(args.master_sequences, args.train, args.seed, settings, args.validation,
                                        args.hold_present, _progress(args))
        graphs, params = run.graphs, run.params
    def write(directory):
        for g in graphs:
            g.export(os.path.join(directory, "%s.yaml" % g.action))
        save_parameters(os.path.join(directory, PARAMETERS_FILE), params["alpha"], params["beta"], settings.decay,
                        settings.rate_hz, gamma=params["gamma"], trained=settings.train_params,
                        matching=matching_to_dict(settings.matching), **experiments.training_perception(settings))

    out = replace_graph_dir(args.out, write)
    for g in graphs:
        print("%-16s %4d nodes %4d edges" % (g.action, g.n_nodes, g.n_edges))
    print("alpha %g, beta %g, gamma %g -> %s" % (params["alpha"], params["beta"], params["gamma"], out))
    return 0


# ---------------------------------------------------------------- evaluate
ROWS = (("Undetected Action Sequences", "undetected_rate", "%5.1f %%", 100),
        ("True Positives", "true_positive_rate", "%5.1f %%", 100),
        ("False Positives", "false_positive_rate", "%5.1f %%", 100),
        ("Average EDT", "mean_edt", "%5.1f %%", 100),
        ("Average COD", "mean_cod", "%7.2f", 1),
        ("Accuracy (forced choice) at 25 %", "accuracy_at_25", "%5.1f %%", 100),
        ("Accuracy at 50 %", "accuracy_at_50", "%5.1f %%", 100),
        ("Accuracy at 75 %", "accuracy_at_75", "%5.1f %%", 100),
        ("Accuracy at the end", "accuracy_at_end", "%5.1f %%", 100))


def format_table(columns, rows=ROWS):
    """columns: [(title, metrics dict)] -> text table shaped like thesis Table 15.1."""
    width = 34
    lines = ["%-*s" % (width, "") + "".join("%24s" % title for title, _ in columns)]
    for label, key, fmt, scale in rows:
        cells = []
        for _, metrics in columns:
            value = metrics.get(key)
            cells.append("%24s" % (fmt % (value * scale) if value is not None else "-"))
        lines.append("%-*s" % (width, label) + "".join(cells))
    params = ["alpha %s beta %s" % (_num(m.get("alpha")), _num(m.get("beta"))) if "alpha" in m else ""
              for _, m in columns]
    lines.append("%-*s" % (width, "Parameters") + "".join("%24s" % p for p in params))
    gammas = ["%.3g" % m["gamma"] if m.get("gamma") is not None else "" for _, m in columns]
    lines.append("%-*s" % (width, "Edge weight exponent gamma") + "".join("%24s" % g for g in gammas))
    return "\n".join(lines)


def _num(x):
    return "-" if x is None else "%.3g" % x


def _evaluate_evidence(args):
    rate_hz = args.rate if args.rate is not None else DEFAULT_RATE_HZ
    check_rate(rate_hz)
    if args.master_sequences:
        result = evidence_protocols.master_protocol(args.master_sequences, args.train, args.tests, args.seed, rate_hz,
                                                    args.validation, args.hold_present)
        print("%d tests, %d training sequences per action, seed %d" % (result["n_tests"], args.train, args.seed))
    elif args.train_sequences:
        if not args.test_sequences:
            raise A2SNError("--train-sequences needs --test-sequences")
        result = evidence_protocols.csv_protocol(args.train_sequences, args.test_sequences, rate_hz)
        print("%d test sequences (%s)" % (result["n_tests"], result["protocol"]))
    else:
        if not args.leave_one_group_out:
            raise A2SNError("--sequences needs --leave-one-group-out COLUMN or regex:PATTERN")
        result = evidence_protocols.logo_protocol(args.sequences, args.leave_one_group_out, rate_hz)
        print("%d test sequences (%s)" % (result["n_tests"], result["protocol"]))
    columns = [("A2SN (evidence)", result), ("naive Bayes", result["baseline"]),
               ("early naive Bayes", result["early_baseline"])]
    if args.master_sequences:
        columns.append(("thesis Table 15.1", dict(THESIS_TABLE_15_1, alpha=THESIS_ALPHA, beta=THESIS_BETA, gamma=0.0)))
    print(format_table(columns))
    for fold in result.get("folds") or [result["selection"]]:
        print("%straining: smoothing %g, order weight %g, duration weight %g, burstiness %g, %s kinds, log-odds %g "
              "(early naive Bayes: posterior %.10g), %.1f s CPU"
              % ("%s: " % fold["group"] if "group" in fold else "", fold["smoothing"], fold["order_weight"],
                 fold["duration_weight"], fold["burstiness"], "pooled" if fold["pooled_kinds"] else "own",
                 fold["threshold"], fold["early_threshold"], fold["training_cpu_s"]))
    _write_json(args.json, result)
    return 0


def cmd_evaluate(args):
    if evidence_cli.recogniser(args) == "evidence":
        return _evaluate_evidence(args)
    settings = _settings(args)
    progress = _progress(args)
    noise = NoiseSettings(args.drop_events, args.spurious_events, args.confusion)
    if args.master_sequences:
        result = experiments.master_protocol(args.master_sequences, args.train, args.tests, args.seed, settings,
                                             args.validation, args.hold_present, progress, noise,
                                             args.noisy_validation)
        columns = [("this run" + (" (trained)" if settings.train_params else ""), result)]
        if "thesis_parameters" in result:
            columns.append(("thesis: exact, a5 b10", result["thesis_parameters"]))
        columns.append(("thesis Table 15.1", dict(THESIS_TABLE_15_1, alpha=THESIS_ALPHA, beta=THESIS_BETA, gamma=0.0)))
        print("%d tests, %d training sequences per action, seed %d" % (result["n_tests"], args.train, args.seed))
    else:
        if args.noisy_validation:
            raise A2SNError("--noisy-validation is for the thesis protocol (--master-sequences)")
        if args.train_sequences:
            if not args.test_sequences:
                raise A2SNError("--train-sequences needs --test-sequences")
            result = experiments.csv_protocol(args.train_sequences, args.test_sequences, settings, progress, noise,
                                              args.seed)
        else:
            if not args.leave_one_group_out:
                raise A2SNError("--sequences needs --leave-one-group-out COLUMN or regex:PATTERN")
            result = experiments.logo_protocol(args.sequences, args.leave_one_group_out, settings, progress, noise,
                                               args.seed)
        columns = [("A2SN" + (" (trained)" if settings.train_params else ""), result),
                   ("naive Bayes", result["baseline"]), ("early naive Bayes", result["early_baseline"])]
        print("%d test sequences (%s)" % (result["n_tests"], result["protocol"]))
    print(format_table(columns))
    _write_json(args.json, result)
    return 0


def cmd_evaluate_streams(args):
    settings = _settings(args)
    if args.streams < 1 or not args.period > 0:
        raise A2SNError("--streams must be >= 1 and --period > 0")
    run = experiments.master_graphs(args.master_sequences, args.train, args.seed, settings, args.validation,
                                    args.hold_present, _progress(args))
    actions = [g.action for g in run.graphs]
    # A batch lives at most twice the longest training action: its wave has passed by then.
    max_age = 2 * max(s.duration for seqs in run.train_by_action.values() for s in seqs)
    pool = Pool(run.graphs, settings.decay, matching=settings.matching)
    runner = BatchRunner(pool, settings.dt, run.params["alpha"], run.params["beta"], args.period, max_age,
                         args.min_utility)
    out = dict({k: run.params[k] for k in ("alpha", "beta", "gamma")}, period_s=args.period, max_age_s=max_age,
               min_utility=args.min_utility, seed=args.seed)
    rng, generators = run.stream_rng, run.generators
    for mode, switch in (("consecutive", False), ("switch_mid_action", True)):
        streams = [generate_stream(generators, int(rng.integers(2, 4)), rng, switch, args.hold_present)
                   for _ in range(args.streams)]
        out[mode] = evaluate_streams(runner, streams, actions)
        r = out[mode]
        print("%-18s %4d segments, %5.1f %% recognised, delay after a switch %s s (%s of the segment)"
              % (mode, r["n_segments"], 100 * r["segments_recognised"], _num(r["mean_delay_after_switch_s"]),
                 _num(r["mean_delay_after_switch_fraction"])))
    _write_json(args.json, out)
    return 0


# ---------------------------------------------------------------- plot
def _fixed_sequence(events, event_s):
    """Events in the given order, each starting ``event_s`` after the previous one; present
    events last until the end (as generated sequences do)."""
    end = event_s * len(events)
    return Sequence("events", "", [(e, i * event_s, end if e % 10 == 1 else (i + 1) * event_s)
                                   for i, e in enumerate(events)])


def cmd_plot(args):
    defaults, objects, generators = {}, None, None
    if args.graphs:
        graphs = load_graph_dir(args.graphs)
        objects = KitchenObjects(graphs[0].objects) if graphs[0].objects else None
        if os.path.exists(os.path.join(args.graphs, PARAMETERS_FILE)):
            defaults = load_parameters(os.path.join(args.graphs, PARAMETERS_FILE))
    settings = _settings(args, defaults)
    if not args.graphs:
        run = experiments.master_graphs(args.master_sequences, args.train, args.seed, settings)
        graphs, objects, generators = run.graphs, run.objects, run.generators
    actions = [g.action for g in graphs]
    if args.events:
        try:
            events = [int(e) for e in args.events.replace("-", ",").split(",") if e.strip()]
        except ValueError:
            raise A2SNError("--events: expected event ids like 31-41-91") from None
        sequence = _fixed_sequence(events, args.event_s)
    elif generators is None:
        raise A2SNError("--graphs needs --events (no master sequences to generate a sequence from)")
    performed = args.action or (None if args.events else actions[0])
    shown = args.graph_action or performed or actions[0]
    for name in {performed, shown} - {None}:
        if name not in actions:
            raise A2SNError("unknown action %r (known: %s)" % (name, ", ".join(actions)))
    if not args.events:
        sequence = generators[performed].generate(np.random.default_rng(args.sequence_seed))
    pool = Pool(graphs, settings.decay, matching=settings.matching)
    trace = run_sequence(pool, sequence, settings.dt)
    decisions = decide_trace(trace, settings.alpha, settings.beta)
    decided = np.flatnonzero(decisions >= 0)
    decision = (int(decided[0]), int(decisions[decided[0]])) if len(decided) else None
    out = _makedirs(args.out)
    title = "A2SN action recognition - %s (alpha %g, beta %g)" % (performed or args.events, settings.alpha,
                                                                   settings.beta)
    curves = os.path.join(out, "max_values.png")
    plotting.plot_max_values(trace, settings.dt, actions, curves, title, decision, performed)
    drawing = os.path.join(out, "graph_%s.png" % shown)
    index = actions.index(shown)
    plotting.plot_graph_evolution(graphs[index], _snapshots(pool, sequence, settings.dt, index, args.snapshot_s),
                                  drawing, objects)
    print("%s\n%s" % (curves, drawing))
    if decision:
        print("recognised %s at %.0f s of %.0f s" % (actions[decision[1]], (decision[0] + 1) * settings.dt,
                                                     sequence.duration))
    return 0


def _snapshots(pool, sequence, dt, graph, every_s):
    """Node values of one graph every ``every_s`` seconds of the sequence (Fig 13.4)."""
    pool.reset()
    shots = []
    for k, events in enumerate(sequence.active_per_tick(dt)):
        pool.update_events(events)
        pool.update()
        t = (k + 1) * dt
        if t % every_s < dt - 1e-9 or k == sequence.n_ticks(dt) - 1:
            shots.append((t, pool.values(graph)))
    return shots[:8]


def cmd_oracle(args):
    noise = NoiseSettings(args.drop_events, args.spurious_events, args.confusion)
    try:
        thresholds = [float(t) for t in args.thresholds.split(",")]
    except ValueError:
        raise A2SNError("--thresholds: expected posteriors like 0.6,0.7,0.8") from None
    result = oracle.oracle_protocol(args.master_sequences, noise, args.samples, args.tests, args.seed, thresholds,
                                    _progress(args))
    print("%d tests, %d generated sequences per action; forced choice at the end %.1f %%"
          % (result["n_tests"], args.samples, 100 * result["accuracy_at_end"]))
    print("%10s %8s %8s %11s" % ("posterior", "TP", "FP", "undetected"))
    for r in result["thresholds"]:
        print("%10.2f %6.1f %% %6.1f %% %9.1f %%" % (r["threshold"], 100 * r["true_positive_rate"],
                                                  100 * r["false_positive_rate"], 100 * r["undetected_rate"]))
    _write_json(args.json, result)
    return 0


def cmd_classifiers(args):
    result = standard_classifiers.classifiers_protocol(args.sequences, args.leave_one_group_out, args.rate,
                                                       _progress(args))
    print("%d recordings, leave-one-group-out by %s; forced choice after"
          % (result["n_tests"], args.leave_one_group_out))
    print("%-38s %7s %7s %7s %7s" % ("classifier", "25 %", "50 %", "75 %", "end"))
    for r in result["classifiers"]:
        print("%-38s %5.1f %% %5.1f %% %5.1f %% %5.1f %%" % (r["name"], *(100 * r[k] for k in (
            "accuracy_at_25", "accuracy_at_50", "accuracy_at_75", "accuracy_at_end"))))
    print("wrong at the end for every classifier: %s" % (", ".join(result["missed_at_end_by_all"]) or "none"))
    early = result["early_baseline"]
    print("%s, early decisions: TP %.1f %%, FP %.1f %%, undetected %.1f %%, mean EDT %s"
          % (early["name"], 100 * early["true_positive_rate"], 100 * early["false_positive_rate"],
             100 * early["undetected_rate"], "-" if early["mean_edt"] is None else "%.1f %%" % (100 * early["mean_edt"])))
    _write_json(args.json, result)
    return 0


# ---------------------------------------------------------------- bench
def cmd_bench(args):
    if args.max_graphs < 1 or args.nodes_per_graph < 2 or args.repeats < 1 or args.reference_repeats < 1:
        raise A2SNError("--max-graphs, --repeats, --reference-repeats must be >= 1, --nodes-per-graph >= 2")
    counts = tuple(n for n in benchmark.GRAPH_COUNTS if n < args.max_graphs) + (args.max_graphs,)
    result = benchmark.run(counts, args.nodes_per_graph, args.repeats, args.reference_repeats, args.seed,
                           _progress(args))
    print("%8s %9s %9s %12s %14s %10s %16s" % ("graphs", "nodes", "edges", "engine ms", "networkx ms", "ratio",
                                               "all events ms"))
    for r in result["rows"]:
        print("%8d %9d %9d %12.4f %14.3f %10.0f %16.4f" % (r["n_graphs"], r["n_nodes"], r["n_edges"], r["fast_ms"],
                                                           r["networkx_ms"], r["ratio"], r["fast_all_events_ms"]))
    _write_json(args.json, result)
    if args.png:
        plotting.plot_bench(result, args.png)
    return 0


# ---------------------------------------------------------------- parser
def _subcommand(sub, name, func, help_text):
    """The parser of one subcommand, bound to the function that runs it."""
    p = sub.add_parser(name, help=help_text)
    p.set_defaults(func=func)
    return p


def _add_build_command(sub):
    p = _subcommand(sub, "build", cmd_build, "build one graph YAML per action (+ decision.yaml)")
    p.add_argument("--master-sequences", metavar="FILE", help="actions from master sequences (generated training)")
    p.add_argument("--sequences", nargs="+", metavar="CSV", help="actions from labelled sequences (recordings), all "
                                                                 "used for training; with --master-sequences: both")
    p.add_argument("--models", metavar="DIR", help="with --sequences: refuse objects this kitchen_recognition model "
                                                   "never reports (its labels mapped by --labels)")
    p.add_argument("--labels", metavar="FILE", help="perception label -> object name (default: a2sn's "
                                                    "config/labels.yaml)")
    _add_generation_options(p)
    evidence_cli.add_recogniser_option(p)
    _add_run_options(p)
    p.add_argument("--out", required=True, metavar="DIR")


def _add_evaluate_command(sub):
    p = _subcommand(sub, "evaluate", cmd_evaluate, "recognition figures (thesis protocol or recordings)")
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--master-sequences", metavar="FILE", help="thesis protocol §15.2")
    src.add_argument("--train-sequences", metavar="CSV")
    src.add_argument("--sequences", metavar="CSV", help="one CSV, with --leave-one-group-out")
    p.add_argument("--test-sequences", metavar="CSV")
    p.add_argument("--leave-one-group-out", metavar="COLUMN_OR_RULE",
                   help="a CSV column (e.g. subject) or regex:PATTERN on the sequence name")
    p.add_argument("--tests", type=int, default=1000, help="generated test sequences (default 1000)")
    evidence_cli.add_recogniser_option(p)
    _add_generation_options(p)
    _add_run_options(p)
    _add_noise_options(p)
    p.add_argument("--json", metavar="OUT")


def _add_evaluate_streams_command(sub):
    p = _subcommand(sub, "evaluate-streams", cmd_evaluate_streams, "consecutive actions and changes mid-action (graph batches)")
    p.add_argument("--master-sequences", metavar="FILE", required=True)
    p.add_argument("--streams", type=int, default=200, help="streams per mode (default 200)")
    p.add_argument("--period", type=float, default=10.0, help="seconds between batch starts (default 10)")
    p.add_argument("--min-utility", type=float, default=1e-3,
                   help="retire a batch below this max value per second of age (default 0.001)")
    _add_generation_options(p)
    _add_run_options(p)
    p.add_argument("--json", metavar="OUT")


def _add_plot_command(sub):
    p = _subcommand(sub, "plot", cmd_plot, "PNG: max node values over one sequence, graph activation")
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--graphs", metavar="DIR", help="graph YAMLs (and decision.yaml) from build")
    src.add_argument("--master-sequences", metavar="FILE")
    p.add_argument("--train", type=int, default=5)
    p.add_argument("--seed", type=int, default=0, help="seed of the training sequences")
    p.add_argument("--action", help="action performed in the plotted sequence (default: the first)")
    p.add_argument("--sequence-seed", type=int, default=1, help="seed of the plotted sequence")
    p.add_argument("--events", help="play these events instead, e.g. 31-41-91-61-32-62-42 (Fig 13.4)")
    p.add_argument("--event-s", type=float, default=8.0, help="seconds between --events (default 8)")
    p.add_argument("--graph-action", help="graph to draw (default: the performed action's)")
    p.add_argument("--snapshot-s", type=float, default=8.0, help="seconds between graph snapshots")
    g = p.add_argument_group("recognition parameters")
    g.add_argument("--alpha", type=float)
    g.add_argument("--beta", type=float)
    g.add_argument("--decay", type=float)
    g.add_argument("--rate", type=float)
    _add_matching_options(p)
    p.add_argument("--out", required=True, metavar="DIR")


def _add_oracle_command(sub):
    p = _subcommand(sub, "oracle", cmd_oracle, "upper bound under noise: a Bayes oracle knowing the master sequences")
    p.add_argument("--master-sequences", metavar="FILE", required=True)
    p.add_argument("--samples", type=int, default=100000, help="generated sequences per action (default 100000)")
    p.add_argument("--tests", type=int, default=1000, help="test sequences per action (default 1000)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--thresholds", default="0.5,0.6,0.7,0.8,0.9", help="posteriors to decide at (comma-separated)")
    g = p.add_argument_group("perception noise (as evaluate's)")
    g.add_argument("--drop-events", type=float, default=0.0, metavar="P")
    g.add_argument("--spurious-events", type=float, default=0.0, metavar="P")
    g.add_argument("--confusion", metavar="FILE")
    p.add_argument("--json", metavar="OUT")


def _add_classifiers_command(sub):
    p = _subcommand(sub, "classifiers", cmd_classifiers, "how far recordings' events separate the actions: standard "
                                          "classifiers, leave-one-group-out")
    p.add_argument("--sequences", metavar="CSV", required=True, help="labelled sequences")
    p.add_argument("--leave-one-group-out", metavar="COLUMN_OR_RULE", required=True,
                   help="a CSV column (subject) or regex:PATTERN on the sequence name")
    p.add_argument("--rate", type=float, default=DEFAULT_RATE_HZ, help="ticks per second (default 1)")
    p.add_argument("--json", metavar="OUT")


def _add_bench_command(sub):
    p = _subcommand(sub, "bench", cmd_bench, "update time against graphs and nodes (thesis Fig 15.3)")
    p.add_argument("--json", metavar="OUT")
    p.add_argument("--png", metavar="OUT.png")
    p.add_argument("--max-graphs", type=int, default=1000)
    p.add_argument("--nodes-per-graph", type=int, default=100)
    p.add_argument("--repeats", type=int, default=200, help="timed updates per pool size (engine)")
    p.add_argument("--reference-repeats", type=int, default=5, help="timed updates per pool size (networkx)")
    p.add_argument("--seed", type=int, default=0)


#: One function per subcommand, adding its parser; in the order ``a2sn --help`` lists them.
COMMANDS = (_add_build_command, _add_evaluate_command, _add_evaluate_streams_command, _add_plot_command,
            _add_oracle_command, _add_classifiers_command, _add_bench_command, converters_cli.add_kscgr_command,
            converters_cli.add_breakfast_command, demonstrations.add_command)


def build_parser():
    parser = _Parser(prog="a2sn", description="A2SN action intention recognition (ROS-free tool).")
    parser.add_argument("--no-progress", action="store_true", help="no progress bars on stderr")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for add_command in COMMANDS:
        add_command(sub)
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except A2SNError as e:
        return _fail("a2sn %s: error: %s" % (args.command, e), 2)
    except OSError as e:
        return _fail("a2sn %s: error: %s: %s" % (args.command, e.filename or "", e.strerror or e), 1)
    except KeyboardInterrupt:
        return _fail("a2sn: interrupted", 130)


if __name__ == "__main__":
    sys.exit(main())
