# Staging file for teaching a task over the shipped objects (README "Your own kitchen: teach a
# task"): a2sn's master sequences plus a yogurt task (mug, yogurt cup and sugar pot brought, then
# the yogurt and the sugar handled), which kitchen_sim record --task yogurt performs. The graphs
# of yogurt are taught from those recordings, not from this file.
# Master sequences of the thesis's test database (§15.1): coffee, cereals, cacao.
# Format: DESIGN.md "Master sequences file". Event id = object id x 10 + kind
# (1 present, 2 moving), object id = position in `objects` + 1.
#
# Choices where the thesis is silent or inconsistent:
# - Object ids. The only ids the thesis gives are those of its sample coffee
#   sequence 31-41-91-61-32-62-42 (§12.2, Fig 13.4): 3 = sugar, 4 = coffee,
#   6 = milk, 9 = mug. Neither of its object tables (Table 14.1, Fig 14.1)
#   orders its ten objects that way, and neither holds a cereals object, so
#   the list uses generic names, keeps those four ids, places cereals and
#   cacao at 1 and 2, and fills 5, 7 and 8 with other kitchen objects no
#   action uses (they never produce events here, they only keep the ids).
#   The action_recognition node maps perception labels (e.g. nescafe,
#   lletnostra) to these names with its ~labels parameter.
# - Coffee (4 items, steps of 4 and 3 events): the thesis's own steps (§12.2):
#   mug, coffee, milk, sugar present; then coffee, milk, sugar moving.
#   4! x 3! = 144 variations; the sample sequence is one of them.
# - Cereals and cacao (3 items: mug, milk and the ingredient; steps of 3 and
#   4 events): step 1 brings the three items (3 present events). Three items
#   have only three moving events, so the fourth event of step 2 is the
#   ingredient put back on the table: a second "present" event of it. A state
#   counts repeated events (a multiset), so it is a new, distinct state, and
#   the four events of step 2 are distinct: 3! x 4! = 144 variations.
# - Durations. The thesis gives only the sample of §13.1.3 (5-40 s) and a
#   60 s sample coffee sequence (Fig 13.4). Events here last 3-10 s (present)
#   and 5-15 s (moving), one after the other, so that a sequence lasts about
#   55 s on average (35-90 s).
objects: [cereals, cacao, sugar, coffee, yogurt, milk, bowl, spoon, mug]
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
  yogurt:
    steps:
      - [{object: mug, event: present, min_s: 3, max_s: 10},
         {object: yogurt, event: present, min_s: 3, max_s: 10},
         {object: sugar, event: present, min_s: 3, max_s: 10}]
      - [{object: yogurt, event: moving, min_s: 5, max_s: 15},
         {object: sugar, event: moving, min_s: 5, max_s: 15}]
