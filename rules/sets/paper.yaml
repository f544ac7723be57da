name: paper
description: >-
  The nine simplification rules as published (paper section 7): directions only, not
  complete (nothing for TL, RL or HEL; offset fits taken as coaxial).
# One fact per constraint on a body, world frame. Rules 1-6 pair the paper's CV1
# (first pattern) with CV2 (second). Rule 6 concludes "TL if CV1 . CV2 = 0, else FIX":
# the engine's actions have no if/else, so it is written as rule-6-perpendicular and
# rule-6-oblique. Where the paper says "(either one)" the first constraint is kept
# whole; rule 5 keeps the fit's axis point with the direction, which adds no condition.
facts:
  constraint: [body, code, cv, point, pitch, source]
functions: [parallel, perpendicular, cross, unit]
rules:
  - name: rule-7-stationary
    description: "paper rule 7: STATIONARY & anything -> STATIONARY"
    salience: 30
    when:
      - constraint: {body: "?b", code: STATIONARY}
      - constraint: {body: "?b"}
        as: ?other
    then:
      - retract: "?other"
  - name: rule-8-fix
    description: "paper rule 8: FIX & anything but STATIONARY -> FIX"
    salience: 20
    when:
      - constraint: {body: "?b", code: FIX}
      - constraint: {body: "?b", code: "?c"}
        as: ?other
      - test: ?c != 'STATIONARY'
    then:
      - retract: "?other"
  - name: rule-9-free
    description: "paper rule 9: FREE & C -> C"
    salience: 10
    when:
      - constraint: {body: "?b", code: FREE}
        as: ?free
      - constraint: {body: "?b"}
    then:
      - retract: "?free"
  - name: rule-1-tpr-tpr-crossed
    description: "paper rule 1: TPR CV1 & TPR CV2, not parallel -> TL (CV1 x CV2)"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?n1"}
        as: ?f1
      - constraint: {body: "?b", code: TPR, cv: "?n2"}
        as: ?f2
      - test: not parallel(?n1, ?n2)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: TL, cv: "= unit(cross(?n1, ?n2))", point: null}}
  - name: rule-2-tpr-tpr-parallel
    description: "paper rule 2: TPR CV1 & TPR CV2, parallel -> TPR CV1 (either one)"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?n1"}
      - constraint: {body: "?b", code: TPR, cv: "?n2"}
        as: ?f2
      - test: parallel(?n1, ?n2)
    then:
      - retract: "?f2"
  - name: rule-3-tlr-tlr-crossed
    description: "paper rule 3: TLR CV1 & TLR CV2, not parallel -> FIX"
    when:
      - constraint: {body: "?b", code: TLR, cv: "?a1"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?a2"}
        as: ?f2
      - test: not parallel(?a1, ?a2)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: rule-4-tlr-tlr-parallel
    description: "paper rule 4: TLR CV1 & TLR CV2, parallel -> TLR CV1 (either one)"
    when:
      - constraint: {body: "?b", code: TLR, cv: "?a1"}
      - constraint: {body: "?b", code: TLR, cv: "?a2"}
        as: ?f2
      - test: parallel(?a1, ?a2)
    then:
      - retract: "?f2"
  - name: rule-5-tpr-tlr-parallel
    description: "paper rule 5: TPR CV1 & TLR CV2, parallel -> RL CV1 (either one)"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?n"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?a", point: "?p"}
        as: ?f2
      - test: parallel(?n, ?a)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: RL, cv: "?a", point: "?p"}}
  - name: rule-6-perpendicular
    description: "paper rule 6: TPR CV1 & TLR CV2, not parallel -> TL CV2 if CV1 . CV2 = 0"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?n"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?a"}
        as: ?f2
      - test: not parallel(?n, ?a) and perpendicular(?n, ?a)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: TL, cv: "?a", point: null}}
  - name: rule-6-oblique
    description: "paper rule 6: TPR CV1 & TLR CV2, not parallel -> FIX unless CV1 . CV2 = 0"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?n"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?a"}
        as: ?f2
      - test: not parallel(?n, ?a) and not perpendicular(?n, ?a)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
