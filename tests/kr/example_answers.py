"""The answers the examples in ``examples/`` should give: ground truth, worked out by hand.

Pure data for the CLI tests (nothing here is computed by the code under test).

- :data:`ANSWERS` -- ``kr dof FILE BODY [BODY...] --json``: for each file and set of
  bodies, the code, the constraint vector (its sign carries no meaning) and, for TLR,
  RL and HEL, a point on the axis (any point on that line will do); ``rules`` is
  ``"default"`` (the exact answer) or ``"paper"`` (the nine rules as published), given
  for the paper only where its answer differs. ``UNRESOLVED``: the nine rules cannot
  reduce the set to one constraint. Optional ``other_points``: where a rule may keep
  either of two constraints (rule 4's "TLR CV1 or TLR CV2" on offset parallel axes), the
  other axes that are equally the rule's answer; a point on any of them is right.
  Optional ``pitch``: for HEL, the travel per turn. The curved contacts: TPRP (a ball on a
  table: the plane's normal and a point on the normal line through the ball's centre),
  TPRL (a roller on a table: the normal, a point of the line it rolls about, anywhere in
  the plane of that line and the normal, and ``roll``, the line's direction), RP (a ball
  seated in a hole's mouth: its centre).
- :data:`SAVED_ANSWERS` -- the same as :data:`ANSWERS`, but of the state ``kr run FILE
  --save SAVED`` leaves (``kr dof SAVED BODY...``): the examples assembled from parts lying
  apart have no relations before their tasks.
- :data:`GROUP_ORDERS` -- ``kr groups FILE BODY --json``: the cooperative search order.
- :data:`RANGE_ANSWERS` -- ``kr range FILE BODY... --json``: for each freedom (slides
  first, in the order ``kr range`` lists them) how far each way goes (``plus``, ``minus``:
  a length or degrees; None unbounded) and what stops it (the stop's ``kind``); ``saved``
  for the state ``kr run FILE --save`` leaves. The joints' examples (``joints/``).
- :data:`TASK_OUTCOMES` -- ``kr run FILE --json``: each task's status (and, where given, the
  bodies of each motion it sent, and each motion's ``angle`` in degrees, signed and with
  its turns, and ``translation``, as hand-derived in the example's header).

Semantics (the brief): a joint -> its kind's code on the second body relative to the first
(revolute RL, prismatic TL, cylindrical TLR, planar TPR, spherical RP, screw HEL, fixed FIX),
its limits the ends of its range of motion; against -> TPR along the face normal (a cylinder's side on a plane ->
TPRL, a sphere on a plane -> TPRP); circular fit -> TLR along
the axis through the axis point; restricted fit -> RL; key -> TL; thread -> HEL with the
pitch; stationary -> STATIONARY; attached bodies and the parts of a rigid assembly form
one group whose constraints are their outside ones; relations inside a set moving
together are ignored. World axes: x right, y into the page, z up.
"""

from __future__ import annotations

X = [1.0, 0.0, 0.0]
Y = [0.0, 1.0, 0.0]
Z = [0.0, 0.0, 1.0]

ANSWERS: list[dict] = [
    # -- Fig. 5 ------------------------------------------------------------------
    dict(file="fig05.yaml", bodies=["B2"], rules="default", code="TL", cv=Y, point=None,
         note="TPR x (B1) and TPR z (B3) at right angles: rule 1, TL along x cross z"),
    dict(file="fig05.yaml", bodies=["B1"], rules="default", code="TPR", cv=X, point=None,
         note="one contact, B2's left face: TPR along its normal"),
    dict(file="fig05-b4.yaml", bodies=["B2"], rules="default", code="FIX", cv=None, point=None,
         note="three independent contact normals x, y, z leave no translation and no rotation"),
    dict(file="fig05-b4.yaml", bodies=["B2"], rules="paper", code="UNRESOLVED", cv=None, point=None,
         note="the paper says FIX but its rules cannot: TPR & TPR -> TL, then TL & TPR has no rule"),
    dict(file="fig05-b4.yaml", bodies=["B2", "B4"], rules="default", code="TL", cv=Y, point=None,
         note="B2-B4 ignored; B1 (x) and B3 (z) remain: TL along y"),
    dict(file="fig05-b4.yaml", bodies=["B2", "B3"], rules="default", code="TL", cv=Z, point=None,
         note="B2-B3 ignored; B1 (x) and B4 (y) remain: TL along z"),
    dict(file="fig05-b4.yaml", bodies=["B2", "B1"], rules="default", code="TL", cv=X, point=None,
         note="B2-B1 ignored; B3 (z) and B4 (y) remain: TL along x"),
    # -- Figs. 6, 7 --------------------------------------------------------------
    dict(file="fig06.yaml", bodies=["B1"], rules="default", code="TL", cv=Y, point=None,
         note="TPR z (B2 below) and TPR x (B3 at the left): rule 1, TL along z cross x"),
    dict(file="fig07a.yaml", bodies=["B1"], rules="default", code="TPR", cv=Z, point=None,
         note="contacts below and above, normals opposite: rule 2, TPR"),
    dict(file="fig07b.yaml", bodies=["B1"], rules="default", code="TPR", cv=Z, point=None,
         note="two supports under one face, normals the same: rule 2, TPR"),
    # -- Fig. 8 ------------------------------------------------------------------
    dict(file="fig08.yaml", bodies=["B1"], rules="default", code="FIX", cv=None, point=None,
         note="TLR z (peg B2) and TLR x (shaft in B3), not parallel: rule 3, FIX"),
    dict(file="fig08.yaml", bodies=["B1", "B2"], rules="default", code="TLR", cv=X, point=[0.0, 0.0, 15.0],
         note="the peg is carried along; only B1's shaft in B3 remains, axis y = 0, z = 15"),
    dict(file="fig08.yaml", bodies=["B1", "B3"], rules="default", code="TLR", cv=Z, point=[0.0, 0.0, 0.0],
         note="B3 is carried along; only the peg B2 in B1's hole remains, axis x = y = 0"),
    # -- Figs. 9, 10, 11 ---------------------------------------------------------
    dict(file="fig09.yaml", bodies=["B1"], rules="default", code="TLR", cv=Z, point=[0.0, 0.0, 0.0],
         note="one pin in two coaxial holes: rule 4, TLR (right here because the axes coincide)"),
    dict(file="fig10.yaml", bodies=["B1"], rules="default", code="RL", cv=Z, point=[0.0, 0.0, 0.0],
         note="contact normal parallel to the fit axis: rule 5, rotation about the hole's axis only"),
    dict(file="fig11a.yaml", bodies=["B1"], rules="default", code="TL", cv=X, point=None,
         note="fit axis x in the contact plane (CV1 . CV2 = 0): rule 6, TL along the axis"),
    dict(file="fig11b.yaml", bodies=["B1"], rules="default", code="FIX", cv=None, point=None,
         note="fit axis (0.6, 0, 0.8) oblique to the contact normal z: rule 6, FIX"),
    # -- Figs. 15, 17 ------------------------------------------------------------
    dict(file="fig15.yaml", bodies=["B2"], rules="default", code="FREE", cv=None, point=None,
         note="B2 moves with its attached B1; the group has no relation with anything outside"),
    dict(file="fig15.yaml", bodies=["B1"], rules="default", code="FREE", cv=None, point=None,
         note="the same attached group B1+B2, seen from B1"),
    dict(file="fig17.yaml", bodies=["B1"], rules="default", code="TPR", cv=Z, point=None,
         note="on B2 and under B3, both contact normals z: rule 2, TPR"),
    # -- hinge -------------------------------------------------------------------
    dict(file="hinge.yaml", bodies=["LEAF2"], rules="default", code="RL", cv=Z, point=[100.0, 0.0, 0.0],
         note="knuckle on the lower leaf (TPR z) and the pin through it (TLR z, coaxial): rule 5, RL about the pin"),
    dict(file="hinge.yaml", bodies=["PIN"], rules="default", code="RL", cv=Z, point=[100.0, 0.0, 0.0],
         note="restricted fit in LEAF1 (RL) and a coaxial fit in LEAF2 (TLR): RL about the pin"),
    dict(file="hinge.yaml", bodies=["PIN"], rules="paper", code="UNRESOLVED", cv=None, point=None,
         note="the paper has no rule for RL with TLR; exactly RL about the pin, the TLR adds nothing"),
    dict(file="hinge.yaml", bodies=["LEAF2", "PIN"], rules="default", code="RL", cv=Z, point=[100.0, 0.0, 0.0],
         note="outside: PIN's restricted fit in LEAF1 (RL) and LEAF2 on LEAF1 (TPR z): RL about the pin"),
    dict(file="hinge.yaml", bodies=["LEAF2", "PIN"], rules="paper", code="UNRESOLVED", cv=None, point=None,
         note="no rule for RL with TPR; exactly RL about the pin (rotation about a normal's parallel is allowed)"),
    dict(file="hinge.yaml", bodies=["LEAF1"], rules="default", code="STATIONARY", cv=None, point=None,
         note="attached to the stationary FRAME: rule 7"),
    # -- drawer ------------------------------------------------------------------
    dict(file="drawer.yaml", bodies=["DRAWER"], rules="default", code="TL", cv=X, point=None,
         note="two parallel rods 60 apart (TLR x at y = 30 and at y = -30): turning about one "
              "moves the other's hole off its rod, so TL along x"),
    dict(file="drawer.yaml", bodies=["DRAWER"], rules="paper", code="TLR", cv=X, point=[0.0, 30.0, 0.0],
         other_points=[[0.0, -30.0, 0.0]],
         note="the paper is wrong here: rule 4 looks only at directions and keeps TLR (point: the "
              "first listed rod's axis, ROD1 at y = 30; ROD2's at y = -30 is rule 4's other choice); exactly TL"),
    dict(file="drawer.yaml", bodies=["ROD1"], rules="default", code="STATIONARY", cv=None, point=None,
         note="a part of the rigid CABINET, which is stationary: the group is stationary"),
    # -- piston ------------------------------------------------------------------
    dict(file="piston.yaml", bodies=["PISTON"], rules="default", code="FIX", cv=None, point=None,
         note="bore (TLR z) and wrist pin (TLR y) not parallel: rule 3, FIX"),
    dict(file="piston.yaml", bodies=["ROD"], rules="default", code="TL", cv=Y, point=None,
         note="wrist pin (TLR y at z = 100) and crank pin (TLR y at z = 40), parallel but 60 apart: TL along y"),
    dict(file="piston.yaml", bodies=["ROD"], rules="paper", code="TLR", cv=Y, point=[0.0, 0.0, 100.0],
         other_points=[[0.0, 0.0, 40.0]],
         note="the paper is wrong: rule 4 ignores the offset (point: the first listed pin, the wrist pin; "
              "the crank pin's axis at z = 40 is its other choice); exactly TL"),
    dict(file="piston.yaml", bodies=["CRANK"], rules="default", code="TL", cv=Y, point=None,
         note="crank pin (TLR y at z = 40) and journal (TLR y at z = 15), parallel, 25 apart: TL along y"),
    dict(file="piston.yaml", bodies=["CRANK"], rules="paper", code="TLR", cv=Y, point=[0.0, 0.0, 40.0],
         other_points=[[0.0, 0.0, 15.0]],
         note="the paper is wrong: rule 4 keeps TLR (point: the first listed, the crank pin; the "
              "journal at z = 15 is its other choice); exactly TL"),
    dict(file="piston.yaml", bodies=["ROD", "CRANK"], rules="default", code="TL", cv=Y, point=None,
         note="outside: wrist pin (TLR y at z = 100) and journal (TLR y at z = 15): TL along y"),
    dict(file="piston.yaml", bodies=["ROD", "CRANK"], rules="paper", code="TLR", cv=Y, point=[0.0, 0.0, 100.0],
         other_points=[[0.0, 0.0, 15.0]],
         note="the paper is wrong: rule 4 keeps TLR (point: the wrist pin, listed first; the "
              "journal at z = 15 is its other choice); exactly TL"),
    dict(file="piston.yaml", bodies=["PISTON", "ROD", "CRANK"], rules="default", code="FIX", cv=None, point=None,
         note="outside: bore (TLR z) and journal (TLR y): rule 3, FIX; the slider-crank's one DOF "
              "is not a motion of a rigid set"),
    dict(file="piston.yaml", bodies=["ENGINE"], rules="default", code="STATIONARY", cv=None, point=None,
         note="declared stationary: rule 7"),
    # -- bolt --------------------------------------------------------------------
    dict(file="bolt.yaml", bodies=["BOLT"], rules="default", code="HEL", cv=Z, point=[0.0, 0.0, 0.0],
         note="thread in the nut (HEL, pitch 1.5) and a coaxial fit in the plate (TLR): the screw motion"),
    dict(file="bolt.yaml", bodies=["BOLT"], rules="paper", code="UNRESOLVED", cv=None, point=None,
         note="the paper has no rule for HEL; exactly HEL about the bolt's axis"),
    dict(file="bolt.yaml", bodies=["NUT"], rules="default", code="FIX", cv=None, point=None,
         note="the screw motion (HEL) needs translation along z that the contact with the plate (TPR z) forbids"),
    dict(file="bolt.yaml", bodies=["NUT"], rules="paper", code="UNRESOLVED", cv=None, point=None,
         note="no rule for HEL with TPR; exactly FIX"),
    dict(file="bolt.yaml", bodies=["BOLT", "NUT"], rules="default", code="RL", cv=Z, point=[0.0, 0.0, 0.0],
         note="thread ignored; bolt in the plate's hole (TLR z) and nut on the plate (TPR z): rule 5, RL"),
    # -- keyed -------------------------------------------------------------------
    dict(file="keyed.yaml", bodies=["BAR"], rules="default", code="TL", cv=Z, point=None,
         note="a rectangular tenon in a matching slot: a key, TL along the slot's axis"),
    # -- bolted joint, the nut on its thread ------------------------------------------
    dict(file="bolted-joint-nut.yaml", bodies=["NUT"], rules="default", code="HEL", cv=Z, point=[0.0, 0.0, 0.0],
         pitch=1.25, note="the nut's only relation is its thread on the shank: HEL about the bolt's axis, pitch 1.25"),
    dict(file="bolted-joint-nut.yaml", bodies=["BOLT"], rules="default", code="FIX", cv=None, point=None,
         note="the head on TOP (TPR z) and the fits (TLR z) leave RL; the thread's HEL needs the travel "
              "along z that RL forbids: FIX"),
    dict(file="bolted-joint-nut.yaml", bodies=["BOLT"], rules="paper", code="UNRESOLVED", cv=None, point=None,
         note="the paper has no rule for HEL with RL; exactly FIX"),
    dict(file="bolted-joint-nut.yaml", bodies=["TOP"], rules="default", code="RL", cv=Z, point=[0.0, 0.0, 0.0],
         note="on BASE (TPR z) round the shank (TLR z, coaxial): rule 5, RL about the bolt"),
    dict(file="bolted-joint-nut.yaml", bodies=["BOLT", "NUT"], rules="default", code="RL", cv=Z,
         point=[0.0, 0.0, 0.0],
         note="thread ignored; the shank in both holes (TLR z) and the head on TOP (TPR z): rule 5, RL"),
    # -- door past its frame --------------------------------------------------------
    dict(file="door-past-frame.yaml", bodies=["DOOR"], rules="default", code="RL", cv=Z, point=[0.0, 0.0, 0.0],
         note="the pin in both knuckles (TLR z, coaxial) and K1 on the frame's knuckle (TPR z): rule 5, RL"),
    dict(file="door-past-frame.yaml", bodies=["LEAF"], rules="default", code="RL", cv=Z, point=[0.0, 0.0, 0.0],
         note="a part of the rigid DOOR: the door's answer"),
    # -- roller: a cylinder lying on a table ----------------------------------------
    dict(file="roller.yaml", bodies=["ROLLER"], rules="default", code="TPRL", cv=Z, point=[0.0, 0.0, 0.0], roll=X,
         note="its side on the top along the x axis: slides in the plane, turns about z, rolls about the "
              "contact line (or, with a slide, about its own axis 10 above it)"),
    dict(file="roller.yaml", bodies=["TABLE"], rules="default", code="STATIONARY", cv=None, point=None,
         note="declared stationary"),
    # -- curved: a side on a parallel side, a sphere on a side, a sphere on a sphere ------
    dict(file="curved/contacts.yaml", bodies=["ROLL"], rules="default", code="TPRL", cv=Z, point=[0.0, 0.0, 20.0], roll=X,
         note="its side on the log's, parallel, along z = 20: slides in the plane, turns about z, rolls about x"),
    dict(file="curved/contacts.yaml", bodies=["MARBLE"], rules="default", code="TPRP", cv=Y, point=[-30.0, 14.0, 10.0],
         note="on the log's side at (-30, 10, 10), the normal along y: turns about its centre, slides in x and z"),
    dict(file="curved/contacts.yaml", bodies=["PEBBLE"], rules="default", code="TPRP", cv=Z, point=[80.0, 0.0, 13.0],
         note="on the ball at (80, 0, 10), on the line of the centres"),
    dict(file="curved/contacts.yaml", bodies=["BALL"], rules="default", code="TPRP", cv=Z, point=[80.0, 0.0, 5.0],
         note="the floor and the pebble forbid one motion: a force along the vertical through (80, 0)"),
    # -- ball: a sphere on a table ----------------------------------------------------
    dict(file="ball.yaml", bodies=["BALL"], rules="default", code="TPRP", cv=Z, point=[20.0, 10.0, 5.0],
         note="its surface on the top at (20, 10, 0): slides in the plane, turns about any axis through its "
              "centre (20, 10, 5), on the normal line through the contact point"),
    dict(file="ball.yaml", bodies=["TABLE"], rules="default", code="STATIONARY", cv=None, point=None,
         note="declared stationary"),
    dict(file="ball.yaml", bodies=["SEAT"], rules="default", code="RP", cv=None, point=[-40.0, 0.0, 14.0],
         note="seated on the rim of a round mouth of radius 3, its centre 4 above it on the axis: turns only, "
              "about its centre"),
    # -- gears and belts: a train of two gears and a pulley on revolute joints -----------
    dict(file="gears/train.yaml", bodies=["G1"], rules="default", code="FIX", cv=None, point=None,
         note="its joint's turn about z moves the mesh's pitch point (20, 0, 0) across the line of centres"),
    dict(file="gears/train.yaml", bodies=["G2"], rules="default", code="FIX", cv=None, point=None,
         note="its joint's turn about z through (30, 0, 0) moves the pitch point (20, 0, 0) along y"),
    dict(file="gears/train.yaml", bodies=["G1", "G2", "P3"], rules="default", code="FIX", cv=None, point=None,
         note="as one rigid body nothing turns about three axes at once; they turn with each other instead"),
    dict(file="gears/bevel.yaml", bodies=["PINION"], rules="default", code="FIX", cv=None, point=None,
         note="its turn about x moves the pitch point (-30, -15, 0) along z, across the axes' plane"),
    # -- joints: a hinge, a slide, an arm, a ball joint, a lead screw ------------------
    dict(file="joints/door-hinge.yaml", bodies=["DOOR"], rules="default", code="RL", cv=Z, point=[5.0, 0.0, 0.0],
         note="a revolute joint about z through the frame's edge (5, 0, 0): RL"),
    dict(file="joints/door-hinge.yaml", bodies=["FRAME"], rules="default", code="STATIONARY", cv=None, point=None,
         note="declared stationary"),
    dict(file="joints/slider.yaml", bodies=["CART"], rules="default", code="TL", cv=X, point=None,
         note="a prismatic joint along x: TL"),
    dict(file="joints/slider.yaml", bodies=["RAIL"], rules="default", code="STATIONARY", cv=None, point=None,
         note="declared stationary"),
    dict(file="joints/kinds.yaml", bodies=["SLEEVE"], rules="default", code="TLR", cv=Z, point=[-60.0, 0.0, 0.0],
         note="a cylindrical joint about and along z through (-60, 0, 5): TLR"),
    dict(file="joints/kinds.yaml", bodies=["PUCK"], rules="default", code="TPR", cv=Z, point=None,
         note="a planar joint in the plane z = 5: TPR"),
    dict(file="joints/kinds.yaml", bodies=["BRACKET"], rules="default", code="FIX", cv=None, point=None,
         note="a fixed joint to the stationary base: FIX"),
    dict(file="joints/arm.yaml", bodies=["L3"], rules="default", code="RL", cv=Z, point=[180.0, 0.0, 0.0],
         note="the last link: its own joint, about z at L2's end (x = 180)"),
    dict(file="joints/arm.yaml", bodies=["L2"], rules="default", code="FIX", cv=None, point=None,
         note="RL about x = 100 (to L1) and RL about x = 180 (to L3, held): parallel axes apart, FIX"),
    dict(file="joints/arm.yaml", bodies=["L1"], rules="default", code="FIX", cv=None, point=None,
         note="RL about the origin (to the base) and RL about x = 100 (to L2, held): FIX"),
    dict(file="joints/arm.yaml", bodies=["L2", "L3"], rules="default", code="RL", cv=Z, point=[100.0, 0.0, 0.0],
         note="L2-L3 inside the set; outside only L1-L2's joint: RL about x = 100"),
    dict(file="joints/arm.yaml", bodies=["L1", "L2", "L3"], rules="default", code="RL", cv=Z,
         point=[0.0, 0.0, 0.0], note="outside only the base's joint: RL about z through the origin"),
    dict(file="joints/ball-joint.yaml", bodies=["STICK"], rules="default", code="RP", cv=None,
         point=[0.0, 0.0, 10.0], note="a spherical joint: turns about any axis through its centre, (0, 0, 10)"),
    dict(file="joints/ball-joint.yaml", bodies=["SOCKET"], rules="default", code="STATIONARY", cv=None, point=None,
         note="declared stationary"),
    dict(file="joints/lead-screw.yaml", bodies=["NUT"], rules="default", code="HEL", cv=Z, point=[0.0, 0.0, 0.0],
         pitch=2.0, note="a screw joint about z through the origin, 2 per turn: HEL"),
    dict(file="joints/lead-screw.yaml", bodies=["SCREW"], rules="default", code="STATIONARY", cv=None, point=None,
         note="declared stationary"),
]

SAVED_ANSWERS: list[dict] = [
    # -- roller, rolled one turn along y and slid 40 along x --------------------------
    dict(file="curved/contacts.yaml", bodies=["ROLL"], rules="default", code="TPRL", cv=Z, point=[30.0, 0.0, 20.0], roll=X,
         note="spun a half turn and slid 30 along the log: the same contact line"),
    dict(file="curved/contacts.yaml", bodies=["MARBLE"], rules="default", code="TPRP", cv=Y, point=[-40.0, 14.0, 10.0],
         note="slid 10 along -x on the log's side"),
    dict(file="roller.yaml", bodies=["ROLLER"], rules="default", code="TPRL", cv=Z, point=[40.0, 62.831853, 0.0],
         roll=X, note="one turn rolls it 2 pi r = 62.831853 along y; it lies on the top along the line y = 62.831853"),
    # -- bolted joint: plates, bolt and nut assembled, the nut on the bolt by a fit ------
    dict(file="bolted-joint.yaml", bodies=["NUT"], rules="default", code="RL", cv=Z, point=[0.0, 0.0, 0.0],
         note="on the shank (TLR z) and against BASE's underside (TPR z): rule 5, RL"),
    dict(file="bolted-joint.yaml", bodies=["TOP"], rules="default", code="RL", cv=Z, point=[0.0, 0.0, 0.0],
         note="between BASE and the head (TPR z) round the shank (TLR z): RL"),
    dict(file="bolted-joint.yaml", bodies=["BOLT"], rules="default", code="RL", cv=Z, point=[0.0, 0.0, 0.0],
         note="the head on TOP (TPR z), the shank in the holes and the nut (TLR z): RL"),
    dict(file="bolted-joint.yaml", bodies=["BOLT", "NUT", "TOP"], rules="default", code="RL", cv=Z,
         point=[0.0, 0.0, 0.0],
         note="outside: on BASE, under BASE (TPR z) and in BASE's hole (TLR z): RL"),
    # -- door: hung and shut against its stop ---------------------------------------
    dict(file="door.yaml", bodies=["DOOR"], rules="default", code="FIX", cv=None, point=None,
         note="RL about the pin, and the leaf's back on the stop (TPR y, not along the pin): FIX"),
    # -- gearbox ------------------------------------------------------------------------
    dict(file="gearbox.yaml", bodies=["SHAFT"], rules="default", code="TL", cv=X, point=None,
         note="two coaxial bearings (TLR x) and the key in its keyway (TL x): TL along the axis"),
    dict(file="gearbox.yaml", bodies=["GEAR"], rules="default", code="TL", cv=X, point=None,
         note="as the shaft: its bore on the shaft (TLR x) and its slot on the key (TL x)"),
    dict(file="gearbox.yaml", bodies=["KEY"], rules="default", code="TL", cv=X, point=None,
         note="a key in the keyway and in the gear's slot, both along x: TL"),
    dict(file="gearbox.yaml", bodies=["SHAFT", "KEY", "GEAR"], rules="default", code="TLR", cv=X,
         point=[0.0, 0.0, 0.0],
         note="outside: the shaft in the two bearings (TLR x, coaxial): turns and slides (no shoulders)"),
    dict(file="gearbox.yaml", bodies=["BRG1"], rules="default", code="TLR", cv=X, point=[0.0, 0.0, 0.0],
         note="in its bore (TLR x) and round the shaft (TLR x), coaxial: TLR"),
    # -- joints, after their tasks ------------------------------------------------------
    dict(file="joints/door-hinge.yaml", bodies=["DOOR"], rules="default", code="RL", cv=Z, point=[5.0, 0.0, 0.0],
         note="open at 110 deg: the hinge's axis has not moved"),
    dict(file="joints/slider.yaml", bodies=["CART"], rules="default", code="TL", cv=X, point=None,
         note="slid 60: still TL along x"),
    dict(file="joints/kinds.yaml", bodies=["SLEEVE"], rules="default", code="TLR", cv=Z, point=[-60.0, 0.0, 0.0],
         note="turned 45 and slid 30 along its own axis: the same axis"),
    dict(file="joints/kinds.yaml", bodies=["PUCK"], rules="default", code="TPR", cv=Z, point=None,
         note="turned and slid in its plane: the same plane"),
    dict(file="joints/arm.yaml", bodies=["L3"], rules="default", code="RL", cv=Z, point=[29.294476, 163.876606, 0.0],
         note="L2-L3's joint (180, 0) turned 45 about (100, 0), then 60 about the origin"),
    dict(file="joints/arm.yaml", bodies=["L2", "L3"], rules="default", code="RL", cv=Z,
         point=[50.0, 86.60254, 0.0], note="L1-L2's joint (100, 0) turned 60 about the origin"),
    dict(file="joints/ball-joint.yaml", bodies=["STICK"], rules="default", code="RP", cv=None,
         point=[0.0, 0.0, 10.0], note="tilted and turned about its centre, which stays"),
    dict(file="joints/lead-screw.yaml", bodies=["NUT"], rules="default", code="HEL", cv=Z, point=[0.0, 0.0, 0.0],
         pitch=2.0, note="8 turns along: the same helix"),
]

GROUP_ORDERS: list[dict] = [
    dict(file="fig17.yaml", body="B1", order=[
        ["B1"],
        ["B1", "B2"],
        ["B1", "B3"],
        ["B1", "B2", "B3"],
        ["B1", "B2", "B4"],
        ["B1", "B2", "B5"],
        ["B1", "B2", "B3", "B4"],
        ["B1", "B2", "B3", "B5"],
        ["B1", "B2", "B4", "B5"],  # the set the paper's list leaves out, in its place
        ["B1", "B2", "B3", "B4", "B5"],
    ]),
]

RANGE_ANSWERS: list[dict] = [
    dict(file="joints/door-hinge.yaml", bodies=["DOOR"], saved=False, ways=[(110, "joint-limit", 0, "joint-limit")],
         note="shut at 0, opens to 110"),
    dict(file="joints/door-hinge.yaml", bodies=["DOOR"], saved=True, ways=[(0, "joint-limit", 110, "joint-limit")],
         note="open at 110: it may only shut"),
    dict(file="joints/slider.yaml", bodies=["CART"], saved=False, ways=[(100, "joint-limit", 20, "joint-limit")],
         note="at 20 of 0 to 120"),
    dict(file="joints/slider.yaml", bodies=["CART"], saved=True, ways=[(40, "joint-limit", 80, "joint-limit")],
         note="at 80 of 0 to 120"),
    dict(file="joints/arm.yaml", bodies=["L3"], saved=False, ways=[(150, "joint-limit", 150, "joint-limit")],
         note="L2-L3 at 0 of -150 to 150"),
    dict(file="joints/arm.yaml", bodies=["L1", "L2", "L3"], saved=False,
         ways=[(90, "joint-limit", 90, "joint-limit")], note="BASE-L1 at 0 of -90 to 90"),
    dict(file="joints/arm.yaml", bodies=["L1", "L2", "L3"], saved=True,
         ways=[(30, "joint-limit", 150, "joint-limit")], note="BASE-L1 at 60 of -90 to 90"),
    dict(file="joints/ball-joint.yaml", bodies=["STICK"], saved=False,
         ways=[(None, "unbounded", None, "unbounded")] * 3, note="a whole turn about x, y and z: no limits"),
    dict(file="curved/contacts.yaml", bodies=["MARBLE"], saved=False,
         ways=[(79.999999, "face-edge", 19.999999, "face-edge"), (0.005291, "face-edge", 0.005291, "face-edge")]
         + [(None, "unbounded", None, "unbounded")] * 3,
         note="the contact point along the log's side to its ends (less the tolerance, as every face edge); "
              "across it, off the curve by the tolerance"),
    dict(file="joints/kinds.yaml", bodies=["SLEEVE"], saved=False,
         ways=[(50, "joint-limit", 0, "joint-limit"), (90, "joint-limit", 90, "joint-limit")],
         note="at slide 0 of 0 to 50, turn 0 of -90 to 90"),
    dict(file="joints/kinds.yaml", bodies=["SLEEVE"], saved=True,
         ways=[(20, "joint-limit", 30, "joint-limit"), (45, "joint-limit", 135, "joint-limit")],
         note="at slide 30, turn 45"),
    dict(file="joints/kinds.yaml", bodies=["PUCK"], saved=False,
         ways=[(45, "collision", 40, "collision"), (None, "unbounded", None, "unbounded"),
               (None, "unbounded", None, "unbounded")],
         note="the bracket 45 along +x, the sleeve 40 along -x; nothing along y; a whole turn"),
    dict(file="joints/lead-screw.yaml", bodies=["NUT"], saved=False, ways=[(7200, "joint-limit", 0, "joint-limit")],
         note="20 turns from its lower limit, at it"),
    dict(file="joints/lead-screw.yaml", bodies=["NUT"], saved=True,
         ways=[(4320, "joint-limit", 2880, "joint-limit")], note="at 2880 of 0 to 7200"),
]

TASK_OUTCOMES: list[dict] = [
    dict(file="gears/train.yaml", statuses=["done", "done", "refused"],
         motions=[[["G1"], ["G2"], ["P3"]], [["P3"], ["G1"], ["G2"]], []],
         angles=[[90, -180, 45], [-90, -180, 360], []],
         note="G1 turned 90: G2 -2 times as far, P3 half as far; P3 turned -90: G1 -180, G2 360, every turn; "
              "G2 cannot slide up: its joint, and no set of neighbours can"),
    dict(file="gears/bevel.yaml", statuses=["done"], motions=[[["PINION"], ["WHEEL"]]],
         note="the pinion turned 90 about x: the wheel 45 about -y (the other way, half as far)"),
    dict(file="fig17.yaml", statuses=["done"], motions=[[["B1"], ["B1", "B2", "B3", "B4", "B5"]]],
         note="B1 alone slides (10, 0, 0) in its TPR z; the lift (0, 0, 5) needs all five: each smaller "
              "set keeps a contact with normal z (paper Fig. 17: partly alone, partly with neighbours)"),
    dict(file="fig15.yaml", statuses=["refused"],
         note="B2 against B1 while B1 is attached to B2: B1 moves along, no progress, never possible"),
    dict(file="drawer.yaml", statuses=["done"],
         note="the drawer pulled out 20 along -x: its TL; the rods stay 40 deep in the through holes"),
    dict(file="hinge.yaml", statuses=["done"],
         note="LEAF2 swung 90 degrees about the pin's axis: its RL; the knuckle faces still overlap"),
    dict(file="bolted-joint.yaml", statuses=["done"] * 6,
         motions=[[["TOP"]], [["BOLT", "HEAD", "SHANK"]], [["BOLT", "HEAD", "SHANK"]], [], [["NUT"]], [["NUT"]]],
         angles=[[0], [0], [0], [], [0], [0]],
         translations=[[[0, 0, -20]], [[0, 0, -63]], [[0, 0, -2]], [], [[-30, 0, 15]], [[0, 0, 16]]],
         note="TOP on BASE; the bolt through both plates, its head on TOP; the nut onto the shank and "
              "slid up to BASE's underside (an insert makes a fit, so it slides)"),
    dict(file="bolted-joint-nut.yaml", statuses=["done", "done"], motions=[[["NUT"]], [["NUT"]]],
         angles=[[720], [180]], translations=[[[0, 0, 2.5]], [[0, 0, 0.625]]],
         note="2 turns at pitch 1.25 (720 deg, 2.5 up), then the last 0.625 = half a turn (180 deg): "
              "the gap of 2.5 pitches, all of it turned, none slid"),
    dict(file="door.yaml", statuses=["done"] * 5, motions=[[["DOOR", "K1", "K2", "LEAF"]], [],
                                                          [["DOOR", "K1", "K2", "LEAF"]],
                                                          [["DOOR", "K1", "K2", "LEAF"]],
                                                          [["DOOR", "K1", "K2", "LEAF"]]],
         angles=[[0], [], [0], [-90], [90]], translations=[[[0, 0, -99]], [], [[0, 0, -1]], [[0, 0, 0]], [[0, 0, 0]]],
         note="down the pin 99 + 1, swung open -90, and shut against the stop by +90 about the pin (its RL)"),
    dict(file="door-past-frame.yaml", statuses=["refused", "done", "refused"],
         motions=[[], [["DOOR", "K1", "K2", "LEAF"]], []], angles=[[], [-110], []], translations=[[], [[0, 0, 0]], []],
         note="the leaf meets the jamb's corner at -111.09 deg: a whole turn is refused, -110 is done, "
              "2 more (to -112) refused"),
    dict(file="roller.yaml", statuses=["done", "done"], motions=[[["ROLLER"], ["ROLLER"]], [["ROLLER"]]],
         translations=[[[0, 0, 0], [0, 62.831853, 0]], [[40, 0, 0]]],
         note="the roll: -360 deg about its own axis (its TPRL holds a turn about the line 10 above the "
              "contact), then the slide 2 pi r along y, two motions; then 40 along its axis"),
    dict(file="joints/door-hinge.yaml", statuses=["done", "done", "refused"], motions=[[["DOOR"]], [["DOOR"]], []],
         angles=[[90], [20], []], translations=[[[0, 0, 0]], [[0, 0, 0]], []],
         note="opened 90, then 20 more to the limit 110; 10 more would pass it"),
    dict(file="joints/slider.yaml", statuses=["done", "refused", "refused"], motions=[[["CART"]], [], []],
         translations=[[[60, 0, 0]], [], []], note="60 along x (20 -> 80); 50 more passes 120; a lift is no slide"),
    dict(file="curved/contacts.yaml", statuses=["done", "done", "done", "done", "refused"],
         motions=[[["ROLL"]], [["ROLL"]], [["MARBLE"]], [["PEBBLE"]], []],
         note="ROLL spins about its own axis and slides along the log; MARBLE slides along it; PEBBLE turns "
              "about the vertical through it; ROLL may not lift off the log"),
    dict(file="joints/kinds.yaml", statuses=["done", "refused", "done", "refused", "refused"],
         motions=[[["SLEEVE"]], [], [["PUCK"]], [], []], angles=[[45], [], [90], [], []],
         note="the sleeve turned 45 and slid 30; 30 more passes the slide's 50; the puck turned and slid in "
              "its plane; a lift is no planar motion; the bracket is fixed to the stationary base"),
    dict(file="joints/arm.yaml", statuses=["done", "done", "done", "refused"],
         motions=[[["L3"]], [["L2", "L3"]], [["L1", "L2", "L3"]], []], angles=[[90], [45], [60], []],
         translations=[[[0, 0, 0]], [[0, 0, 0]], [[0, 0, 0]], []],
         note="L3 alone about its joint; L2 with L3 about theirs; about the base's joint all three; 40 more "
              "passes BASE-L1's limit 90"),
    dict(file="joints/ball-joint.yaml", statuses=["done", "done", "refused"], motions=[[["STICK"]], [["STICK"]], []],
         note="tilted 30 about x and turned 90 about z through its centre; a lift is refused"),
    dict(file="joints/lead-screw.yaml", statuses=["done", "done", "refused"], motions=[[["NUT"]], [["NUT"]], []],
         angles=[[3600], [-720], []], translations=[[[0, 0, 20]], [[0, 0, -4]], []],
         note="10 turns up 20, 2 back down 4; 13 more would be 7560 deg, past 7200"),
    dict(file="gearbox.yaml", statuses=["done"] * 7,
         motions=[[["BRG1"]], [["BRG2"]], [["SHAFT"]], [], [["KEY"]], [["GEAR"]], []],
         angles=[[0], [0], [0], [], [0], [0], []],
         translations=[[[-20, 0, 0]], [[20, 0, 0]], [[-125, 0, 0]], [], [[-37, 0, 0]], [[-67.5, 0, 0]], []],
         note="bearings into their bores, the shaft through both, the key into its keyway, the gear onto "
              "shaft and key; the second fits of the shaft and the gear need no motion"),
]
