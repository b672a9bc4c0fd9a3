"""Layer 5, planners: the thesis's pList, fList and fCell, and displace's own ``auto``.

A planner builds a search graph over a riddle (:class:`~.base.Graph`: successors,
node identity, step cost) and runs any search of :mod:`displace.search` on it
(:mod:`.base`); :mod:`.registry` names them.  :mod:`.heuristics` holds the
estimates (with :mod:`.link_distance`); :mod:`.cobstacles` and :mod:`.plist_key`
are pList's C-obstacles and cell key.
"""
