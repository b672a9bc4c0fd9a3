"""Layer 8, benchmarks: the thesis's tables (:mod:`.thesis`), OMPL as a peer (:mod:`.ompl_peer`,
imported lazily; :mod:`.peers`) and scaling on synthetic riddles (:mod:`.scaling`); every
result file records the machine (:mod:`.machine`) and is named for what it holds."""
