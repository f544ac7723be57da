name: default
description: >-
  Exact pairwise simplification of FREE TPR TLR TL RL FIX STATIONARY HEL, axis
  positions included (the paper's nine rules, corrected and completed).
# One fact per constraint on a body, world frame: cv a unit vector (sign meaningless),
# point a point on the axis (TLR, RL, HEL, TPRP), on the line rolled about (TPRL) or
# turned about (RP), pitch a thread's signed travel per turn, roll the direction of a
# TPRL's line (at right angles to cv). Each rule takes two constraints of one body and
# leaves one (retracting both and asserting the result, or retracting the one that adds
# nothing), concluding exactly the intersection of the two motion spaces, so applying
# the rules in any order to any number of constraints ends with the one exact
# constraint (`kr rules check default` compares with kr.dof.twists). The codes of flat
# contacts, fits and threads are closed under these pairings; a curved contact's meet
# with a plane or another contact is sometimes a motion no code names (a point contact
# and a tilted plane contact leave a slide and a turn about an axis off the slide), and
# for those pairs the last rule hands the body to the exact reference.
# Notation below: TPRP N at P (a point contact: normal N through P, the sphere's centre
# on it); TPRL N at P roll A (a line contact: normal N, the line along A through P;
# B = A x N lies in the plane across the line); RP at Q (turning about the point Q).
# A turn about an axis C through Q keeps a point contact N at P exactly when the
# moment N . ((Q - P) x C) is zero; with a slide of L per radian along C, when
# N . ((Q - P) x C) + L (N . C) is.
facts:
  constraint: [body, code, cv, point, pitch, source, roll]
  exact: [body]
functions: [parallel, perpendicular, coaxial, cross, unit, close, dot, sub, zero, on_line, norm]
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

  # -- TPRP, a point contact: normal N through P (a sphere on a plane) -----------------
  - name: tpr-tprp-parallel
    description: "TPR M & TPRP N at P, M parallel to N -> TPR M (a plane contact keeps the point's)"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?m"}
      - constraint: {body: "?b", code: TPRP, cv: "?n"}
        as: ?f2
      - test: parallel(?m, ?n)
    then:
      - retract: "?f2"
  - name: tprp-tlr-within
    description: "TPRP N at P & TLR C at Q, C in the plane and the turn keeps the point -> TLR C at Q"
    when:
      - constraint: {body: "?b", code: TPRP, cv: "?n", point: "?p"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?c", point: "?q"}
      - test: perpendicular(?n, ?c) and zero(dot(?n, cross(sub(?q, ?p), ?c)))
    then:
      - retract: "?f1"
  - name: tprp-tlr-slide
    description: "TPRP N at P & TLR C at Q, C in the plane, the turn moves the point off it -> TL C"
    when:
      - constraint: {body: "?b", code: TPRP, cv: "?n", point: "?p"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?c", point: "?q"}
        as: ?f2
      - test: perpendicular(?n, ?c) and not zero(dot(?n, cross(sub(?q, ?p), ?c)))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: TL, cv: "?c"}}
  - name: tprp-tlr-turn
    description: "TPRP N at P & TLR C at Q, C not in the plane, the turn keeps the point -> RL C at Q"
    when:
      - constraint: {body: "?b", code: TPRP, cv: "?n", point: "?p"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?c", point: "?q"}
        as: ?f2
      - test: not perpendicular(?n, ?c) and zero(dot(?n, cross(sub(?q, ?p), ?c)))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: RL, cv: "?c", point: "?q"}}
  - name: tprp-tlr-screw
    description: "TPRP N at P & TLR C at Q, C not in the plane, the turn moves the point -> HEL C at Q (the slide that puts it back)"
    when:
      - constraint: {body: "?b", code: TPRP, cv: "?n", point: "?p"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?c", point: "?q"}
        as: ?f2
      - test: not perpendicular(?n, ?c) and not zero(dot(?n, cross(sub(?q, ?p), ?c)))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: HEL, cv: "?c", point: "?q",
                              pitch: "= -6.283185307179586 * dot(?n, cross(sub(?q, ?p), ?c)) / dot(?n, ?c)"}}
  - name: tprp-tl-in-plane
    description: "TPRP N & TL C, C in the plane -> TL C"
    when:
      - constraint: {body: "?b", code: TPRP, cv: "?n"}
        as: ?f1
      - constraint: {body: "?b", code: TL, cv: "?c"}
      - test: perpendicular(?n, ?c)
    then:
      - retract: "?f1"
  - name: tprp-tl-out-of-plane
    description: "TPRP N & TL C, C not in the plane -> FIX"
    when:
      - constraint: {body: "?b", code: TPRP, cv: "?n"}
        as: ?f1
      - constraint: {body: "?b", code: TL, cv: "?c"}
        as: ?f2
      - test: not perpendicular(?n, ?c)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: tprp-rl-keeps
    description: "TPRP N at P & RL C at Q, the turn keeps the point -> RL C at Q"
    when:
      - constraint: {body: "?b", code: TPRP, cv: "?n", point: "?p"}
        as: ?f1
      - constraint: {body: "?b", code: RL, cv: "?c", point: "?q"}
      - test: zero(dot(?n, cross(sub(?q, ?p), ?c)))
    then:
      - retract: "?f1"
  - name: tprp-rl-lifts
    description: "TPRP N at P & RL C at Q, the turn moves the point off the plane -> FIX"
    when:
      - constraint: {body: "?b", code: TPRP, cv: "?n", point: "?p"}
        as: ?f1
      - constraint: {body: "?b", code: RL, cv: "?c", point: "?q"}
        as: ?f2
      - test: not zero(dot(?n, cross(sub(?q, ?p), ?c)))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: tprp-hel-keeps
    description: "TPRP N at P & HEL C at Q pitch H, the screw keeps the point -> HEL C at Q pitch H"
    when:
      - constraint: {body: "?b", code: TPRP, cv: "?n", point: "?p"}
        as: ?f1
      - constraint: {body: "?b", code: HEL, cv: "?c", point: "?q", pitch: "?h"}
      - test: zero(dot(?n, cross(sub(?q, ?p), ?c)) + ?h / 6.283185307179586 * dot(?n, ?c))
    then:
      - retract: "?f1"
  - name: tprp-hel-lifts
    description: "TPRP N at P & HEL C at Q pitch H, the screw moves the point off the plane -> FIX"
    when:
      - constraint: {body: "?b", code: TPRP, cv: "?n", point: "?p"}
        as: ?f1
      - constraint: {body: "?b", code: HEL, cv: "?c", point: "?q", pitch: "?h"}
        as: ?f2
      - test: not zero(dot(?n, cross(sub(?q, ?p), ?c)) + ?h / 6.283185307179586 * dot(?n, ?c))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: tprp-tprp-same
    description: "TPRP N1 at P1 & TPRP N2 at P2, the same normal line -> TPRP N1 at P1"
    when:
      - constraint: {body: "?b", code: TPRP, cv: "?n1", point: "?p1"}
      - constraint: {body: "?b", code: TPRP, cv: "?n2", point: "?p2"}
        as: ?f2
      - test: parallel(?n1, ?n2) and on_line(?p2, ?p1, ?n1)
    then:
      - retract: "?f2"
  - name: tprp-tprp-line
    description: "TPRP N1 at P1 & TPRP N2 at P2, parallel normals on two lines -> TPRL N1 at P1, rolling about the line through both"
    when:
      - constraint: {body: "?b", code: TPRP, cv: "?n1", point: "?p1"}
        as: ?f1
      - constraint: {body: "?b", code: TPRP, cv: "?n2", point: "?p2"}
        as: ?f2
      - test: parallel(?n1, ?n2) and not on_line(?p2, ?p1, ?n1)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: TPRL, cv: "?n1", point: "?p1",
                              roll: "= unit(cross(?n1, cross(sub(?p2, ?p1), ?n1)))"}}
  - name: tprp-rp-on-normal
    description: "TPRP N at P & RP at Q, Q on the normal line through P -> RP at Q (turning about Q keeps the point)"
    when:
      - constraint: {body: "?b", code: TPRP, cv: "?n", point: "?p"}
        as: ?f1
      - constraint: {body: "?b", code: RP, point: "?q"}
      - test: on_line(?q, ?p, ?n)
    then:
      - retract: "?f1"
  - name: tprp-tprl-within
    description: "TPRP N at P & TPRL M at Q roll A, parallel normals, P in the plane of the line and M -> TPRL M at Q roll A"
    when:
      - constraint: {body: "?b", code: TPRP, cv: "?n", point: "?p"}
        as: ?f1
      - constraint: {body: "?b", code: TPRL, cv: "?m", point: "?q", roll: "?a"}
      - test: parallel(?n, ?m) and zero(dot(sub(?p, ?q), cross(?a, ?m)))
    then:
      - retract: "?f1"
  - name: tprp-tprl-plane
    description: "TPRP N at P & TPRL M at Q roll A, parallel normals, P off the plane of the line and M -> TPR M (a point beside a line holds a plane)"
    when:
      - constraint: {body: "?b", code: TPRP, cv: "?n", point: "?p"}
        as: ?f1
      - constraint: {body: "?b", code: TPRL, cv: "?m", point: "?q", roll: "?a"}
        as: ?f2
      - test: parallel(?n, ?m) and not zero(dot(sub(?p, ?q), cross(?a, ?m)))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: TPR, cv: "?m"}}

  # -- TPRL, a line contact: normal N, the line along A through P (a roller on a plane) --
  - name: tpr-tprl-parallel
    description: "TPR M & TPRL N, M parallel to N -> TPR M (a plane contact keeps the line's)"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?m"}
      - constraint: {body: "?b", code: TPRL, cv: "?n"}
        as: ?f2
      - test: parallel(?m, ?n)
    then:
      - retract: "?f2"
  - name: tpr-tprl-crossed
    description: "TPR M & TPRL N roll A, M not in the plane of A and N -> TL along M x N (no turn keeps both)"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?m"}
        as: ?f1
      - constraint: {body: "?b", code: TPRL, cv: "?n", roll: "?a"}
        as: ?f2
      - test: not perpendicular(?m, cross(?a, ?n))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: TL, cv: "= unit(cross(?m, ?n))"}}
  - name: tprl-tlr-within
    description: "TPRL N at P roll A & TLR C at Q, C along A, Q in the plane of the line and N -> TLR C at Q (a roller on its axle)"
    when:
      - constraint: {body: "?b", code: TPRL, cv: "?n", point: "?p", roll: "?a"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?c", point: "?q"}
      - test: perpendicular(?n, ?c) and perpendicular(?c, cross(?a, ?n)) and zero(dot(?n, cross(sub(?q, ?p), ?c)))
    then:
      - retract: "?f1"
  - name: tprl-tlr-slide
    description: "TPRL N at P roll A & TLR C at Q, C in the plane, no turn about C keeps the line -> TL C"
    when:
      - constraint: {body: "?b", code: TPRL, cv: "?n", point: "?p", roll: "?a"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?c", point: "?q"}
        as: ?f2
      - test: >-
          perpendicular(?n, ?c) and
          not (perpendicular(?c, cross(?a, ?n)) and zero(dot(?n, cross(sub(?q, ?p), ?c))))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: TL, cv: "?c"}}
  - name: tprl-tlr-turn
    description: "TPRL N at P roll A & TLR C at Q, C across the plane in the plane of A and N, the turn keeps the line -> RL C at Q"
    when:
      - constraint: {body: "?b", code: TPRL, cv: "?n", point: "?p", roll: "?a"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?c", point: "?q"}
        as: ?f2
      - test: >-
          not perpendicular(?n, ?c) and perpendicular(?c, cross(?a, ?n)) and
          zero(dot(?n, cross(sub(?q, ?p), ?c)))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: RL, cv: "?c", point: "?q"}}
  - name: tprl-tlr-screw
    description: "TPRL N at P roll A & TLR C at Q, C across the plane in the plane of A and N, the turn moves the line -> HEL C at Q"
    when:
      - constraint: {body: "?b", code: TPRL, cv: "?n", point: "?p", roll: "?a"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?c", point: "?q"}
        as: ?f2
      - test: >-
          not perpendicular(?n, ?c) and perpendicular(?c, cross(?a, ?n)) and
          not zero(dot(?n, cross(sub(?q, ?p), ?c)))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: HEL, cv: "?c", point: "?q",
                              pitch: "= -6.283185307179586 * dot(?n, cross(sub(?q, ?p), ?c)) / dot(?n, ?c)"}}
  - name: tprl-tlr-locked
    description: "TPRL N roll A & TLR C, C across the plane and out of the plane of A and N -> FIX"
    when:
      - constraint: {body: "?b", code: TPRL, cv: "?n", roll: "?a"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?c"}
        as: ?f2
      - test: not perpendicular(?n, ?c) and not perpendicular(?c, cross(?a, ?n))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: tprl-tl-in-plane
    description: "TPRL N & TL C, C in the plane -> TL C"
    when:
      - constraint: {body: "?b", code: TPRL, cv: "?n"}
        as: ?f1
      - constraint: {body: "?b", code: TL, cv: "?c"}
      - test: perpendicular(?n, ?c)
    then:
      - retract: "?f1"
  - name: tprl-tl-out-of-plane
    description: "TPRL N & TL C, C not in the plane -> FIX"
    when:
      - constraint: {body: "?b", code: TPRL, cv: "?n"}
        as: ?f1
      - constraint: {body: "?b", code: TL, cv: "?c"}
        as: ?f2
      - test: not perpendicular(?n, ?c)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: tprl-rl-keeps
    description: "TPRL N at P roll A & RL C at Q, C in the plane of A and N and the turn keeps the line -> RL C at Q"
    when:
      - constraint: {body: "?b", code: TPRL, cv: "?n", point: "?p", roll: "?a"}
        as: ?f1
      - constraint: {body: "?b", code: RL, cv: "?c", point: "?q"}
      - test: perpendicular(?c, cross(?a, ?n)) and zero(dot(?n, cross(sub(?q, ?p), ?c)))
    then:
      - retract: "?f1"
  - name: tprl-rl-lifts
    description: "TPRL N at P roll A & RL C at Q, the turn lifts the line -> FIX"
    when:
      - constraint: {body: "?b", code: TPRL, cv: "?n", point: "?p", roll: "?a"}
        as: ?f1
      - constraint: {body: "?b", code: RL, cv: "?c", point: "?q"}
        as: ?f2
      - test: not (perpendicular(?c, cross(?a, ?n)) and zero(dot(?n, cross(sub(?q, ?p), ?c))))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: tprl-hel-keeps
    description: "TPRL N at P roll A & HEL C at Q pitch H, the screw keeps the line -> HEL C at Q pitch H"
    when:
      - constraint: {body: "?b", code: TPRL, cv: "?n", point: "?p", roll: "?a"}
        as: ?f1
      - constraint: {body: "?b", code: HEL, cv: "?c", point: "?q", pitch: "?h"}
      - test: >-
          perpendicular(?c, cross(?a, ?n)) and
          zero(dot(?n, cross(sub(?q, ?p), ?c)) + ?h / 6.283185307179586 * dot(?n, ?c))
    then:
      - retract: "?f1"
  - name: tprl-hel-lifts
    description: "TPRL N at P roll A & HEL C at Q pitch H, the screw lifts the line -> FIX"
    when:
      - constraint: {body: "?b", code: TPRL, cv: "?n", point: "?p", roll: "?a"}
        as: ?f1
      - constraint: {body: "?b", code: HEL, cv: "?c", point: "?q", pitch: "?h"}
        as: ?f2
      - test: >-
          not (perpendicular(?c, cross(?a, ?n)) and
               zero(dot(?n, cross(sub(?q, ?p), ?c)) + ?h / 6.283185307179586 * dot(?n, ?c)))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: tprl-tprl-same
    description: "TPRL N1 at P1 roll A1 & TPRL N2 at P2 roll A2, the same line contact -> TPRL N1 at P1 roll A1"
    when:
      - constraint: {body: "?b", code: TPRL, cv: "?n1", point: "?p1", roll: "?a1"}
      - constraint: {body: "?b", code: TPRL, cv: "?n2", point: "?p2", roll: "?a2"}
        as: ?f2
      - test: parallel(?n1, ?n2) and parallel(?a1, ?a2) and zero(dot(sub(?p2, ?p1), cross(?a1, ?n1)))
    then:
      - retract: "?f2"
  - name: tprl-tprl-plane
    description: "TPRL N1 at P1 roll A1 & TPRL N2 at P2 roll A2, parallel normals, two lines -> TPR N1 (two lines hold a plane)"
    when:
      - constraint: {body: "?b", code: TPRL, cv: "?n1", point: "?p1", roll: "?a1"}
        as: ?f1
      - constraint: {body: "?b", code: TPRL, cv: "?n2", point: "?p2", roll: "?a2"}
        as: ?f2
      - test: >-
          parallel(?n1, ?n2) and
          not (parallel(?a1, ?a2) and zero(dot(sub(?p2, ?p1), cross(?a1, ?n1))))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: TPR, cv: "?n1"}}
  - name: tprl-rp-off-plane
    description: "TPRL N at P roll A & RP at Q, Q off the plane of the line and N -> RL N at Q (only the turn about the normal through Q keeps both)"
    when:
      - constraint: {body: "?b", code: TPRL, cv: "?n", point: "?p", roll: "?a"}
        as: ?f1
      - constraint: {body: "?b", code: RP, point: "?q"}
        as: ?f2
      - test: not zero(dot(sub(?q, ?p), cross(?a, ?n)))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: RL, cv: "?n", point: "?q"}}

  # -- RP, turning about a point Q (a sphere seated in a round hole's mouth) ------------
  - name: tpr-rp
    description: "TPR M & RP at Q -> RL M at Q (the one turn about Q a plane contact allows)"
    when:
      - constraint: {body: "?b", code: TPR, cv: "?m"}
        as: ?f1
      - constraint: {body: "?b", code: RP, point: "?q"}
        as: ?f2
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: RL, cv: "?m", point: "?q"}}
  - name: rp-tlr-through
    description: "RP at Q & TLR C at R, Q on the axis -> RL C at R"
    when:
      - constraint: {body: "?b", code: RP, point: "?q"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?c", point: "?r"}
        as: ?f2
      - test: on_line(?q, ?r, ?c)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: RL, cv: "?c", point: "?r"}}
  - name: rp-tlr-apart
    description: "RP at Q & TLR C at R, Q off the axis -> FIX"
    when:
      - constraint: {body: "?b", code: RP, point: "?q"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?c", point: "?r"}
        as: ?f2
      - test: not on_line(?q, ?r, ?c)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: rp-tl
    description: "RP & TL -> FIX (a slide moves the point turned about)"
    when:
      - constraint: {body: "?b", code: RP}
        as: ?f1
      - constraint: {body: "?b", code: TL}
        as: ?f2
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: rp-rl-through
    description: "RP at Q & RL C at R, Q on the axis -> RL C at R"
    when:
      - constraint: {body: "?b", code: RP, point: "?q"}
        as: ?f1
      - constraint: {body: "?b", code: RL, cv: "?c", point: "?r"}
      - test: on_line(?q, ?r, ?c)
    then:
      - retract: "?f1"
  - name: rp-rl-apart
    description: "RP at Q & RL C at R, Q off the axis -> FIX"
    when:
      - constraint: {body: "?b", code: RP, point: "?q"}
        as: ?f1
      - constraint: {body: "?b", code: RL, cv: "?c", point: "?r"}
        as: ?f2
      - test: not on_line(?q, ?r, ?c)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: rp-hel
    description: "RP & HEL -> FIX (a screw moves every point of its axis)"
    when:
      - constraint: {body: "?b", code: RP}
        as: ?f1
      - constraint: {body: "?b", code: HEL}
        as: ?f2
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX}}
  - name: rp-rp-same
    description: "RP at Q1 & RP at Q2, the same point -> RP at Q1"
    when:
      - constraint: {body: "?b", code: RP, point: "?q1"}
      - constraint: {body: "?b", code: RP, point: "?q2"}
        as: ?f2
      - test: zero(norm(sub(?q2, ?q1)))
    then:
      - retract: "?f2"
  - name: rp-rp-apart
    description: "RP at Q1 & RP at Q2, two points -> RL about the line through both (a rod between two ball joints)"
    when:
      - constraint: {body: "?b", code: RP, point: "?q1"}
        as: ?f1
      - constraint: {body: "?b", code: RP, point: "?q2"}
        as: ?f2
      - test: not zero(norm(sub(?q2, ?q1)))
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: RL, cv: "= unit(sub(?q2, ?q1))", point: "?q1"}}

  # -- what no code names: the exact reference ------------------------------------------
  - name: exact-fallback
    description: "two constraints no rule above reduces (a curved contact's meet no code names) -> the exact reference answers"
    salience: -10
    when:
      - constraint: {body: "?b"}
      - constraint: {body: "?b"}
      - not: {exact: {body: "?b"}}
    then:
      - assert: {exact: {body: "?b"}}
