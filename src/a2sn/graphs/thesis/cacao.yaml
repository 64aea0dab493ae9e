format: a2sn-graph/1
action: cacao
objects: [cereals, cacao, sugar, coffee, yogurt, milk, bowl, spoon, mug]
nodes:
- id: 0
  depth: 0
  state: []
- id: 1
  depth: 1
  state: [21]
- id: 2
  depth: 1
  state: [61]
- id: 3
  depth: 1
  state: [91]
- id: 4
  depth: 2
  state: [21, 61]
- id: 5
  depth: 2
  state: [21, 91]
- id: 6
  depth: 2
  state: [61, 91]
- id: 7
  depth: 3
  state: [21, 61, 91]
- id: 8
  depth: 4
  state: [21, 21, 61, 91]
- id: 9
  depth: 4
  state: [21, 22, 61, 91]
- id: 10
  depth: 4
  state: [21, 61, 62, 91]
- id: 11
  depth: 4
  state: [21, 61, 91, 92]
- id: 12
  depth: 5
  state: [21, 21, 22, 61, 91]
- id: 13
  depth: 5
  state: [21, 21, 61, 62, 91]
- id: 14
  depth: 5
  state: [21, 22, 61, 91, 92]
- id: 15
  depth: 6
  state: [21, 21, 22, 61, 62, 91]
- id: 16
  depth: 6
  state: [21, 21, 22, 61, 91, 92]
- id: 17
  depth: 6
  state: [21, 22, 61, 62, 91, 92]
- id: 18
  depth: 7
  state: [21, 21, 22, 61, 62, 91, 92]
  end: true
edges:
- {source: 0, target: 1, trigger: 21, weight: 1.0, factor: 1.0}
- {source: 0, target: 2, trigger: 61, weight: 1.0, factor: 1.0}
- {source: 0, target: 3, trigger: 91, weight: 1.0, factor: 1.0}
- {source: 1, target: 4, trigger: 61, weight: 1.0, factor: 1.0}
- {source: 2, target: 6, trigger: 91, weight: 1.0, factor: 0.5}
- {source: 3, target: 5, trigger: 21, weight: 1.0, factor: 1.0}
- {source: 3, target: 6, trigger: 61, weight: 1.0, factor: 0.5}
- {source: 4, target: 7, trigger: 91, weight: 1.0, factor: 0.3333333333333333}
- {source: 5, target: 7, trigger: 61, weight: 1.0, factor: 0.3333333333333333}
- {source: 6, target: 7, trigger: 21, weight: 1.0, factor: 0.3333333333333333}
- {source: 7, target: 8, trigger: 21, weight: 1.0, factor: 1.0}
- {source: 7, target: 9, trigger: 22, weight: 1.0, factor: 1.0}
- {source: 7, target: 10, trigger: 62, weight: 1.0, factor: 1.0}
- {source: 7, target: 11, trigger: 92, weight: 1.0, factor: 1.0}
- {source: 8, target: 12, trigger: 22, weight: 1.0, factor: 1.0}
- {source: 9, target: 14, trigger: 92, weight: 1.0, factor: 0.5}
- {source: 10, target: 13, trigger: 21, weight: 1.0, factor: 1.0}
- {source: 11, target: 14, trigger: 22, weight: 1.0, factor: 0.5}
- {source: 12, target: 15, trigger: 62, weight: 1.0, factor: 0.5}
- {source: 13, target: 15, trigger: 22, weight: 1.0, factor: 0.5}
- {source: 14, target: 16, trigger: 21, weight: 1.0, factor: 1.0}
- {source: 14, target: 17, trigger: 62, weight: 1.0, factor: 1.0}
- {source: 15, target: 18, trigger: 92, weight: 1.0, factor: 0.3333333333333333}
- {source: 16, target: 18, trigger: 62, weight: 1.0, factor: 0.3333333333333333}
- {source: 17, target: 18, trigger: 21, weight: 1.0, factor: 0.3333333333333333}
