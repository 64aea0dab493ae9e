format: a2sn-evidence-graph/1
action: cereals
objects: [cereals, cacao, sugar, coffee, yogurt, milk, bowl, spoon, mug]
sequences: 5
onsets:
- {event: 11, count: 10, active_s: 261.0}
- {event: 12, count: 5, active_s: 53.0}
- {event: 61, count: 5, active_s: 284.0}
- {event: 62, count: 5, active_s: 66.0}
- {event: 91, count: 5, active_s: 273.0}
- {event: 92, count: 5, active_s: 66.0}
transitions:
- {source: 0, target: 11, count: 1}
- {source: 0, target: 61, count: 2}
- {source: 0, target: 91, count: 2}
- {source: 11, target: 11, count: 2}
- {source: 11, target: 12, count: 2}
- {source: 11, target: 62, count: 2}
- {source: 11, target: 91, count: 2}
- {source: 11, target: 92, count: 1}
- {source: 12, target: 11, count: 2}
- {source: 12, target: 62, count: 2}
- {source: 12, target: 92, count: 1}
- {source: 61, target: 11, count: 3}
- {source: 61, target: 12, count: 1}
- {source: 61, target: 91, count: 1}
- {source: 62, target: 12, count: 2}
- {source: 62, target: 92, count: 3}
- {source: 91, target: 11, count: 1}
- {source: 91, target: 61, count: 3}
- {source: 91, target: 62, count: 1}
- {source: 92, target: 11, count: 1}
