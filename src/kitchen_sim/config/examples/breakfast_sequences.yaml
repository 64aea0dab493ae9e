# The master sequences of a2sn/config/master_sequences.yaml (same object ids: the two
# new objects are appended, ids 10 and 11) plus a task using the objects of
# breakfast_kitchen.yaml that the shipped kitchen does not have: tea (mug, tea box and
# jam jar brought; then the tea box taken to the mug, the sugar pot brought, the jam
# jar opened and stirred in any order).
objects: [cereals, cacao, sugar, coffee, yogurt, milk, bowl, spoon, mug, teabox, jamjar]
actions:
  coffee:
    steps:
      - [{object: mug, event: present, min_s: 3, max_s: 10},
         {object: coffee, event: present, min_s: 3, max_s: 10},
         {object: milk, event: present, min_s: 3, max_s: 10},
         {object: sugar, event: present, min_s: 3, max_s: 10}]
      - [{object: coffee, event: moving, min_s: 5, max_s: 15},
         {object: milk, event: moving, min_s: 5, max_s: 15},
         {object: sugar, event: moving, min_s: 5, max_s: 15}]
  cereals:
    steps:
      - [{object: mug, event: present, min_s: 3, max_s: 10},
         {object: milk, event: present, min_s: 3, max_s: 10},
         {object: cereals, event: present, min_s: 3, max_s: 10}]
      - [{object: cereals, event: moving, min_s: 5, max_s: 15},
         {object: milk, event: moving, min_s: 5, max_s: 15},
         {object: mug, event: moving, min_s: 5, max_s: 15},
         {object: cereals, event: present, min_s: 3, max_s: 10}]
  cacao:
    steps:
      - [{object: mug, event: present, min_s: 3, max_s: 10},
         {object: milk, event: present, min_s: 3, max_s: 10},
         {object: cacao, event: present, min_s: 3, max_s: 10}]
      - [{object: cacao, event: moving, min_s: 5, max_s: 15},
         {object: milk, event: moving, min_s: 5, max_s: 15},
         {object: mug, event: moving, min_s: 5, max_s: 15},
         {object: cacao, event: present, min_s: 3, max_s: 10}]
  tea:
    steps:
      - [{object: mug, event: present, min_s: 3, max_s: 10},
         {object: teabox, event: present, min_s: 3, max_s: 10},
         {object: jamjar, event: present, min_s: 3, max_s: 10}]
      - [{object: teabox, event: moving, min_s: 5, max_s: 15},
         {object: sugar, event: present, min_s: 3, max_s: 10},
         {object: jamjar, event: moving, min_s: 5, max_s: 15}]
