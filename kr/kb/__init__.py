"""The knowledge base: the assembly as a network of frames with demons.

- :mod:`~kr.kb.domain` -- the generic frames and the demons that map relations to
  constraints and compute a body's DOF on demand.
- :mod:`~kr.kb.knowledge_base` -- :class:`KnowledgeBase`: built from a model; its
  queries (DOF, contact graph, groups) and its way back to a model.
"""
