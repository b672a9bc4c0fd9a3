"""Layer 3, motion: moves and the successor function, on the kernel's view of a riddle.

* :mod:`.moves` — :class:`~.moves.Move` values (``Translate``, ``Rotate``) and their text form;
* :mod:`.solution` — :class:`~.solution.Solution`, its :class:`~.solution.Verdict` and
  statistics, the ``displace-solution/1`` file;
* :mod:`.world` — a riddle compiled for the kernel (shapes per pose, the scene of a state);
* :mod:`.move_model` — which stops slides and turns may make (:class:`~.move_model.MoveModel`);
* :mod:`.successors`, :mod:`.stops`, :mod:`.lattice` — the move generator, its stop rules,
  the coordinate lattice; :mod:`.sliding_blocks` — the exact generator for sliding-block puzzles;
* :mod:`.corridors` — what stands in a targeted piece's way to its target;
* :mod:`.keys` — state identity with interchangeable pieces merged.
"""
