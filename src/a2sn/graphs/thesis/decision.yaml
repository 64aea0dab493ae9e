alpha: 5.0
beta: 10.0
decay: 0.9
rate_hz: 1.0
gamma: 0.0
trained: false
matching:
  mode: exact
event_weights: specificity
