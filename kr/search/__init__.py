"""Searches over the contact graph (paper 8.2): attached groups, cooperative order, tree.

- :mod:`~kr.search.groups` -- attached groups and the graph contracted to them.
- :mod:`~kr.search.cooperative` -- the sets of bodies to try moving together, fewest first.
- :mod:`~kr.search.contact_tree` -- the graph-to-tree expansion of paper Fig. 18.

Pure functions of a networkx graph: they know nothing of frames.
"""
