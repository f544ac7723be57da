"""The assembly knowledge base: a loaded assembly file as a network of frames.

- :class:`KnowledgeBase` -- the one object the rest of ``kr`` and the CLI hold: built
  from an :class:`~kr.model.assembly.AssemblyModel` (``KnowledgeBase(model)``,
  :meth:`KnowledgeBase.load`, :meth:`KnowledgeBase.from_text`), it keeps the network
  ``net`` and the ``model`` and hands each question to the module whose job it is:

  ============================  ==========================================================
  :mod:`~kr.kb.build`           the frames from the model; the collector held off meanwhile
  :mod:`~kr.kb.relations`       adding, dissolving, listing and checking relations
  :mod:`~kr.kb.bodies`          names checked, poses, placed features, parts
  :mod:`~kr.kb.dof_query`       what bodies can still do (:class:`DofAnswer`)
  :mod:`~kr.kb.contact_graph`   the contact graph and the searches' graphs (paper 8.2)
  :mod:`~kr.kb.broad_phase`     the bodies' bounding spheres, kept between tasks
  :mod:`~kr.kb.write_back`      the knowledge base as a model again (:meth:`to_model`)
  ============================  ==========================================================

- :class:`DofAnswer` -- re-exported from :mod:`kr.kb.dof_query`.
- :func:`unsolved_error` -- the :class:`~kr.errors.LoadError` a model with rough or
  unknown poses is refused with (every command that builds a knowledge base gives its
  advice: ``kr solve`` first).

Every object, feature, relation and constraint is an instance frame; the demons of
:mod:`kr.kb.domain` map relations to constraints and compute ``dof`` on demand. The model
is kept only for what frames do not change: shapes, sizes and features. Nothing the
network holds refers back to the knowledge base, so a dropped knowledge base is freed.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import networkx as nx
import numpy as np

from frames import Network
from kr.errors import LoadError, Problem
from kr.geometry.features import PlacedFeature
from kr.kb import bodies as _bodies
from kr.kb import contact_graph as _graphs
from kr.kb import dof_query as _dof
from kr.kb import relations as _relations
from kr.kb import trains as _trains
from kr.kb import write_back as _write
from kr.kb.broad_phase import BroadPhase
from kr.kb.build import build_frames, collector_paused
from kr.kb.dof_query import DofAnswer
from kr.kb.domain import define_domain, domain_registry, is_stationary, rules_of
from kr.model.assembly import AssemblyModel, Relation
from kr.model.loader import load_assembly, parse_assembly
from kr.model.tasks import Task
from kr.search.contact_tree import TreeNode

__all__ = ["KnowledgeBase", "DofAnswer", "unsolved_error"]


def unsolved_error(model: AssemblyModel) -> LoadError:
    """The error refusing a knowledge base of ``model``: one problem per unsolved object, at its pose,
    saying that ``kr solve`` places it."""
    problems = []
    for name in model.unsolved:
        obj = model.objects[name]
        state = "unknown (pose: solve)" if obj.pose_state == "unknown" else "a rough guess (rough: true)"
        problems.append(Problem(model.file if obj.pose_mark is None else obj.pose_mark,
                                f"{name}'s pose is {state}: run 'kr solve {model.file}' to place it"))
    return LoadError(problems)


class KnowledgeBase:
    """A loaded assembly: frames in a semantic network, with the model's geometry.

    Parameters
    ----------
    model
        The validated assembly file, every pose given: a model with objects whose pose is
        rough or unknown (:attr:`~kr.model.assembly.AssemblyModel.unsolved`) is refused with
        :func:`unsolved_error`, since the relations of those objects need not hold yet.
    rules
        The rule set ``dof`` simplifies with: a shipped name or a path.
    """

    def __init__(self, model: AssemblyModel, rules: str = "default") -> None:
        if model.unsolved:
            raise unsolved_error(model)
        self.model = model
        # The network holds the table's listeners; the table holds neither the network
        # nor this object, so no reference cycle keeps a dropped knowledge base alive.
        self._broad = BroadPhase(model)
        self.net = Network(domain_registry(self._broad.moved))
        self.net.on_rollback(self._broad.forget)
        define_domain(self.net)
        build_frames(self.net, model, rules)

    @classmethod
    def load(cls, path: str | Path, rules: str = "default") -> KnowledgeBase:
        """Load the assembly file at ``path``; :class:`~kr.errors.LoadError` lists every problem."""
        with collector_paused():
            return cls(load_assembly(path), rules)

    @classmethod
    def from_text(cls, text: str, file: str = "<string>", rules: str = "default") -> KnowledgeBase:
        """Load an assembly from ``text`` (``file`` names it in error messages)."""
        with collector_paused():
            return cls(parse_assembly(text, file), rules)

    # ------------------------------------------------------------------ relations
    def add_relation(self, relation: Relation, order: int | None = None, *, check: bool = True) -> str:
        """Add ``relation`` as a frame and map it to constraints; return the frame's name.

        Raises :class:`~kr.errors.RelationError` (and changes nothing) when the relation
        does not hold in the current poses, saying by how much it misses.
        """
        return _relations.add_relation(self.net, self.model, relation, order, check=check)

    def remove_relation(self, name: str) -> None:
        """Dissolve the relation frame ``name``: its constraints go, then the frame."""
        _relations.remove_relation(self.net, self.model, name)

    def relations(self) -> tuple[str, ...]:
        """Every relation frame, in the order they were added."""
        return _relations.relation_names(self.net)

    def relations_of(self, name: str) -> tuple[str, ...]:
        """The relation frames involving object ``name`` (those linking to it by ``bodies``), oldest first."""
        return _relations.relations_of(self.net, self.model, name)

    def relation_misses(self, rel: str) -> list[str]:
        """By how much the relation frame ``rel`` misses in the current poses ([] when it holds)."""
        return _relations.relation_misses(self.net, self.model, rel)

    # ------------------------------------------------------------------ bodies
    @property
    def rules(self) -> str:
        """The rule set ``dof`` uses."""
        return rules_of(self.net)

    def objects(self) -> tuple[str, ...]:
        """Every object, in file order (assemblies before their parts)."""
        return tuple(self.model.objects)

    def check_body(self, name: str) -> None:
        """Raise :class:`~kr.errors.UnknownBodyError` unless ``name`` is an object of the assembly."""
        _bodies.check_body(self.model, name)

    def pose(self, name: str) -> np.ndarray:
        """The world pose (body2world) of object ``name``."""
        return _bodies.pose_of(self.net, self.model, name)

    def placed(self, ref: str) -> PlacedFeature:
        """The feature ``OBJECT.FEATURE`` with its world frame from the object's current pose."""
        return _bodies.placed(self.net, self.model, ref)

    def is_stationary(self, name: str) -> bool:
        """Is object ``name``, or an assembly it is a part of, declared stationary?"""
        _bodies.check_body(self.model, name)
        return is_stationary(self.net, name)

    def stationary(self) -> tuple[str, ...]:
        """The objects declared stationary."""
        return _bodies.stationary_objects(self.net, self.model)

    def primitives_of(self, names: tuple[str, ...] | list[str]) -> tuple[str, ...]:
        """The primitive bodies among ``names``, assemblies replaced by their parts."""
        return _graphs.primitives_of(self.model, names)

    # ------------------------------------------------------------------ DOF
    def dof(self, bodies: str | tuple[str, ...] | list[str], rules: str | None = None, *,
            trace: bool = True) -> DofAnswer:
        """What ``bodies`` moving together can still do, simplified with ``rules`` (default: the KB's set).

        Computed on the spot, with everything ``kr dof --explain`` shows (the firings only
        with ``trace``); a body's ``dof`` slot (:meth:`dof_slot`) holds the same answer
        cached by the frames.
        """
        return _dof.dof_answer(self.net, self.model, bodies, rules, trace=trace)

    def coupled(self, bodies: str | tuple[str, ...] | list[str]) -> list[dict[str, np.ndarray]]:
        """The motions ``bodies``' units make with each other through gears and belts, beyond moving as one
        (:func:`kr.kb.trains.coupled_answer`; none when no gear or belt joins two of them)."""
        asked = (bodies,) if isinstance(bodies, str) else tuple(bodies)
        for name in asked:
            self.check_body(name)
        return _trains.coupled_answer(self.net, asked)

    def train(self, body: str) -> list[frozenset[str]]:
        """The units ``body``'s gears and belts couple it to, its own first (:func:`kr.kb.trains.train_of`)."""
        self.check_body(body)
        return _trains.train_of(self.net, body)

    def dof_slot(self, body: str) -> dict[str, object]:
        """A copy of the body's ``dof`` slot (computed by its if-needed demon, then cached)."""
        return _dof.dof_slot(self.net, self.model, body)

    # ------------------------------------------------------------------ broad phase
    def primitive_radii(self) -> tuple[tuple[str, ...], np.ndarray]:
        """The primitive bodies and the radius of the sphere about each centre that holds it.

        Shapes never change, so this is computed once (the drivers' broad phase).
        """
        return self._broad.radii()

    def primitive_centres(self) -> np.ndarray:
        """The world positions of the primitives' reference points, rows as :meth:`primitive_radii` names them.

        Kept between calls: the ``pose-moved`` demon notes each body that moves, and only
        those rows are read again (a rollback, which restores poses without demons,
        makes the rows of the bodies moved since their load be read again). So the
        drivers' broad phase costs what moved.
        """
        return self._broad.centres(self.net)

    def primitives_near(self, point: np.ndarray, distance: float) -> np.ndarray:
        """The rows of the primitives whose bounding spheres come within ``distance`` of ``point``.

        The drivers' broad phase: answered from a spatial grid kept in step with the poses,
        in time that does not grow with the bodies far away.
        """
        return self._broad.near(self.net, point, distance)

    def primitive_index(self) -> dict[str, int]:
        """Each primitive's row in :meth:`primitive_radii` and :meth:`primitive_centres`."""
        return self._broad.index()

    # ------------------------------------------------------------------ contact graph
    def contact_graph(self) -> nx.MultiGraph:
        """Primitive bodies joined by their relations (edge ``kind``), parts of a rigid assembly by ``rigid``.

        Assemblies are not nodes: their parts are. The graph is built from the relation
        frames each time it is asked for, so it is never out of step with them.
        """
        return _graphs.contact_graph(self.net, self.model)

    def search_graph(self, body: str, radius: int | None = None) -> nx.MultiGraph:
        """The contact graph the cooperative search from ``body`` runs on.

        Everything that moves with ``body`` is joined into its group; ``radius`` bounds
        it to a neighbourhood (see :func:`kr.kb.contact_graph.search_graph`).
        """
        return _graphs.search_graph(self.net, self.model, body, radius)

    def neighbourhood_graph(self, body: str, radius: int) -> nx.MultiGraph:
        """The contact graph of the primitives within ``radius`` steps of ``body`` (see
        :func:`kr.kb.contact_graph.neighbourhood_graph`)."""
        return _graphs.neighbourhood_graph(self.net, self.model, body, radius)

    def moving_with(self, body: str) -> tuple[str, ...]:
        """The primitive bodies that move when ``body`` moves, ``body``'s own first."""
        return _graphs.moving_with(self.net, self.model, body)

    def cooperative_order(self, body: str, *, max_size: int | None = None, limit: int | None = None,
                          radius: int | None = None) -> Iterator[tuple[str, ...]]:
        """The sets of bodies to try moving with ``body``, fewest first (paper 8.2, Fig. 17).

        ``radius`` bounds the search to that neighbourhood (the drivers' bounded search);
        stationary bodies end the search along their path.
        """
        return _graphs.cooperative_sets(self.net, self.model, body, max_size=max_size, limit=limit,
                                              radius=radius)

    def contact_tree(self, body: str, max_depth: int | None = None) -> TreeNode:
        """The contact graph from ``body`` expanded to a tree (paper Fig. 18)."""
        return _graphs.contact_tree_of(self.net, self.model, body, max_depth)

    # ------------------------------------------------------------------ writing back
    def to_model(self, tasks: tuple[Task, ...] | None = None) -> AssemblyModel:
        """The knowledge base as a model: the file's geometry, the frames' poses and relations.

        ``tasks`` are the tasks to keep (default: the file's, as loaded); a caller that ran
        some passes the ones not carried out, so the saved file does not run them again.
        """
        return _write.to_model(self.net, self.model, tasks)
