"""The ``a2sn`` tool's side of the evidence recogniser: which recogniser a command runs, and
``a2sn build`` of an evidence graph directory (cli.py holds the rest of the tool)."""
from . import evidence_files, evidence_protocols, evidence_training, mixed
from .engine import check_rate
from .errors import A2SNError
from .settings import DEFAULT_RATE_HZ, FALSE_POSITIVE_COST

#: Options of the thesis's state formalism (and of the test noise it is measured under), with their
#: defaults: giving one selects ``--recogniser states``.
STATE_OPTIONS = {"alpha": None, "beta": None, "train_params": False, "train_confusion": None, "train_copies": 20,
                 "event_weights": "specificity", "gamma": None, "false_positive_cost": FALSE_POSITIVE_COST,
                 "decay": None, "matching": None, "missing_penalty": None, "count_repeats": False,
                 "matching_confusion": None, "drop_events": 0.0, "spurious_events": 0.0, "confusion": None,
                 "noisy_validation": False}


def recogniser(args):
    """``--recogniser``, else states when an option of the state formalism is given, else evidence."""
    given = ["--" + k.replace("_", "-") for k, default in STATE_OPTIONS.items()
             if hasattr(args, k) and getattr(args, k) != default]
    if args.recogniser == "evidence" and given:
        raise A2SNError("%s belong(s) to --recogniser states" % ", ".join(given))
    return args.recogniser or ("states" if given else "evidence")


def add_recogniser_option(p):
    p.add_argument("--recogniser", choices=("evidence", "states"), default=None,
                   help="evidence: graphs pooling every training sequence, all choices made on the training data "
                        "(default); states: the thesis's state graphs (default when one of their options is given)")


def build(args, replace_graph_dir):
    """``a2sn build`` with the evidence recogniser; ``replace_graph_dir(out, write)`` writes the directory."""
    rate_hz = check_rate(args.rate if args.rate is not None else DEFAULT_RATE_HZ)
    dt = 1.0 / rate_hz
    if args.sequences:  # recorded actions, with the generated ones of --master-sequences: chosen by inner folds
        objects, by_action = mixed.training_sequences(args.master_sequences, args.sequences, args.train, args.seed,
                                                      args.hold_present)
        train_seqs = [s for sequences in by_action.values() for s in sequences]
        validation = None
    else:
        objects, _, train_seqs, validation, _ = evidence_protocols.master_model(
            args.master_sequences, args.train, args.seed, args.validation, args.hold_present)
    pooled_kinds = evidence_training.pooled_kinds_of(generated=bool(args.master_sequences),
                                                     recorded=bool(args.sequences))
    model, selection = evidence_training.fit(train_seqs, dt, validation=validation, objects=objects.names,
                                             pooled_kinds=pooled_kinds)
    replace_graph_dir(args.out, lambda directory: evidence_files.save_model(directory, model, rate_hz, selection))
    for g in model.graphs:
        print("%-16s %4d sequences %4d events %4d transitions" % (g.action, g.n_sequences, len(g.onsets),
                                                                 len(g.transitions)))
    print("smoothing %g, order weight %g, duration weight %g, burstiness %g, %s kinds, log-odds %g (chosen on %d "
          "validation sequences, %d fold(s), training %.1f s CPU) -> %s"
          % (model.smoothing, model.order_weight, model.duration_weight, model.burstiness,
             "pooled" if model.pooled_kinds else "own", model.threshold,
             selection["n_validation"],
             selection["n_folds"], selection["training_cpu_s"], args.out))
    return 0
