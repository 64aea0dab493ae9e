# Thesis Fig 14.1 (§14.1): normalised confusion matrix of the object recogniser, ten objects,
# 1,000 frames. Rows: true label, columns: predicted label (the matrix as printed; rows are
# normalised on loading: the nesquik and yogurt rows sum to 1.01 there).
# `objects` maps the thesis's labels to the objects of master_sequences.yaml as labels.yaml
# does (the thesis's plain "sugar" cylinder is the object sugar, like acorsugar). When two
# labels are one object (nescafe and marcillacafe are both coffee) the object's row is the
# mean of theirs: either brand is equally likely on the table. Used by
#   a2sn evaluate --master-sequences config/master_sequences.yaml --confusion config/thesis_confusion.yaml
# Objects without a row (cereals, bowl, spoon) are never confused.
labels: [lletnostra, mug, pascual, marcillacafe, colacao, nescafe, sugar, nesquik, yogurt, acorsugar]
matrix:
  - [0.99, 0.01, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00]   # lletnostra
  - [0.00, 1.00, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00]   # mug
  - [0.00, 0.01, 0.33, 0.01, 0.00, 0.66, 0.00, 0.00, 0.00, 0.00]   # pascual
  - [0.00, 0.00, 0.00, 0.99, 0.00, 0.01, 0.00, 0.00, 0.00, 0.00]   # marcillacafe
  - [0.00, 0.02, 0.00, 0.00, 0.00, 0.98, 0.00, 0.00, 0.00, 0.00]   # colacao
  - [0.00, 0.01, 0.00, 0.00, 0.00, 0.99, 0.00, 0.00, 0.00, 0.00]   # nescafe
  - [0.00, 0.80, 0.00, 0.00, 0.00, 0.19, 0.00, 0.01, 0.00, 0.00]   # sugar
  - [0.00, 0.00, 0.00, 0.03, 0.00, 0.01, 0.00, 0.97, 0.00, 0.00]   # nesquik
  - [0.00, 0.00, 0.00, 0.01, 0.00, 0.99, 0.00, 0.00, 0.00, 0.01]   # yogurt
  - [0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 1.00]   # acorsugar
objects:
  lletnostra: milk
  pascual: milk
  marcillacafe: coffee
  nescafe: coffee
  colacao: cacao
  nesquik: cacao
  acorsugar: sugar
