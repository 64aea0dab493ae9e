format: a2sn-evidence-graph/1
action: cacao
objects: [cereals, cacao, sugar, coffee, yogurt, milk, bowl, spoon, mug]
sequences: 5
onsets:
- {event: 21, count: 10, active_s: 257.0}
- {event: 22, count: 5, active_s: 45.0}
- {event: 61, count: 5, active_s: 257.0}
- {event: 62, count: 5, active_s: 57.0}
- {event: 91, count: 5, active_s: 259.0}
- {event: 92, count: 5, active_s: 54.0}
transitions:
- {source: 0, target: 21, count: 2}
- {source: 0, target: 61, count: 1}
- {source: 0, target: 91, count: 2}
- {source: 21, target: 22, count: 3}
- {source: 21, target: 61, count: 3}
- {source: 21, target: 62, count: 2}
- {source: 22, target: 21, count: 1}
- {source: 22, target: 62, count: 1}
- {source: 22, target: 92, count: 3}
- {source: 61, target: 21, count: 2}
- {source: 61, target: 91, count: 3}
- {source: 62, target: 21, count: 3}
- {source: 62, target: 92, count: 1}
- {source: 91, target: 21, count: 2}
- {source: 91, target: 22, count: 1}
- {source: 91, target: 61, count: 1}
- {source: 91, target: 92, count: 1}
- {source: 92, target: 22, count: 1}
- {source: 92, target: 62, count: 2}
