name: default
description: >-
  Exact pairwise simplification of FREE TPR TLR TL RL FIX STATIONARY HEL, axis
  positions included (the paper's nine rules, corrected and completed).
# One fact per constraint on a body, world frame: cv a unit vector (sign meaningless),
# point a point on the axis (TLR, RL, HEL), pitch a thread's signed travel per turn.
# Each rule takes two constraints of one body and leaves one (retracting both and
# asserting the result, or retracting the one that adds nothing). The codes are closed
# under these pairings and each rule concludes exactly the intersection of the two
# motion spaces, so applying the rules in any order to any number of constraints ends
# with the one exact constraint (`kr rules check default` compares with kr.dof.twists).
facts:
  constraint: [body, code, cv, point, pitch, source]
functions: [parallel, perpendicular, coaxial, cross, unit, close]
rules:
  # -- declarations and absorbing codes (paper rules 7, 8, 9) --------------------------
  - name: stationary-wins
    description: "STATIONARY & anything -> STATIONARY (paper rule 7)"
    salience: 30
    when:
      - constraint: {body: "?b", code: STATIONARY}
      - constraint: {body: "?b"}
        as: ?other
    then:
      - retract: "?other"
  - name: fix-absorbs
    description: "FIX & anything but STATIONARY -> FIX (paper rule 8)"
    salience: 20
    when:
      - constraint: {body: "?b", code: FIX}
      - constraint: {body: "?b", code: "?c"}
        as: ?other
      - test: ?c != 'STATIONARY'
    then:
      - retract: "?other"
  - name: free-yields
    description: "FREE & C -> C (paper rule 9)"
    salience: 10
    when:
      - constraint: {body: "?b", code: FREE}
        as: ?free
      - constraint: {body: "?b"}
    then:
      - retract: "?free"

  # -- TPR with TPR (paper rules 1, 2) -------------------------------------------------
  - name: tpr-tpr-parallel
    description: "TPR N1 & TPR N2, N1 parallel to N2 -> TPR N1 (paper rule 2)"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?n1"}
      - constraint: {body: "?b", code: TPR, cv: "?n2"}
        as: ?f2
      - test: parallel(?n1, ?n2)
    then:
      - retract: "?f2"
  - name: tpr-tpr-crossed
    description: "TPR N1 & TPR N2, not parallel -> TL along N1 x N2 (paper rule 1)"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?n1"}
        as: ?f1
      - constraint: {body: "?b", code: TPR, cv: "?n2"}
        as: ?f2
      - test: not parallel(?n1, ?n2)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: TL, cv: "= unit(cross(?n1, ?n2))"}}

  # -- TPR with TLR (paper rules 5, 6) -------------------------------------------------
  - name: tpr-tlr-parallel
    description: "TPR N & TLR A at P, N parallel to A -> RL A at P (paper rule 5, with the axis position)"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?n"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?a", point: "?p"}
        as: ?f2
      - test: parallel(?n, ?a)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: RL, cv: "?a", point: "?p"}}
  - name: tpr-tlr-perpendicular
    description: "TPR N & TLR A, A in the plane (N . A = 0) -> TL A (paper rule 6)"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?n"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?a"}
        as: ?f2
      - test: perpendicular(?n, ?a)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: TL, cv: "?a"}}
  - name: tpr-tlr-oblique
    description: "TPR N & TLR A, neither parallel nor perpendicular -> FIX (paper rule 6)"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?n"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?a"}
        as: ?f2
      - test: not parallel(?n, ?a) and not perpendicular(?n, ?a)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}

  # -- TLR with TLR (paper rules 3, 4, corrected for offset axes) -----------------------
  - name: tlr-tlr-coaxial
    description: "TLR A1 at P1 & TLR A2 at P2, the same axis -> TLR A1 at P1 (paper rule 4, coaxial case)"
    when:
      - constraint: {body: "?b", code: TLR, cv: "?a1", point: "?p1"}
      - constraint: {body: "?b", code: TLR, cv: "?a2", point: "?p2"}
        as: ?f2
      - test: coaxial(?p1, ?a1, ?p2, ?a2)
    then:
      - retract: "?f2"
  - name: tlr-tlr-offset
    description: "TLR A1 at P1 & TLR A2 at P2, parallel but offset -> TL A1 (the paper's rule 4 says TLR)"
    when:
      - constraint: {body: "?b", code: TLR, cv: "?a1", point: "?p1"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?a2", point: "?p2"}
        as: ?f2
      - test: parallel(?a1, ?a2) and not coaxial(?p1, ?a1, ?p2, ?a2)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: TL, cv: "?a1"}}
  - name: tlr-tlr-crossed
    description: "TLR A1 & TLR A2, not parallel -> FIX (paper rule 3)"
    when:
      - constraint: {body: "?b", code: TLR, cv: "?a1"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?a2"}
        as: ?f2
      - test: not parallel(?a1, ?a2)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}

  # -- TL with TPR, TLR, TL (not in the paper) -----------------------------------------
  - name: tpr-tl-in-plane
    description: "TPR N & TL A, A in the plane (N . A = 0) -> TL A"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?n"}
        as: ?f1
      - constraint: {body: "?b", code: TL, cv: "?a"}
      - test: perpendicular(?n, ?a)
    then:
      - retract: "?f1"
  - name: tpr-tl-out-of-plane
    description: "TPR N & TL A, A not in the plane -> FIX"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?n"}
        as: ?f1
      - constraint: {body: "?b", code: TL, cv: "?a"}
        as: ?f2
      - test: not perpendicular(?n, ?a)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: tlr-tl-parallel
    description: "TLR A1 & TL A2, parallel -> TL A2 (wherever the axis is)"
    when:
      - constraint: {body: "?b", code: TLR, cv: "?a1"}
        as: ?f1
      - constraint: {body: "?b", code: TL, cv: "?a2"}
      - test: parallel(?a1, ?a2)
    then:
      - retract: "?f1"
  - name: tlr-tl-crossed
    description: "TLR A1 & TL A2, not parallel -> FIX"
    when:
      - constraint: {body: "?b", code: TLR, cv: "?a1"}
        as: ?f1
      - constraint: {body: "?b", code: TL, cv: "?a2"}
        as: ?f2
      - test: not parallel(?a1, ?a2)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: tl-tl-parallel
    description: "TL A1 & TL A2, parallel -> TL A1"
    when:
      - constraint: {body: "?b", code: TL, cv: "?a1"}
      - constraint: {body: "?b", code: TL, cv: "?a2"}
        as: ?f2
      - test: parallel(?a1, ?a2)
    then:
      - retract: "?f2"
  - name: tl-tl-crossed
    description: "TL A1 & TL A2, not parallel -> FIX"
    when:
      - constraint: {body: "?b", code: TL, cv: "?a1"}
        as: ?f1
      - constraint: {body: "?b", code: TL, cv: "?a2"}
        as: ?f2
      - test: not parallel(?a1, ?a2)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}

  # -- RL with TPR, TLR, TL, RL (not in the paper) --------------------------------------
  - name: tpr-rl-parallel
    description: "TPR N & RL A at P, N parallel to A -> RL A at P (turning about a normal keeps the faces together)"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?n"}
        as: ?f1
      - constraint: {body: "?b", code: RL, cv: "?a"}
      - test: parallel(?n, ?a)
    then:
      - retract: "?f1"
  - name: tpr-rl-crossed
    description: "TPR N & RL A, not parallel -> FIX"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?n"}
        as: ?f1
      - constraint: {body: "?b", code: RL, cv: "?a"}
        as: ?f2
      - test: not parallel(?n, ?a)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: tlr-rl-coaxial
    description: "TLR A1 at P1 & RL A2 at P2, the same axis -> RL A2 at P2"
    when:
      - constraint: {body: "?b", code: TLR, cv: "?a1", point: "?p1"}
        as: ?f1
      - constraint: {body: "?b", code: RL, cv: "?a2", point: "?p2"}
      - test: coaxial(?p1, ?a1, ?p2, ?a2)
    then:
      - retract: "?f1"
  - name: tlr-rl-apart
    description: "TLR A1 at P1 & RL A2 at P2, not the same axis (crossed or offset) -> FIX"
    when:
      - constraint: {body: "?b", code: TLR, cv: "?a1", point: "?p1"}
        as: ?f1
      - constraint: {body: "?b", code: RL, cv: "?a2", point: "?p2"}
        as: ?f2
      - test: not coaxial(?p1, ?a1, ?p2, ?a2)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: tl-rl
    description: "TL & RL -> FIX (a translation is never a turn)"
    when:
      - constraint: {body: "?b", code: TL}
        as: ?f1
      - constraint: {body: "?b", code: RL}
        as: ?f2
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: rl-rl-coaxial
    description: "RL A1 at P1 & RL A2 at P2, the same axis -> RL A1 at P1"
    when:
      - constraint: {body: "?b", code: RL, cv: "?a1", point: "?p1"}
      - constraint: {body: "?b", code: RL, cv: "?a2", point: "?p2"}
        as: ?f2
      - test: coaxial(?p1, ?a1, ?p2, ?a2)
    then:
      - retract: "?f2"
  - name: rl-rl-apart
    description: "RL A1 at P1 & RL A2 at P2, not the same axis (crossed or offset) -> FIX"
    when:
      - constraint: {body: "?b", code: RL, cv: "?a1", point: "?p1"}
        as: ?f1
      - constraint: {body: "?b", code: RL, cv: "?a2", point: "?p2"}
        as: ?f2
      - test: not coaxial(?p1, ?a1, ?p2, ?a2)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}

  # -- HEL, a thread: screw about A at P, H travel per turn (not in the paper) ----------
  - name: tpr-hel
    description: "TPR & HEL -> FIX (a screw turn always moves off the plane or turns out of it)"
    when:
      - constraint: {body: "?b", code: TPR}
        as: ?f1
      - constraint: {body: "?b", code: HEL}
        as: ?f2
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: tlr-hel-coaxial
    description: "TLR A1 at P1 & HEL A2 at P2 pitch H, the same axis -> HEL A2 at P2 pitch H (bolt in a round hole)"
    when:
      - constraint: {body: "?b", code: TLR, cv: "?a1", point: "?p1"}
        as: ?f1
      - constraint: {body: "?b", code: HEL, cv: "?a2", point: "?p2"}
      - test: coaxial(?p1, ?a1, ?p2, ?a2)
    then:
      - retract: "?f1"
  - name: tlr-hel-apart
    description: "TLR A1 at P1 & HEL A2 at P2, not the same axis -> FIX"
    when:
      - constraint: {body: "?b", code: TLR, cv: "?a1", point: "?p1"}
        as: ?f1
      - constraint: {body: "?b", code: HEL, cv: "?a2", point: "?p2"}
        as: ?f2
      - test: not coaxial(?p1, ?a1, ?p2, ?a2)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: tl-hel
    description: "TL & HEL -> FIX (a screw always turns; a translation never does)"
    when:
      - constraint: {body: "?b", code: TL}
        as: ?f1
      - constraint: {body: "?b", code: HEL}
        as: ?f2
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: rl-hel
    description: "RL & HEL -> FIX (a pure turn is no screw of non-zero pitch)"
    when:
      - constraint: {body: "?b", code: RL}
        as: ?f1
      - constraint: {body: "?b", code: HEL}
        as: ?f2
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: hel-hel-same
    description: "HEL A1 at P1 pitch H1 & HEL A2 at P2 pitch H2, the same axis and pitch -> HEL A1 at P1 pitch H1"
    when:
      - constraint: {body: "?b", code: HEL, cv: "?a1", point: "?p1", pitch: "?h1"}
      - constraint: {body: "?b", code: HEL, cv: "?a2", point: "?p2", pitch: "?h2"}
        as: ?f2
      - test: coaxial(?p1, ?a1, ?p2, ?a2) and close(?h1, ?h2)
    then:
      - retract: "?f2"
  - name: hel-hel-different
    description: "HEL & HEL, another axis or another pitch -> FIX (two threads that disagree lock)"
    when:
      - constraint: {body: "?b", code: HEL, cv: "?a1", point: "?p1", pitch: "?h1"}
        as: ?f1
      - constraint: {body: "?b", code: HEL, cv: "?a2", point: "?p2", pitch: "?h2"}
        as: ?f2
      - test: not (coaxial(?p1, ?a1, ?p2, ?a2) and close(?h1, ?h2))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
