format: a2sn-evidence-graph/1
action: coffee
objects: [cereals, cacao, sugar, coffee, yogurt, milk, bowl, spoon, mug]
sequences: 5
onsets:
- {event: 31, count: 5, active_s: 207.0}
- {event: 32, count: 5, active_s: 56.0}
- {event: 41, count: 5, active_s: 260.0}
- {event: 42, count: 5, active_s: 42.0}
- {event: 61, count: 5, active_s: 207.0}
- {event: 62, count: 5, active_s: 62.0}
- {event: 91, count: 5, active_s: 246.0}
transitions:
- {source: 0, target: 41, count: 4}
- {source: 0, target: 91, count: 1}
- {source: 31, target: 61, count: 3}
- {source: 31, target: 62, count: 2}
- {source: 32, target: 42, count: 2}
- {source: 32, target: 62, count: 1}
- {source: 41, target: 42, count: 1}
- {source: 41, target: 61, count: 1}
- {source: 41, target: 91, count: 3}
- {source: 42, target: 32, count: 2}
- {source: 42, target: 62, count: 1}
- {source: 61, target: 31, count: 1}
- {source: 61, target: 41, count: 1}
- {source: 61, target: 42, count: 1}
- {source: 61, target: 62, count: 1}
- {source: 61, target: 91, count: 1}
- {source: 62, target: 32, count: 3}
- {source: 62, target: 42, count: 1}
- {source: 91, target: 31, count: 4}
- {source: 91, target: 61, count: 1}
