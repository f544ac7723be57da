"""The knowledge base: the assembly as a network of frames with demons.

- :mod:`~kr.kb.knowledge_base` -- :class:`KnowledgeBase`, the facade the rest of ``kr``
  and the CLI hold; each of its questions is answered by one of the modules below.
- :mod:`~kr.kb.domain` -- the generic frames and the demons that map relations to
  constraints and compute a body's DOF on demand.
- :mod:`~kr.kb.build` -- the frames built from a model; the collector held off while
  loading, nothing frozen.
- :mod:`~kr.kb.relations` -- adding, dissolving, listing and checking relation frames.
- :mod:`~kr.kb.bodies` -- object names checked, poses, placed features, parts.
- :mod:`~kr.kb.dof_query` -- :class:`~kr.kb.dof_query.DofAnswer`: what bodies can
  still do, on the spot or from the cached ``dof`` slot.
- :mod:`~kr.kb.dof_sources` -- where an answer came from: the relations it follows from,
  or the chain of attachments to the body declared stationary (``kr dof``'s gloss).
- :mod:`~kr.kb.dof_explain` -- :func:`~kr.kb.dof_explain.explain_freedoms`: ``kr dof --explain``'s
  redundant relations and freedoms lacked, in ``kr dof``'s words.
- :mod:`~kr.kb.contact_graph` -- the contact graph, neighbourhoods, and the searches of
  :mod:`kr.search` run on them (paper 8.2).
- :mod:`~kr.kb.broad_phase` -- the bodies' bounding spheres, kept between tasks.
- :mod:`~kr.kb.write_back` -- the knowledge base as a model again.

How it all fits together is told in docs/knowledge-base.md.
"""
