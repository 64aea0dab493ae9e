"""How graphs run and decide: the settings of the node and of the offline tools, and their defaults.

The node reads them from decision.yaml (or its parameters); ``a2sn build`` and ``a2sn evaluate``
from the command line. Training itself lives in training.py and experiments.py.
"""
from dataclasses import dataclass

from .decision import check_parameters
from .engine import check_decay, check_rate
from .errors import A2SNError

THESIS_ALPHA, THESIS_BETA = 5.0, 10.0
DEFAULT_DECAY, DEFAULT_RATE_HZ = 0.9, 1.0
FALSE_POSITIVE_COST = 1.0  # c of the training objective (training.py): a wrong decision costs twice an undetected one
#: The rules for the base of the learned edge weights (training.EVENT_WEIGHTS implements them).
EVENT_WEIGHT_RULES = ("specificity", "likelihood")


@dataclass
class Settings:
    """How graphs run and decide. ``train_params`` learns alpha, beta and the edge weights."""
    alpha: float = THESIS_ALPHA
    beta: float = THESIS_BETA
    decay: float = DEFAULT_DECAY
    rate_hz: float = DEFAULT_RATE_HZ
    train_params: bool = False
    matching: object = None  # None: the thesis's exact states; engine.NearestMatching: nearest states
    # Perception model known at training time: graphs are built from the training sequences
    # plus ``train_copies`` copies of each with this confusion matrix applied (never the tests).
    train_confusion: str = None
    train_copies: int = 20
    event_weights: str = "specificity"  # the base of the edge weights, one of EVENT_WEIGHT_RULES
    gamma: float = 0.0  # edge weight exponent when not trained (0: the thesis's uniform weights)
    false_positive_cost: float = FALSE_POSITIVE_COST

    def __post_init__(self):
        if self.train_copies < 1:
            raise A2SNError("--train-copies must be >= 1")
        if self.event_weights not in EVENT_WEIGHT_RULES:
            raise A2SNError("event weights must be one of %s" % ", ".join(EVENT_WEIGHT_RULES))
        if isinstance(self.gamma, bool) or not isinstance(self.gamma, (int, float)) \
                or not 0.0 <= self.gamma < float("inf"):
            raise A2SNError("gamma must be a number >= 0, got %r" % (self.gamma,))
        if not 0.0 <= self.false_positive_cost < float("inf"):
            raise A2SNError("--false-positive-cost must be >= 0, got %r" % (self.false_positive_cost,))
        check_parameters(self.alpha, self.beta)
        check_decay(self.decay)
        check_rate(self.rate_hz)

    @property
    def dt(self):
        return 1.0 / self.rate_hz
