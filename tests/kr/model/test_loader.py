"""Tests of kr.model.loader: every part of the format loads; every problem has its message and place."""

from __future__ import annotations

import copy
import re
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.errors import KRError, LoadError, Problem, UnknownNameError
from kr.geometry.tolerance import DEFAULT, Tolerance
from kr.geometry.transforms import transform_from_axis_angle_point, transform_from_xyz_rpy
from kr.model.assembly import AssemblyModel
from kr.model.loader import load_assembly, parse_assembly, parse_task
from kr.model.poses import motion_from_rotation
from kr.model.tasks import Break, EstablishAgainst, Insert, Move
from kr.model.writer import dump_assembly

HEAD = "assembly: t\nobjects:\n"
AB = ("  A: {shape: block, size: [10, 10, 10]}\n"
      "  B: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 10]}}\n")
PEG = ("  S: {shape: cylinder, radius: 2, length: 10, pose: {xyz: [0, 0, 7]}}\n"
       "  H:\n"
       "    shape: block\n"
       "    size: [10, 10, 10]\n"
       "    features:\n"
       "      h: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 2, depth: 5}\n"
       "      k: {kind: hole, at: [3, 0, 5], axis: [0, 0, 1], profile: {rect: [2, 1]}, depth: 5}\n")
#: Small files, each wrong in one way or a few; the problems they give are in EXPECTED.
CASES = {
 "not-a-mapping": "- 1\n",
 "empty": "",
 "syntax": "assembly: [\n",
 "duplicate-key": "assembly: t\nassembly: u\nobjects: {}\n",
 "top-keys": "assembly: t\nobject: {}\n",
 "format-other": "format: 2\nassembly: t\nobjects: {A: 3}\n",
 "format-text": "format: '1'\nassembly: t\nobjects: {}\n",
 "format-flag": "assembly: t\nformat: true\nobjects: {}\n",
 "name": "assembly: ''\nobjects: {}\n",
 "tolerance-not-mapping": "assembly: t\ntolerance: 1\nobjects: {}\n",
 "tolerance-values": "assembly: t\ntolerance: {linear: 0, angular: x, relative: 1}\nobjects: {}\n",
 "objects-not-mapping": "assembly: t\nobjects: [A]\n",
 "object-not-mapping": HEAD + "  A: 3\n",
 "object-name": HEAD + "  A.1: {shape: block, size: [1, 1, 1]}\n",
 "missing-shape": HEAD + "  A: {size: [1, 1, 1]}\n",
 "bad-shape": HEAD + "  A: {shape: cone, radius: 1}\n",
 "unknown-object-key": HEAD + "  A: {shape: block, size: [1, 1, 1], colour: red}\n",
 "missing-size": HEAD + "  A: {shape: block}\n  C: {shape: cylinder, radius: 1}\n",
 "size-values": HEAD + "  A: {shape: block, size: [1, -1, x]}\n  C: {shape: block, size: [1, 1]}\n",
 "cylinder-values": HEAD + "  C: {shape: cylinder, radius: 0, length: true}\n",
 "stationary": HEAD + "  A: {shape: block, size: [1, 1, 1], stationary: yes please}\n",
 "duplicate-object": HEAD + "  A: {shape: block, size: [1, 1, 1]}\n  G:\n    parts:\n      A: {shape: block, size: [1, 1, 1]}\n",
 "assembly-keys": HEAD + "  G: {shape: assembly, size: [1, 1, 1]}\n",
 "assembly-lists": HEAD + "  G: {parts: [P]}\n  H:\n    parts: {P: {shape: block, size: [1, 1, 1]}}\n    relations: {attached: [P, G]}\n",
 "pose-not-mapping": HEAD + "  A: {shape: block, size: [1, 1, 1], pose: [0, 0, 1]}\n",
 "pose-keys": HEAD + "  A: {shape: block, size: [1, 1, 1], pose: {xyz: [0, 0], rpy: [0, 0, 0], scale: 2}}\n",
 "pose-both": HEAD + "  A: {shape: block, size: [1, 1, 1], pose: {xyz: [0, 0, 0], matrix: []}}\n",
 "matrix-shape": HEAD + "  A: {shape: block, size: [1, 1, 1], pose: {matrix: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]}}\n",
 "matrix-row": HEAD + "  A: {shape: block, size: [1, 1, 1], pose: {matrix: [[1, 0, 0, 0], [0, 1, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}}\n",
 "matrix-not-orthonormal": HEAD + "  A: {shape: block, size: [1, 1, 1], pose: {matrix: [[1, 0, 0, 0], [0, 0.9, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}}\n",
 "matrix-reflection": HEAD + "  A: {shape: block, size: [1, 1, 1], pose: {matrix: [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}}\n",
 "matrix-last-row": HEAD + "  A: {shape: block, size: [1, 1, 1], pose: {matrix: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]]}}\n",
 "features-not-mapping": HEAD + "  A: {shape: block, size: [1, 1, 1], features: [h]}\n",
 "feature-not-mapping": HEAD + "  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n      h: hole\n",
 "feature-kind": HEAD + "  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n      h: {kind: slot, at: [0, 0, 0]}\n      g: {at: [0, 0, 0]}\n",
 "feature-keys": HEAD + "  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n      f: {kind: face, at: [0, 0, 0], axis: [0, 0, 1]}\n",
 "feature-builtin-name": HEAD + "  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n      top: {kind: face, at: [0, 0, 0], normal: [0, 0, 1]}\n",
 "feature-name": HEAD + "  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n      a b: {kind: face, at: [0, 0, 0], normal: [0, 0, 1]}\n",
 "feature-vectors": HEAD + "  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n      f: {kind: face, at: [0, 0], normal: [0, 0, 0]}\n      g: {kind: face, at: [0, 0, 0], normal: [0, 0, 0]}\n",
 "feature-xdir": HEAD + "  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n      f: {kind: face, at: [0, 0, 0], normal: [0, 0, 1], xdir: [1, 0, 1]}\n",
 "face-extent-and-radius": HEAD + "  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n      f: {kind: face, at: [0, 0, 0], normal: [0, 0, 1], extent: [1, 1], radius: 1}\n      g: {kind: face, at: [0, 0, 0], normal: [0, 0, 1], extent: [1, 0]}\n",
 "hole-depth": HEAD + "  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n      h: {kind: hole, at: [0, 0, 0], axis: [0, 0, 1], radius: 1}\n      g: {kind: hole, at: [0, 0, 0], axis: [0, 0, 1], radius: 1, depth: -2, through: 1}\n",
 "hole-profile": HEAD + "  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n      h: {kind: hole, at: [0, 0, 0], axis: [0, 0, 1], depth: 1}\n      g: {kind: hole, at: [0, 0, 0], axis: [0, 0, 1], radius: 1, profile: {rect: [1, 1]}, depth: 1}\n      k: {kind: hole, at: [0, 0, 0], axis: [0, 0, 1], profile: {square: 1}, depth: 1}\n      m: {kind: hole, at: [0, 0, 0], axis: [0, 0, 1], profile: {rect: [1]}, depth: 1}\n",
 "shaft-length": HEAD + "  A:\n    shape: block\n    size: [1, 1, 1]\n    features:\n      s: {kind: shaft, at: [0, 0, 0], axis: [0, 0, 1], radius: 1}\n",
 "relations-not-list": HEAD + AB + "relations: {against: [A.top, B.bottom]}\n",
 "relation-kind": HEAD + AB + "relations:\n  - glued: [A, B]\n  - [A, B]\n  - {against: [A.top, B.bottom], fit: [A.top, B.bottom]}\n",
 "relation-pair": HEAD + AB + "relations:\n  - against: [A.top]\n  - against: A.top\n",
 "feature-refs": HEAD + AB + "relations:\n  - against: [A, B.bottom]\n  - against: [C.top, B.bottom]\n  - against: [A.hole, B.bottom]\n",
 "feature-ref-kind": HEAD + AB + PEG + "relations:\n  - against: [A.top, S.shaft]\n  - fit: [A.top, H.h]\n  - fit: [S.shaft, A.top]\n",
 "same-object": HEAD + AB + "relations:\n  - against: [A.top, A.bottom]\n  - attached: [A, A]\n",
 "part-and-assembly": HEAD + "  G:\n    parts:\n      P: {shape: block, size: [1, 1, 1]}\n    relations:\n      - attached: [P, Q]\n  Q: {shape: block, size: [1, 1, 1]}\nrelations:\n  - attached: [P, G]\n",
 "attached-names": HEAD + AB + "relations:\n  - attached: [A, 3]\n  - attached: [A, Z]\n",
 "thread-forms": HEAD + PEG + "relations:\n  - thread: [S.shaft, H.h]\n  - thread: {shaft: S.shaft, hole: H.h}\n  - thread: {shaft: S.shaft, hole: H.h, pitch: -1}\n",
 "fit-forms": HEAD + PEG + "relations:\n  - fit: {shaft: S.shaft, hole: H.h, kind: loose}\n  - fit: {shaft: S.shaft, hole: H.h, kind: key}\n  - fit: {shaft: S.shaft, hole: H.h, depth: 3}\n  - fit: {shaft: S.shaft}\n",
 "against-misses": HEAD + "  A: {shape: block, size: [10, 10, 10]}\n  B: {shape: block, size: [10, 10, 10], pose: {xyz: [13, 0, 10.5], rpy: [0, 0, 45]}}\nrelations:\n  - against: [B.bottom, A.top]\n",
 "fit-misses": HEAD + PEG.replace("[0, 0, 7]", "[0.5, 0, 3]") + "relations:\n  - fit: [S.shaft, H.h]\n  - fit: [S.shaft, H.k]\n",
 "tasks-not-list": HEAD + AB + "tasks: {move: A}\n",
 "task-op": HEAD + AB + "tasks:\n  - fly: A\n  - move\n",
 "establish-against": HEAD + AB + PEG + "tasks:\n  - establish-against: [A.top, A.bottom]\n  - establish-against: [S.shaft, A.top]\n  - establish-against: [A.top]\n",
 "insert": HEAD + PEG + "tasks:\n  - insert: [S.shaft, H.k]\n  - insert: {shaft: S.shaft, hole: H.h, depth: 6}\n  - insert: {shaft: S.shaft, hole: H.h, depth: -1}\n  - insert: {shaft: S.shaft, hole: H.h, deep: 1}\n  - insert: [H.h, S.shaft]\n",
 "move": HEAD + AB + "tasks:\n  - move: {object: A}\n  - move: {object: A, by: {xyz: [1, 0, 0]}, to: {xyz: [1, 0, 0]}}\n  - move: {object: Z, by: {xyz: [1, 0, 0]}}\n  - move: {by: {xyz: [1, 0, 0]}}\n",
 "move-by-unknown-key": HEAD + AB + "tasks:\n  - move: {object: A, by: {xyx: [1, 0, 0]}}\n  - move: {object: A, by: {xyz: [1, 0, 0], turn: 1}}\n",
 "move-motion": HEAD + AB + "tasks:\n  - move: {object: A, by: {rotate: {axis: [0, 0, 1], angle: 90}, rpy: [0, 0, 1]}}\n  - move: {object: A, by: {rotate: {axis: [0, 0, 1]}}}\n  - move: {object: A, by: {rotate: {axis: [0, 0, 0], angle: 90}}}\n  - move: {object: A, by: {rotate: {axis: [0, 0, 1], angle: 90, about: [1, 2]}}}\n  - move: {object: A, to: {matrix: [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}}\n",
 "break": HEAD + AB + "relations:\n  - against: [B.bottom, A.top]\ntasks:\n  - break: [A.top, B.bottom]\n  - break: [A.top, A.bottom]\n  - break: [A, 1]\n  - establish-against: [A.bottom, B.top]\n  - break: [B.top, A.bottom]\n",
}

#: The exact problems (FILE:LINE:COL: message) of each case, in file order.
EXPECTED = {
    'not-a-mapping': [
        'f.yaml:1:1: expected the assembly file to be a mapping, got a list of 1 items',
    ],
    'empty': [
        'f.yaml:1:1: expected the assembly file to be a mapping, got nothing',
    ],
    'syntax': [
        'f.yaml:2:1: invalid YAML: did not find expected node content',
    ],
    'duplicate-key': [
        "f.yaml:2:1: duplicate key 'assembly' (first given at f.yaml:1:1)",
    ],
    'top-keys': [
        "f.yaml:1:1: missing key 'objects' in the assembly file",
        "f.yaml:2:1: unknown key 'object' in the assembly file (allowed: format, assembly, tolerance, clearance, objects, relations, tasks)",
    ],
    'format-other': [  # another version's file is not read further (its keys may mean other things)
        'f.yaml:1:9: expected format 1 (the only version this kr reads), got 2',
    ],
    'format-text': [
        "f.yaml:1:9: expected format 1 (the only version this kr reads), got the string '1'",
    ],
    'format-flag': [
        'f.yaml:2:9: expected format 1 (the only version this kr reads), got True',
    ],
    'name': [
        "f.yaml:1:11: expected the assembly name to be a non-empty string, got the string ''",
    ],
    'tolerance-not-mapping': [
        'f.yaml:2:12: expected tolerance to be a mapping, got 1',
    ],
    'tolerance-values': [
        'f.yaml:2:21: expected tolerance linear to be positive, got 0',
        "f.yaml:2:33: expected tolerance angular (degrees) to be a number, got the string 'x'",
        "f.yaml:2:36: unknown key 'relative' in tolerance (allowed: linear, angular)",
    ],
    'objects-not-mapping': [
        'f.yaml:2:10: expected objects to be a mapping of names to objects, got a list of 1 items',
    ],
    'object-not-mapping': [
        'f.yaml:3:6: expected object A to be a mapping, got 3',
    ],
    'object-name': [
        "f.yaml:3:3: expected an object name of letters, digits, '_' and '-', got the string 'A.1'",
    ],
    'missing-shape': [
        "f.yaml:3:6: missing key 'shape' in object A (or 'parts' for an assembly)",
    ],
    'bad-shape': [
        "f.yaml:3:14: expected shape 'block', 'cylinder', 'sphere' or 'assembly', got the string 'cone'",
    ],
    'unknown-object-key': [
        "f.yaml:3:38: unknown key 'colour' in object A (block) (allowed: shape, size, pose, stationary, features)",
    ],
    'missing-size': [
        "f.yaml:3:6: missing key 'size' in object A (block)",
        "f.yaml:4:6: missing key 'length' in object C (cylinder)",
    ],
    'size-values': [
        'f.yaml:3:31: expected the size of A[1] to be positive, got -1',
        "f.yaml:3:35: expected the size of A[2] to be a number, got the string 'x'",
        'f.yaml:4:27: expected the size of C to be a list of 3 numbers, got a list of 2 items',
    ],
    'cylinder-values': [
        'f.yaml:3:32: expected the radius of C to be positive, got 0',
        'f.yaml:3:43: expected the length of C to be a number, got True',
    ],
    'stationary': [
        "f.yaml:3:50: expected stationary of A to be true or false, got the string 'yes please'",
    ],
    'duplicate-object': [
        "f.yaml:6:7: duplicate object name 'A' (first given at f.yaml:3:3)",
    ],
    'assembly-keys': [
        "f.yaml:3:6: missing key 'parts' in object G (assembly)",
        "f.yaml:3:24: unknown key 'size' in object G (assembly) (allowed: shape, pose, stationary, rigid, parts, relations)",
    ],
    'assembly-lists': [
        'f.yaml:3:14: expected the parts of G to be a mapping of names to objects, got a list of 1 items',
        'f.yaml:6:16: expected the relations of H to be a list, got a mapping',
    ],
    'pose-not-mapping': [
        "f.yaml:3:44: expected the pose of A to be a pose mapping or 'solve', got a list of 3 items",
    ],
    'pose-keys': [
        'f.yaml:3:50: expected the pose of A xyz to be a list of 3 numbers, got a list of 2 items',
        "f.yaml:3:74: unknown key 'scale' in the pose of A (allowed: xyz, rpy, matrix, rough)",
    ],
    'pose-both': [
        "f.yaml:3:44: expected either 'matrix' or 'xyz'/'rpy' in the pose of A, got both",
    ],
    'matrix-shape': [
        'f.yaml:3:53: expected the matrix of the pose of A to be 4 rows of 4 numbers, got a list of 3 items',
    ],
    'matrix-row': [
        'f.yaml:3:68: expected the matrix of the pose of A row 2 to be a list of 4 numbers, got a list of 3 items',
    ],
    'matrix-not-orthonormal': [
        'f.yaml:3:53: the matrix of the pose of A: expected an orthonormal rotation part, got one off by 0.19 (R^T R - I)',
    ],
    'matrix-reflection': [
        'f.yaml:3:53: the matrix of the pose of A: expected a rotation (determinant +1), got a reflection (determinant -1)',
    ],
    'matrix-last-row': [
        'f.yaml:3:53: the matrix of the pose of A: expected last row [0, 0, 0, 1], got [0.0, 0.0, 1.0, 1.0]',
    ],
    'features-not-mapping': [
        'f.yaml:3:48: expected the features of A to be a mapping of names to features, got a list of 1 items',
    ],
    'feature-not-mapping': [
        "f.yaml:7:10: expected feature A.h to be a mapping, got the string 'hole'",
    ],
    'feature-kind': [
        "f.yaml:7:17: expected kind 'face', 'hole' or 'shaft' for feature A.h, got the string 'slot'",
        "f.yaml:8:10: expected kind 'face', 'hole' or 'shaft' for feature A.g, got nothing",
    ],
    'feature-keys': [
        "f.yaml:7:10: missing key 'normal' in feature A.f (face)",
        "f.yaml:7:38: unknown key 'axis' in feature A.f (face) (allowed: kind, at, normal, xdir, extent, radius)",
    ],
    'feature-builtin-name': [
        "f.yaml:7:7: duplicate feature name 'top' in A (a built-in feature of a block)",
    ],
    'feature-name': [
        "f.yaml:7:7: expected a feature name of letters, digits, '_' and '-', got the string 'a b'",
    ],
    'feature-vectors': [
        "f.yaml:7:27: expected 'at' of A.f to be a list of 3 numbers, got a list of 2 items",
        'f.yaml:8:46: normal of A.g: expected a non-zero vector, got [0.0, 0.0, 0.0]',
    ],
    'feature-xdir': [
        'f.yaml:7:63: xdir of A.f: expected xdir at right angles to the axis (0, 0, 1), got (1, 0, 1)',
    ],
    'face-extent-and-radius': [
        "f.yaml:7:10: expected either 'extent' or 'radius' for face A.f, got both",
        'f.yaml:8:69: expected extent of A.g[1] to be positive, got 0',
    ],
    'hole-depth': [
        "f.yaml:7:10: missing key 'depth' in feature A.h (hole; or through: true)",
        'f.yaml:8:73: expected depth of A.g to be positive, got -2',
        'f.yaml:8:86: expected through of A.g to be true or false, got 1',
    ],
    'hole-profile': [
        "f.yaml:7:10: expected exactly one of 'radius' and 'profile' in feature A.h, got neither",
        "f.yaml:8:10: expected exactly one of 'radius' and 'profile' in feature A.g, got both",
        "f.yaml:9:64: missing key 'rect' in the profile of A.k",
        "f.yaml:9:65: unknown key 'square' in the profile of A.k (allowed: rect)",
        'f.yaml:10:71: expected rect of A.m to be a list of 2 numbers, got a list of 1 items',
    ],
    'shaft-length': [
        "f.yaml:7:10: missing key 'length' in feature A.s (shaft)",
    ],
    'relations-not-list': [
        'f.yaml:5:12: expected relations to be a list, got a mapping',
    ],
    'relation-kind': [
        "f.yaml:6:5: expected a relation: a mapping with one key among against, fit, attached, thread, joint, gear, belt, got keys ['glued']",
        'f.yaml:7:5: expected a relation: a mapping with one key among against, fit, attached, thread, joint, gear, belt, got a list of 2 items',
        "f.yaml:8:5: expected a relation: a mapping with one key among against, fit, attached, thread, joint, gear, belt, got keys ['against', 'fit']",
    ],
    'relation-pair': [
        'f.yaml:6:14: expected against to be a list of 2 names, got a list of 1 items',
        "f.yaml:7:14: expected against to be a list of 2 names, got the string 'A.top'",
    ],
    'feature-refs': [
        "f.yaml:6:15: expected the first feature as OBJECT.FEATURE, got the string 'A'",
        "f.yaml:7:15: unknown object 'C' in 'C.top'",
        "f.yaml:8:15: unknown feature 'hole' of A in 'A.hole' (it has: right, left, back, front, top, bottom)",
    ],
    'feature-ref-kind': [
        'f.yaml:13:22: expected the second feature to be a face or a hole, got S.shaft (a shaft)',
        'f.yaml:14:11: expected the shaft to be a shaft, got A.top (a face)',
        'f.yaml:15:20: expected the hole to be a hole, got A.top (a face)',
    ],
    'same-object': [
        'f.yaml:6:5: expected two different objects in a relation, got A twice',
        'f.yaml:7:5: expected two different objects in a relation, got A twice',
    ],
    'part-and-assembly': [
        'f.yaml:7:9: Q is not a part of G, whose relations list names it',
        'f.yaml:10:5: a relation between P and the assembly G it belongs to is not allowed',
    ],
    'attached-names': [
        'f.yaml:6:19: expected the name of an object, got 3',
        "f.yaml:7:19: unknown object 'Z'",
    ],
    'thread-forms': [
        'f.yaml:11:13: expected thread as a mapping {shaft, hole, pitch}, got a list',
        "f.yaml:12:13: missing key 'pitch' in thread",
        'f.yaml:13:48: expected pitch to be positive, got -1',
    ],
    'fit-forms': [
        "f.yaml:11:44: expected fit kind 'circular', 'restricted' or 'key', got the string 'loose'",
        "f.yaml:12:44: fit kind 'key' does not suit circular profiles",
        "f.yaml:13:38: unknown key 'depth' in fit (allowed: shaft, hole, kind, clearance)",
        "f.yaml:14:10: missing key 'hole' in fit",
    ],
    'against-misses': [
        'f.yaml:6:5: B.bottom against A.top: faces are 0.5 apart (must touch), faces do not overlap (outlines 0.928932 apart in the contact plane)',
    ],
    'fit-misses': [
        "f.yaml:11:5: S.shaft fits H.h: axes are 0.5 apart, insertion depth 7 exceeds the hole's depth 5",
        "f.yaml:12:5: S.shaft fits H.k: axes are 2.5 apart, profiles differ: the shaft is circular, the hole rectangular, insertion depth 7 exceeds the hole's depth 5",
    ],
    'tasks-not-list': [
        'f.yaml:5:8: expected tasks to be a list, got a mapping',
    ],
    'task-op': [
        "f.yaml:6:5: expected a task: a mapping with one key among establish-against, insert, move, break, screw, got keys ['fly']",
        "f.yaml:7:5: expected a task: a mapping with one key among establish-against, insert, move, break, screw, got the string 'move'",
    ],
    'establish-against': [
        'f.yaml:13:24: expected features of two different objects, got A twice',
        'f.yaml:14:25: expected the first feature to be a face or a hole, got S.shaft (a shaft)',
        'f.yaml:15:24: expected establish-against to be a list of 2 names, got a list of 1 items',
    ],
    'insert': [
        'f.yaml:11:13: insert S.shaft into H.k: profiles differ: the shaft is circular, the hole rectangular',
        'f.yaml:12:48: expected an insertion depth of at most 5 (the depth of the blind hole H.h), got 6',
        'f.yaml:13:48: expected the insertion depth to be at least 0, got -1',
        "f.yaml:14:41: unknown key 'deep' in insert (allowed: shaft, hole, depth, moving, pitch, kind)",
        'f.yaml:15:14: expected the shaft to be a shaft, got H.h (a hole)',
        'f.yaml:15:19: expected the hole to be a hole, got S.shaft (a shaft)',
    ],
    'move': [
        "f.yaml:6:11: expected exactly one of 'by' and 'to' in move, got neither",
        "f.yaml:7:11: expected exactly one of 'by' and 'to' in move, got both",
        "f.yaml:8:20: unknown object 'Z'",
        "f.yaml:9:11: missing key 'object' in move",
    ],
    'move-by-unknown-key': [  # one problem each, naming every key a motion allows
        "f.yaml:6:28: unknown key 'xyx' in the motion ('by') (allowed: xyz, rpy, matrix, rotate)",
        "f.yaml:7:44: unknown key 'turn' in the motion ('by') (allowed: xyz, rpy, matrix, rotate)",
    ],
    'move-motion': [
        "f.yaml:6:27: expected 'rotate' or 'rpy'/'matrix' in the motion ('by'), got both",
        "f.yaml:7:36: missing key 'angle' in rotate",
        'f.yaml:8:43: the rotation axis: expected a non-zero vector, got [0.0, 0.0, 0.0]',
        "f.yaml:9:72: expected the point 'about' to be a list of 3 numbers, got a list of 2 items",
        "f.yaml:10:36: the matrix of the destination ('to'): expected an orthonormal rotation part, got one off by 3 (R^T R - I)",
    ],
    'break': [
        'f.yaml:9:12: break A.top, A.bottom: expected the features (or objects) of a relation, which joins two different objects',
        "f.yaml:10:12: expected break to name two features or two objects, got ['A', 1]",
    ],
}


def problems(text: str, file: str = "f.yaml") -> list[str]:
    with pytest.raises(LoadError) as info:
        parse_assembly(text, file)
    return [str(p) for p in info.value.problems]


@pytest.mark.parametrize("case", list(CASES), ids=list(CASES))
def test_each_problem_has_its_message_and_place(case):
    """Every problem the loader can find, with its exact message and FILE:LINE:COL."""
    assert problems(CASES[case]) == EXPECTED[case]


def test_every_case_has_an_expectation():
    """The two tables cover the same cases."""
    assert set(CASES) == set(EXPECTED)


def test_load_error_prints_one_problem_a_line():
    """str(LoadError) is the problems, one a line; it is a KRError and a ValueError."""
    with pytest.raises(LoadError) as info:
        parse_assembly(CASES["size-values"], "f.yaml")
    err = info.value
    assert isinstance(err, KRError) and isinstance(err, ValueError)
    assert str(err).splitlines() == EXPECTED["size-values"]
    assert all(isinstance(p, Problem) for p in err.problems)
    assert (err.problems[0].mark.line, err.problems[0].mark.column) == (3, 31)


def test_all_problems_in_a_file_are_reported_in_file_order():
    """Problems in objects, nested relations, top relations and tasks all come out, sorted by place."""
    text = (
        "assembly: t\n"
        "objects:\n"
        "  A: {shape: block, size: [10, 10, 10], colour: red}\n"
        "  G:\n"
        "    parts:\n"
        "      P: {shape: block, size: [1, 1, 1]}\n"
        "      Q: {shape: block, size: [1, 1, 1], pose: {xyz: [0, 0, 3]}}\n"
        "    relations:\n"
        "      - against: [P.top, Q.bottom]\n"
        "  C: {shape: cube}\n"
        "relations:\n"
        "  - against: [A.top, C.bottom]\n"
        "  - against: [A.top, P.nose]\n"
        "tasks:\n"
        "  - move: {object: A}\n"
    )
    assert problems(text) == [
        "f.yaml:3:41: unknown key 'colour' in object A (block) (allowed: shape, size, pose, stationary, features)",
        "f.yaml:9:9: P.top against Q.bottom: faces are 2 apart (must touch)",
        "f.yaml:10:14: expected shape 'block', 'cylinder', 'sphere' or 'assembly', got the string 'cube'",
        "f.yaml:13:22: unknown feature 'nose' of P in 'P.nose' (it has: right, left, back, front, top, bottom)",
        "f.yaml:15:11: expected exactly one of 'by' and 'to' in move, got neither",
    ]


def test_numbers_too_large_to_compute_with():
    """Numbers that would overflow are refused where written, each with its range; a long axis within it is a direction."""
    text = (
        "assembly: t\n"
        "objects:\n"
        "  A: {shape: block, size: [10, 10, 10]}\n"
        "  C: {shape: block, size: [10, 10, 10], pose: {xyz: [1.0e+308, 0, 10]}}\n"
        "  D:\n"
        "    shape: block\n"
        "    size: [1, 1, 1]\n"
        "    features:\n"
        "      s: {kind: shaft, at: [0, 0, 0], axis: [1.0e+308, 1.0e+308, 0], radius: 1, length: 1}\n"
        "relations:\n"
        "  - against: [C.bottom, A.top]\n"
    )
    assert problems(text) == [
        "f.yaml:4:54: expected the pose of C xyz[0] to be a coordinate from -1e9 to 1e9, got 1e+308",
        "f.yaml:9:46: expected axis of D.s[0] to be a component from -1e9 to 1e9, got 1e+308",
        "f.yaml:9:56: expected axis of D.s[1] to be a component from -1e9 to 1e9, got 1e+308",
    ]
    model = parse_assembly(text.split("relations:")[0].replace("1.0e+308", "1.0e+9"))
    assert np.allclose(model.feature("D.s").axis, [np.sqrt(0.5), np.sqrt(0.5), 0])


def test_no_cascade_from_a_wrong_object_or_feature():
    """A relation naming an object or feature already reported wrong is not a second problem."""
    text = (
        "assembly: t\n"
        "objects:\n"
        "  A: {shape: block, size: [10, 0, 10]}\n"
        "  B: {shape: block, size: [10, 10, 10], pose: {matrix: [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}}\n"
        "  C: {shape: blob}\n"
        "  D:\n"
        "    shape: block\n"
        "    size: [10, 10, 10]\n"
        "    features:\n"
        "      h: {kind: hole, at: [0, 0, 5], axis: [0, 0, 0], radius: 1, depth: 1}\n"
        "relations:\n"
        "  - against: [A.top, D.bottom]\n"
        "  - against: [B.top, D.bottom]\n"
        "  - attached: [C, D]\n"
        "  - fit: [A.shaft, D.h]\n"
    )
    assert problems(text) == [
        "f.yaml:3:32: expected the size of A[1] to be positive, got 0",
        "f.yaml:4:56: the matrix of the pose of B: expected an orthonormal rotation part, got one off by 3 (R^T R - I)",
        "f.yaml:5:14: expected shape 'block', 'cylinder', 'sphere' or 'assembly', got the string 'blob'",
        "f.yaml:10:44: axis of D.h: expected a non-zero vector, got [0.0, 0.0, 0.0]",
    ]


class TestSafeLoading:
    """Nothing from a file is executed; alias bombs are refused before they are built."""

    def test_python_tags_are_refused(self):
        """A python/object tag is an error, not a call."""
        text = 'assembly: !!python/object/apply:os.system ["echo hi"]\nobjects: {}\n'
        assert problems(text) == ["f.yaml:1:11: unsupported tag 'tag:yaml.org,2002:python/object/apply:os.system'"]

    def test_one_document_only(self):
        """A second document is an error."""
        assert problems("assembly: t\nobjects: {}\n---\nassembly: u\n") == [
            "f.yaml:3:1: expected a single YAML document, got another"]

    def test_billion_laughs_is_refused_unbuilt(self):
        """Nine levels of nine aliases (9^9 strings) are refused without building them."""
        lines = ["a: &a [" + ", ".join(["lol"] * 9) + "]"]
        for prev, name in zip("abcdefgh", "bcdefghi", strict=True):
            lines.append(f"{name}: &{name} [" + ", ".join([f"*{prev}"] * 9) + "]")
        text = "\n".join(lines) + "\nassembly: x\nobjects: {}\n"
        found = problems(text, "bomb.yaml")
        # Building the expansion would take minutes and gigabytes: reaching this line at
        # all shows it was refused unbuilt.
        assert len(found) == 1 and found[0].startswith("bomb.yaml:") and "alias" in found[0]

    def test_modest_aliases_are_fine(self):
        """Aliases that expand a little are allowed (a shared size, say)."""
        text = ("assembly: t\nobjects:\n  A: {shape: block, size: &s [10, 10, 10]}\n"
                "  B: {shape: block, size: *s, pose: {xyz: [0, 0, 10]}}\n")
        model = parse_assembly(text)
        assert model.objects["B"].size == (10.0, 10.0, 10.0)


#: One file with every part of the format: shapes, extra features (rect profile, xdir,
#: through hole, disc face), a rigid and a mechanism assembly, nested assemblies,
#: stationary, a tolerance override, every relation kind, every task form.
TOUR = """\
assembly: format tour
tolerance: {linear: 1.0e-5, angular: 0.01}
objects:
  B1: {shape: block, size: [40, 40, 10], pose: {xyz: [0, 0, 0]}, stationary: true}
  B2: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 10], rpy: [0, 0, 30]}}
  S1: {shape: cylinder, radius: 3, length: 30, pose: {xyz: [50, 0, 15]}}
  B3:
    shape: block
    size: [20, 20, 20]
    pose: {matrix: [[1, 0, 0, 50], [0, 1, 0, 0], [0, 0, 1, -10], [0, 0, 0, 1]]}
    features:
      H1: {kind: hole,  at: [0, 0, 10], axis: [0, 0, 1], radius: 3, depth: 20}
      K1: {kind: hole,  at: [5, 5, 10], axis: [0, 0, 1], profile: {rect: [4, 2]}, depth: 8}
      T1: {kind: hole,  at: [-5, -5, 10], axis: [0, 0, 2], radius: 1, depth: 20, through: true}
      F7: {kind: face,  at: [0, 0, 5], normal: [0, 0, 1], extent: [10, 10]}
      D1: {kind: face,  at: [0, 0, -10], normal: [0, 0, -1], radius: 4}
  K2:
    shape: block
    size: [2, 4, 10]
    pose: {xyz: [55, 5, 5]}
    features:
      S1: {kind: shaft, at: [0, 0, -5], axis: [0, 0, -1], xdir: [0, 1, 0], profile: {rect: [2, 4]}, length: 10}
  BOLT: {shape: cylinder, radius: 1, length: 40, pose: {xyz: [45, -5, 0]}}
  HINGE:
    pose: {xyz: [100, 0, 0]}
    parts:
      LEAF1: {shape: block, size: [20, 2, 30]}
      LEAF2: {shape: block, size: [20, 2, 30], pose: {xyz: [0, 2, 0]}}
    relations:
      - against: [LEAF1.back, LEAF2.front]
  RIG:
    pose: {xyz: [0, 100, 0], rpy: [0, 0, 90]}
    stationary: true
    parts:
      BASE: {shape: block, size: [10, 10, 10]}
      TOP:
        parts:
          CAP: {shape: cylinder, radius: 2, length: 4, pose: {xyz: [0, 0, 7]}}
relations:
  - against: [B2.bottom, B1.top]
  - fit: [S1.shaft, B3.H1]
  - fit: {shaft: K2.S1, hole: B3.K1}
  - attached: [B1, B3]
  - thread: {shaft: BOLT.shaft, hole: B3.T1, pitch: 1.5}
tasks:
  - establish-against: [B2.bottom, B1.top]
  - insert: [S1.shaft, B3.H1]
  - insert: {shaft: S1.shaft, hole: B3.H1, depth: 10}
  - move: {object: B2, by: {xyz: [5, 0, 0]}}
  - move: {object: B2, by: {rotate: {axis: [0, 0, 1], angle: 90, about: [0, 0, 10]}}}
  - move: {object: B2, to: {xyz: [5, 0, 10], rpy: [0, 0, 90]}}
  - break: [B2.bottom, B1.top]
"""


@pytest.fixture(scope="module")
def model() -> AssemblyModel:
    """The tour file, loaded once."""
    return parse_assembly(TOUR, "tour.yaml")


class TestTour:
    """Every part of the format spec loads into the model."""

    def test_name_tolerance_and_objects(self, model):
        """The name, the overridden tolerance (angular in degrees in the file), objects parents first."""
        assert model.name == "format tour" and model.file == "tour.yaml"
        assert model.tolerance == Tolerance(1e-5, float(np.radians(0.01)))
        assert list(model.objects) == ["B1", "B2", "S1", "B3", "K2", "BOLT", "HINGE", "LEAF1", "LEAF2",
                                       "RIG", "BASE", "TOP", "CAP"]
        assert model.roots == ("B1", "B2", "S1", "B3", "K2", "BOLT", "HINGE", "RIG")
        assert model.members("RIG") == ("BASE", "TOP", "CAP")

    def test_shapes_and_poses(self, model):
        """Dimensions, stationary, and poses from xyz/rpy (degrees) and from a matrix."""
        b1, b2, s1, b3 = (model.objects[n] for n in ("B1", "B2", "S1", "B3"))
        assert b1.size == (40.0, 40.0, 10.0) and b1.stationary and not b2.stationary
        assert (s1.shape, s1.radius, s1.length) == ("cylinder", 3.0, 30.0)
        assert np.allclose(b2.body2parent, transform_from_xyz_rpy([0, 0, 10], [0, 0, np.pi / 6]))
        assert np.array_equal(b3.body2parent[:3, 3], [50, 0, -10])
        assert b3.body2parent.dtype == np.float64

    def test_builtin_and_extra_features(self, model):
        """Built-in faces and shaft, plus holes (round, key, through), a face with extent and a disc."""
        b3 = model.objects["B3"]
        assert list(b3.features) == ["right", "left", "back", "front", "top", "bottom", "H1", "K1", "T1", "F7", "D1"]
        assert b3.features["K1"].rect == (4.0, 2.0) and b3.features["K1"].profile == "rect"
        t1 = b3.features["T1"]
        assert t1.through and t1.depth == 20.0 and np.allclose(t1.axis, [0, 0, 1])  # normalised
        assert b3.features["F7"].extent == (5.0, 5.0) and b3.features["D1"].radius == 4.0
        k2 = model.feature("K2.S1")
        assert np.allclose(k2.xdir, [0, 1, 0]) and k2.length == 10.0
        assert model.feature("S1.shaft").builtin and not k2.builtin

    def test_nested_assemblies_compose_their_poses(self, model):
        """A part's world pose is its assembly's pose times its own; an assembly of assemblies too."""
        rig = transform_from_xyz_rpy([0, 100, 0], [0, 0, np.pi / 2])
        assert np.allclose(model.body2world["CAP"], rig @ transform_from_xyz_rpy([0, 0, 7]))
        assert np.allclose(model.body2world["LEAF2"][:3, 3], [100, 2, 0])
        assert model.objects["CAP"].parent == "TOP" and model.objects["TOP"].parent == "RIG"
        assert np.allclose(model.placed("CAP.top").origin, [0, 100, 9])

    def test_rigid_when_no_relations(self, model):
        """An assembly without relations among its parts is rigid; one with them is a mechanism."""
        assert model.objects["RIG"].rigid and model.objects["TOP"].rigid
        assert not model.objects["HINGE"].rigid
        assert model.objects["RIG"].stationary and model.objects["RIG"].is_assembly

    def test_relations(self, model):
        """Every kind, with its fit kind, pitch, owner and the list it was written in."""
        got = [(r.kind, r.first, r.second, r.fit, r.pitch, r.owner, r.listed_in) for r in model.relations]
        assert got == [
            ("against", "B2.bottom", "B1.top", None, None, None, None),
            ("fit", "S1.shaft", "B3.H1", "circular", None, None, None),
            ("fit", "K2.S1", "B3.K1", "key", None, None, None),
            ("attached", "B1", "B3", None, None, None, None),
            ("thread", "BOLT.shaft", "B3.T1", None, 1.5, None, None),
            ("against", "LEAF1.back", "LEAF2.front", None, None, "HINGE", "HINGE"),
        ]
        assert [str(r) for r in model.relations[:2]] == ["B2.bottom against B1.top", "S1.shaft fits B3.H1 (circular)"]
        assert model.relations[0].objects == ("B2", "B1")

    def test_tasks(self, model):
        """Each task form as its class, its motion as a world 4x4 (angles in degrees in the file)."""
        ops = [t.op for t in model.tasks]
        assert ops == ["establish-against", "insert", "insert", "move", "move", "move", "break"]
        assert [type(t) for t in model.tasks] == [EstablishAgainst, Insert, Insert, Move, Move, Move, Break]
        t = model.tasks
        assert t[0] == EstablishAgainst("B2.bottom", "B1.top")
        assert t[1] == Insert("S1.shaft", "B3.H1") and t[1].depth is None
        assert t[2] == Insert("S1.shaft", "B3.H1", 10.0)
        assert t[3].object == "B2" and np.array_equal(t[3].by, transform_from_xyz_rpy([5, 0, 0]))
        assert np.allclose(t[4].by, transform_from_axis_angle_point([0, 0, 1], np.pi / 2, [0, 0, 10]))
        assert np.array_equal(t[4].by, motion_from_rotation([0, 0, 1], 90, [0, 0, 10]))
        assert t[4].written == {"rotate": {"axis": (0.0, 0.0, 1.0), "angle": 90.0, "about": (0.0, 0.0, 10.0)}}
        assert np.allclose(t[5].to, transform_from_xyz_rpy([5, 0, 10], [0, 0, np.pi / 2])) and t[5].by is None
        assert (t[6].first, t[6].second) == ("B2.bottom", "B1.top")


class TestModel:
    """Looking things up in a loaded model."""

    def test_unknown_names(self):
        """Unknown objects and features raise UnknownNameError (a KeyError) naming the file."""
        model = parse_assembly(TOUR, "tour.yaml")
        with pytest.raises(UnknownNameError, match=r"^tour.yaml: unknown object 'NOPE'$") as info:
            model.object("NOPE")
        assert isinstance(info.value, KeyError) and isinstance(info.value, KRError)
        with pytest.raises(UnknownNameError, match=r"tour.yaml: unknown feature 'S1.nose' \(expected one of \['bottom', 'shaft', 'side', 'top'\]\)"):
            model.feature("S1.nose")

    def test_default_tolerance_and_optional_sections(self):
        """Without tolerance, relations or tasks: the defaults and empty tuples."""
        model = parse_assembly("assembly: 5\nobjects: {A: {shape: block, size: [1, 1, 1]}}\n")
        assert model.name == "5" and model.tolerance == DEFAULT
        assert model.relations == () and model.tasks == ()
        assert np.array_equal(model.body2world["A"], np.eye(4))

    def test_exponents_without_a_dot_are_numbers(self):
        """YAML reads 1e-5 as text; the loader takes it as the number (1.0e-5 is YAML's own)."""
        model = parse_assembly("assembly: t\ntolerance: {linear: 1e-5, angular: 2E-3}\n"
                               "objects: {A: {shape: block, size: [1e1, 1, +1e0]}}\n")
        assert model.tolerance == Tolerance(1e-5, float(np.radians(2e-3)))
        assert model.objects["A"].size == (10.0, 1.0, 1.0)
        assert problems("assembly: t\nobjects: {A: {shape: block, size: [1e, 1, 1]}}\n") == [
            "f.yaml:2:36: expected the size of A[0] to be a number, got the string '1e'"]

    def test_partial_tolerance(self):
        """Either tolerance may be given alone; the other keeps its default."""
        model = parse_assembly("assembly: t\ntolerance: {linear: 0.5}\nobjects: {}\n")
        assert model.tolerance == Tolerance(0.5, DEFAULT.angular)

    def test_tolerance_is_used_by_the_checks(self):
        """A gap of 0.001 fails by default and holds under a looser file tolerance."""
        body = ("objects:\n  A: {shape: block, size: [10, 10, 10]}\n"
                "  B: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 10.001]}}\n"
                "relations:\n  - against: [B.bottom, A.top]\n")
        assert problems("assembly: t\n" + body)[0].endswith("faces are 0.001 apart (must touch)")
        assert len(parse_assembly("assembly: t\ntolerance: {linear: 0.01}\n" + body).relations) == 1

    def test_load_from_a_file(self, tmp_path: Path):
        """load_assembly reads a path; marks name it; a missing file is an OSError."""
        path = tmp_path / "a.yaml"
        path.write_text("assembly: t\nobjects: {A: {shape: ball}}\n", encoding="utf-8")
        with pytest.raises(LoadError, match=rf"^{path}:2:22: expected shape"):
            load_assembly(path)
        path.write_text(TOUR, encoding="utf-8")
        assert load_assembly(str(path)).file == str(path)
        with pytest.raises(OSError):
            load_assembly(tmp_path / "missing.yaml")
        path.write_bytes(b"assembly: caf\xe9\n")
        with pytest.raises(LoadError, match=rf"^{path}:1:14: expected UTF-8 text, got byte 0xe9 \(byte offset 13\)$"):
            load_assembly(path)

    def test_models_compare_by_value(self):
        """Two loads of one text are equal; a changed pose is not."""
        assert parse_assembly(TOUR) == parse_assembly(TOUR, "other.yaml")
        assert parse_assembly(TOUR) != parse_assembly(TOUR.replace("[50, 0, 15]", "[50, 0, 16]").replace(
            "  - fit: [S1.shaft, B3.H1]\n", "").replace("  - insert: [S1.shaft, B3.H1]\n", ""))


# -- robustness: whatever a file holds, the loader answers with a model or a LoadError --

junk = st.one_of(
    st.none(), st.booleans(), st.integers(-3, 3), st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([2**64, -(2**70), 10**300, 1e308, 1e-320, 1e10, 361]),
    st.sampled_from(["", "x", "A.top", "B1.top", "S1.shaft", "B3.H1", "block", "hole", "1e-3"]),
    st.lists(st.integers(-2, 2), max_size=5), st.lists(st.lists(st.integers(0, 1), max_size=4), max_size=4),
    st.dictionaries(st.sampled_from(["xyz", "rpy", "kind", "shape", "at", "radius", "x"]), st.integers(0, 2),
                    max_size=3),
)


def _paths(node, path=()):
    yield path
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _paths(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _paths(v, path + (i,))


_TOUR_DATA = yaml.safe_load(TOUR)
_TOUR_PATHS = [p for p in _paths(_TOUR_DATA) if p]


@settings(max_examples=60)
@given(st.lists(st.tuples(st.sampled_from(_TOUR_PATHS), junk, st.sampled_from(["set", "add", "delete"])),
                min_size=1, max_size=3))
def test_any_damage_gives_a_model_or_a_load_error(damage):
    """Values replaced by junk anywhere in the tour: a model that round-trips through the writer,
    or a LoadError whose every line has its place, FILE:LINE:COL."""
    data = copy.deepcopy(_TOUR_DATA)
    for path, value, how in damage:
        node = data
        try:
            for key in path[:-1]:
                node = node[key]
            if how == "set":
                node[path[-1]] = value
            elif how == "delete":
                del node[path[-1]]
            elif isinstance(node, dict):
                node[f"extra_{len(node)}"] = value
            else:
                node.append(value)
        except (KeyError, IndexError, TypeError, AttributeError):
            continue
    text = yaml.safe_dump(data, sort_keys=False)
    try:
        model = parse_assembly(text, "d.yaml")
    except LoadError as err:
        assert err.problems
        for line in str(err).splitlines():
            assert re.match(r"d\.yaml:\d+:\d+: ", line), line
    else:
        assert parse_assembly(dump_assembly(model)) == model


def test_a_repeated_relation_is_refused_in_either_order():
    """Two relations between the same features (or objects) are refused at the second, naming the first."""
    text = ("assembly: d\nobjects:\n  B1: {shape: block, size: [10, 10, 10]}\n"
            "  B2: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 10]}}\n"
            "relations:\n  - against: [B2.bottom, B1.top]\n  - attached: [B1, B2]\n"
            "  - against: [B1.top, B2.bottom]\n  - attached: [B2, B1]\n")
    with pytest.raises(LoadError) as info:
        parse_assembly(text, "d.yaml")
    assert str(info.value).splitlines() == [
        "d.yaml:8:5: B1.top against B2.bottom: a second relation between B1.top and B2.bottom "
        "(first stated at line 6, column 5)",
        "d.yaml:9:5: B2 attached to B1: a second relation between B2 and B1 (first stated at line 7, column 5)",
    ]


def test_rigid_key_overrides_what_the_relations_say():
    text = ("assembly: r\nobjects:\n  A:\n    rigid: false\n    parts:\n"
            "      P: {shape: block, size: [1, 1, 1]}\n      Q: {shape: block, size: [1, 1, 1], pose: {xyz: [5, 0, 0]}}\n"
            "  M:\n    rigid: true\n    parts:\n      S: {shape: block, size: [1, 1, 1], pose: {xyz: [0, 5, 0]}}\n"
            "      T: {shape: block, size: [1, 1, 1], pose: {xyz: [0, 5, 1]}}\n"
            "    relations:\n      - against: [T.bottom, S.top]\n")
    model = parse_assembly(text, "r.yaml")
    assert model.objects["A"].rigid is False and model.objects["M"].rigid is True
    with pytest.raises(LoadError, match="r.yaml:4:12: .*rigid"):
        parse_assembly(text.replace("rigid: false", "rigid: maybe"), "r.yaml")


def test_a_break_of_features_not_related_in_the_file_loads():
    """A saved file may keep a break of a relation a done task broke: it loads, and is refused when run."""
    text = (HEAD + AB + "tasks:\n  - break: [A.top, B.bottom]\n  - break: [A.top, B.nope]\n")
    with pytest.raises(LoadError) as info:
        parse_assembly(text, "f.yaml")
    problems = [str(p) for p in info.value.problems]
    assert len(problems) == 1 and problems[0].startswith("f.yaml:") and "B.nope" in problems[0]
    model = parse_assembly(HEAD + AB + "tasks:\n  - break: [A.top, B.bottom]\n", "f.yaml")
    assert model.tasks[0].op == "break"


def test_format_1_is_read_and_may_be_left_out():
    """``format: 1`` at the top is this kr's format; a file without it is read as format 1."""
    with_version = parse_assembly("format: 1\nassembly: t\nobjects: {A: {shape: block, size: [1, 1, 1]}}\n")
    assert with_version == parse_assembly("assembly: t\nobjects: {A: {shape: block, size: [1, 1, 1]}}\n")


PARSE_TASK_MODEL = HEAD + AB + PEG + "relations:\n  - against: [B.bottom, A.top]\n"


class TestParseTask:
    """One task read against an existing model's names and tolerance, exactly as in a file."""

    @pytest.fixture(scope="class")
    @staticmethod
    def model() -> AssemblyModel:
        return parse_assembly(PARSE_TASK_MODEL, "m.yaml")

    @pytest.mark.parametrize("text, task", [
        ("establish-against: [A.top, B.bottom]", EstablishAgainst("A.top", "B.bottom")),
        ("insert: {shaft: S.shaft, hole: H.h, depth: 5}", Insert("S.shaft", "H.h", 5.0)),
        ("break: [B.bottom, A.top]", Break("B.bottom", "A.top")),
        ("{break: [A, B]}", Break("A", "B")),
    ], ids=["establish", "insert", "break-a-relation", "break-objects"])
    def test_text(self, model, text, task):
        assert parse_task(text, model) == task

    def test_a_move_keeps_its_written_form(self, model):
        move = parse_task("move: {object: B, by: {rotate: {axis: [0, 0, 1], angle: 90}}}", model)
        assert isinstance(move, Move) and move.to is None
        assert np.array_equal(move.by, motion_from_rotation([0, 0, 1], 90))
        assert move.written == {"rotate": {"axis": (0.0, 0.0, 1.0), "angle": 90.0}}

    def test_data_already_loaded(self, model):
        """Plain data (no marks) is read the same; its problems are placed at the name given."""
        assert parse_task({"move": {"object": "A", "to": {"xyz": [1, 2, 3]}}}, model) == \
            Move("A", to=transform_from_xyz_rpy([1, 2, 3]))
        with pytest.raises(LoadError) as info:
            parse_task({"move": {"object": "Z", "by": {"xyz": [1, 2]}}}, model, "request.json")
        assert [str(p) for p in info.value.problems] == [
            "request.json: unknown object 'Z'",
            "request.json: expected the motion ('by') xyz to be a list of 3 numbers, got a list of 2 items"]

    @pytest.mark.parametrize("text, message", [
        ("move: {object: B, by: {xyx: [1, 0, 0]}}",
         "<task>:1:24: unknown key 'xyx' in the motion ('by') (allowed: xyz, rpy, matrix, rotate)"),
        ("insert: {shaft: S.shaft, hole: H.h, depth: 6}",
         "<task>:1:44: expected an insertion depth of at most 5 (the depth of the blind hole H.h), got 6"),
        ("insert: [S.shaft, H.k]", "<task>:1:9: insert S.shaft into H.k: profiles differ: the shaft is circular, the hole rectangular"),
        ("break: [A.top, B.nope]", "<task>:1:16: unknown feature 'nope' of B in 'B.nope' (it has: right, left, "
                                   "back, front, top, bottom)"),
        ("fly: A", "<task>:1:1: expected a task: a mapping with one key among establish-against, insert, move, "
                   "break, screw, got keys ['fly']"),
        ("move", "<task>:1:1: expected a task: a mapping with one key among establish-against, insert, move, break, screw, "
                 "got the string 'move'"),
        ("move: {object: A", "<task>:2:1: invalid YAML: did not find expected ',' or '}'"),
    ], ids=["motion-key", "depth", "profiles", "break-names", "op", "not-a-mapping", "syntax"])
    def test_problems_have_their_places(self, model, text, message):
        with pytest.raises(LoadError) as info:
            parse_task(text, model)
        assert [str(p) for p in info.value.problems] == [message]

    def test_the_models_tolerance_is_used(self):
        """A depth just past the hole is allowed within the model's linear tolerance, not beyond."""
        loose = parse_assembly("tolerance: {linear: 0.01}\n" + PARSE_TASK_MODEL)
        assert parse_task("insert: {shaft: S.shaft, hole: H.h, depth: 5.005}", loose).depth == 5.005
        with pytest.raises(LoadError, match="at most 5 "):
            parse_task("insert: {shaft: S.shaft, hole: H.h, depth: 5.02}", loose)
