alpha: 0.0
beta: 0.9
decay: 0.9
rate_hz: 1.0
gamma: 6.0
trained: true
matching:
  mode: exact
event_weights: specificity
