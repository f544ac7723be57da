# Paper Fig. 15: B1 ATTACHED B2 (F3 F4); then the task B2 AGAINST B1 (F1 F1).
# The figure shows two blocks joined by a bracket, a gap between B2's left face and
# B1's right face. The motion that would close the gap is a translation of B2 along -x,
# but B1 is attached to B2 and moves by the same amount, so the gap never closes.
# Answer: the task is never possible; kr run refuses it (no progress on iteration):
#   kr run fig15.yaml       ->  task 0 establish-against refused
#   kr dof fig15.yaml B2    ->  FREE   (the attached group B1+B2 has no outside relation)
#   kr dof fig15.yaml B1    ->  FREE   (the same group)
# Counts: objects=2 relations=1 tasks=1
assembly: fig15
objects:
  B1: {shape: block, size: [20, 20, 20], pose: {xyz: [0, 0, 10]}}
  B2: {shape: block, size: [20, 20, 20], pose: {xyz: [40, 0, 10]}}
relations:
  - attached: [B1, B2]
tasks:
  - establish-against: [B2.left, B1.right]
